"""An independent .glb reader (struct and json only, no glTF library) for the UV-layout tests.

    glb_corner_uvs.py FILE NODE                      -> JSON {"uv": [[u, v], ...], "position": [[x, y, z], ...]},
                                                        one entry per triangle corner of NODE's mesh in file order
    glb_corner_uvs.py FILE NODE X Y Z IMAGE.png      -> JSON {"texel": [x, y], "uv": [u, v], "rgba": [...]}:
                                                        the texel of IMAGE that the point (world space, on the
                                                        mesh) reads through TEXCOORD_0 (glTF: 0,0 = top-left)

Positions are in world space (the node's matrix or TRS applied; the test scenes have no parents).
"""
import json
import struct
import sys

COMPONENT = {5120: ('b', 1), 5121: ('B', 1), 5122: ('h', 2), 5123: ('H', 2), 5125: ('I', 4), 5126: ('f', 4)}
COUNT = {'SCALAR': 1, 'VEC2': 2, 'VEC3': 3, 'VEC4': 4, 'MAT4': 16}


def read_glb(path):
    data = open(path, 'rb').read()
    magic, version, length = struct.unpack_from('<III', data, 0)
    assert magic == 0x46546C67 and version == 2 and length == len(data), 'not a glTF 2.0 binary'
    off, doc, binary = 12, None, b''
    while off < length:
        chunk_len, chunk_type = struct.unpack_from('<II', data, off)
        body = data[off + 8:off + 8 + chunk_len]
        if chunk_type == 0x4E4F534A:
            doc = json.loads(body.decode('utf-8'))
        elif chunk_type == 0x004E4942:
            binary = body
        off += 8 + chunk_len
    return doc, binary


def accessor(doc, binary, index):
    a = doc['accessors'][index]
    view = doc['bufferViews'][a['bufferView']]
    fmt, size = COMPONENT[a['componentType']]
    n = COUNT[a['type']]
    stride = view.get('byteStride', size * n)
    base = view.get('byteOffset', 0) + a.get('byteOffset', 0)
    return [list(struct.unpack_from('<' + fmt * n, binary, base + i * stride)) for i in range(a['count'])]


def node_matrix(node):
    if 'matrix' in node:
        m = node['matrix']
        return [[m[c * 4 + r] for c in range(4)] for r in range(4)]  # row-major from column-major
    t = node.get('translation', [0, 0, 0])
    x, y, z, w = node.get('rotation', [0, 0, 0, 1])
    s = node.get('scale', [1, 1, 1])
    r = [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    return [[r[i][0] * s[0], r[i][1] * s[1], r[i][2] * s[2], t[i]] for i in range(3)] + [[0, 0, 0, 1]]


def corners(path, name):
    doc, binary = read_glb(path)
    node = next(n for n in doc['nodes'] if n.get('name') == name)
    m = node_matrix(node)
    uv, pos = [], []
    for prim in doc['meshes'][node['mesh']]['primitives']:
        p = accessor(doc, binary, prim['attributes']['POSITION'])
        t = accessor(doc, binary, prim['attributes']['TEXCOORD_0'])
        idx = [i[0] for i in accessor(doc, binary, prim['indices'])]
        for i in idx:
            q = p[i]
            pos.append([sum(m[r][c] * (q[c] if c < 3 else 1.0) for c in range(4)) for r in range(3)])
            uv.append(t[i])
    return {'uv': uv, 'position': pos}


def probe(path, name, point, image):
    from PIL import Image
    c = corners(path, name)
    best = None
    for k in range(0, len(c['position']), 3):
        a, b, d = c['position'][k:k + 3]
        # Barycentric coordinates of the point's projection onto the triangle's plane.
        e1 = [b[i] - a[i] for i in range(3)]
        e2 = [d[i] - a[i] for i in range(3)]
        w = [point[i] - a[i] for i in range(3)]
        dot = lambda x, y: sum(x[i] * y[i] for i in range(3))
        d11, d12, d22, w1, w2 = dot(e1, e1), dot(e1, e2), dot(e2, e2), dot(w, e1), dot(w, e2)
        den = d11 * d22 - d12 * d12
        if den <= 0:
            continue
        s = (d22 * w1 - d12 * w2) / den
        t = (d11 * w2 - d12 * w1) / den
        if s < -1e-6 or t < -1e-6 or s + t > 1 + 1e-6:
            continue
        plane = [a[i] + s * e1[i] + t * e2[i] for i in range(3)]
        off = sum((plane[i] - point[i]) ** 2 for i in range(3)) ** 0.5
        if best is None or off < best[0]:
            uv = [(1 - s - t) * c['uv'][k][j] + s * c['uv'][k + 1][j] + t * c['uv'][k + 2][j] for j in range(2)]
            best = (off, uv)
    assert best is not None and best[0] < 1e-4, 'the point is on no triangle of %s' % name
    img = Image.open(image).convert('RGBA')
    x = min(img.width - 1, int(best[1][0] * img.width))
    y = min(img.height - 1, int(best[1][1] * img.height))
    return {'texel': [x, y], 'uv': best[1], 'rgba': list(img.getpixel((x, y)))}


if __name__ == '__main__':
    if len(sys.argv) == 3:
        print(json.dumps(corners(sys.argv[1], sys.argv[2])))
    else:
        print(json.dumps(probe(sys.argv[1], sys.argv[2], [float(v) for v in sys.argv[3:6]], sys.argv[6])))

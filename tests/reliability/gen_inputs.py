"""Binary inputs for the bad-input corpus, made at test time so the repository holds no binaries.

Each generator returns bytes. The valid ones (png, glb, exr) are complete, spec-conforming files, so a
"control" case can show that the reader accepts them and that the truncated or renamed variants fail
because of the damage, not because the generator is wrong.
"""
import json
import struct
import zlib


def png(width=4, height=4):
    """An RGBA 8-bit PNG with a colour ramp."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    rows = b""
    for y in range(height):
        rows += b"\x00" + b"".join(bytes((x * 60 % 256, y * 60 % 256, 128, 255)) for x in range(width))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def _pad4(b, fill=b"\x00"):
    return b + fill * (-len(b) % 4)


def glb(with_uvs=True, degenerate=False):
    """A binary glTF 2.0 file: a 2x2 'plate' quad on y=0 and an 'arm' triangle above it, both with UVs.

    degenerate: the plate's vertices lie on one line (every triangle has zero area)."""
    plate_pos = [(-1, 0, -1), (1, 0, -1), (1, 0, 1), (-1, 0, 1)]
    if degenerate:
        plate_pos = [(-1, 0, 0), (0, 0, 0), (1, 0, 0), (1, 0, 0)]
    plate_uv = [(0, 0), (1, 0), (1, 1), (0, 1)]
    plate_idx = [0, 2, 1, 0, 3, 2]
    arm_pos = [(0, 0.1, 0), (0.2, 0.1, 0), (0, 0.1, 0.2)]
    arm_uv = [(0, 0), (1, 0), (0, 1)]
    arm_idx = [0, 2, 1]

    buf = b""
    views, accessors = [], []

    def add(data, target, count, comp, kind, minmax=None):
        nonlocal buf
        offset = len(buf)
        buf = _pad4(buf + data)
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(data), "target": target})
        acc = {"bufferView": len(views) - 1, "componentType": comp, "count": count, "type": kind}
        if minmax:
            acc["min"], acc["max"] = minmax
        accessors.append(acc)
        return len(accessors) - 1

    def mesh(pos, uv, idx, name):
        lo = [min(p[i] for p in pos) for i in range(3)]
        hi = [max(p[i] for p in pos) for i in range(3)]
        attrs = {"POSITION": add(b"".join(struct.pack("<3f", *p) for p in pos), 34962, len(pos), 5126, "VEC3",
                                 (lo, hi))}
        if with_uvs:
            attrs["TEXCOORD_0"] = add(b"".join(struct.pack("<2f", *t) for t in uv), 34962, len(uv), 5126, "VEC2")
        ind = add(b"".join(struct.pack("<H", i) for i in idx), 34963, len(idx), 5123, "SCALAR")
        return {"name": name, "primitives": [{"attributes": attrs, "indices": ind}]}

    meshes = [mesh(plate_pos, plate_uv, plate_idx, "plate"), mesh(arm_pos, arm_uv, arm_idx, "arm")]
    doc = {
        "asset": {"version": "2.0", "generator": "texgraph reliability corpus"},
        "scene": 0,
        "scenes": [{"nodes": [0, 1]}],
        "nodes": [{"name": "plate", "mesh": 0}, {"name": "arm", "mesh": 1}],
        "meshes": meshes,
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": len(buf)}],
    }
    js = _pad4(json.dumps(doc).encode(), b" ")
    body = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(buf), 0x004E4942) + buf
    return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def exr(width=8, height=8):
    """An uncompressed scanline OpenEXR file with one FLOAT channel 'Y' holding a ramp."""
    def attr(name, kind, value):
        return name.encode() + b"\x00" + kind.encode() + b"\x00" + struct.pack("<i", len(value)) + value

    chlist = b"Y\x00" + struct.pack("<iB3xii", 2, 0, 1, 1) + b"\x00"
    box = struct.pack("<iiii", 0, 0, width - 1, height - 1)
    header = (b"\x76\x2f\x31\x01" + struct.pack("<I", 2) + attr("channels", "chlist", chlist) +
              attr("compression", "compression", b"\x00") + attr("dataWindow", "box2i", box) +
              attr("displayWindow", "box2i", box) + attr("lineOrder", "lineOrder", b"\x00") +
              attr("pixelAspectRatio", "float", struct.pack("<f", 1.0)) +
              attr("screenWindowCenter", "v2f", struct.pack("<ff", 0, 0)) +
              attr("screenWindowWidth", "float", struct.pack("<f", 1.0)) + b"\x00")
    lines = []
    for y in range(height):
        data = b"".join(struct.pack("<f", (x + y * width) / (width * height)) for x in range(width))
        lines.append(struct.pack("<ii", y, len(data)) + data)
    table_end = len(header) + 8 * height
    offsets, pos = [], table_end
    for line in lines:
        offsets.append(pos)
        pos += len(line)
    return header + b"".join(struct.pack("<Q", o) for o in offsets) + b"".join(lines)


def truncated(data, fraction=0.6):
    return data[: int(len(data) * fraction)]


def deep_json(depth=200000):
    """A graph whose params hold an array nested `depth` levels deep (a stack-exhaustion attack)."""
    return ('{"texgraph": 1, "nodes": {"k": {"type": "const.number", "params": {"value": ' + "[" * depth +
            "]" * depth + "}}}}").encode()


def invalid_utf8_json():
    return b'{"texgraph": 1, "description": "caf\xe9 \xff\xfe", "nodes": {"k": {"type": "const.number"}}}'


def wide_json(count=10000):
    """One math.add summing `count` const.number nodes of value 1 (a wide graph)."""
    nodes = {f"k{i}": {"type": "const.number", "params": {"value": 1}} for i in range(count)}
    nodes["sum"] = {"type": "math.add", "inputs": {"values": [f"k{i}" for i in range(count)]}}
    nodes["w"] = {"type": "util.write_number", "inputs": {"in": "sum"}, "params": {"path": "sum.txt"}}
    return json.dumps({"texgraph": 1, "nodes": nodes, "outputs": ["w"]}).encode()


def deep_chain_json(count=10000):
    """A chain of `count` math.add nodes, each adding 1 to the previous one (a deep graph)."""
    nodes = {"n0": {"type": "math.add", "params": {"offset": 1}}}
    for i in range(1, count):
        nodes[f"n{i}"] = {"type": "math.add", "inputs": {"values": [f"n{i - 1}"]}, "params": {"offset": 1}}
    nodes["w"] = {"type": "util.write_number", "inputs": {"in": f"n{count - 1}"}, "params": {"path": "chain.txt"}}
    return json.dumps({"texgraph": 1, "nodes": nodes, "outputs": ["w"]}).encode()


def deep_cycle_json(count=10000):
    """A cycle through `count` nodes: the cycle report must not recurse per node."""
    nodes = {f"n{i}": {"type": "math.add", "inputs": {"values": [f"n{(i + 1) % count}"]}} for i in range(count)}
    return json.dumps({"texgraph": 1, "nodes": nodes, "outputs": ["n0"]}).encode()


def deep_set_args(depth=50000):
    """A --set whose value nests `depth` arrays (one argument stays under Linux's 128 KiB limit)."""
    return ["--set", "value=" + "[" * depth + "]" * depth]


def invalid_utf8_set_args():
    """A --set whose bare-string value is Latin-1, not UTF-8 (found by fuzz_set_value)."""
    return [b"--set", b"value=caf\xe9"]


ARG_GENERATORS = {"deep_set": deep_set_args, "invalid_utf8_set": invalid_utf8_set_args}

GENERATORS = {
    "png": png,
    "glb": glb,
    "glb_no_uvs": lambda: glb(with_uvs=False),
    "glb_degenerate": lambda: glb(degenerate=True),
    "glb_truncated": lambda: truncated(glb()),
    "glb_header_only": lambda: glb()[:12],
    "exr": exr,
    "exr_truncated": lambda: truncated(exr()),
    "exr_header_only": lambda: exr()[:40],
    "deep_json": deep_json,
    "invalid_utf8_json": invalid_utf8_json,
    "binary_json": png,
    "wide_json": wide_json,
    "deep_chain_json": deep_chain_json,
    "deep_cycle_json": deep_cycle_json,
}

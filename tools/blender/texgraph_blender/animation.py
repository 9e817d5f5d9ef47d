"""Reads the parts' evaluated meshes from Blender's depsgraph, frame by frame (modifiers, constraints,
drivers, armatures and shape keys as Blender evaluates them), into arrays for a texgraph.Scene.

Reading steps scene.frame_set, so it runs on Blender's main thread: `AnimationReader.step()` reads a
few frames per call, so a modal operator can keep the UI alive and cancel between calls."""
import numpy as np


class TopologyChanged(RuntimeError):
    pass


def _world_points(obj_eval, mesh):
    n = len(mesh.vertices)
    co = np.empty(n * 3, np.float32)
    mesh.vertices.foreach_get("co", co)
    m = np.array(obj_eval.matrix_world, dtype=np.float64)
    return (co.reshape(-1, 3).astype(np.float64) @ m[:3, :3].T + m[:3, 3]).astype(np.float32)


def _topology(mesh, uv_names):
    mesh.calc_loop_triangles()
    tris = np.empty(len(mesh.loop_triangles) * 3, np.uint32)
    mesh.loop_triangles.foreach_get("loops", tris)
    corners = np.empty(len(mesh.loops), np.uint32)
    mesh.loops.foreach_get("vertex_index", corners)
    uvs = {}
    for name in uv_names:
        layer = mesh.uv_layers.get(name)
        if layer is None:
            continue
        uv = np.empty(len(mesh.loops) * 2, np.float32)
        layer.data.foreach_get("uv", uv)
        uvs[name] = uv.reshape(-1, 2)
    return tris.reshape(-1, 3), corners, uvs


class AnimationReader:
    """Reads `objects` (names) over frames [first, last]; `uv_maps` maps a name to the UV maps kept."""

    def __init__(self, context, objects, uv_maps, first, last):
        self.context = context
        self.objects = list(objects)
        self.uv_maps = uv_maps
        self.frames = list(range(first, last + 1))
        self.next = 0
        self.topology = {}
        self.points = {name: [] for name in self.objects}
        self.saved_frame = (context.scene.frame_current, context.scene.frame_subframe)

    @property
    def fraction(self):
        return self.next / max(1, len(self.frames))

    @property
    def done(self):
        return self.next >= len(self.frames)

    def step(self, count=1):
        scene = self.context.scene
        for _ in range(count):
            if self.done:
                return
            frame = self.frames[self.next]
            scene.frame_set(frame)
            depsgraph = self.context.evaluated_depsgraph_get()
            for name in self.objects:
                obj = scene.objects[name].evaluated_get(depsgraph)
                mesh = obj.to_mesh()
                try:
                    pts = _world_points(obj, mesh)
                    if name not in self.topology:
                        self.topology[name] = _topology(mesh, self.uv_maps.get(name, ()))
                    elif len(pts) != len(self.points[name][0]):
                        raise TopologyChanged(
                            f"'{name}' has {len(pts)} vertices at frame {frame} but "
                            f"{len(self.points[name][0])} at frame {self.frames[0]}: its topology changes "
                            "(a modifier adds or removes geometry); apply it or bake it to a mesh cache")
                    self.points[name].append(pts)
                finally:
                    obj.to_mesh_clear()
            self.next += 1

    def restore_frame(self):
        frame, sub = self.saved_frame
        self.context.scene.frame_set(frame, subframe=sub)

    def scene(self, texgraph, fps, texture_uv):
        """The texgraph.Scene; texture_uv maps an object name to the UV map its textures use."""
        s = texgraph.Scene(fps=fps, frames=[float(f) for f in self.frames])
        for name in self.objects:
            tris, corners, uvs = self.topology[name]
            s.add_object(name, positions=np.stack(self.points[name]), triangles=tris, corners=corners,
                         uvs=uvs or None, texture_uv=texture_uv.get(name) if uvs else None)
        return s

    def surface_area(self, names):
        """World-space area of the objects' surfaces at the first frame read."""
        total = 0.0
        for name in names:
            tris, corners, _ = self.topology[name]
            p = self.points[name][0][corners[tris]].astype(np.float64)  # (triangles, 3, 3)
            total += 0.5 * float(np.linalg.norm(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]), axis=1).sum())
        return total

    def closest_approach(self, scratchers, scratchee, max_frames=64, max_points=4000):
        """(distance, frame) of the scratchers' vertices' closest approach to the scratchee's surface."""
        from mathutils.bvhtree import BVHTree

        tris = self.topology[scratchee][0]
        corners = self.topology[scratchee][1]
        faces = corners[tris].tolist()
        best = (float("inf"), self.frames[0])
        step = max(1, len(self.frames) // max_frames)
        for k in range(0, len(self.frames), step):
            tree = BVHTree.FromPolygons(self.points[scratchee][k].tolist(), faces)
            for name in scratchers:
                pts = self.points[name][k]
                for p in pts[:: max(1, len(pts) // max_points)]:
                    hit = tree.find_nearest(p.tolist())
                    if hit[0] is not None and hit[3] < best[0]:
                        best = (hit[3], self.frames[k])
        return best

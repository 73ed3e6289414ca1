"""Skinned and morphing meshes (glTF skins and morph targets through assimp) against an
independent reading of the same glTF files: its accessors decoded here with numpy, the joints'
world matrices composed from the nodes and the animation's keys, linear blend skinning and
blended targets computed as the glTF specification says. Then the renderers and the lines of an
animated frame against the mesh posed at that frame's time."""

import base64
import json
import pathlib

import numpy as np
import pytest

import depict
from conftest import data_file

SKIN = "deb/usr/share/assimp/models/glTF2/simple_skin/simple_skin.gltf"
MORPH = ("deb/usr/share/assimp/models/glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/"
         "AnimatedMorphCube.gltf")


class Gltf:
    """A glTF file's JSON and accessors (embedded or side buffers), as numpy arrays."""

    def __init__(self, path):
        self.path = pathlib.Path(path)
        self.doc = json.loads(self.path.read_text())
        self.buffers = []
        for b in self.doc["buffers"]:
            uri = b["uri"]
            self.buffers.append(base64.b64decode(uri.split(",", 1)[1]) if uri.startswith("data:")
                                else (self.path.parent / uri).read_bytes())

    def accessor(self, i):
        a = self.doc["accessors"][i]
        view = self.doc["bufferViews"][a["bufferView"]]
        n = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}[a["type"]]
        dtype = np.dtype({5126: np.float32, 5123: np.uint16, 5125: np.uint32,
                          5121: np.uint8}[a["componentType"]])
        stride = view.get("byteStride", n * dtype.itemsize)
        raw = self.buffers[view["buffer"]]
        start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
        return np.array([np.frombuffer(raw, dtype, n, start + k * stride)
                         for k in range(a["count"])], dtype=np.float64)

    def sampler(self, channel):
        s = self.doc["animations"][0]["samplers"][channel["sampler"]]
        return self.accessor(s["input"])[:, 0], self.accessor(s["output"])


def rotation(q):
    x, y, z, w = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def trs(t=(0, 0, 0), q=(0, 0, 0, 1), s=(1, 1, 1)):
    m = np.eye(4)
    m[:3, :3] = rotation(np.asarray(q, dtype=float)) * np.asarray(s, dtype=float)
    m[:3, 3] = t
    return m


def slerp(a, b, u):
    if np.dot(a, b) < 0:
        b = -b
    angle = np.arccos(np.clip(np.dot(a, b), -1, 1))
    if angle < 1e-6:
        return a
    return (np.sin((1 - u) * angle) * a + np.sin(u * angle) * b) / np.sin(angle)


def keyed(times, values, t, mix):
    if t <= times[0]:
        return values[0]
    if t >= times[-1]:
        return values[-1]
    i = int(np.searchsorted(times, t, side="right"))
    u = (t - times[i - 1]) / (times[i] - times[i - 1])
    return mix(values[i - 1], values[i], u)


def same_points(got, want, tol):
    """Each vertex of one set within tol of one of the other's (welding merges copies)."""
    d = np.sqrt(((got[:, None, :] - want[None, :, :]) ** 2).sum(-1))
    return max(d.min(axis=1).max(), d.min(axis=0).max()) < tol


def skinned_positions(g, t):
    # simple_skin: the mesh node (0) has no transform, joints are nodes 1 and 2 (2 a child of
    # 1), the animation turns node 2.
    doc = g.doc
    prim = doc["meshes"][0]["primitives"][0]
    pos = g.accessor(prim["attributes"]["POSITION"])
    joints = g.accessor(prim["attributes"]["JOINTS_0"]).astype(int)
    weights = g.accessor(prim["attributes"]["WEIGHTS_0"])
    skin = doc["skins"][0]
    ibm = g.accessor(skin["inverseBindMatrices"]).reshape(-1, 4, 4).transpose(0, 2, 1)
    local = {i: trs(n.get("translation", (0, 0, 0)), n.get("rotation", (0, 0, 0, 1)),
                    n.get("scale", (1, 1, 1))) for i, n in enumerate(doc["nodes"])}
    for ch in doc["animations"][0]["channels"]:
        times, values = g.sampler(ch)
        node = doc["nodes"][ch["target"]["node"]]
        assert ch["target"]["path"] == "rotation"
        q = keyed(times, values, t, slerp)
        local[ch["target"]["node"]] = trs(node.get("translation", (0, 0, 0)), q)
    parent = {c: i for i, n in enumerate(doc["nodes"]) for c in n.get("children", [])}

    def world(i):
        return local[i] if i not in parent else world(parent[i]) @ local[i]

    mats = [world(j) @ ibm[k] for k, j in enumerate(skin["joints"])]
    out = np.zeros_like(pos)
    for v in range(len(pos)):
        p = np.append(pos[v], 1.0)
        out[v] = sum(weights[v, k] * (mats[joints[v, k]] @ p)[:3] for k in range(4))
    return out


def test_a_skinned_mesh_deforms_as_its_keys_say():
    path = data_file(SKIN)
    g = Gltf(path)
    mesh = depict.Mesh.load(str(path))
    assert mesh.deforms
    # At keys (0.5 s apart: 45° steps) and between them (slerp).
    for t in (0.0, 0.5, 1.0, 1.25, 2.0, 3.7, 5.5):
        assert same_points(mesh.at(t).vertices, skinned_positions(g, t), 1e-4), t
    # Bent by 90° at 1 s: the tip (0, 2) is swung round the joint to x = -1.
    assert mesh.at(1.0).vertices[:, 0].min() < -0.99


def test_morph_targets_blend_as_their_keys_say():
    path = data_file(MORPH)
    g = Gltf(path)
    prim = g.doc["meshes"][0]["primitives"][0]
    base = g.accessor(prim["attributes"]["POSITION"])
    targets = [g.accessor(tg["POSITION"]) for tg in prim["targets"]]
    times, weights = g.sampler(g.doc["animations"][0]["channels"][0])
    weights = weights.reshape(len(times), -1)
    node = g.doc["nodes"][0]
    place = trs((0, 0, 0), node["rotation"], node["scale"])
    mesh = depict.Mesh.load(str(path))
    assert mesh.deforms
    for t in (times[0], times[30], 0.5 * (times[40] + times[41]), times[-1], 2.5):
        w = keyed(times, weights, t, lambda a, b, u: a + u * (b - a))
        want = (base + sum(w[k] * targets[k] for k in range(len(targets)))) @ place[:3, :3].T
        assert same_points(mesh.at(t).vertices, want, 1e-4), t
    # The squash is real: at 1 s the cube is shorter than at rest along the node's axis.
    assert np.ptp(mesh.at(1.0).vertices[:, 2]) < 0.8 * np.ptp(mesh.at(0.0).vertices[:, 2])


CAMERA = {"eye": (0.0, 1.0, 6.0), "direction": (0.0, 0.0, -1.0), "up": (0.0, 1.0, 0.0),
          "fov": 40}


def test_an_animated_frame_is_the_mesh_posed_at_its_time():
    # The lines and the toon picture of frame k of the animation (fps 4: t = k / 4) are those of
    # the mesh posed at that time, drawn still: the renderers take the deformed vertices.
    path = str(data_file(SKIN))
    mesh = depict.Mesh.load(path)
    moving = dict(CAMERA, animation=0, fps=4)
    drawings, _ = depict.lines(path, size=(160, 120), camera=moving, frames=5, kinds="silhouette,border")
    frames, _ = depict.render(path, "toon", size=(160, 120), camera=moving, frames=5)
    for k in (0, 2, 4):
        still = mesh.at(k / 4)
        want, _ = depict.lines(still, size=(160, 120), camera=CAMERA, kinds="silhouette,border")
        got_pts = np.concatenate([s.points for s in drawings[k].strokes])
        want_pts = np.concatenate([s.points for s in want[0].strokes])
        assert same_points(got_pts, want_pts, 0.05), k
        picture, _ = depict.render(still, "toon", size=(160, 120), camera=CAMERA)
        a = frames[k].to_numpy("float32", "srgb")
        b = picture[0].to_numpy("float32", "srgb")
        # The same pixels but along the edges, where the fitted frame's rounding may flip one.
        assert (np.abs(a - b).max(axis=2) > 2 / 255).mean() < 0.01, k
    # And the frames differ: the strip bends (what it covers is not the same).
    def covered(f):
        return f.to_numpy("float32")[..., :3].min(axis=2) < 0.99
    assert (covered(frames[0]) != covered(frames[4])).mean() > 0.02


def test_painterly_strokes_ride_the_bending_surface():
    # Painted at frame 2 (1 s: bent 90°), the strokes cover where the bent strip is (the toon
    # picture of Mesh.at(1.0)), not where the straight strip was: their anchors follow the skin.
    path = str(data_file(SKIN))
    mesh = depict.Mesh.load(path)
    frames, _ = depict.render(path, "painterly", size=(160, 120), frames=3,
                              camera=dict(CAMERA, animation=0, fps=2))
    paper = frames[0].to_numpy("float32")[0, 0, :3]

    def painted(f):
        return np.abs(f.to_numpy("float32")[..., :3] - paper).max(axis=2) > 0.02

    def covered(t):
        f, _ = depict.render(mesh.at(t), "toon", size=(160, 120), camera=CAMERA)
        return f[0].to_numpy("float32")[..., :3].min(axis=2) < 0.99

    def iou(a, b):
        return (a & b).sum() / max(1, (a | b).sum())

    strokes = painted(frames[2])
    bent, straight = iou(strokes, covered(1.0)), iou(strokes, covered(0.0))
    assert bent > 0.7 and bent > straight + 0.2, (bent, straight)

"""depict.Mesh, depict.render and depict.lines against depict render / depict lines: the same
pixels and lines for the same arguments (these need an OpenGL context: llvmpipe in CI)."""

import json
import pathlib

import numpy as np
import pytest

import depict
from conftest import SOURCE_DIR, data_file, run_cli

SIZE = (160, 120)


def cli_frames(tmp_path, *args, frames=1):
    out = tmp_path / "cli.png"
    run_cli("render", *args, "-o", out, "--size", f"{SIZE[0]}x{SIZE[1]}", "--frames", frames)
    if frames == 1:
        return [out.read_bytes()]
    return [(tmp_path / f"cli_{i:04d}.png").read_bytes() for i in range(frames)]


@pytest.mark.parametrize("style", ["toon", "xtoon-dof-blur", "halftone"])
def test_one_frame_is_the_cli_png(tmp_path, style):
    frames, report = depict.render("builtin:torus", style, size=SIZE)
    assert len(frames) == 1 and isinstance(frames[0], depict.Image)
    assert (frames[0].width, frames[0].height) == SIZE
    assert frames[0].to_png() == cli_frames(tmp_path, "builtin:torus", "--style", style)[0]
    assert report["size"] == list(SIZE) and len(report["frames"]) == 1


def test_painterly_sequence_with_a_camera_is_the_cli_sequence(tmp_path):
    mesh = depict.Mesh.load("builtin:sphere")
    frames, report = depict.render(mesh, "painterly", size=SIZE, frames=3, seed=7,
                                   camera={"view": (0.2, -0.3, -1.0), "path": "orbit:40"})
    cli = cli_frames(tmp_path, "builtin:sphere", "--style", "painterly", "--seed", 7,
                     "--view", "0.2,-0.3,-1", "--camera-path", "orbit:40", frames=3)
    assert [f.to_png() for f in frames] == cli
    assert report["shading"] == "painterly"
    assert all(f["layers"] and f["layers"][0]["strokes"] > 0 for f in report["frames"])


def test_passes_composite_to_the_cli_frame(tmp_path):
    """The passes of render --passes from Python: the frame is the CLI's PNG (passes change
    nothing), and the colour passes over the background give it back (2 codes of 8-bit sRGB)."""
    frames, report = depict.render("builtin:torus", "hatching", size=SIZE, passes="all")
    assert frames[0].to_png() == cli_frames(tmp_path, "builtin:torus", "--style", "hatching")[0]
    passes = report["passes"][0]
    assert list(passes) == ["surface", "marks", "lines_silhouette", "depth", "normal", "object",
                            "motion", "tone", "highlight"]
    assert passes["normal"].shape == (SIZE[1], SIZE[0], 3)
    assert passes["depth"].shape == (SIZE[1], SIZE[0], 1)
    bg = np.array(report["background"], dtype=np.float32)
    out = np.broadcast_to(bg[:3] * bg[3], (SIZE[1], SIZE[0], 3)).copy()
    for name in ("surface", "marks", "lines_silhouette"):
        p = passes[name]
        out = p[..., :3] + out * (1.0 - p[..., 3:4])
    picture = frames[0].to_numpy()[..., :3].astype(np.float64)  # 8-bit sRGB codes
    srgb = np.where(out <= 0.0031308, 12.92 * out, 1.055 * np.power(np.maximum(out, 0), 1 / 2.4) - 0.055)
    assert np.max(np.abs(np.round(srgb * 255) - picture)) <= 2


def test_on_twos_holds_the_painting():
    frames, report = depict.render("builtin:torus", "painterly", size=SIZE, frames=4, on=2,
                                   camera={"path": "orbit:60"})
    assert report["key_frames"] == [0, 2]
    assert [f["held"] for f in report["frames"]] == [False, True, False, True]
    assert frames[0].to_png() == frames[1].to_png() != frames[2].to_png() == frames[3].to_png()
    with pytest.raises(depict.InputError, match="not a timing"):
        depict.render("builtin:torus", on=0)
    with pytest.raises(depict.InputError, match="unknown pass"):
        depict.render("builtin:torus", passes="shadow")


def test_style_dict_is_the_style_file(tmp_path):
    doc = json.loads((SOURCE_DIR / "data/styles/warm.json").read_text())
    frames, _ = depict.render("builtin:cube", doc, size=SIZE)
    assert frames[0].to_png() == cli_frames(tmp_path, "builtin:cube", "--style", "warm")[0]
    # A changed parameter changes the picture (the dict is really read).
    doc["background"] = "#000000"
    dark, _ = depict.render("builtin:cube", doc, size=SIZE)
    assert dark[0].to_numpy()[0, 0, 0] == 0
    assert frames[0].to_numpy()[0, 0, 0] == 0xFA


def test_mesh_from_arrays():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64)
    f = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    m = depict.Mesh(v, f)
    assert (m.vertex_count, m.triangle_count) == (4, 4)
    np.testing.assert_array_equal(m.vertices, v.astype(np.float32))
    np.testing.assert_array_equal(m.faces, f)
    np.testing.assert_allclose(np.linalg.norm(m.normals, axis=1), 1.0, atol=1e-6)
    frames, _ = depict.render(m, "lambert", size=(64, 48))
    px = frames[0].to_numpy()
    assert (px[:, :, :3] != px[0, 0, :3]).any()  # something was drawn over the background


def test_loaded_mesh_is_the_file(tmp_path):
    obj = tmp_path / "tri.obj"
    obj.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")
    m = depict.Mesh.load(str(obj))
    assert m.triangle_count == 4
    frames, _ = depict.render(m, "toon", size=SIZE)
    assert frames[0].to_png() == cli_frames(tmp_path, obj, "--style", "toon")[0]


@pytest.mark.parametrize("vertices, faces, message", [
    (np.zeros((3, 2)), [[0, 1, 2]], "shape"),
    ([[0, 0, 0], [1, 0, 0], [0, np.nan, 0]], [[0, 1, 2]], "not finite"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 5]], "vertex 5"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, -1]], "vertex -1"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0.5, 1, 2]], "integer"),
])
def test_bad_mesh_arrays_are_input_errors(vertices, faces, message):
    with pytest.raises(depict.InputError, match=message):
        depict.Mesh(vertices, faces)


def test_bad_render_arguments_are_input_errors(tmp_path):
    with pytest.raises(depict.InputError, match="nope"):
        depict.render("builtin:torus", "nope", size=SIZE)
    with pytest.raises(depict.InputError, match="thresholds"):
        depict.render("builtin:torus", {"shading": "toon", "toon": {"thresholds": "x"}})
    with pytest.raises(depict.InputError, match="frames"):
        depict.render("builtin:torus", frames=0)
    with pytest.raises(depict.InputError, match="camera"):
        depict.render("builtin:torus", camera={"zoom": 2})
    with pytest.raises(depict.InputError, match="missing.obj"):
        depict.render(str(tmp_path / "missing.obj"))
    with pytest.raises(depict.InputError, match="size"):
        depict.render("builtin:torus", size=(0, 10))


def test_lines_are_the_cli_svg(tmp_path):
    drawings, report = depict.lines("builtin:torus", size=SIZE, kinds="silhouette,crease")
    out = tmp_path / "lines.svg"
    run_cli("lines", "builtin:torus", "-o", out, "--size", f"{SIZE[0]}x{SIZE[1]}",
            "--kinds", "silhouette,crease")
    assert drawings[0].to_svg() == out.read_text()
    assert report["frames"][0]["strokes"] == len(drawings[0]) > 0
    assert {s.nature for s in drawings[0].strokes} <= {"silhouette", "crease"}


def test_sphere_silhouette_radius():
    # A sphere's silhouette is a circle round the frame's centre (the camera frames the sphere):
    # every sample at one distance from it, the sphere filling the frame but for its margin.
    drawings, _ = depict.lines("builtin:sphere", size=(400, 400), kinds="silhouette")
    pts = np.concatenate([s.points for s in drawings[0].strokes])
    r = np.linalg.norm(pts - [200, 200], axis=1)
    assert r.std() / r.mean() < 0.01
    assert 150 < r.mean() < 200


def test_materials_and_file_cameras_are_the_clis(tmp_path):
    """The mesh file's materials (Mesh.materials, color="material") and cameras (Mesh.cameras,
    camera={"camera": ...}) give depict render --color and --camera's pixels."""
    truck = data_file("deb/usr/share/assimp/models/glTF/CesiumMilkTruck/CesiumMilkTruck.gltf")
    mesh = depict.Mesh.load(str(truck))
    names = [m["name"] if m else None for m in mesh.materials]
    assert len(names) == len(mesh.object_names)
    assert names.count("Effect-wheels") == 2
    glass = next(m for m in mesh.materials if m and m["name"] == "Effect-glass")
    assert glass["color"][1] == pytest.approx(0.0405063, abs=1e-6) and glass["texture"] is None
    frames, _ = depict.render(mesh, "hatching", size=SIZE, color="material")
    assert frames[0].to_png() == cli_frames(tmp_path, str(truck), "--style", "hatching",
                                            "--color", "material")[0]
    with pytest.raises(depict.InputError, match="give style, material or tint"):
        depict.render(mesh, "toon", size=SIZE, color="materials")

    cams = data_file("deb/usr/share/assimp/models/glTF2/cameras/Cameras.gltf")
    cameras = depict.Mesh.load(str(cams)).cameras
    assert [c["name"] for c in cameras] == ["nodes[1]", "nodes[2]"]
    assert [c["orthographic"] for c in cameras] == [False, True]
    frames, _ = depict.render(str(cams), "warm", size=SIZE, camera={"camera": "nodes[1]"})
    assert frames[0].to_png() == cli_frames(tmp_path, str(cams), "--style", "warm",
                                            "--camera", "0")[0]
    with pytest.raises(depict.InputError, match="view and fov only without it"):
        depict.render(str(cams), "warm", size=SIZE, camera={"camera": "0", "view": (0, 0, -1)})
    assert cameras[1]["half_height"] == pytest.approx(1.0)
    frames, _ = depict.render(str(cams), "xtoon-plastic", size=SIZE, camera={"camera": 1})
    assert frames[0].to_png() == cli_frames(tmp_path, str(cams), "--style", "xtoon-plastic",
                                            "--camera", "nodes[2]")[0]


def test_file_animation_is_the_clis(tmp_path):
    nested = data_file("deb/usr/share/assimp/models/Collada/anims_with_full_rotations_between_keys.DAE")
    frames, _ = depict.render(str(nested), "toon", size=SIZE, frames=3,
                              camera={"animation": 0, "fps": 0.25})
    cli = cli_frames(tmp_path, str(nested), "--style", "toon", "--animation", "0", "--fps", "0.25",
                     frames=3)
    assert [f.to_png() for f in frames] == cli
    assert frames[0].to_png() != frames[1].to_png()
    with pytest.raises(depict.InputError, match="no such animation"):
        depict.render(str(nested), size=SIZE, camera={"animation": "walk"})


def test_orthographic_framing_is_the_clis(tmp_path):
    for style in ("toon", "painterly"):
        frames, _ = depict.render("builtin:pair", style, size=SIZE,
                                  camera={"orthographic": True, "view": (1, -0.5, -1)})
        assert frames[0].to_png() == cli_frames(tmp_path, "builtin:pair", "--style", style,
                                                "--orthographic", "--view", "1,-0.5,-1")[0]
    with pytest.raises(depict.InputError, match="no field of view"):
        depict.render("builtin:sphere", size=SIZE, camera={"orthographic": True, "fov": 20})
    with pytest.raises(depict.InputError, match="expected True or False"):
        depict.render("builtin:sphere", size=SIZE, camera={"orthographic": 1})


def test_file_lights_are_the_clis(tmp_path):
    lamp = data_file("deb/usr/share/assimp/models/Collada/lights.dae")
    frames, _ = depict.render(str(lamp), "lambert", size=SIZE, lights="file")
    assert frames[0].to_png() == cli_frames(tmp_path, str(lamp), "--style", "lambert",
                                            "--lights", "file")[0]
    with pytest.raises(depict.InputError, match="defines no light"):
        depict.render("builtin:sphere", size=SIZE, lights="file")


def test_scene_document_is_the_clis(tmp_path):
    # A hatched torus (its pattern tracked over the frames) beside a flat red sphere.
    scene = tmp_path / "scene.json"
    scene.write_text(json.dumps({
        "meshes": "builtin:pair",
        "styles": {"ink": "hatching",
                   "flat": {"renderer": "toon", "toon": {"ramp": ["#ff0000"]}}},
        "style": "flat",
        "objects": [{"match": "torus", "style": "ink", "layer": 1}],
        "size": [96, 64], "frames": 3, "camera": {"path": "orbit:30"}}))
    # size= replaces the document's, as cli_frames's --size does.
    frames, report = depict.render_scene(scene, size=SIZE)
    assert report["styles"] == ["ink", "flat"]
    assert [o["style"] for o in report["objects"]] == ["ink", "flat"]
    assert [f.to_png() for f in frames] == cli_frames(tmp_path, str(scene), frames=3)
    # Left None, the document's values: its size; frames=1 replaces its three.
    one, report = depict.render_scene(scene, frames=1)
    assert (one[0].width, one[0].height) == (96, 64)
    assert len(one) == 1 and report["frames"] == 1
    scene.write_text(json.dumps({"meshes": "builtin:pair",
                                 "objects": [{"match": "cube*", "style": "toon"}]}))
    with pytest.raises(depict.InputError, match=r"objects\[0\]\.match: 'cube\*' matches no object"):
        depict.render_scene(scene)


def test_a_camera_by_its_pose_and_a_mesh_of_objects():
    # A unit sphere from (0, 0, 4), fov 40°: the silhouette's radius is
    # tan(asin(1/4)) / tan(20°) of the half height, in pixels.
    import math
    sphere = depict.Mesh.load("builtin:sphere")
    w, h = 400, 300
    drawings, _ = depict.lines(sphere, size=(w, h), kinds="silhouette",
                               camera={"eye": (0, 0, 4), "direction": (0, 0, -1), "up": (0, 1, 0),
                                       "fov": 40})
    want = math.tan(math.asin(0.25)) / math.tan(math.radians(20)) * h / 2
    pts = np.concatenate([s.points for s in drawings[0].strokes])
    radii = np.hypot(pts[:, 0] - w / 2, pts[:, 1] - h / 2)
    assert abs(radii.mean() - want) < 0.01 * want and radii.std() < 0.01 * want
    # Two objects from arrays: their lines in a layer each, named as given.
    v = np.concatenate([sphere.vertices, sphere.vertices + (3, 0, 0)])
    f = np.concatenate([sphere.faces, sphere.faces + len(sphere.vertices)])
    ids = np.repeat([0, 1], len(sphere.vertices))
    two = depict.Mesh(v, f, object_ids=ids, object_names=["left", "right"])
    assert two.object_names == ["left", "right"]
    drawings, _ = depict.lines(two, size=(w, h), kinds="silhouette")
    assert {s.category for s in drawings[0].strokes} == {"left", "right"}
    with pytest.raises(depict.InputError, match="needs eye and direction"):
        depict.lines(sphere, camera={"eye": (0, 0, 4)})
    with pytest.raises(depict.InputError, match="2 object names for 1 objects"):
        depict.Mesh(sphere.vertices, sphere.faces, object_names=["a", "b"])
    with pytest.raises(depict.InputError, match="one id per vertex"):
        depict.Mesh(sphere.vertices, sphere.faces, object_ids=[0, 1])


def test_a_scene_given_in_memory_is_the_files():
    # The Blender add-on's render engine: a scene document as a dict and its mesh as arrays.
    # builtin:pair rebuilt from its own arrays renders as the document naming it, byte for byte.
    pair = depict.Mesh.load("builtin:pair")
    rebuilt = depict.Mesh(pair.vertices, pair.faces, normals=pair.normals,
                          object_ids=pair.object_ids, object_names=pair.object_names)
    doc = {"styles": {"ink": "hatching", "flat": "toon"}, "style": "flat",
           "objects": [{"match": "torus", "style": "ink", "layer": 1}], "size": list(SIZE)}
    want, _ = depict.render_scene(dict(doc, meshes="builtin:pair"))
    got, report = depict.render_scene(doc, mesh=rebuilt)
    assert got[0].to_png() == want[0].to_png()
    assert [o["style"] for o in report["objects"]] == ["ink", "flat"]
    with pytest.raises(depict.InputError, match="meshes: the scene's mesh is given"):
        depict.render_scene(dict(doc, meshes="builtin:pair"), mesh=rebuilt)
    with pytest.raises(depict.InputError, match="meshes: required"):
        depict.render_scene(doc)
    with pytest.raises(depict.InputError, match="mesh= goes with a document given as a dict"):
        depict.render_scene("scene.json", mesh=rebuilt)


def two_spheres(**kwargs):
    sphere = depict.Mesh.load("builtin:sphere")
    n = len(sphere.vertices)
    return depict.Mesh(np.concatenate([sphere.vertices - (1.5, 0, 0), sphere.vertices + (1.5, 0, 0)]),
                       np.concatenate([sphere.faces, sphere.faces + n]),
                       object_ids=np.repeat([0, 1], n), object_names=["left", "right"], **kwargs)


FRONT = {"eye": (0, 0, 8), "direction": (0, 0, -1), "up": (0, 1, 0), "fov": 40}


def test_a_meshs_materials_and_lights_from_arrays():
    # Materials: each sphere in its base colour (color="material"); a material glob picks the
    # blue one's style.
    mesh = two_spheres(materials=[{"name": "Red paint", "color": (0.8, 0.05, 0.05)},
                                  {"name": "Blue paint", "color": (0.05, 0.05, 0.8, 1.0)}],
                       object_materials=[0, 1])
    frames, report = depict.render_scene(
        {"styles": {"flat": "toon", "ink": "hatching"}, "style": "flat",
         "objects": [{"material": "Blue*", "style": "ink"}]},
        mesh=mesh, size=(200, 100), camera=FRONT, color="material")
    assert [o["style"] for o in report["objects"]] == ["flat", "ink"]
    px = frames[0].to_numpy("float32", "linear")
    left = px[50, 74, :3]  # the left sphere's centre (17 pixels to the unit at 8, 40°)
    assert left[0] > 2 * left[2], f"the red sphere is red: {left}"
    # Lights (what --lights file takes): a directional light travelling toward -x lights the
    # spheres' +x sides (the picture's right: the camera looks down -z with y up), and back.
    def sides(direction):
        m = two_spheres(lights=[{"type": "directional", "direction": direction}])
        f, _ = depict.render_scene({"style": "lambert"}, mesh=m, size=(200, 100), camera=FRONT,
                                   lights="file")
        lum = f[0].to_numpy("float32", "linear")[..., :3].sum(axis=2)
        return lum[45:55, 60:68].mean(), lum[45:55, 80:88].mean()  # the left sphere's sides
    west, east = sides((-1, 0, 0))
    assert east > west + 0.2, (west, east)
    west, east = sides((1, 0, 0))
    assert west > east + 0.2, (west, east)
    with pytest.raises(depict.InputError, match=r"materials\[0\]\.color: each component"):
        two_spheres(materials=[{"name": "x", "color": (2, 0, 0)}], object_materials=[0, 0])
    with pytest.raises(depict.InputError, match="1 object_materials for 2 objects"):
        two_spheres(materials=[{"name": "x", "color": (1, 0, 0)}], object_materials=[0])
    with pytest.raises(depict.InputError, match="give materials and object_materials together"):
        two_spheres(materials=[{"name": "x", "color": (1, 0, 0)}])
    with pytest.raises(depict.InputError, match=r"lights\[0\]\.type: directional, point or spot"):
        two_spheres(lights=[{"type": "area"}])


def test_an_orthographic_camera_by_its_pose():
    # half_height 2 over 120 pixels: the unit sphere's silhouette is 30 pixels in radius.
    sphere = depict.Mesh.load("builtin:sphere")
    cam = {"eye": (0, 0, 5), "direction": (0, 0, -1), "up": (0, 1, 0), "half_height": 2.0}
    drawings, _ = depict.lines(sphere, size=(160, 120), kinds="silhouette", camera=cam)
    pts = np.concatenate([s.points for s in drawings[0].strokes])
    radii = np.hypot(pts[:, 0] - 80, pts[:, 1] - 60)
    assert abs(radii.mean() - 30) < 0.3 and radii.std() < 0.3, (radii.mean(), radii.std())
    with pytest.raises(depict.InputError, match="half_height makes the pose orthographic"):
        depict.lines(sphere, camera=dict(cam, fov=40))

# The Blender add-on (blender/depict_addon, docs/blender.md) in Blender's background mode:
#   blender -b --factory-startup --python-exit-code 1 --python test_addon.py -- OUT_DIR
# (DEPICT_PYTHONPATH: the depict package's folder; DEPICT_CLI: the depict program). It installs
# from its zip into a clean user profile and registers and unregisters cleanly; a scene of two
# objects in two styles, a camera and a light renders as `depict render` renders the scene
# document it exports; a cube's lines become Grease Pencil strokes where the camera sees them;
# an image's palette is depict.palette's; errors are Blender reports, never a crash.
import json
import os
import pathlib
import subprocess
import sys
import traceback
import zipfile

import bpy
import numpy as np

OUT = pathlib.Path(sys.argv[sys.argv.index("--") + 1])
ROOT = pathlib.Path(__file__).resolve().parents[2]
CLI = os.environ["DEPICT_CLI"]
sys.path.insert(0, os.environ["DEPICT_PYTHONPATH"])
import depict  # noqa: E402

FAILURES = []


def check(ok, what):
    if not ok:
        FAILURES.append(what)
        print("FAIL:", what)


def test(fn):
    try:
        fn()
        print("ok  ", fn.__name__)
    except Exception:
        FAILURES.append(fn.__name__)
        print("FAIL:", fn.__name__)
        traceback.print_exc()
    return fn


def clean_scene():
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.preferences.addon_enable(module="depict_addon")
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y = 160, 120
    scene.render.resolution_percentage = 100
    return scene


def add_camera(scene, location=(0.0, -7.0, 1.5)):
    cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    scene.collection.objects.link(cam)
    cam.location = location
    direction = -cam.location
    cam.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()
    scene.camera = cam
    return cam


@test
def installs_from_its_zip_and_registers_cleanly():
    zpath = OUT / "depict_addon.zip"
    with zipfile.ZipFile(zpath, "w") as z:
        for f in (ROOT / "blender" / "depict_addon").rglob("*.py"):
            z.write(f, pathlib.Path("depict_addon") / f.relative_to(ROOT / "blender" / "depict_addon"))
    bpy.ops.preferences.addon_install(filepath=str(zpath), overwrite=True)
    bpy.ops.preferences.addon_enable(module="depict_addon")
    check(hasattr(bpy.ops.render, "depict_render"), "the render operator is registered")
    check("DEPICT" in bpy.types.EEVEE_MATERIAL_PT_surface.COMPAT_ENGINES and
          "DEPICT" in bpy.types.RENDER_PT_format.COMPAT_ENGINES,
          "the engine shows the material surface and the output format panels")
    check(hasattr(bpy.types.Object, "depict_style"), "objects have a depict style")
    bpy.ops.preferences.addon_disable(module="depict_addon")
    check(not hasattr(bpy.types.Object, "depict_style"), "unregistered: no depict style left")
    check("DEPICT" not in bpy.types.EEVEE_MATERIAL_PT_surface.COMPAT_ENGINES,
          "unregistered: no panel left marked for the engine")
    check("DEPICT_PT_object" not in dir(bpy.types), "unregistered: no panel left")
    bpy.ops.preferences.addon_enable(module="depict_addon")
    check(hasattr(bpy.types.Object, "depict_style"), "registers again")


def two_object_scene(scene):
    """A UV sphere 'Ball' (hatching, layer 1) and a bevelled cube 'Box' in a red material, a
    camera and a sun."""
    bpy.ops.mesh.primitive_uv_sphere_add(radius=1.0, location=(-1.3, 0.0, 0.0))
    ball = bpy.context.object
    ball.name = "Ball"
    bpy.ops.mesh.primitive_cube_add(size=1.6, location=(1.3, 0.0, 0.0))
    box = bpy.context.object
    box.name = "Box"
    box.modifiers.new("bevel", "BEVEL").width = 0.2
    red = bpy.data.materials.new("Red")
    red.use_nodes = True
    red.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.8, 0.05, 0.05, 1)
    box.data.materials.append(red)
    ball.depict_style = "hatching"
    ball.depict_layer = 1
    cam = add_camera(scene)
    sun = bpy.data.objects.new("Sun", bpy.data.lights.new("Sun", "SUN"))
    scene.collection.objects.link(sun)
    sun.rotation_euler = (0.6, 0.2, 0.3)
    return ball, box, cam


def srgb_of(img, w=160, h=120):
    px = np.empty(w * h * 4, dtype=np.float32)
    img.pixels.foreach_get(px)
    linear = depict.Image.from_numpy(np.ascontiguousarray(px.reshape(h, w, 4)[::-1]), "linear")
    return linear.to_numpy("float32", "srgb")


@test
def two_objects_in_two_styles_render_as_depict_render():
    scene = clean_scene()
    two_object_scene(scene)  # the box's bevel: modifiers applied on export
    scene.depict_style = "toon"
    keep = OUT / "two"
    # With lines over every style: more dark pixels, and still the CLI's picture of the document.
    lined = OUT / "two_lines"
    result = bpy.ops.render.depict_render(keep_dir=str(lined), lines=True, line_width=2.0)
    check(result == {"FINISHED"}, f"the operator with lines finished ({result})")
    with_lines = np.empty(160 * 120 * 4, dtype=np.float32)
    bpy.data.images["depict"].pixels.foreach_get(with_lines)
    ldoc = json.loads((lined / "scene.json").read_text())
    check(all(isinstance(v, dict) and ("lines" in v or "lines" in v.get("pattern", {}))
              for v in ldoc["styles"].values()), "every style has lines")
    result = bpy.ops.render.depict_render(keep_dir=str(keep))
    check(result == {"FINISHED"}, f"the operator finished ({result})")
    without = np.empty(160 * 120 * 4, dtype=np.float32)
    bpy.data.images["depict"].pixels.foreach_get(without)
    dark = lambda p: int((p.reshape(-1, 4)[:, :3].max(axis=1) < 0.05).sum())  # noqa: E731
    check(dark(with_lines) > dark(without) + 50, f"lines drawn: {dark(with_lines)} dark pixels "
          f"vs {dark(without)}")
    doc = json.loads((keep / "scene.json").read_text())
    check(doc["styles"] == {"toon": "toon", "hatching": "hatching"}, f"styles {doc['styles']}")
    check(doc["objects"] == [{"match": "Ball/*", "style": "hatching", "layer": 1}],
          f"objects {doc['objects']}")
    check(doc["lights"] == "file" and doc["size"] == [160, 120], "lights and size")
    ref = OUT / "two.png"
    subprocess.run([CLI, "render", str(keep / "scene.json"), "-o", str(ref), "-q"], check=True)
    img = bpy.data.images["depict"]
    px = np.empty(160 * 120 * 4, dtype=np.float32)
    img.pixels.foreach_get(px)
    ours = px.reshape(120, 160, 4)[::-1]
    # Encoded as depict encodes its PNGs: the CLI's bytes.
    mine = depict.Image.from_numpy(np.ascontiguousarray(ours), "linear").to_png()
    check(mine == ref.read_bytes(), "the add-on's picture is the CLI's PNG, byte for byte")
    want = depict.Image.read(str(ref)).to_numpy("float32", "linear")
    # Each object in its style: the hatched ball has ink and paper, the toon box flat bands.
    check(len(np.unique(np.round(want[:, :80, 0], 2))) > len(np.unique(np.round(want[60:, 110:, 0], 2))),
          "the hatched half holds more tones than the toon box")


@test
def the_render_engine_draws_what_the_export_draws():
    # depict as Blender's render engine (F12): the evaluated scene handed over in memory (no
    # file) gives the picture the exported scene document gives, to within 2/255 per channel
    # (float rounding between the glTF export and the handover; Blender's dither off); the
    # material's colour where the style takes it; an orthographic camera too; a bad style is an
    # error report.
    scene = clean_scene()
    ball, box, cam = two_object_scene(scene)
    style = OUT / "material-toon.json"
    style.write_text(json.dumps({"renderer": "toon", "color": "material"}))
    scene.depict_style = str(style)
    scene.render.engine = "DEPICT"
    scene.view_settings.view_transform = "Standard"
    scene.render.image_settings.file_format = "PNG"
    scene.render.image_settings.color_mode = "RGBA"
    scene.render.dither_intensity = 0.0  # Blender dithers 8-bit output by default
    for view in ("PERSP", "ORTHO"):
        cam.data.type = view
        cam.data.ortho_scale = 6.0
        result = bpy.ops.render.depict_render()
        check(result == {"FINISHED"}, f"the operator finished ({result})")
        want = srgb_of(bpy.data.images["depict"])
        scene.render.filepath = str(OUT / f"engine_{view}.png")
        bpy.ops.render.render(write_still=True)
        got = depict.Image.read(str(OUT / f"engine_{view}.png")).to_numpy("float32", "srgb")
        diff = float(np.abs(got - want).max())
        print(f"  {view}: the engine and the export differ by at most {diff * 255:.1f}/255")
        check(diff <= 2.0 / 255, f"{view}: the engine's picture is the export's (largest "
              f"difference {diff * 255:.1f}/255)")
        r, g, b = got[60, 120, :3]  # the box's middle
        check(r > 2 * g and r > 2 * b, f"{view}: the box takes its red material ({r, g, b})")
        check(len(np.unique(np.round(got[:, :80, 0], 2))) > 4, f"{view}: the ball is hatched")
    ball.depict_style = "no-such-style"
    try:
        bpy.ops.render.render(write_still=False)
        check(False, "a bad style in the engine raised no error")
    except RuntimeError as e:
        check("depict: scene: styles.no-such-style" in str(e), f"the report names it: {e}")


@test
def a_frame_range_is_one_sequence_that_follows_the_keys():
    # A cube keyed from x = -2 (frame 1) to x = 2 (frame 9): frame k's picture has the cube
    # where Blender puts it at frame k, and the frames are one painterly sequence (its strokes
    # carried from frame to frame: the CLI's frames of the same document, byte for byte).
    scene = clean_scene()
    scene.frame_start, scene.frame_end = 1, 9
    scene.render.fps = 24
    bpy.ops.mesh.primitive_cube_add(size=1.0)
    cube = bpy.context.object
    cube.location = (-2.0, 0.0, 0.0)
    cube.keyframe_insert("location", frame=1)
    cube.location = (2.0, 0.0, 0.0)
    cube.keyframe_insert("location", frame=9)
    for fc in cube.animation_data.action.fcurves:
        for k in fc.keyframe_points:
            k.interpolation = "LINEAR"
    scene.depict_style = "painterly"
    cam = add_camera(scene, (0.0, -8.0, 0.0))
    scene.render.filepath = str(OUT / "range" / "f_")
    keep = OUT / "range_doc"
    result = bpy.ops.render.depict_render(keep_dir=str(keep), animation=True)
    check(result == {"FINISHED"}, f"the operator finished ({result})")
    doc = json.loads((keep / "scene.json").read_text())
    check(doc.get("frames") == 9 and doc.get("animation") == 0 and doc.get("fps") == 24,
          f"the document's frames {doc.get('frames')}, animation {doc.get('animation')}")
    files = sorted((OUT / "range").glob("f_*.png"))
    check(len(files) == 9, f"{len(files)} frames written")
    from bpy_extras.object_utils import world_to_camera_view
    for frame in (1, 5, 9):
        scene.frame_set(frame)
        want_x = world_to_camera_view(scene, cam, cube.matrix_world.translation).x * 160
        px = depict.Image.read(str(files[frame - 1])).to_numpy("float32", "linear")
        ink = np.where((np.abs(px[..., :3] - px[0, 0, :3]).max(axis=2) > 0.05).any(axis=0))[0]
        got_x = 0.5 * (ink.min() + ink.max()) if len(ink) else -1
        check(abs(got_x - want_x) < 4, f"frame {frame}: the cube at x {got_x}, Blender's {want_x:.1f}")
    cli = OUT / "range_cli"
    cli.mkdir(exist_ok=True)
    subprocess.run([CLI, "render", str(keep / "scene.json"), "-o", str(cli / "c.png"), "-q"],
                   check=True)
    same = all((cli / f"c_{i:04d}.png").read_bytes() == files[i].read_bytes() for i in range(9))
    check(same, "the frames are the CLI's sequence of the same document")


@test
def a_bad_style_is_a_report_not_a_crash():
    scene = clean_scene()
    bpy.ops.mesh.primitive_cube_add()
    bpy.context.object.depict_style = "no-such-style"
    add_camera(scene)
    try:
        bpy.ops.render.depict_render()
        check(False, "a bad style raised no error")
    except RuntimeError as e:
        check("not a built-in style" in str(e), f"the report names the problem: {e}")
    scene.camera = None
    try:
        bpy.ops.render.depict_render()
        check(False, "no camera raised no error")
    except RuntimeError as e:
        check("no active camera" in str(e), f"the report names the problem: {e}")


@test
def a_cubes_lines_become_grease_pencil_strokes_where_the_camera_sees_them():
    scene = clean_scene()
    bpy.ops.mesh.primitive_cube_add(size=2.0)
    cam = add_camera(scene, (4.0, -5.0, 3.0))
    result = bpy.ops.object.depict_lines_to_gpencil(kinds="silhouette,crease")
    check(result == {"FINISHED"}, f"the operator finished ({result})")
    gp = bpy.data.objects["depict lines"]
    strokes = [s for layer in gp.data.layers for f in layer.frames for s in f.strokes]
    check(len(strokes) > 0, "strokes were made")
    # depict lines of the same scene exported to glTF (its file camera): as many strokes,
    # each point back on its pixel.
    from bpy_extras.object_utils import world_to_camera_view
    gltf_dir = OUT / "cube"
    bpy.ops.render.depict_render(keep_dir=str(gltf_dir))
    drawings, _ = depict.lines(str(gltf_dir / "scene.gltf"), size=(160, 120),
                               camera={"camera": 0}, kinds="silhouette,crease")
    check(len(strokes) == len(drawings[0].strokes),
          f"{len(strokes)} strokes, depict lines draws {len(drawings[0].strokes)}")
    worst = 0.0
    for s, d in zip(strokes, drawings[0].strokes):
        for p, q in zip(s.points, d.points):
            v = world_to_camera_view(scene, cam, p.co)
            worst = max(worst, abs(v.x * 160 - q[0]), abs((1 - v.y) * 120 - q[1]))
    check(worst < 0.05, f"points project back to their pixels (worst {worst:.4f} px)")
    # The cube's 9 visible edges seen from a corner: 6 silhouette + 3 inner creases.
    check(sum(len(s.points) for s in strokes) > 8, "the strokes have points")


@test
def an_images_palette_is_depict_palettes():
    clean_scene()
    img = bpy.data.images.new("bands", 60, 20, alpha=False)
    px = np.zeros((20, 60, 4), dtype=np.float32)
    px[..., 3] = 1
    px[:, :20, :3] = (0.9, 0.1, 0.1)
    px[:, 20:40, :3] = (0.1, 0.6, 0.2)
    px[:, 40:, :3] = (0.1, 0.2, 0.8)
    img.pixels.foreach_set(px.ravel())
    result = bpy.ops.image.depict_palette(image="bands")
    check(result == {"FINISHED"}, f"the operator finished ({result})")
    pal = bpy.data.palettes["depict bands"]
    path = OUT / "bands.png"
    img.filepath_raw = str(path)
    img.file_format = "PNG"
    img.save()
    want = depict.palette(str(path))
    got = ["#%02x%02x%02x" % tuple(round(c * 255) for c in col.color) for col in pal.colors]
    check(got == [p.hex for p in want.prototypes], f"palette {got}, depict {[p.hex for p in want.prototypes]}")
    sw, want_sw = bpy.data.images.get("depict bands swatch"), want.swatch()
    check(sw is not None and tuple(sw.size) == (want_sw.width, want_sw.height),
          "the swatch image is depict's swatch's size")
    if sw is not None:
        spx = np.empty(sw.size[0] * sw.size[1] * 4, dtype=np.float32)
        sw.pixels.foreach_get(spx)
        spx = spx.reshape(sw.size[1], sw.size[0], 4)[::-1]
        d = float(np.abs(spx - want_sw.to_numpy("float32", "linear")).max())
        check(d < 1e-6, f"the swatch image is depict's swatch (largest difference {d})")
    # Its first colour edited in the palette: the recoloured image is depict recolor's with
    # that edit.
    pal.colors[0].color = (0.0, 1.0, 0.0)
    result = bpy.ops.image.depict_recolor(image="bands")
    check(result == {"FINISHED"}, f"recolour finished ({result})")
    out = bpy.data.images["bands recoloured"]
    px = np.empty(60 * 20 * 4, dtype=np.float32)
    out.pixels.foreach_get(px)
    ours = px.reshape(20, 60, 4)[::-1]
    addon = sys.modules["depict_addon"]
    picture = addon._image_as_depict(depict, img)
    expect = depict.recolor(picture, depict.palette(picture), edits=["1:hex=#00ff00"])
    diff = float(np.abs(ours - expect.to_numpy("float32", "linear")).max())
    check(diff < 1e-6, f"the recoloured image is depict recolor's (largest difference {diff})")


def gp_object(scene, name="sketch"):
    return sys.modules["depict_addon"].gpencil_object(bpy.context, name)


@test
def simplifying_a_grease_pencil_layer_is_depict_simplify():
    # A shared sketch (beside the checkout, as CI has it) drawn as a Grease Pencil layer in the
    # front view: the operator's strokes are depict.simplify's of the sketch, point for point.
    sketches = ROOT.parent / "shared" / "data" / "sketches"
    files = sorted(sketches.glob("*.scap")) if sketches.is_dir() else []
    if not files:
        print("skip simplifying_a_grease_pencil_layer_is_depict_simplify: no shared sketches")
        return
    scene = clean_scene()
    sketch = depict.Drawing.read(str(files[0]))
    data = gp_object(scene).data
    frame = data.layers.new("strokes").frames.new(scene.frame_current)
    addon = sys.modules["depict_addon"]
    addon.set_gpencil_strokes(frame, sketch, "XZ")
    eps = 8.0
    result = bpy.ops.gpencil.depict_simplify(epsilon=eps, plane="XZ")
    check(result == {"FINISHED"}, f"the operator finished ({result})")
    want = depict.simplify(sketch, eps).drawing
    got = addon.gpencil_drawing(depict, data.layers["strokes"].active_frame, "XZ")
    check(len(got.strokes) == len(want.strokes) and len(want.strokes) < len(sketch.strokes),
          f"{len(got.strokes)} strokes, depict simplify makes {len(want.strokes)} of "
          f"{len(sketch.strokes)}")
    worst = max((float(np.abs(np.asarray(a.points) - np.asarray(b.points)).max())
                 for a, b in zip(got.strokes, want.strokes)), default=0.0)
    check(worst < 1e-3, f"the strokes are depict simplify's (worst {worst})")


@test
def the_camera_view_plane_is_the_pictures_pixels():
    # Strokes put through the camera onto a moved Grease Pencil object at depth 6 lie where
    # Blender's own projection (world_to_camera_view) sees those pixels, at that depth; read
    # back they are the same pixels; depict simplify on the camera view (epsilon in pixels) is
    # depict.simplify of those pixels, put back at the strokes' depth.
    from bpy_extras.object_utils import world_to_camera_view
    from mathutils import Vector
    scene = clean_scene()
    cam = add_camera(scene)
    addon = sys.modules["depict_addon"]
    obj = gp_object(scene)
    obj.location, obj.rotation_euler = (0.5, 1.0, -0.3), (0.2, 0.0, 0.4)
    bpy.context.view_layer.update()
    lines = [depict.Stroke([(20, 30), (80, 28), (140, 30)], widths=[2.0, 3.0, 2.0]),
             depict.Stroke([(22, 33), (138, 32)]), depict.Stroke([(20, 90), (140, 100)])]
    put = addon.Plane("VIEW", bpy.context, obj)
    put.depths = [6.0]
    frame = obj.data.layers.new("strokes").frames.new(scene.frame_current)
    addon.set_gpencil_strokes(frame, depict.Drawing(strokes=lines), put)

    def seen(fr):  # each point as Blender's camera sees it: pixel (y down) and depth
        out = []
        for st in fr.strokes:
            for p in st.points:
                v = world_to_camera_view(scene, cam, obj.matrix_world @ Vector(p.co))
                out.append((v.x * 160, (1 - v.y) * 120, v.z))
        return np.array(out)

    where = seen(frame)
    want_px = np.concatenate([np.asarray(s.points) for s in lines])
    check(np.abs(where[:, :2] - want_px).max() < 1e-3 and np.abs(where[:, 2] - 6).max() < 1e-4,
          f"the strokes lie where the camera sees their pixels at depth 6 ({where})")
    back = addon.gpencil_drawing(depict, frame, addon.Plane("VIEW", bpy.context, obj))
    diff = max(float(np.abs(np.asarray(a.points) - np.asarray(b.points)).max()) +
               float(np.abs(np.asarray(a.widths) - np.asarray(b.widths)).max())
               for a, b in zip(back.strokes, lines))
    check(diff < 1e-3, f"read back, the strokes are the same pixels and widths ({diff})")
    result = bpy.ops.gpencil.depict_simplify(epsilon=8.0, plane="VIEW")
    check(result == {"FINISHED"}, f"simplify on the camera view finished ({result})")
    want = depict.simplify(depict.Drawing(strokes=lines), 8.0).drawing
    got = addon.gpencil_drawing(depict, frame, addon.Plane("VIEW", bpy.context, obj))
    check(len(got.strokes) == len(want.strokes) == 2,
          f"{len(got.strokes)} strokes, depict simplify makes {len(want.strokes)} of 3")
    worst = max(float(np.abs(np.asarray(a.points) - np.asarray(b.points)).max())
                for a, b in zip(got.strokes, want.strokes))
    check(worst < 1e-3, f"the strokes are depict simplify's pixels (worst {worst})")
    check(np.abs(seen(frame)[:, 2] - 6).max() < 1e-4, "the simplified strokes lie at depth 6")
    scene.camera = None
    try:
        bpy.ops.gpencil.depict_simplify(epsilon=8.0, plane="VIEW")
        check(False, "the camera view without a camera raised no error")
    except RuntimeError as e:
        check("no active camera" in str(e), f"the report says there is no camera: {e}")


@test
def over_sketching_and_pattern_fills_are_depicts():
    scene = clean_scene()
    addon = sys.modules["depict_addon"]
    # Three strokes and a fourth retracing the first: depict.oversketch of the first three and
    # the last.
    lines = [depict.Stroke([(0, 0), (100, 0)]), depict.Stroke([(0, 40), (100, 40)]),
             depict.Stroke([(0, 80), (100, 80)]), depict.Stroke([(10, 3), (90, 2)])]
    obj = gp_object(scene)
    frame = obj.data.layers.new("strokes").frames.new(scene.frame_current)
    addon.set_gpencil_strokes(frame, depict.Drawing(strokes=lines), "XZ")
    result = bpy.ops.gpencil.depict_oversketch(epsilon=8.0, last=1)
    check(result == {"FINISHED"}, f"over-sketch finished ({result})")
    want = depict.oversketch(depict.Drawing(strokes=lines[:3]), depict.Drawing(strokes=lines[3:]),
                             8.0).drawing
    got = addon.gpencil_drawing(depict, obj.data.layers["strokes"].active_frame)
    check(len(got.strokes) == len(want.strokes), f"{len(got.strokes)} vs {len(want.strokes)}")
    worst = max(float(np.abs(np.asarray(a.points) - np.asarray(b.points)).max())
                for a, b in zip(got.strokes, want.strokes))
    check(worst < 1e-3, f"over-sketch is depict's (worst {worst})")
    # A hatching reference and a closed square region: depict.synth's strokes in a new layer.
    ref = [depict.Stroke([(x, 0), (x + 12, 12)]) for x in range(0, 120, 8)]
    ref += [depict.Stroke([(x, 20), (x + 12, 32)]) for x in range(0, 120, 8)]
    square = depict.Stroke([(0, 0), (150, 0), (150, 150), (0, 150)], closed=True)
    obj = gp_object(scene, "pattern")
    addon.set_gpencil_strokes(obj.data.layers.new("reference").frames.new(1),
                              depict.Drawing(strokes=ref))
    region_layer = obj.data.layers.new("region")
    addon.set_gpencil_strokes(region_layer.frames.new(1), depict.Drawing(strokes=[square]))
    obj.data.layers.active = region_layer
    result = bpy.ops.gpencil.depict_fill_pattern(reference="reference", scale=12.0, seed=3)
    check(result == {"FINISHED"}, f"the fill finished ({result})")
    want, _ = depict.synth(depict.Drawing(strokes=ref), 12.0,
                           region=depict.Drawing(strokes=[square]), seed=3)
    got = addon.gpencil_drawing(depict, obj.data.layers["depict pattern"].active_frame)
    check(len(got.strokes) == len(want.strokes) > 10,
          f"{len(got.strokes)} pattern strokes, depict synth makes {len(want.strokes)}")
    try:
        bpy.ops.gpencil.depict_fill_pattern(reference="nope")
        check(False, "an unknown reference layer raised no error")
    except RuntimeError as e:
        check("no reference layer 'nope'" in str(e), f"the report names it: {e}")


print(f"{len(FAILURES)} failure(s)")
sys.exit(1 if FAILURES else 0)

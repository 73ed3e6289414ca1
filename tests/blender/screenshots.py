# The add-on's screenshots (docs/blender.md), made by Blender itself with its interface drawn
# (under xvfb-run: Blender's window on a virtual display, OpenGL through Mesa):
#   blender --factory-startup --python screenshots.py -- OUT_DIR
# (DEPICT_PYTHONPATH: the depict package's folder). Each step sets the interface up, waits for
# Blender to draw it, and saves the window: the render panel and engine with depict's picture,
# the object panel, lines as Grease Pencil over Suzanne, a sketch before and after depict
# simplify on the camera view, an over-sketch before and after, a pattern fill, a picture and
# its palette, and the picture recoloured through it. Writes OUT_DIR/screenshots.ok when
# every step went through.
import pathlib
import sys
import traceback

import bpy
import numpy as np

OUT = pathlib.Path(sys.argv[sys.argv.index("--") + 1])
OUT.mkdir(parents=True, exist_ok=True)
sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "blender"))
import depict_addon  # noqa: E402

depict_addon.register()
depict = depict_addon._import_depict()
bpy.context.preferences.view.show_splash = False
W, H = 480, 360  # the picture's size


def window():
    win = bpy.context.window_manager.windows[0]
    return win, win.screen


def area(kind):
    """The screen's largest area of this kind."""
    return max((a for a in window()[1].areas if a.type == kind), key=lambda a: a.width * a.height)


def shoot(name, only=None):
    """Save the window (or one area) as OUT/name."""
    win, screen = window()
    path = str(OUT / name)
    if only is None:
        with bpy.context.temp_override(window=win, screen=screen):
            bpy.ops.screen.screenshot(filepath=path)
    else:
        region = next(r for r in only.regions if r.type == "WINDOW")
        with bpy.context.temp_override(window=win, screen=screen, area=only, region=region):
            bpy.ops.screen.screenshot_area(filepath=path)
    # A screenshot is the window's (or the area's) size and shows something.
    shot = depict.Image.read(path).to_numpy("float32", "srgb")
    want = (only.width, only.height) if only is not None else (win.width, win.height)
    if (shot.shape[1], shot.shape[0]) != want or float(shot[..., :3].std()) < 0.02:
        raise RuntimeError(f"{name}: {shot.shape[1]}x{shot.shape[0]} (want {want}), "
                           f"deviation {float(shot[..., :3].std()):.3f}")
    print("wrote", path)
    return shot


def scene_setup():
    scene = bpy.context.scene
    for o in list(scene.objects):
        if o.type == "MESH":
            bpy.data.objects.remove(o)
    scene.render.resolution_x, scene.render.resolution_y = W, H
    scene.render.resolution_percentage = 100
    scene.view_settings.view_transform = "Standard"
    bpy.ops.mesh.primitive_uv_sphere_add(radius=1.0, location=(-1.3, 0.0, 0.0))
    ball = bpy.context.object
    ball.name = "Ball"
    bpy.ops.object.shade_smooth()
    bpy.ops.mesh.primitive_monkey_add(size=1.8, location=(1.3, 0.0, 0.1))
    monkey = bpy.context.object
    monkey.name = "Suzanne"
    monkey.rotation_euler = (0.0, 0.0, 0.5)
    monkey.modifiers.new("smooth", "SUBSURF").levels = 2
    bpy.ops.object.shade_smooth()
    ball.depict_style = "hatching"
    ball.depict_layer = 1
    scene.depict_style = "toon"
    scene.depict_lines = True
    scene.render.engine = "DEPICT"
    cam = scene.camera
    cam.location = (0.0, -7.0, 1.2)
    cam.rotation_euler = (-cam.location).to_track_quat("-Z", "Y").to_euler()
    cam.data.lens = 40
    bpy.context.view_layer.objects.active = ball
    return scene


def step_render():
    scene = scene_setup()
    with bpy.context.temp_override(window=window()[0]):
        bpy.ops.render.depict_render(lines=True)
        # The engine too, with Blender's interface up (its OpenGL context current here).
        scene.render.dither_intensity = 0.0  # Blender dithers 8-bit output by default
        scene.render.filepath = str(OUT / "engine.png")
        bpy.ops.render.render(write_still=True)
    engine = depict.Image.read(str(OUT / "engine.png")).to_numpy("float32", "srgb")
    px = np.empty(W * H * 4, dtype=np.float32)
    bpy.data.images["depict"].pixels.foreach_get(px)
    op = depict.Image.from_numpy(np.ascontiguousarray(px.reshape(H, W, 4)[::-1]), "linear")
    diff = float(np.abs(engine - op.to_numpy("float32", "srgb")).max())
    (OUT / "engine.png").unlink()
    if diff > 2.0 / 255:  # a level of rounding, as test_addon.py allows
        raise RuntimeError(f"the engine's picture differs from the operator's by {diff * 255:.1f}/255")
    props = area("PROPERTIES")
    props.spaces.active.context = "RENDER"
    view = area("VIEW_3D")
    view.type = "IMAGE_EDITOR"
    view.spaces.active.image = bpy.data.images["depict"]
    return scene


def step_render_shot():
    shoot("blender_render.png")


def step_object():
    area("PROPERTIES").spaces.active.context = "OBJECT"
    editor = area("IMAGE_EDITOR")
    editor.type = "VIEW_3D"
    space = editor.spaces.active
    space.region_3d.view_perspective = "CAMERA"
    space.shading.type = "SOLID"


def step_object_shot():
    shoot("blender_object.png")


def paper(space):
    """The 3D viewport as a sheet: white, without the grid, axes and cursor."""
    space.shading.background_type = "VIEWPORT"
    space.shading.background_color = (1.0, 1.0, 1.0)
    for flag in ("show_floor", "show_axis_x", "show_axis_y", "show_cursor", "show_text"):
        setattr(space.overlay, flag, False)


def step_lines():
    with bpy.context.temp_override(window=window()[0]):
        bpy.ops.object.depict_lines_to_gpencil()
    for name in ("Ball", "Suzanne"):
        bpy.data.objects[name].hide_set(True)
    paper(area("VIEW_3D").spaces.active)


def step_lines_shot():
    shoot("blender_lines.png", area("VIEW_3D"))


def sketch():
    """An over-drawn sketch (each line drawn three times, a little apart), in picture pixels:
    a box and a wave, as a hand goes over a line to find it."""
    rng = np.random.default_rng(3)
    lines = [[(120, 100), (360, 100)], [(360, 100), (360, 260)], [(360, 260), (120, 260)],
             [(120, 260), (120, 100)]]
    wave = [(140 + 10 * k, 180 + 30 * np.sin(k / 3.0)) for k in range(21)]
    strokes = []
    for line in lines + [wave]:
        pts = np.array(line, dtype=float)
        if len(pts) == 2:
            pts = np.linspace(pts[0], pts[1], 12)
        for _ in range(3):
            jitter = rng.normal(0, 1.5, size=2) + rng.normal(0, 0.6, size=pts.shape)
            strokes.append(depict.Stroke(pts + jitter, widths=np.full(len(pts), 6.0)))
    return depict.Drawing(strokes=strokes)


def step_simplify():
    for o in list(bpy.data.objects):
        if o.type == "GPENCIL":
            bpy.data.objects.remove(o)
    scene = bpy.context.scene
    obj = depict_addon.gpencil_object(bpy.context, "sketch")
    frame = obj.data.layers.new("strokes").frames.new(scene.frame_current)
    plane = depict_addon.Plane("VIEW", bpy.context, obj)
    plane.depths = [7.0]
    depict_addon.set_gpencil_strokes(frame, sketch(), plane, line_width=30)


BEFORE = []


def step_simplify_before():
    BEFORE.append(shoot("blender_simplify_before.png", area("VIEW_3D")))
    with bpy.context.temp_override(window=window()[0]):
        bpy.ops.gpencil.depict_simplify(epsilon=8.0, plane="VIEW")


def step_simplify_after():
    after = shoot("blender_simplify_after.png", area("VIEW_3D"))
    # Fewer, merged strokes: fewer inked pixels than the over-drawn sketch.
    ink = [int((a[..., :3].max(axis=2) < 0.5).sum()) for a in (BEFORE[0], after)]
    if not ink[1] < ink[0]:
        raise RuntimeError(f"simplify left {ink[1]} inked pixels of {ink[0]}")


def view_strokes(name, layers):
    """A new Grease Pencil object with these layers ({name: [depict.Stroke]}, in picture
    pixels) on the camera view at depth 7; the last layer active."""
    for o in list(bpy.data.objects):
        if o.type == "GPENCIL":
            bpy.data.objects.remove(o)
    obj = depict_addon.gpencil_object(bpy.context, name)
    for layer_name, strokes in layers.items():
        layer = obj.data.layers.new(layer_name)
        plane = depict_addon.Plane("VIEW", bpy.context, obj)
        plane.depths = [7.0]
        depict_addon.set_gpencil_strokes(layer.frames.new(bpy.context.scene.frame_current),
                                         depict.Drawing(strokes=strokes), plane, line_width=30)
        obj.data.layers.active = layer
    return obj


def wave(x0, x1, y, amplitude, n=40, bump=0.0):
    """y + amplitude sin((x - 80) / 40) from x0 to x1, less a hump of `bump` pixels at 240."""
    xs = np.linspace(x0, x1, n)
    ys = y + amplitude * np.sin((xs - 80) / 40.0) - bump * np.exp(-((xs - 240) / 40.0) ** 2)
    return depict.Stroke(np.stack([xs, ys], axis=1), widths=np.full(n, 6.0))


def step_oversketch():
    # A wave and a line; the last stroke redraws the wave's middle with a hump.
    view_strokes("over-sketch", {"strokes": [wave(80, 400, 150, 30), wave(80, 400, 250, 0),
                                             wave(180, 300, 150, 30, n=20, bump=15)]})


def step_oversketch_before():
    BEFORE[:] = [shoot("blender_oversketch_before.png", area("VIEW_3D"))]
    with bpy.context.temp_override(window=window()[0]):
        bpy.ops.gpencil.depict_oversketch(epsilon=20.0, last=1, plane="VIEW")
    # One wave and the line are left, the wave's middle pulled toward the over-sketch's hump
    # (its top 15 px above the wave's 127.3 at x = 240): nearer the hump than the old middle.
    obj = bpy.context.active_object
    got = depict_addon.gpencil_drawing(depict, obj.data.layers["strokes"].active_frame,
                                       depict_addon.Plane("VIEW", bpy.context, obj))
    pts = np.concatenate([np.asarray(st.points) for st in got.strokes])
    near = lambda x, y: float(np.hypot(pts[:, 0] - x, pts[:, 1] - y).min())  # noqa: E731
    if not (len(got.strokes) == 2 and near(240, 112.3) < near(240, 127.3) - 2):
        raise RuntimeError(f"over-sketch: {len(got.strokes)} strokes, {near(240, 112.3):.1f} "
                           f"px from the hump's top, {near(240, 127.3):.1f} from the old middle")


def step_oversketch_after():
    shoot("blender_oversketch_after.png", area("VIEW_3D"))


def step_fill():
    # A block of hatching (the reference) and a closed region to fill with its pattern; the
    # scale below the hatching's spacing (9 px), so that each stroke is an element.
    hatch = [depict.Stroke([(x, y), (x + 14, y - 14)], widths=[4.0, 4.0])
             for x in range(40, 130, 9) for y in (150, 190, 230)]
    t = np.linspace(0, 2 * np.pi, 48, endpoint=False)
    ring = depict.Stroke(np.stack([320 + 100 * np.cos(t), 180 + 100 * np.sin(t)], axis=1),
                         widths=np.full(48, 6.0), closed=True)
    view_strokes("pattern", {"reference": hatch, "region": [ring]})
    with bpy.context.temp_override(window=window()[0]):
        bpy.ops.gpencil.depict_fill_pattern(reference="reference", scale=6.0, seed=2,
                                            plane="VIEW")
    made = bpy.context.active_object.data.layers["depict pattern"].active_frame.strokes
    if len(made) < 20:
        raise RuntimeError(f"the fill made {len(made)} strokes")


def step_fill_shot():
    shoot("blender_fill_pattern.png", area("VIEW_3D"))


def step_palette():
    # A painterly picture of the scene, and its palette beside it as a swatch.
    scene = bpy.context.scene
    for name in ("Ball", "Suzanne"):
        bpy.data.objects[name].hide_set(False)
    for o in list(bpy.data.objects):
        if o.type == "GPENCIL":
            bpy.data.objects.remove(o)
    scene.depict_style, scene.depict_lines = "painterly", False
    bpy.data.objects["Ball"].depict_style = "xtoon-aerial-pink"
    with bpy.context.temp_override(window=window()[0]):
        bpy.ops.render.depict_render()
    px = np.empty(W * H * 4, dtype=np.float32)
    bpy.data.images["depict"].pixels.foreach_get(px)
    picture = bpy.data.images.new("painting", W, H, alpha=True, float_buffer=True)
    picture.pixels.foreach_set(px)
    view = area("VIEW_3D")
    view.type = "IMAGE_EDITOR"
    view.spaces.active.image = picture
    with bpy.context.temp_override(window=window()[0], area=view):
        bpy.ops.image.depict_palette(image="painting")
    props = area("PROPERTIES")
    props.type = "IMAGE_EDITOR"
    props.spaces.active.image = bpy.data.images["depict painting swatch"]


def step_palette_fit():
    win, screen = window()
    for a in screen.areas:
        if a.type == "IMAGE_EDITOR":
            region = next(r for r in a.regions if r.type == "WINDOW")
            with bpy.context.temp_override(window=win, screen=screen, area=a, region=region):
                bpy.ops.image.view_all(fit_view=True)


def step_palette_shot():
    shoot("blender_palette.png")
    # The palette's first colour (the paper) moved to a pale blue: depict recolour.
    bpy.data.palettes["depict painting"].colors[0].color = (0.62, 0.78, 0.95)
    with bpy.context.temp_override(window=window()[0]):
        bpy.ops.image.depict_recolor(image="painting")
    area("IMAGE_EDITOR").spaces.active.image = bpy.data.images["painting recoloured"]
    if float(np.abs(np.array(bpy.data.images["painting recoloured"].pixels[:]) -
                    np.array(bpy.data.images["painting"].pixels[:])).max()) < 0.1:
        raise RuntimeError("the recoloured picture is the picture")


def step_recolor_shot():
    shoot("blender_recolor.png")


STEPS = [step_render, step_render_shot, step_object, step_object_shot, step_lines,
         step_lines_shot, step_simplify, step_simplify_before, step_simplify_after,
         step_oversketch, step_oversketch_before, step_oversketch_after, step_fill,
         step_fill_shot, step_palette, step_palette_fit, step_palette_shot, step_recolor_shot]
FAILED = []


def next_step():
    if not STEPS:
        if not FAILED:  # what the wrapper (screenshots.sh) takes for success
            (OUT / "screenshots.ok").write_text("ok\n")
        bpy.ops.wm.quit_blender()
        return None
    fn = STEPS.pop(0)
    try:
        fn()
    except Exception:
        traceback.print_exc()
        FAILED.append(fn.__name__)
        STEPS.clear()
    return 1.0  # time for Blender to draw what changed


bpy.app.timers.register(next_step, first_interval=2.0)

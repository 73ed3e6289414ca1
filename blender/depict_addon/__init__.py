# depict inside Blender (docs/blender.md): render the scene with a depict style per object, its
# lines as Grease Pencil strokes, and an image's palette as a Blender palette. The add-on
# exports the evaluated scene as glTF (modifiers applied, the active camera, the lights, the
# material colours), writes a depict scene document beside it (scene/scene_document.h) and
# calls the depict Python package, so a picture here is `depict render scene.json`'s.
import json
import os
import pathlib
import re
import sys
import tempfile

import bpy
from bpy.props import BoolProperty, EnumProperty, FloatProperty, StringProperty

bl_info = {
    "name": "depict",
    "author": "the depict authors",
    "version": (0, 1, 0),
    "blender": (3, 4, 0),
    "location": "Properties > Render / Object > depict; Image Editor > Image",
    "description": "Expressive rendering (X-Toon, painterly, halftone, hatching, lines) and "
                   "style tools (palettes) with depict",
    "category": "Render",
    "doc_url": "https://depict.invalid/docs/blender.md",
}

# [SECTION] Finding depict

_SEARCHED = []


def _import_depict():
    """The depict package: importable as it is, else from the add-on's preference, the
    DEPICT_PYTHONPATH variable, or a build beside the add-on (blender/../build/python)."""
    try:
        import depict  # noqa: F401
        return sys.modules["depict"]
    except ImportError:
        pass
    places = []
    prefs = bpy.context.preferences.addons.get(__name__)
    if prefs and prefs.preferences.package_dir:
        places.append(prefs.preferences.package_dir)
    if os.environ.get("DEPICT_PYTHONPATH"):
        places.extend(os.environ["DEPICT_PYTHONPATH"].split(os.pathsep))
    places.append(str(pathlib.Path(__file__).resolve().parents[2] / "build" / "python"))
    _SEARCHED[:] = places
    for p in places:
        if p and os.path.isdir(os.path.join(p, "depict")):
            if p not in sys.path:
                sys.path.insert(0, p)
            try:
                import depict  # noqa: F401
                return sys.modules["depict"]
            except ImportError:
                sys.path.remove(p)
    raise RuntimeError("the depict Python package is not found (searched: " +
                       ", ".join(places) + "): set its folder in the add-on's preferences")


def _on_gl_thread(fn, *args, **kwargs):
    """Run a depict call that draws with OpenGL on the add-on's own thread, and wait for it.
    depict's headless OpenGL context (EGL) is current on the thread that made it, and a thread
    has one current context at a time: Blender's interface keeps its own current on the main
    thread (EGL refuses depict's there: EGL_BAD_ACCESS), and F12 renders on another thread.
    One thread, kept on the depict module so that it outlives a reload of the add-on."""
    import concurrent.futures
    depict = _import_depict()
    worker = getattr(depict, "_blender_gl_thread", None)
    if worker is None:
        worker = concurrent.futures.ThreadPoolExecutor(max_workers=1,
                                                       thread_name_prefix="depict-gl")
        depict._blender_gl_thread = worker
    return worker.submit(fn, *args, **kwargs).result()


class DepictPreferences(bpy.types.AddonPreferences):
    bl_idname = __name__
    package_dir: StringProperty(
        name="depict package folder", subtype="DIR_PATH",
        description="The folder holding the depict Python package (a build's build/python)")

    def draw(self, context):
        self.layout.prop(self, "package_dir")


# [SECTION] The scene as depict reads it


def _glob_escape(name):
    """A Blender name as a glob that matches it alone."""
    return re.sub(r"([\[\]\*\?\\])", r"\\\1", name)


def _style_value(style):
    """A style as the scene document names it: a preset's name, or a file's absolute path."""
    style = style.strip()
    if not style:
        return None
    if style.startswith("//") or os.sep in style or style.endswith(".json"):
        return bpy.path.abspath(style)
    return style


_GEOMETRY = {"MESH", "CURVE", "SURFACE", "META", "FONT"}


def _renderable(o):
    """Whether the object draws: geometry (a mesh, or what evaluates to one) and visible."""
    return o.type in _GEOMETRY and o.visible_get()


def _picture_size(scene):
    r = scene.render
    pct = r.resolution_percentage / 100.0
    return max(1, round(r.resolution_x * pct)), max(1, round(r.resolution_y * pct))


def _with_lines(depict, value, width):
    """A style (a preset's name, a file or a document) with depict's mesh lines drawn over it,
    as an inline document (its own lines kept when it has them)."""
    doc = depict.load_style(value) if isinstance(value, str) else dict(value)
    if "lines" not in doc and "lines" not in doc.get("pattern", {}):
        doc["lines"] = {"width": width}
    return doc


def scene_styles(scene, objects):
    """The scene document's styles, default style and "objects" entries for these objects:
    each object's style (Object > depict) where it is not the scene's, matching the object's
    depict objects (OBJECT/…: its glTF primitives, or its material slots in memory)."""
    default = _style_value(scene.depict_style) or "toon"
    styles, entries = {}, []

    def name_of(value):
        for k, v in styles.items():
            if v == value:
                return k
        key = re.sub(r"[^A-Za-z0-9_-]", "_", os.path.splitext(os.path.basename(value))[0])
        while key in styles:
            key += "_"
        styles[key] = value
        return key

    default_name = name_of(default)
    for o in objects:
        value = _style_value(o.depict_style)
        if value and value != default:
            entries.append({"match": _glob_escape(o.name) + "/*", "style": name_of(value),
                            "layer": o.depict_layer})
    return styles, default_name, entries


def _background(scene):
    """The document's "background" for the scene's choice (None: the style's)."""
    if scene.world is not None and scene.depict_background == "WORLD":
        c = scene.world.color
        return [min(1.0, max(0.0, x)) ** (1 / 2.2) for x in (c.r, c.g, c.b)]
    if scene.depict_background == "TRANSPARENT":
        return "transparent"
    return None


def export_scene(context, folder, animation=False, lines=False, line_width=1.5):
    """Export the evaluated scene into `folder` (scene.gltf) and write scene.json: a style per
    object, the active camera, the lights, the picture's size; with `animation`, the scene's
    frame range (its objects' and camera's keys, sampled at every frame, merged into one glTF
    animation that depict plays at the scene's frame rate). Returns the document's path."""
    scene = context.scene
    folder = pathlib.Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    gltf = folder / "scene.gltf"
    meshes = [o for o in scene.objects if _renderable(o)]
    if not meshes:
        raise RuntimeError("the scene has no visible mesh to render")
    if scene.camera is None:
        raise RuntimeError("the scene has no active camera")
    bpy.ops.export_scene.gltf(filepath=str(gltf), export_format="GLTF_SEPARATE",
                              use_selection=False, export_apply=True, export_cameras=True,
                              export_lights=True, export_yup=True, export_extras=False,
                              use_visible=True, export_animations=animation,
                              **({"export_frame_range": True, "export_force_sampling": True,
                                  "export_nla_strips": False, "export_current_frame": False}
                                 if animation else {}))
    styles, default_name, objects = scene_styles(scene, meshes)
    # The active camera: the glTF camera of its node (depict reads the file's cameras in order).
    exported = json.loads(gltf.read_text())
    cam = next((n["camera"] for n in exported.get("nodes", [])
                if n.get("name") == scene.camera.name and "camera" in n), 0)
    w, h = _picture_size(scene)
    doc = {"meshes": "scene.gltf", "styles": styles, "style": default_name, "objects": objects,
           "size": [w, h], "camera": {"file": cam}, "seed": scene.depict_seed,
           "lights": "file" if any(o.type == "LIGHT" and o.visible_get()
                                   for o in scene.objects) else "style"}
    if animation:
        frames = scene.frame_end - scene.frame_start + 1
        if exported.get("animations"):  # else nothing moves but the frame
            doc["animation"] = 0
        doc["frames"] = frames
        fps = scene.render.fps / scene.render.fps_base
        doc["fps"] = fps
        # The exporter keys frame F at F / fps seconds: frame 0 of depict's is frame_start.
        doc["animation_start"] = scene.frame_start / fps
    if _background(scene) is not None:
        doc["background"] = _background(scene)
    if lines:  # the lines over every style (an overlay of depict's mesh lines)
        depict = _import_depict()
        doc["styles"] = {k: _with_lines(depict, v, line_width) for k, v in styles.items()}
    path = folder / "scene.json"
    path.write_text(json.dumps(doc, indent=2) + "\n")
    return path


def _to_blender_image(picture, name):
    """A depict.Image as a float Blender image (linear, rows bottom-up)."""
    import numpy as np
    px = picture.to_numpy("float32", "linear")[::-1]
    img = bpy.data.images.get(name)
    if img is None or tuple(img.size) != (picture.width, picture.height) or not img.is_float:
        if img is not None:
            bpy.data.images.remove(img)
        img = bpy.data.images.new(name, picture.width, picture.height, alpha=True,
                                  float_buffer=True)
    img.pixels.foreach_set(np.ascontiguousarray(px, dtype=np.float32).ravel())
    img.update()
    return img


# [SECTION] Operators


class DEPICT_OT_render(bpy.types.Operator):
    """Render the current frame with depict: a style per object (Object > depict), the active
    camera and lights, into the image 'depict' (and the output path when asked)"""
    bl_idname = "render.depict_render"
    bl_label = "Render with depict"
    bl_options = {"REGISTER"}

    keep_dir: StringProperty(name="Keep files in", subtype="DIR_PATH",
                             description="Keep the exported glTF and scene.json here")
    save: BoolProperty(name="Save to the output path", default=False)
    lines: BoolProperty(name="Lines", default=False,
                        description="Draw depict's lines (silhouettes, creases, borders, "
                                    "hidden removed) over every style")
    line_width: FloatProperty(name="Line width", default=1.5, min=0.1, max=64.0)
    animation: BoolProperty(
        name="Frame range", default=False,
        description="Render the scene's frame range as one sequence (painterly strokes age, "
                    "patterns track the motion, X-Toon's motion map follows), each frame saved "
                    "to the output path")

    def execute(self, context):
        try:
            depict = _import_depict()
            with tempfile.TemporaryDirectory(prefix="depict-") as tmp:
                folder = bpy.path.abspath(self.keep_dir) if self.keep_dir else tmp
                scene = context.scene
                doc = export_scene(context, folder, animation=self.animation, lines=self.lines,
                                   line_width=self.line_width)
                frames, report = _on_gl_thread(depict.render_scene, str(doc))
                # The current frame's picture shown (the range's first when outside it).
                shown = scene.frame_current - scene.frame_start if self.animation else 0
                img = _to_blender_image(frames[min(max(shown, 0), len(frames) - 1)], "depict")
                if self.save or self.animation:
                    first = scene.frame_start if self.animation else scene.frame_current
                    for i, f in enumerate(frames):
                        out = bpy.path.abspath(scene.render.frame_path(frame=first + i))
                        if not out.lower().endswith(".png"):
                            out += ".png"
                        os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
                        f.write(out)
                    self.report({"INFO"}, f"depict: wrote {len(frames)} frame(s) to {out}")
        except Exception as e:  # depict.Error, OSError and the rest: a report, never a crash
            self.report({"ERROR"}, f"depict: {e}")
            return {"CANCELLED"}
        for area in context.screen.areas if context.screen else []:
            if area.type == "IMAGE_EDITOR":
                area.spaces.active.image = img
        self.report({"INFO"}, "depict: {} styles, {:.2f} s".format(len(report["styles"]),
                                                                     report["seconds"]))
        return {"FINISHED"}


class DEPICT_OT_lines_to_gpencil(bpy.types.Operator):
    """The scene's lines seen by the active camera (depict lines: silhouettes, creases, borders,
    suggestive contours, hidden lines removed) as a Grease Pencil object, a layer per object"""
    bl_idname = "object.depict_lines_to_gpencil"
    bl_label = "depict lines to Grease Pencil"
    bl_options = {"REGISTER", "UNDO"}

    kinds: StringProperty(name="Kinds", default="all",
                          description="silhouette, crease, border, suggestive, or all")
    crease_angle: FloatProperty(name="Crease angle", default=40.0, min=0.0, max=180.0)
    distance: FloatProperty(name="Distance", default=0.0, min=0.0,
                            description="How far in front of the camera the strokes lie "
                                        "(0: the scene's centre)")

    def execute(self, context):
        try:
            depict = _import_depict()
            scene = context.scene
            if scene.camera is None:
                raise RuntimeError("the scene has no active camera")
            # The evaluated meshes and the camera handed over in memory (no file between).
            drawings, _ = depict.lines(scene_mesh(context, depict), size=_picture_size(scene),
                                       camera=camera_pose(scene), kinds=self.kinds,
                                       crease_angle=self.crease_angle)
            gp = lines_to_gpencil(context, drawings[0], self.distance)
        except Exception as e:
            self.report({"ERROR"}, f"depict: {e}")
            return {"CANCELLED"}
        self.report({"INFO"}, f"depict: {len(drawings[0].strokes)} strokes into {gp.name}")
        return {"FINISHED"}


def _triangles(ob, m):
    """An evaluated object's mesh (modifiers applied) placed by world matrix `m`: (positions
    N×3, triangles M×3, the material slot of each triangle), or None when it has no triangle."""
    import numpy as np
    me = ob.to_mesh()
    try:
        me.calc_loop_triangles()
        n, t = len(me.vertices), len(me.loop_triangles)
        if n == 0 or t == 0:
            return None
        co = np.empty(n * 3, dtype=np.float64)
        me.vertices.foreach_get("co", co)
        tri = np.empty(t * 3, dtype=np.int64)
        me.loop_triangles.foreach_get("vertices", tri)
        slot = np.empty(t, dtype=np.int64)
        me.loop_triangles.foreach_get("material_index", slot)
        return co.reshape(n, 3) @ m[:3, :3].T + m[:3, 3], tri.reshape(t, 3), slot
    finally:
        ob.to_mesh_clear()


def scene_mesh(context, depict):
    """The visible meshes of the evaluated scene (modifiers applied) in world space, one depict
    object per Blender object (named as it), as a depict.Mesh."""
    import numpy as np
    depsgraph = context.evaluated_depsgraph_get()
    verts, faces, ids, names = [], [], [], []
    base = 0
    for o in context.scene.objects:
        if not _renderable(o):
            continue
        ev = o.evaluated_get(depsgraph)
        got = _triangles(ev, np.array(ev.matrix_world))
        if got is None:
            continue
        co, tri, _ = got
        verts.append(co)
        faces.append(tri + base)
        ids.append(np.full(len(co), len(names), dtype=np.int64))
        names.append(o.name)
        base += len(co)
    if not names:
        raise RuntimeError("the scene has no visible mesh")
    return depict.Mesh(np.concatenate(verts), np.concatenate(faces),
                       object_ids=np.concatenate(ids), object_names=names)


# Blender's world (z up) as depict reads the glTF export (y up): (x, y, z) → (x, z, −y).
_Y_UP = ((1.0, 0.0, 0.0), (0.0, 0.0, 1.0), (0.0, -1.0, 0.0))


def camera_pose(scene, y_up=False):
    """The active camera as depict's camera={"eye", "direction", "up", "fov"} (perspective: the
    vertical field of view of the frame it renders, its sensor fit included) or {…,
    "half_height"} (orthographic), in Blender's world (z up) or, with `y_up`, the glTF
    export's."""
    import math
    import numpy as np
    cam = scene.camera
    if cam.data.type not in {"PERSP", "ORTHO"}:
        raise RuntimeError("depict takes a perspective or orthographic camera, not a panoramic one")
    m = np.array(cam.matrix_world)
    frame = cam.data.view_frame(scene=scene)
    height = max(v.y for v in frame) - min(v.y for v in frame)
    r = np.array(_Y_UP) if y_up else np.eye(3)
    axis = m[:3, :3] / np.linalg.norm(m[:3, :3], axis=0)  # the camera's axes, unscaled
    pose = {"eye": tuple(r @ m[:3, 3]), "direction": tuple(r @ -axis[:, 2]),
            "up": tuple(r @ axis[:, 1])}
    if cam.data.type == "ORTHO":
        pose["half_height"] = height / 2
    else:
        pose["fov"] = math.degrees(2 * math.atan(height / 2 / abs(frame[0].z)))
    return pose


def _base_color(material):
    """A material's base colour as the glTF exporter takes it: the Principled BSDF's Base Color
    (and Alpha) when unlinked, else the viewport colour; linear RGBA in [0, 1]."""
    color = tuple(material.diffuse_color)
    if material.use_nodes and material.node_tree is not None:
        for node in material.node_tree.nodes:
            if node.type == "BSDF_PRINCIPLED":
                base, alpha = node.inputs["Base Color"], node.inputs["Alpha"]
                color = tuple(base.default_value)[:3] + (alpha.default_value,)
                break
    return tuple(min(1.0, max(0.0, float(x))) for x in color)


def _light(light, m):
    """A Blender light placed by world matrix `m` as a depict.Mesh light (y up), or None for
    an area light (depict has none). Colours carry the power as the glTF exporter's do before
    its units: a sun's strength, a point or spot's watts over 4π."""
    import math
    import numpy as np
    if light.type not in {"SUN", "POINT", "SPOT"}:
        return None
    r = np.array(_Y_UP)
    power = light.energy if light.type == "SUN" else light.energy / (4 * math.pi)
    out = {"type": {"SUN": "directional", "POINT": "point", "SPOT": "spot"}[light.type],
           "name": light.name, "color": tuple(float(c) * power for c in light.color),
           "position": tuple(r @ m[:3, 3]), "direction": tuple(r @ -m[:3, 2])}
    if light.type == "SPOT":
        outer = min(90.0, math.degrees(light.spot_size) / 2)
        out["outer_cone"], out["inner_cone"] = outer, outer * (1.0 - light.spot_blend)
    return out


def evaluated_scene(depsgraph, depict):
    """The evaluated scene as one depict.Mesh in the glTF export's world (y up): modifiers
    applied and instances expanded, a depict object per Blender object and material slot
    (OBJECT/MATERIAL, as the export's OBJECT/MESH primitives: the globs 'OBJECT/*' match
    both), the materials' base colours and the lights. Returns (mesh, the original objects,
    the number of lights)."""
    import numpy as np
    r = np.array(_Y_UP)
    verts, faces, ids, names, object_materials = [], [], [], [], []
    materials, material_ids, lights, originals, taken = [], {}, [], [], {}
    base = 0
    for inst in depsgraph.object_instances:
        ob = inst.object
        m = np.array(inst.matrix_world)
        if ob.type == "LIGHT":
            light = _light(ob.data, m)
            if light is not None:
                lights.append(light)
            continue
        if ob.type not in _GEOMETRY:
            continue
        got = _triangles(ob, m)
        if got is None:
            continue
        co, tri, slot = got
        co = co @ r.T
        original = ob.original
        if original not in originals:
            originals.append(original)
        for k in np.unique(slot):
            mat = ob.material_slots[k].material if k < len(ob.material_slots) else None
            name = f"{original.name}/{mat.name if mat else 'mesh'}"
            taken[name] = taken.get(name, 0) + 1
            if taken[name] > 1:  # a second instance of the object
                name += f"#{taken[name] - 1}"
            used, inverse = np.unique(tri[slot == k], return_inverse=True)
            verts.append(co[used])
            faces.append(inverse.reshape(-1, 3) + base)
            ids.append(np.full(len(used), len(names), dtype=np.int64))
            names.append(name)
            if mat is not None and mat.name not in material_ids:
                material_ids[mat.name] = len(materials)
                materials.append({"name": mat.name, "color": _base_color(mat)})
            object_materials.append(material_ids[mat.name] if mat is not None else -1)
            base += len(used)
    if not names:
        raise RuntimeError("the scene has no visible mesh to render")
    extra = {"materials": materials, "object_materials": object_materials} if materials else {}
    mesh = depict.Mesh(np.concatenate(verts), np.concatenate(faces),
                       object_ids=np.concatenate(ids), object_names=names,
                       lights=lights or None, **extra)
    return mesh, originals, len(lights)


def render_evaluated(depict, depsgraph):
    """depict.render_scene of the evaluated scene handed over in memory: a style per object,
    the active camera, the lights, the material colours, the scene's size, seed, background
    and lines. Returns (frames, report)."""
    scene = depsgraph.scene
    if scene.camera is None:
        raise RuntimeError("the scene has no active camera")
    mesh, originals, lights = evaluated_scene(depsgraph, depict)
    styles, default_name, objects = scene_styles(scene, originals)
    if scene.depict_lines:
        styles = {k: _with_lines(depict, v, scene.depict_line_width) for k, v in styles.items()}
    w, h = _picture_size(scene)
    doc = {"styles": styles, "style": default_name, "objects": objects, "size": [w, h],
           "seed": scene.depict_seed, "lights": "file" if lights else "style"}
    if _background(scene) is not None:
        doc["background"] = _background(scene)
    return _on_gl_thread(depict.render_scene, doc, mesh=mesh, camera=camera_pose(scene, y_up=True))


class DepictRenderEngine(bpy.types.RenderEngine):
    """depict as a render engine (Render Properties > Render Engine > depict): F12 and Render
    Animation draw the evaluated scene, handed over in memory, with a style per object into
    Blender's render result (each frame a picture of its own: for strokes that age and
    patterns that track over a range, Render frame range with depict)."""
    bl_idname = "DEPICT"
    bl_label = "depict"
    bl_use_preview = False
    bl_use_postprocess = True

    def render(self, depsgraph):
        w, h = _picture_size(depsgraph.scene)
        try:
            import numpy as np
            frames, _ = render_evaluated(_import_depict(), depsgraph)
            px = frames[0].to_numpy("float32", "linear")[::-1].reshape(-1, 4)
        except Exception as e:  # a report, never a crash; the result stays empty
            self.report({"ERROR"}, f"depict: {e}")
            return
        result = self.begin_result(0, 0, w, h)
        result.layers[0].passes["Combined"].rect = np.ascontiguousarray(px)
        self.end_result(result)


def gpencil_object(context, name):
    """A new Grease Pencil object in the active collection, with a black ink material of its
    name, made the active object."""
    data = bpy.data.grease_pencils.new(name)
    obj = bpy.data.objects.new(name, data)
    context.collection.objects.link(obj)
    mat = bpy.data.materials.new(name)
    bpy.data.materials.create_gpencil_data(mat)
    mat.grease_pencil.color = (0.0, 0.0, 0.0, 1.0)
    data.materials.append(mat)
    context.view_layer.objects.active = obj
    return obj


def lines_to_gpencil(context, drawing, distance=0.0):
    """Put a depict drawing (pixels of the camera's picture) into a Grease Pencil object, each
    point where the camera sees that pixel at `distance` along its view axis (0: the depth of
    the meshes' centre)."""
    import numpy as np
    scene = context.scene
    view = CameraView(scene)
    if distance <= 0.0:
        centres = [np.array(o.matrix_world.translation) for o in scene.objects if o.type == "MESH"]
        centre = np.mean(centres, axis=0) if centres else np.zeros(3)
        distance = max(1e-3, float(view.pixels(centre[None, :])[1][0]))
    obj = gpencil_object(context, "depict lines")
    data = obj.data
    layers = {}
    for s in drawing.strokes:
        name = s.category or "lines"
        if name not in layers:
            layer = data.layers.new(name)
            layers[name] = layer.frames.new(scene.frame_current)
        pts = np.asarray(s.points, dtype=np.float64)
        st = layers[name].strokes.new()
        st.display_mode = "3DSPACE"
        st.line_width = 10
        st.points.add(len(pts))
        st.points.foreach_set("co", view.world(pts, distance).astype(np.float32).ravel())
        st.use_cyclic = bool(s.closed)
    return obj


def _target_image(context, name):
    """The image named, else the one the image editor shows."""
    img = bpy.data.images.get(name) if name else None
    if img is None and context.space_data and context.space_data.type == "IMAGE_EDITOR":
        img = context.space_data.image
    if img is None:
        raise RuntimeError("no image: show one in the image editor or name it")
    return img


class DEPICT_OT_palette(bpy.types.Operator):
    """The colour palette of the image shown (depict palette: perceptual mean-shift regions),
    as a Blender palette and a swatch image"""
    bl_idname = "image.depict_palette"
    bl_label = "depict palette"
    bl_options = {"REGISTER", "UNDO"}

    image: StringProperty(name="Image", description="The image (default: the one shown)")
    tolerance: FloatProperty(name="Tolerance", default=0.0, min=0.0,
                             description="ΔE within which colours merge (0: depict's default)")

    def execute(self, context):
        try:
            depict = _import_depict()
            img = _target_image(context, self.image)
            pal = image_palette(depict, img, self.tolerance)
        except Exception as e:
            self.report({"ERROR"}, f"depict: {e}")
            return {"CANCELLED"}
        self.report({"INFO"}, f"depict: {len(pal.colors)} colours into palette {pal.name}")
        return {"FINISHED"}


class DEPICT_OT_recolor(bpy.types.Operator):
    """Recolour the image shown through its depict palette as you edited it (each colour of
    the palette 'depict IMAGE' moved is a depict recolor edit), into the image 'IMAGE
    recoloured'"""
    bl_idname = "image.depict_recolor"
    bl_label = "depict recolour"
    bl_options = {"REGISTER", "UNDO"}

    image: StringProperty(name="Image", description="The image (default: the one shown)")

    def execute(self, context):
        try:
            depict = _import_depict()
            img = _target_image(context, self.image)
            out = image_recolored(depict, img)
        except Exception as e:
            self.report({"ERROR"}, f"depict: {e}")
            return {"CANCELLED"}
        self.report({"INFO"}, f"depict: recoloured into {out.name}")
        return {"FINISHED"}


def image_recolored(depict, img):
    """depict.recolor of a Blender image through its palette 'depict NAME' as edited: each
    colour whose value differs from the one extracted is an edit K:hex=#rrggbb."""
    pal = bpy.data.palettes.get("depict " + img.name)
    if pal is None or "depict_extracted" not in pal:
        raise RuntimeError(f"no depict palette of '{img.name}': make one first (depict palette)")
    picture = _image_as_depict(depict, img)
    kwargs = {"tolerance": pal["depict_tolerance"]} if pal.get("depict_tolerance", 0) > 0 else {}
    palette = depict.palette(picture, **kwargs)
    extracted = list(pal["depict_extracted"])
    if len(extracted) != len(pal.colors) or [p.hex for p in palette.prototypes] != extracted:
        raise RuntimeError("the palette's colours were added or removed, or the image changed: "
                           "make the palette again")
    edits = []
    for k, c in enumerate(pal.colors):
        hx = "#%02x%02x%02x" % tuple(round(min(1.0, max(0.0, x)) * 255) for x in c.color)
        if hx != extracted[k]:
            edits.append(f"{k + 1}:hex={hx}")
    result = depict.recolor(picture, palette, edits=edits) if edits else picture
    return _to_blender_image(result, img.name + " recoloured")


def _image_as_depict(depict, img):
    import numpy as np
    w, h = img.size
    px = np.empty(w * h * 4, dtype=np.float32)
    img.pixels.foreach_get(px)
    px = px.reshape(h, w, 4)[::-1]
    # Blender's float images hold linear light; byte images sRGB values (pixels as 0..1).
    space = "linear" if img.is_float else "srgb"
    return depict.Image.from_numpy(np.ascontiguousarray(px), space)


def image_palette(depict, img, tolerance=0.0):
    """depict.palette of a Blender image into the Blender palette 'depict NAME' (sRGB
    colours, as palettes hold them), largest first, and its swatch into the image
    'depict NAME swatch'."""
    kwargs = {"tolerance": tolerance} if tolerance > 0 else {}
    result = depict.palette(_image_as_depict(depict, img), **kwargs)
    name = "depict " + img.name
    pal = bpy.data.palettes.get(name) or bpy.data.palettes.new(name)
    while len(pal.colors):
        pal.colors.remove(pal.colors[0])
    # What was extracted, for depict recolour to tell the edited colours from the rest.
    pal["depict_extracted"] = [p.hex for p in result.prototypes]
    pal["depict_tolerance"] = tolerance
    for p in result.prototypes:
        hx = p.hex.lstrip("#")
        c = pal.colors.new()
        c.color = tuple(int(hx[i:i + 2], 16) / 255.0 for i in (0, 2, 4))
    # The swatch (a disc per colour showing its spread, as depict palette draws it) beside.
    _to_blender_image(result.swatch(), name + " swatch")
    return pal


# Grease Pencil strokes as a depict drawing (y down), on the object's front (XZ: x right, z up)
# or top (XY: x right, y up) plane in Blender units, or as the active camera sees them (VIEW) in
# the picture's pixels. Widths: the pressure times the line width, a Blender unit per 100 of it.
_PLANES = {"XZ": (0, 2), "XY": (0, 1)}
_UNITS_PER_WIDTH = 0.01
_PLANE_ITEMS = [("XZ", "Front (XZ)", "Strokes drawn in the front view, epsilon in Blender units"),
                ("XY", "Top (XY)", "Strokes drawn in the top view, epsilon in Blender units"),
                ("VIEW", "Camera view", "Strokes as the active camera sees them, epsilon in the "
                                        "picture's pixels; put back at their mean depth")]


class CameraView:
    """The active camera's picture: world points to pixels (y down) and depths along its view
    axis, and back at a depth; perspective or orthographic, the sensor fit as Blender renders."""

    def __init__(self, scene):
        import numpy as np
        cam = scene.camera
        if cam is None:
            raise RuntimeError("the scene has no active camera")
        self.w, self.h = _picture_size(scene)
        frame = cam.data.view_frame(scene=scene)  # the frame's corners (camera space)
        xs, ys = [v.x for v in frame], [v.y for v in frame]
        self.x0, self.x1, self.y0, self.y1 = min(xs), max(xs), min(ys), max(ys)
        self.z = frame[0].z  # the corners' depth (negative: the camera looks down -z)
        self.ortho = cam.data.type == "ORTHO"
        self.m = np.array(cam.matrix_world)
        self.inv = np.linalg.inv(self.m)

    def _scale(self, depth):
        """Camera-space units of the frame's plane per unit at `depth` (1 when orthographic)."""
        return 1.0 if self.ortho else depth / -self.z

    def pixels(self, world):
        """World points (N×3) as pixels (N×2) and depths (N)."""
        import numpy as np
        local = world @ self.inv[:3, :3].T + self.inv[:3, 3]
        depth = -local[:, 2]
        f = 1.0 if self.ortho else self.z / np.where(np.abs(local[:, 2]) > 1e-12, local[:, 2],
                                                     -1e-12)
        px = (local[:, 0] * f - self.x0) / (self.x1 - self.x0) * self.w
        py = (1.0 - (local[:, 1] * f - self.y0) / (self.y1 - self.y0)) * self.h
        return np.stack([px, py], axis=1), depth

    def world(self, pts, depth):
        """Pixels (N×2) as world points at `depth` along the view axis."""
        import numpy as np
        k = self._scale(depth)
        local = np.empty((len(pts), 4))
        local[:, 0] = (self.x0 + pts[:, 0] / self.w * (self.x1 - self.x0)) * k
        local[:, 1] = (self.y0 + (1.0 - pts[:, 1] / self.h) * (self.y1 - self.y0)) * k
        local[:, 2] = -depth
        local[:, 3] = 1.0
        return (local @ self.m.T)[:, :3]

    def units_per_pixel(self, depth):
        """World units a pixel spans at `depth`."""
        return (self.x1 - self.x0) * self._scale(depth) / self.w


class Plane:
    """Where a Grease Pencil object's strokes lie as a depict drawing (see _PLANES): strokes
    read through it remember their depth, and strokes put back lie at the mean of it."""

    def __init__(self, name="XZ", context=None, obj=None):
        import numpy as np
        if name not in _PLANES and name != "VIEW":
            raise RuntimeError(f"unknown plane '{name}' (XZ, XY or VIEW)")
        self.name, self.depths = name, []
        if name == "VIEW":
            if context is None or obj is None:
                raise RuntimeError("the camera view plane needs the scene and the object")
            self.view = CameraView(context.scene)
            self.m = np.array(obj.matrix_world)
            self.inv = np.linalg.inv(self.m)

    def to_drawing(self, co):
        """Object-space points (N×3) as drawing points (N×2) and drawing units per width unit."""
        import numpy as np
        if self.name != "VIEW":
            a, b = _PLANES[self.name]
            return np.stack([co[:, a], -co[:, b]], axis=1), np.full(len(co), _UNITS_PER_WIDTH)
        pts, depth = self.view.pixels(co @ self.m[:3, :3].T + self.m[:3, 3])
        self.depths.extend(depth.tolist())
        return pts, _UNITS_PER_WIDTH / np.array([self.view.units_per_pixel(d) for d in depth])

    def from_drawing(self, pts):
        """Drawing points (N×2) as object-space points (N×3) and drawing units per width unit."""
        import numpy as np
        if self.name != "VIEW":
            a, b = _PLANES[self.name]
            co = np.zeros((len(pts), 3))
            co[:, a], co[:, b] = pts[:, 0], -pts[:, 1]
            return co, _UNITS_PER_WIDTH
        if not self.depths:
            raise RuntimeError("no strokes read through the camera: at what depth?")
        depth = float(np.mean(self.depths))
        world = self.view.world(pts, depth)
        return (world @ self.inv[:3, :3].T + self.inv[:3, 3],
                _UNITS_PER_WIDTH / self.view.units_per_pixel(depth))


def _plane(plane):
    return plane if isinstance(plane, Plane) else Plane(plane)


def gpencil_drawing(depict, frame, plane="XZ"):
    """A Grease Pencil frame's strokes as a depict drawing on `plane` (a Plane or its name)."""
    import numpy as np
    plane = _plane(plane)
    strokes = []
    for st in frame.strokes:
        n = len(st.points)
        if n < 2:
            continue
        co = np.empty(n * 3, dtype=np.float64)
        st.points.foreach_get("co", co)
        pressure = np.empty(n, dtype=np.float64)
        st.points.foreach_get("pressure", pressure)
        pts, per_width = plane.to_drawing(co.reshape(n, 3))
        strokes.append(depict.Stroke(pts, widths=pressure * st.line_width * per_width,
                                     closed=st.use_cyclic))
    if not strokes:
        raise RuntimeError("the layer has no stroke at this frame")
    return depict.Drawing(strokes=strokes)


def set_gpencil_strokes(frame, drawing, plane="XZ", line_width=100):
    """Replace the frame's strokes by the drawing's (on `plane`, a Plane or its name)."""
    import numpy as np
    plane = _plane(plane)
    material = frame.strokes[0].material_index if len(frame.strokes) else 0
    frame.clear()
    for s in drawing.strokes:
        pts = np.asarray(s.points, dtype=np.float64)
        st = frame.strokes.new()
        st.display_mode = "3DSPACE"
        st.line_width = line_width
        st.material_index = material
        st.points.add(len(pts))
        co, per_width = plane.from_drawing(pts)
        st.points.foreach_set("co", co.astype(np.float32).ravel())
        widths = np.asarray(s.widths, dtype=np.float64)
        st.points.foreach_set("pressure", (widths / (line_width * per_width)).astype(np.float32))
        st.use_cyclic = bool(s.closed)


class DEPICT_OT_simplify_gpencil(bpy.types.Operator):
    """Simplify the active Grease Pencil layer at the scale epsilon (depict simplify, thesis
    ch. 7: strokes closer than epsilon merged into one, the drawing's density reduced)"""
    bl_idname = "gpencil.depict_simplify"
    bl_label = "depict simplify"
    bl_options = {"REGISTER", "UNDO"}

    epsilon: FloatProperty(name="Epsilon", default=0.0, min=0.0,
                           description="The scale, in Blender units on the plane or pixels on the "
                                       "camera view (0: automatic)")
    plane: EnumProperty(name="Plane", default="XZ", items=_PLANE_ITEMS)

    @classmethod
    def poll(cls, context):
        o = context.active_object
        return o is not None and o.type == "GPENCIL" and o.data.layers.active is not None

    def execute(self, context):
        try:
            depict = _import_depict()
            layer = context.active_object.data.layers.active
            frame = layer.active_frame
            if frame is None:
                raise RuntimeError("the active layer has no frame here")
            plane = Plane(self.plane, context, context.active_object)
            drawing = gpencil_drawing(depict, frame, plane)
            result = depict.simplify(drawing, self.epsilon if self.epsilon > 0 else "auto")
            set_gpencil_strokes(frame, result.drawing, plane)
        except Exception as e:
            self.report({"ERROR"}, f"depict: {e}")
            return {"CANCELLED"}
        self.report({"INFO"}, "depict: {} strokes into {}".format(
            len(drawing.strokes), len(result.drawing.strokes)))
        return {"FINISHED"}


class DEPICT_OT_oversketch_gpencil(bpy.types.Operator):
    """Over-sketch: merge the last strokes drawn on the active layer into the others (depict
    oversketch, thesis ch. 7: the new strokes replace what they retrace at the scale epsilon)"""
    bl_idname = "gpencil.depict_oversketch"
    bl_label = "depict over-sketch"
    bl_options = {"REGISTER", "UNDO"}

    epsilon: FloatProperty(name="Epsilon", default=8.0, min=1e-3,
                           description="The scale, in Blender units on the plane or pixels on the "
                                       "camera view")
    last: bpy.props.IntProperty(name="Last strokes", default=1, min=1,
                                description="How many of the layer's last strokes are the "
                                            "over-sketch")
    plane: EnumProperty(name="Plane", default="XZ", items=_PLANE_ITEMS)

    poll = DEPICT_OT_simplify_gpencil.poll

    def execute(self, context):
        try:
            depict = _import_depict()
            frame = context.active_object.data.layers.active.active_frame
            if frame is None:
                raise RuntimeError("the active layer has no frame here")
            plane = Plane(self.plane, context, context.active_object)
            drawing = gpencil_drawing(depict, frame, plane)
            if self.last >= len(drawing.strokes):
                raise RuntimeError(f"the layer has {len(drawing.strokes)} strokes: over-sketch "
                                   f"the last {self.last} of them onto what?")
            base = depict.Drawing(strokes=drawing.strokes[:-self.last])
            sketch = depict.Drawing(strokes=drawing.strokes[-self.last:])
            result = depict.oversketch(base, sketch, self.epsilon)
            set_gpencil_strokes(frame, result.drawing, plane)
        except Exception as e:
            self.report({"ERROR"}, f"depict: {e}")
            return {"CANCELLED"}
        self.report({"INFO"}, f"depict: {len(result.drawing.strokes)} strokes")
        return {"FINISHED"}


class DEPICT_OT_fill_pattern_gpencil(bpy.types.Operator):
    """Fill the region of the active layer's last closed stroke with a stroke pattern made from
    a reference layer's strokes (depict synth, thesis ch. 8), into a new layer"""
    bl_idname = "gpencil.depict_fill_pattern"
    bl_label = "depict fill with a pattern"
    bl_options = {"REGISTER", "UNDO"}

    reference: StringProperty(name="Reference layer",
                              description="The layer whose strokes are the pattern's example")
    scale: FloatProperty(name="Scale", default=12.0, min=1e-3,
                         description="The pattern's scale, in Blender units on the plane or "
                                     "pixels on the camera view")
    seed: bpy.props.IntProperty(name="Seed", default=1, min=0)
    plane: EnumProperty(name="Plane", default="XZ", items=_PLANE_ITEMS)

    poll = DEPICT_OT_simplify_gpencil.poll

    def execute(self, context):
        try:
            depict = _import_depict()
            data = context.active_object.data
            ref_layer = data.layers.get(self.reference)
            if ref_layer is None or ref_layer.active_frame is None:
                raise RuntimeError(f"no reference layer '{self.reference}' with strokes here")
            region_frame = data.layers.active.active_frame
            if region_frame is None or data.layers.active == ref_layer:
                raise RuntimeError("draw the region (a closed stroke) on another layer")
            plane = Plane(self.plane, context, context.active_object)
            reference = gpencil_drawing(depict, ref_layer.active_frame, plane)
            plane.depths = []  # the pattern lies where the region does (its depth on VIEW)
            region = gpencil_drawing(depict, region_frame, plane)
            closed = [s for s in region.strokes if s.closed]
            if not closed:
                raise RuntimeError("the active layer has no closed stroke to fill")
            pattern, _ = depict.synth(reference, self.scale,
                                      region=depict.Drawing(strokes=closed[-1:]), seed=self.seed)
            layer = data.layers.new("depict pattern")
            set_gpencil_strokes(layer.frames.new(context.scene.frame_current), pattern, plane)
        except Exception as e:
            self.report({"ERROR"}, f"depict: {e}")
            return {"CANCELLED"}
        self.report({"INFO"}, f"depict: {len(pattern.strokes)} strokes")
        return {"FINISHED"}


# [SECTION] Panels


class DEPICT_PT_render(bpy.types.Panel):
    bl_label = "depict"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"

    def draw(self, context):
        scene = context.scene
        col = self.layout.column()
        col.prop(scene, "depict_style")
        col.prop(scene, "depict_background")
        col.prop(scene, "depict_seed")
        row = col.row()
        row.prop(scene, "depict_lines")
        sub = row.row()
        sub.active = scene.depict_lines
        sub.prop(scene, "depict_line_width")
        if scene.view_settings.view_transform != "Standard":
            col.label(text="View transform Standard shows depict's colours as drawn",
                      icon="INFO")
        op = col.operator(DEPICT_OT_render.bl_idname, icon="RENDER_STILL")
        op.lines, op.line_width = scene.depict_lines, scene.depict_line_width
        op = col.operator(DEPICT_OT_render.bl_idname, text="Render frame range with depict",
                          icon="RENDER_ANIMATION")
        op.animation = True
        op.lines, op.line_width = scene.depict_lines, scene.depict_line_width
        col.operator(DEPICT_OT_lines_to_gpencil.bl_idname, icon="GREASEPENCIL")


class DEPICT_PT_object(bpy.types.Panel):
    bl_label = "depict"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "object"

    def draw(self, context):
        col = self.layout.column()
        col.prop(context.object, "depict_style")
        col.prop(context.object, "depict_layer")


def _image_menu(self, context):
    self.layout.operator(DEPICT_OT_palette.bl_idname)
    self.layout.operator(DEPICT_OT_recolor.bl_idname)


_CLASSES = (DepictPreferences, DepictRenderEngine, DEPICT_OT_render, DEPICT_OT_lines_to_gpencil, DEPICT_OT_palette,
            DEPICT_OT_recolor,
            DEPICT_OT_simplify_gpencil, DEPICT_OT_oversketch_gpencil,
            DEPICT_OT_fill_pattern_gpencil, DEPICT_PT_render, DEPICT_PT_object)


def _style_search(self, context, edit_text):
    try:
        names = _import_depict().style_presets()
    except RuntimeError:
        names = []
    return [n for n in names if edit_text.lower() in n.lower()]


def register():
    for c in _CLASSES:
        bpy.utils.register_class(c)
    bpy.types.Object.depict_style = StringProperty(
        name="Style", search=_style_search, search_options={"SUGGESTION"}, description="A depict style for this object: a preset (toon, hatching, "
        "painterly, xtoon-…) or a style file (empty: the scene's)")
    bpy.types.Object.depict_layer = bpy.props.IntProperty(
        name="Layer", default=0, min=-1000, max=1000,
        description="Where no object covers a pixel, the lines and strokes of the highest "
                    "layer nearby are kept")
    bpy.types.Scene.depict_style = StringProperty(
        name="Style", default="toon", search=_style_search, search_options={"SUGGESTION"},
        description="The depict style of objects without one")
    bpy.types.Scene.depict_seed = bpy.props.IntProperty(name="Seed", default=1, min=0)
    bpy.types.Scene.depict_lines = BoolProperty(
        name="Lines", default=False,
        description="Draw depict's lines (silhouettes, creases, borders, hidden removed) over "
                    "every style")
    bpy.types.Scene.depict_line_width = FloatProperty(name="Line width", default=1.5, min=0.1,
                                                      max=64.0)
    bpy.types.Scene.depict_background = EnumProperty(
        name="Background", default="STYLE",
        items=[("STYLE", "Style", "The default style's background"),
               ("WORLD", "World", "The world's colour"),
               ("TRANSPARENT", "Transparent", "No background")])
    bpy.types.IMAGE_MT_image.append(_image_menu)
    for panel in _compatible_panels():
        panel.COMPAT_ENGINES.add(DepictRenderEngine.bl_idname)


def _compatible_panels():
    """Blender's own panels that hold for any engine (output, dimensions, colour management,
    lights, …: those marked for BLENDER_RENDER), and Eevee's material panels (the surface's
    Base Color is what depict takes), shown for depict's too."""
    for panel in bpy.types.Panel.__subclasses__():
        engines = getattr(panel, "COMPAT_ENGINES", None)
        if not isinstance(engines, set):
            continue
        if "BLENDER_RENDER" in engines or (
                "BLENDER_EEVEE" in engines and getattr(panel, "bl_context", "") == "material"):
            yield panel


def unregister():
    for panel in _compatible_panels():
        panel.COMPAT_ENGINES.discard(DepictRenderEngine.bl_idname)
    bpy.types.IMAGE_MT_image.remove(_image_menu)
    for p in ("depict_style", "depict_layer"):
        delattr(bpy.types.Object, p)
    for p in ("depict_style", "depict_seed", "depict_background", "depict_lines",
              "depict_line_width"):
        delattr(bpy.types.Scene, p)
    for c in reversed(_CLASSES):
        bpy.utils.unregister_class(c)

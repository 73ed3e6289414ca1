# Lines for a frame: depict's through the Blender add-on (export + depict lines + Grease
# Pencil) beside Freestyle's, on the same scene at 1280x960, in one Blender run:
#   blender -b --factory-startup --python bench/blender_lines.py -- MODEL [MODEL ...]
# (DEPICT_PYTHONPATH: the depict package's folder). Freestyle's cost is a Cycles render with
# Freestyle minus the same render without (1 sample, so the shading costs little); depict's is
# the operator's whole time. Prints one JSON line per model.
import json
import os
import pathlib
import sys
import time

import bpy
import numpy

# Debian's Blender 3.4 glTF importer still says numpy.bool, which numpy 1.24 removed.
if not hasattr(numpy, "bool"):
    numpy.bool = bool

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1] / "blender"))
import depict_addon  # noqa: E402

models = sys.argv[sys.argv.index("--") + 1:]


def median(xs):
    xs = sorted(xs)
    return xs[len(xs) // 2]


def load(model):
    try:
        depict_addon.unregister()
    except (RuntimeError, ValueError, AttributeError):
        pass
    bpy.ops.wm.read_factory_settings(use_empty=True)
    depict_addon.register()
    ext = pathlib.Path(model).suffix.lower()
    if ext in (".gltf", ".glb"):
        bpy.ops.import_scene.gltf(filepath=model)
    elif ext == ".ply":
        bpy.ops.import_mesh.ply(filepath=model)
    elif ext == ".obj":
        bpy.ops.import_scene.obj(filepath=model)
    scene = bpy.context.scene
    scene.render.resolution_x, scene.render.resolution_y = 1280, 960
    scene.render.resolution_percentage = 100
    cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    scene.collection.objects.link(cam)
    scene.camera = cam
    meshes = [o for o in scene.objects if o.type == "MESH"]
    bpy.ops.object.select_all(action="DESELECT")
    for o in meshes:
        o.select_set(True)
    # Frame the meshes as Blender's "view selected" would from the front-right.
    from mathutils import Vector
    pts = [o.matrix_world @ Vector(c) for o in meshes for c in o.bound_box]
    lo = Vector([min(p[i] for p in pts) for i in range(3)])
    hi = Vector([max(p[i] for p in pts) for i in range(3)])
    centre, radius = (lo + hi) / 2, (hi - lo).length / 2
    cam.location = centre + Vector((1.0, -1.6, 0.8)).normalized() * radius * 3.2
    cam.rotation_euler = (centre - cam.location).to_track_quat("-Z", "Y").to_euler()
    cam.data.clip_end = radius * 20
    return scene, sum(len(o.data.polygons) for o in meshes)


def cycles_seconds(scene, freestyle):
    scene.render.engine = "CYCLES"
    scene.cycles.samples = 1
    scene.cycles.use_denoising = False  # Debian's Blender has no OpenImageDenoise
    scene.cycles.device = "CPU"
    scene.render.use_freestyle = freestyle
    layer = scene.view_layers[0]
    layer.use_freestyle = freestyle
    fs = layer.freestyle_settings
    if freestyle and len(fs.linesets) == 0:  # silhouettes, borders, creases, hidden removed
        ls = fs.linesets.new("lines")
        ls.select_by_visibility = True
        ls.select_silhouette = ls.select_border = ls.select_crease = True
    for ls in fs.linesets:
        if ls.linestyle is None:
            ls.linestyle = bpy.data.linestyles.new("lines")
    scene.render.filepath = "/tmp/depict-bench-freestyle.png"
    t0 = time.perf_counter()
    bpy.ops.render.render(write_still=False)
    return time.perf_counter() - t0


for model in models:
    if not os.path.exists(model):
        print(json.dumps({"model": model, "skipped": "not installed"}))
        continue
    scene, faces = load(model)
    plain = median([cycles_seconds(scene, False) for _ in range(3)])
    free = median([cycles_seconds(scene, True) for _ in range(3)])
    runs = []
    for _ in range(3):
        t0 = time.perf_counter()
        bpy.ops.object.depict_lines_to_gpencil()
        runs.append(time.perf_counter() - t0)
    ours = median(runs)
    freestyle = max(free - plain, 1e-6)
    print(json.dumps({"model": pathlib.Path(model).name, "faces": faces,
                      "cycles_s": round(plain, 3), "freestyle_s": round(freestyle, 3),
                      "depict_addon_lines_s": round(ours, 3),
                      "speedup": round(freestyle / ours, 1)}))

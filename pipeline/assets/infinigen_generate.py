"""Infinigen factory models, one GLB each: run INSIDE the Infinigen venv (stdlib + bpy + infinigen
only; it must not import the project's modules, whose venv it does not see).

    <infinigen venv>/bin/python -P -s pipeline/assets/infinigen_generate.py --bake-px 256 \
        --max-faces N

reads jobs from stdin, one JSON object a line: {"factory": "ChairFactory", "seed": 3,
"out": "<folder>", "fit": {...}} (fit: the factory's size ranges, yaw and the triangle budget's
max, min and full_side_m, to decimate to the budget the conversion will apply; without it,
to --max-faces), and answers each on the file descriptor $DIVSCENE_ANSWER_FD (default 3;
infinigen and Blender print freely on stdout and stderr) with one JSON line: {"out": ...,
"ok": true, "faces": n, "seconds": s} or {"out": ..., "ok": false, "error": "..."}. The
folder gets model.glb (Blender's glTF export: +y up, Blender's -y is glTF's +z) and meta.json.
The gin configs are applied once per process; each model is made in an empty scene under
FixedSeed(seed), so what a process made before does not change it, and its joined mesh is
made canonical (`canonical`: Blender hands the same model's faces over in another order, and
some vertices a few float ulps apart, from one spawn to the next) before it is decimated,
unwrapped and baked, so the GLB is the same bytes in every process. The process ends with
os._exit(0): bpy can crash at interpreter exit.
"""

from __future__ import annotations

import argparse
import importlib
import json
import os
import sys
import time
import traceback
from pathlib import Path

BAKE_UV = "divscene_bake"
COLOUR_INPUTS = ("Base Color", "Color")
# Infinigen's meshes come with their faces (and some faces' first corner) in another order from
# one spawn to the next, and some vertices a few float ulps (1e-8 m) apart: `canonical` snaps
# every vertex to this grid (metres) and orders faces and vertices by their snapped positions.
# Binary grids (2^-13 m = 0.12 mm, then finer for crowded vertices; exact in float32): a decimal
# one puts its cell boundaries on the round sizes factories use (measured: a cup's vertex at
# 40.25 mm fell either side of 1e-4)
SNAP_LEVELS = tuple(2.0 ** -e for e in (13, 15, 17, 19, 21))
COPIED_DOMAINS = ("POINT", "FACE", "CORNER")
# The decimated mesh's grid (`quantise`): 2^-13 m (0.12 mm; colours and UVs in 1/8192ths).
QUANTUM = 2.0 ** -13
FLOAT_TYPES = ("FLOAT", "FLOAT_VECTOR", "FLOAT2", "FLOAT_COLOR")
ATTRIBUTE_VALUE = {"FLOAT": "value", "INT": "value", "BOOLEAN": "value", "INT8": "value",
                   "FLOAT_VECTOR": "vector", "FLOAT2": "vector", "INT32_2D": "value",
                   "FLOAT_COLOR": "color", "BYTE_COLOR": "color", "QUATERNION": "value"}


def _quiet_imports():
    import bpy  # noqa: F401 - first, so its own output comes before ours
    import infinigen  # noqa: F401
    from infinigen.core import init

    return init


def configure(init) -> None:
    import bpy
    import infinigen

    root = Path(infinigen.__file__).resolve().parent.parent / "infinigen_examples"
    init.apply_gin_configs([root / "configs_indoor", root / "configs_nature"], skip_unknown=True)
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    scene.cycles.device = "CPU"
    scene.cycles.samples = 1
    scene.render.bake.margin = 2


def factory_class(name: str):
    import infinigen

    objects = Path(infinigen.__file__).resolve().parent / "assets" / "objects"
    for sub in sorted(p.name for p in objects.iterdir() if p.is_dir()):
        module = importlib.import_module(f"infinigen.assets.objects.{sub}")
        if hasattr(module, name):
            return getattr(module, name)
    raise LookupError(f"no factory {name} in infinigen.assets.objects")


def spawn(name: str, seed: int):
    from infinigen.core.util import blender as butil
    from infinigen.core.util.math import FixedSeed

    butil.clear_scene()
    cls = factory_class(name)
    with FixedSeed(seed):
        fac = cls(seed)
        obj = fac.spawn_asset(seed)
        fac.finalize_assets(obj)
    return obj


def one_mesh(root):
    """Every mesh under root, instances realised and modifiers applied, joined into one
    object with its transforms applied."""
    import bpy
    from infinigen.tools.export import realizeInstances

    objs = [o for o in [root, *root.children_recursive] if o.type in ("MESH", "CURVE")]
    if not objs:
        raise ValueError("no mesh")
    bpy.ops.object.select_all(action="DESELECT")
    for o in objs:
        if o.type == "MESH":
            realizeInstances(o)
        o.hide_set(False)
        o.hide_viewport = False
        o.select_set(True)
    bpy.context.view_layer.objects.active = objs[0]
    bpy.ops.object.convert(target="MESH")
    meshes = [o for o in bpy.context.selected_objects if o.type == "MESH" and len(o.data.polygons)]
    if not meshes:
        raise ValueError("no faces")
    bpy.ops.object.select_all(action="DESELECT")
    for o in meshes:
        o.select_set(True)
    bpy.context.view_layer.objects.active = meshes[0]
    for o in meshes:  # parents would move the joined mesh again
        o.matrix_world = o.matrix_world.copy()
    bpy.ops.object.parent_clear(type="CLEAR_KEEP_TRANSFORM")
    if len(meshes) > 1:
        bpy.ops.object.join()
    obj = bpy.context.view_layer.objects.active
    bpy.ops.object.transform_apply(location=True, rotation=True, scale=True)
    for other in [o for o in bpy.data.objects if o != obj]:
        bpy.data.objects.remove(other, do_unlink=True)
    return obj


def _corner_order(rank, loop_vert, loop_start, loop_total):
    """Per face its corners from the one of lowest vertex rank (winding kept): the source
    corner of each rotated corner, and a table of each face's rotated corner ranks (padded
    with -1) to sort the faces by."""
    import numpy as np

    faces = len(loop_start)
    face_of = np.repeat(np.arange(faces), loop_total)
    corner_rank = rank[loop_vert]
    lowest = np.minimum.reduceat(corner_rank, loop_start) if faces else corner_rank[:0]
    at_lowest = np.flatnonzero(corner_rank == lowest[face_of])
    _, at = np.unique(face_of[at_lowest], return_index=True)
    offset = at_lowest[at] - loop_start  # each face's first corner of its lowest rank
    local = np.arange(len(loop_vert)) - np.repeat(loop_start, loop_total)
    rotated = np.repeat(loop_start, loop_total) + (local + np.repeat(offset, loop_total)) % \
        np.repeat(loop_total, loop_total)
    width = int(loop_total.max()) if faces else 0
    table = np.full((faces, width), -1, dtype=np.int64)
    table[face_of, local] = rank[loop_vert[rotated]]
    return rotated, table


def canonical(obj, material_index) -> int:
    """obj's mesh rebuilt in an order that depends on its geometry only: every vertex snapped
    to a grid (`snapped`), each face starting at its lowest vertex (by snapped position,
    winding kept), faces sorted by their vertices' positions and material, vertices numbered
    in the order the faces first use them (loose ones dropped); point, face and corner
    attributes (the shaders' UVs and named attributes, material indices) follow. Decimation,
    UVs and the bake then see the same mesh in every process. Vertices at one position (the
    crowded ones `snapped` puts on its finest grid's cell) are told apart by their faces'
    positions (`neighbourhood`). Returns how many vertices were crowded."""
    import bpy
    import numpy as np

    mesh = obj.data
    n_v, n_l, n_f = len(mesh.vertices), len(mesh.loops), len(mesh.polygons)
    co = np.empty(n_v * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    position, crowded = snapped(co.reshape(-1, 3))
    loop_vert = _get(mesh.loops, "vertex_index", n_l, np.int64)
    loop_start = _get(mesh.polygons, "loop_start", n_f, np.int64)
    loop_total = _get(mesh.polygons, "loop_total", n_f, np.int64)
    around = neighbourhood(position, loop_vert, loop_total)
    _, rank = np.unique(np.concatenate([position.astype(np.float64), around], axis=1), axis=0,
                        return_inverse=True)
    rank = rank.reshape(-1)
    rotated, table = _corner_order(rank, loop_vert, loop_start, loop_total)
    columns = [material_index] + [table[:, i] for i in range(table.shape[1])]
    face_order = np.lexsort(columns[::-1]) if n_f else np.arange(0)
    totals = loop_total[face_order]
    within = np.arange(n_l) - np.repeat(np.cumsum(totals) - totals, totals)
    corner_src = rotated[np.repeat(loop_start[face_order], totals) + within]
    old_vert = loop_vert[corner_src]
    used, first = np.unique(old_vert, return_index=True)
    vert_src = used[np.argsort(first, kind="stable")]
    new_index = np.empty(n_v, dtype=np.int64)
    new_index[vert_src] = np.arange(len(vert_src))
    new = bpy.data.meshes.new(mesh.name + ".canonical")
    new.vertices.add(len(vert_src))
    new.vertices.foreach_set("co", position[vert_src].astype(np.float32).reshape(-1))
    new.loops.add(n_l)
    new.loops.foreach_set("vertex_index", new_index[old_vert].astype(np.int32))
    new.polygons.add(n_f)
    new.polygons.foreach_set("loop_start", (np.cumsum(totals) - totals).astype(np.int32))
    for mat in mesh.materials:
        new.materials.append(mat)
    source = {"POINT": vert_src, "FACE": face_order, "CORNER": corner_src}
    _copy_attributes(mesh, new, source)
    new.update(calc_edges=True)
    obj.data = new
    bpy.data.meshes.remove(mesh)
    return crowded


def neighbourhood(position, loop_vert, loop_total):
    """Per vertex, the sum of the positions of the corners of every face it is in (float64):
    exact whatever the faces' order, as every position is a multiple of the finest grid's step
    and the sums stay far inside float64's 53 bits."""
    import numpy as np

    pos = position.astype(np.float64)
    face_of = np.repeat(np.arange(len(loop_total)), loop_total)
    face_sum = np.zeros((len(loop_total), 3))
    np.add.at(face_sum, face_of, pos[loop_vert])
    around = np.zeros_like(pos)
    np.add.at(around, loop_vert, face_sum[face_of])
    return around


def snapped(co):
    """Each vertex on the coarsest grid of SNAP_LEVELS where no other vertex shares its cell
    (distinct vertices snapped together at 0.12 mm stalled decimation), else, crowded, on the
    finest grid's cell with the others there: the float noise sits mostly on such
    near-coincident vertices (within 0.5 um), and where it was left on them it steered the
    collapse (ToiletFactory seed 3 decimated to 1,013 vertices in one fresh build of four,
    1,012 in the others). Returns the positions and how many vertices were crowded."""
    import numpy as np

    out = co.astype(np.float64)
    todo = np.ones(len(co), dtype=bool)
    for step in SNAP_LEVELS:
        keys = np.round(co.astype(np.float64) / step).astype(np.int64)
        _, cell, count = np.unique(keys, axis=0, return_inverse=True, return_counts=True)
        alone = todo & (count[cell.reshape(-1)] == 1)
        out[alone] = keys[alone] * step
        todo &= ~alone
    out[todo] = keys[todo] * SNAP_LEVELS[-1]
    return out.astype(np.float32), int(todo.sum())


def _get(collection, prop: str, count: int, dtype):
    import numpy as np

    out = np.empty(count, dtype=np.int32 if dtype is np.int64 else dtype)
    collection.foreach_get(prop, out)
    return out.astype(dtype)


def _copy_attributes(mesh, new, source: dict) -> None:
    import numpy as np

    for attr in list(mesh.attributes):
        value = ATTRIBUTE_VALUE.get(attr.data_type)
        if (attr.domain not in COPIED_DOMAINS or value is None or attr.name == "position"
                or attr.name.startswith(".")):
            continue
        width = len(getattr(attr.data[0], value)) if len(attr.data) and attr.data_type not in (
            "FLOAT", "INT", "BOOLEAN", "INT8") else 1
        dtype = {"INT": np.int32, "INT8": np.int32, "BOOLEAN": bool,
                 "INT32_2D": np.int32}.get(attr.data_type, np.float32)
        data = np.empty(len(attr.data) * width, dtype=dtype)
        attr.data.foreach_get(value, data)
        data = data.reshape(len(attr.data), width)[source[attr.domain]].reshape(-1)
        target = new.attributes.get(attr.name) or new.attributes.new(
            attr.name, attr.data_type, attr.domain)
        target.data.foreach_set(value, data)


def material_indices(obj):
    import numpy as np

    return _get(obj.data.polygons, "material_index", len(obj.data.polygons), np.int64)


def budget(obj, fit: dict) -> int:
    """The triangles the project's conversion will allow this model (its TriangleBudget of the
    box it fits the model to: the model's size, turned by yaw, clamped into the factory's
    ranges), so the mesh is decimated here, welded, before its UVs split it into islands."""
    import numpy as np

    co = np.empty(len(obj.data.vertices) * 3)
    obj.data.vertices.foreach_get("co", co)
    co = co.reshape(-1, 3)
    x, depth, up = (co.max(axis=0) - co.min(axis=0)).tolist()  # Blender: z up, -y front
    if fit["yaw"] in (90, 270):
        x, depth = depth, x
    sides = [min(max(v, lo), hi) for v, (lo, hi) in
             ((x, fit["width"]), (up, fit["height"]), (depth, fit["depth"]))]
    share = min(1.0, max(sides) / fit["full_side_m"])
    return max(fit["min"], min(fit["max"], round(fit["max"] * share)))


def decimate(obj, max_faces: int) -> None:
    """Triangulated, then collapsed to about max_faces triangles (again while 5% above)."""
    import bpy

    bpy.ops.object.mode_set(mode="OBJECT")
    bpy.context.view_layer.objects.active = obj
    tri = obj.modifiers.new("divscene_triangulate", "TRIANGULATE")
    bpy.ops.object.modifier_apply(modifier=tri.name)
    for _ in range(3):
        tris = len(obj.data.polygons)
        if tris <= max_faces * 1.05:
            return
        mod = obj.modifiers.new("divscene_decimate", "DECIMATE")
        mod.ratio = max_faces / tris
        mod.use_collapse_triangulate = True
        bpy.ops.object.modifier_apply(modifier=mod.name)


def on_grid(values):
    """float32 values rounded to multiples of QUANTUM (exact in float32 below 256)."""
    import numpy as np

    return (np.round(np.asarray(values, dtype=np.float64) / QUANTUM) * QUANTUM).astype(np.float32)


def quantise(obj) -> None:
    """The decimated mesh's positions and float attributes put on the QUANTUM grid: the
    collapse places a vertex by its neighbours, so the float noise of crowded vertices that
    `snapped` leaves where they were (a wine glass's stem axis: 1 ulp, 5e-11 m) reaches the
    decimated mesh, its UVs and its bake (54 texels off by 2 in one of two fresh builds).
    Rounding cannot absorb every noise: a value e off crosses a cell boundary with a chance
    of about 2e / QUANTUM, 1 in 500,000 for 1 ulp near an axis (1e-3 m), 1 in 1,000 at 0.5 m."""
    import numpy as np

    mesh = obj.data
    co = np.empty(len(mesh.vertices) * 3, dtype=np.float32)
    mesh.vertices.foreach_get("co", co)
    mesh.vertices.foreach_set("co", on_grid(co))
    for attr in list(mesh.attributes):
        if (attr.name == "position" or attr.name.startswith(".") or not len(attr.data)
                or attr.data_type not in FLOAT_TYPES):
            continue
        value = ATTRIBUTE_VALUE[attr.data_type]
        width = 1 if attr.data_type == "FLOAT" else len(getattr(attr.data[0], value))
        data = np.empty(len(attr.data) * width, dtype=np.float32)
        attr.data.foreach_get(value, data)
        attr.data.foreach_set(value, on_grid(data))
    mesh.update()


def unwrap(obj) -> None:
    import bpy

    mesh = obj.data
    while mesh.uv_layers:
        mesh.uv_layers.remove(mesh.uv_layers[0])
    mesh.uv_layers.new(name=BAKE_UV)
    bpy.context.view_layer.objects.active = obj
    bpy.ops.object.mode_set(mode="EDIT")
    bpy.ops.mesh.select_all(action="SELECT")
    bpy.ops.uv.smart_project(angle_limit=1.15, island_margin=0.003)
    bpy.ops.object.mode_set(mode="OBJECT")


def _emission_for(tree, node) -> None:
    """The node's shader output replaced by an Emission of its colour input (its link or its
    value): the EMIT bake then records the base colour, unlit, through any Mix Shader."""
    colour = next((node.inputs[n] for n in COLOUR_INPUTS if n in node.inputs), None)
    links = [link for link in tree.links if link.from_node == node
             and link.from_socket.type == "SHADER"]
    if colour is None or not links:
        return
    emit = tree.nodes.new("ShaderNodeEmission")
    if colour.is_linked:
        tree.links.new(colour.links[0].from_socket, emit.inputs["Color"])
    else:
        emit.inputs["Color"].default_value = colour.default_value
    for link in links:
        tree.links.new(emit.outputs["Emission"], link.to_socket)


def _route_colours(tree, seen: set[int]) -> None:
    if tree is None or tree.as_pointer() in seen:  # trees share names: tell them by pointer
        return
    seen.add(tree.as_pointer())
    for node in list(tree.nodes):
        if node.type == "GROUP":
            _route_colours(node.node_tree, seen)
        elif node.type.startswith("BSDF") or node.type in ("SUBSURFACE_SCATTERING",
                                                             "PRINCIPLED_VOLUME"):
            _emission_for(tree, node)


def bake(obj, px: int):
    import bpy

    image = bpy.data.images.new("divscene_bake", px, px, alpha=False)
    image.generated_color = (0.8, 0.8, 0.8, 1.0)
    seen: set[int] = set()
    for slot in obj.material_slots:
        mat = slot.material
        if mat is None:
            continue
        mat.use_nodes = True
        _route_colours(mat.node_tree, seen)
        target = mat.node_tree.nodes.new("ShaderNodeTexImage")
        target.image = image
        for n in mat.node_tree.nodes:
            n.select = False
        target.select = True
        mat.node_tree.nodes.active = target
    if not any(s.material for s in obj.material_slots):
        mat = bpy.data.materials.new("divscene_grey")
        mat.use_nodes = True
        obj.data.materials.append(mat)
        return _plain_material(obj, image)
    bpy.ops.object.select_all(action="DESELECT")
    obj.select_set(True)
    bpy.context.view_layer.objects.active = obj
    bpy.ops.object.bake(type="EMIT", margin=2, use_clear=True)
    return _plain_material(obj, image)


def _plain_material(obj, image):
    """One material: the baked image as base colour, nothing else."""
    import bpy

    mat = bpy.data.materials.new("divscene_baked")
    mat.use_nodes = True
    nodes = mat.node_tree.nodes
    bsdf = nodes.get("Principled BSDF")
    tex = nodes.new("ShaderNodeTexImage")
    tex.image = image
    mat.node_tree.links.new(tex.outputs["Color"], bsdf.inputs["Base Color"])
    bsdf.inputs["Roughness"].default_value = 1.0
    obj.data.materials.clear()
    obj.data.materials.append(mat)
    for poly in obj.data.polygons:
        poly.material_index = 0
    return image


def export(obj, out: Path) -> None:
    import bpy

    bpy.ops.object.select_all(action="DESELECT")
    obj.select_set(True)
    bpy.ops.export_scene.gltf(filepath=str(out), export_format="GLB", use_selection=True,
                              export_yup=True, export_apply=True, export_normals=False,
                              export_texcoords=True, export_materials="EXPORT",
                              export_image_format="AUTO",
                              export_animations=False, export_skins=False,
                              export_morph=False, export_extras=False, export_cameras=False,
                              export_lights=False)


def purge() -> None:
    import bpy

    for obj in list(bpy.data.objects):
        bpy.data.objects.remove(obj, do_unlink=True)
    for image in list(bpy.data.images):
        if image.name.startswith("divscene_"):
            bpy.data.images.remove(image)
    bpy.data.orphans_purge(do_recursive=True)


def make(job: dict, bake_px: int, max_faces: int) -> dict:
    out = Path(job["out"])
    out.mkdir(parents=True, exist_ok=True)
    steps: dict[str, float] = {}
    clock = [time.monotonic()]

    def step(name: str) -> None:
        now = time.monotonic()
        steps[name] = round(now - clock[0], 2)
        clock[0] = now

    root = spawn(job["factory"], int(job["seed"]))
    step("spawn")
    obj = one_mesh(root)
    crowded = canonical(obj, material_indices(obj))
    obj.data.calc_loop_triangles()
    source_faces = len(obj.data.loop_triangles)
    step("join")
    decimate(obj, int(budget(obj, job["fit"]) * 0.95) if "fit" in job else max_faces)
    quantise(obj)
    step("decimate")
    unwrap(obj)
    step("unwrap")
    bake(obj, bake_px)
    step("bake")
    obj.data.calc_loop_triangles()
    tmp = out / "model.tmp.glb"
    export(obj, tmp)
    meta = {"factory": job["factory"], "seed": int(job["seed"]),
            "source_faces": source_faces, "faces": len(obj.data.loop_triangles),
            "crowded": crowded}
    (out / "meta.json").write_text(json.dumps(meta, sort_keys=True))
    os.replace(tmp, out / "model.glb")
    purge()
    step("export")
    return {**meta, "out": str(out), "ok": True, "seconds": round(sum(steps.values()), 2),
            "steps": steps}


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--bake-px", type=int, default=256)
    parser.add_argument("--max-faces", type=int, default=20000)
    args = parser.parse_args()
    answers = os.fdopen(int(os.environ.get("DIVSCENE_ANSWER_FD", "3")), "w", buffering=1)
    init = _quiet_imports()
    configure(init)
    answers.write(json.dumps({"ready": True}) + "\n")
    for line in sys.stdin:
        if not line.strip():
            continue
        job = json.loads(line)
        try:
            answer = make(job, args.bake_px, args.max_faces)
        except Exception as exc:  # noqa: BLE001 - any factory failure is one rejection
            traceback.print_exc()
            answer = {"out": job.get("out"), "ok": False,
                      "error": f"{type(exc).__name__}: {str(exc).splitlines()[0][:200]}"}
            try:
                purge()
            except Exception:  # noqa: BLE001
                pass
        answers.write(json.dumps(answer, sort_keys=True) + "\n")
    answers.flush()
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)


if __name__ == "__main__":
    main()

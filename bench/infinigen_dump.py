"""Infinigen determinism, step 1 (run INSIDE the Infinigen venv, like the generator):

    <infinigen venv>/bin/python -P -s bench/infinigen_dump.py OUT ChairFactory:1 CupFactory:2 ...

makes each (factory, seed) as the generator does (canonical mesh, decimated to 1,500
triangles, unwrapped, baked at 256 px, exported) in this one process and keeps, per model in
OUT/<factory>_<seed>/, the mesh after the join (join.npz), the decimation (dec.npz) and the
unwrap (uv.npz), the baked pixels (px.npy) and model.glb. Run it twice (in two processes, one
list led by another model) and compare with `python -m bench.infinigen_compare OUT_A OUT_B`.
"""

from __future__ import annotations

import os
import sys
import traceback
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "pipeline" / "assets"))
import infinigen_generate as gen  # noqa: E402
import numpy as np  # noqa: E402


def dump(obj, path: Path) -> None:
    mesh = obj.data
    arrays = {"co": np.empty(len(mesh.vertices) * 3, dtype=np.float32),
              "loops": np.empty(len(mesh.loops), dtype=np.int32),
              "tot": np.empty(len(mesh.polygons), dtype=np.int32),
              "mat": np.empty(len(mesh.polygons), dtype=np.int32)}
    mesh.vertices.foreach_get("co", arrays["co"])
    mesh.loops.foreach_get("vertex_index", arrays["loops"])
    mesh.polygons.foreach_get("loop_total", arrays["tot"])
    mesh.polygons.foreach_get("material_index", arrays["mat"])
    arrays["co"] = arrays["co"].reshape(-1, 3)
    if mesh.uv_layers:
        arrays["uv"] = np.empty(len(mesh.loops) * 2, dtype=np.float32)
        mesh.uv_layers[0].data.foreach_get("uv", arrays["uv"])
    np.savez(path, **arrays)


def one(factory: str, seed: int, out: Path) -> None:
    out.mkdir(parents=True, exist_ok=True)
    obj = gen.one_mesh(gen.spawn(factory, seed))
    gen.canonical(obj, gen.material_indices(obj))
    dump(obj, out / "join.npz")
    gen.decimate(obj, 1500)
    dump(obj, out / "dec.npz")
    gen.unwrap(obj)
    dump(obj, out / "uv.npz")
    image = gen.bake(obj, 256)
    pixels = np.empty(256 * 256 * 4, dtype=np.float32)
    image.pixels.foreach_get(pixels)
    np.save(out / "px.npy", pixels)
    gen.export(obj, out / "model.glb")


def main() -> None:
    root = Path(sys.argv[1])
    gen.configure(gen._quiet_imports())
    for spec in sys.argv[2:]:
        factory, seed = spec.split(":")
        try:
            one(factory, int(seed), root / f"{factory}_{seed}")
        except Exception:  # noqa: BLE001 - a failed factory is noted, the others go on
            traceback.print_exc()
        gen.purge()
    sys.stdout.flush()
    os._exit(0)


if __name__ == "__main__":
    main()

"""The same models convert to the same GLB bytes, and a house renders the same frames,
whatever CPU kernels numpy, OpenBLAS and numba pick.

numpy dispatches its loops and its sorts to the best SIMD the CPU has (x86-64-v4 with AVX-512,
v3 with AVX2, the v2 baseline), and its OpenBLAS picks a GEMM/GEMV/dot kernel per CPU
(SkylakeX, Haswell, Zen, ...). Both can be pinned lower by environment variables at start-up,
so two processes on this one machine stand in for two machines: a few real models that each
came out different (a concave face projected on its plane through BLAS, the copies of a
vertex ordered by an unstable SIMD argsort, an atlas packed in such an order) are
converted in each, and their bytes compared. Each of them differed before its fix. numba
compiles the renderer's kernels for the host CPU (AVX-512, AVX2, FMA...); NUMBA_CPU_NAME=x86-64
compiles them for the plain x86-64 target instead, and the frames (textured, lit, with masks)
must come out the same. Frames are quantised (8-bit colours, fixed-point depths), so a last-bit
difference rarely shows: even every kernel compiled with fastmath gave these poses the same
bytes on both targets. What this catches is a result that depends on the CPU by more.
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
from pathlib import Path

import pytest

from pipeline.config import REPO_ROOT, load_params

# (asset id, what made it CPU-dependent)
MODELS = {
    "blendswap_cc_0.largefridge": "concave faces projected on their plane with BLAS",
    "blendswap_cc_by.campinglamp": "concave faces projected on their plane with BLAS",
    "scopia.black_table": "the OBJ loader's unstable argsort of vertex copies",
    "blendswap_cc_by.hamburger": "the atlas packer's unstable argsort of equal swatches",
}


def _debs_cached() -> bool:
    from pipeline.assets.sources import deb_name

    settings = load_params(REPO_ROOT / "params.yaml").assets
    cache = REPO_ROOT / settings.cache_dir
    return all((cache / deb_name(s.package, s.version)).is_file()
               for s in settings.sources if s.kind == "debian")


def _numpy_targets() -> list[str]:
    """numpy's SIMD dispatch targets above its baseline (X86_V3 X86_V4 on numpy 2.4; older
    numpy names features: AVX2, AVX512_SKX, ...)."""
    from numpy.lib.introspect import opt_func_info

    names = {t for sigs in opt_func_info().values() for d in sigs.values()
             for t in d["available"].split() if not t.startswith("baseline")}
    return sorted(names)


def convert_main(out: str) -> None:
    """In the subprocess: convert MODELS into `out`; print the kernels actually in use."""
    import numpy as np
    from numpy.lib.introspect import opt_func_info

    from pipeline.assets.build import convert_job, plan_sweethome3d
    from pipeline.assets.convert import TriangleBudget
    from pipeline.assets.sources import library_files

    settings = load_params(REPO_ROOT / "params.yaml").assets
    jobs = {j.asset_id: j for j in plan_sweethome3d(
        library_files(settings.sources, REPO_ROOT / settings.cache_dir)).jobs}
    budget = TriangleBudget(settings.max_triangles, settings.min_triangles,
                            settings.full_budget_side_m)
    for asset_id in MODELS:
        convert_job(jobs[asset_id], budget, settings.texture_px, Path(out))
    add = opt_func_info(func_name="^add$")["add"]["ddd"]["current"]
    print(json.dumps({"numpy_add": add, "numpy": np.__version__}))


def _convert(out: Path, env: dict[str, str]) -> dict:
    code = ("from tests.assets.test_cpu_independence import convert_main; "
            f"convert_main({str(out)!r})")
    run = subprocess.run([sys.executable, "-c", code], cwd=REPO_ROOT, capture_output=True,
                         text=True, env={**os.environ, "OPENBLAS_VERBOSE": "2", **env},
                         timeout=120)
    assert run.returncode == 0, run.stderr
    report = json.loads(run.stdout.strip().splitlines()[-1])
    cores = [line.split(":", 1)[1].strip() for line in run.stderr.splitlines()
             if line.startswith("Core:")]
    report["openblas_core"] = cores[0] if cores else None
    return report


@pytest.mark.slow
@pytest.mark.skipif(platform.machine() not in ("x86_64", "AMD64"),
                    reason="the kernels pinned here are x86-64's")
@pytest.mark.skipif(not _debs_cached(),
                    reason="the Sweet Home 3D packages are not in assets.cache_dir "
                           "(dvc repro -s assets fetches them)")
def test_models_convert_to_the_same_bytes_on_other_cpu_kernels(tmp_path: Path) -> None:
    best, low = tmp_path / "best", tmp_path / "low"
    best.mkdir()
    low.mkdir()
    mine = _convert(best, {})
    pinned = _convert(low, {"NPY_DISABLE_CPU_FEATURES": " ".join(_numpy_targets()),
                            "OPENBLAS_CORETYPE": "Prescott"})
    # the pins took: otherwise both runs used the same kernels and compared nothing
    assert pinned["numpy_add"].startswith("baseline"), pinned
    if mine["openblas_core"] is not None:
        assert pinned["openblas_core"] != mine["openblas_core"], (mine, pinned)
    differ = [f"{asset_id} ({why})" for asset_id, why in MODELS.items()
              if (best / f"{asset_id}.glb").read_bytes() != (low / f"{asset_id}.glb").read_bytes()]
    assert not differ, f"differ between {mine} and {pinned}: {differ}"


def frames_main(catalogue: str) -> None:
    """In the subprocess: sha256 of a furnished two-room house's textured frames and masks from
    a dozen poses; print it with the kernels in use."""
    import hashlib

    import numba
    from numpy.lib.introspect import opt_func_info

    from pipeline.config import SimParams
    from pipeline.sim.camera import Camera
    from pipeline.sim.world import World
    from tests.grid.test_grid import furnished_objects, two_room_house
    from tests.sim.test_textured import POSES

    digest = hashlib.sha256()
    sim = SimParams(shading="textured", textures_dir=catalogue)
    with World(two_room_house(furnished_objects()), sim) as world:
        camera = Camera(world)
        for pose in POSES:
            frame = camera.render(pose, with_segmentation=True)
            digest.update(frame.rgb.tobytes())
            digest.update(frame.segmentation.tobytes())
            digest.update(camera._raster._zbuffer.tobytes())  # fixed-point depths: finer
    add = opt_func_info(func_name="^add$")["add"]["ddd"]["current"]
    print(json.dumps({"frames": digest.hexdigest(), "numpy_add": add,
                      "numba_cpu": numba.config.CPU_NAME or "host"}))


@pytest.mark.slow
@pytest.mark.skipif(platform.machine() not in ("x86_64", "AMD64"),
                    reason="the kernels pinned here are x86-64's")
def test_frames_are_the_same_bytes_on_other_cpu_kernels(tmp_path: Path) -> None:
    from tests.sim.test_textured import write_checker_catalogue

    catalogue = write_checker_catalogue(tmp_path)

    def frames(env: dict[str, str]) -> dict:
        code = ("from tests.assets.test_cpu_independence import frames_main; "
                f"frames_main({catalogue!r})")
        run = subprocess.run([sys.executable, "-c", code], cwd=REPO_ROOT, capture_output=True,
                             text=True, env={**os.environ, **env}, timeout=600)
        assert run.returncode == 0, run.stderr
        return json.loads(run.stdout.strip().splitlines()[-1])

    mine = frames({})
    pinned = frames({"NPY_DISABLE_CPU_FEATURES": " ".join(_numpy_targets()),
                     "OPENBLAS_CORETYPE": "Prescott", "NUMBA_CPU_NAME": "x86-64",
                     "NUMBA_CACHE_DIR": str(tmp_path / "numba-x86-64")})
    assert pinned["numpy_add"].startswith("baseline") and pinned["numba_cpu"] == "x86-64", pinned
    assert mine["frames"] == pinned["frames"], (mine, pinned)

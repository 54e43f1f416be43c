"""Infinigen determinism, step 2: `python -m bench.infinigen_compare OUT_A OUT_B` prints, per
model both runs of bench/infinigen_dump.py made, whether its vertices (exactly, else the
largest difference), faces (in order, else as sets of vertex positions), UVs, material
indices, baked pixels and GLB bytes are the same after the join, the decimation and the
unwrap."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np


def _faces(d) -> list[tuple]:
    starts = np.concatenate([[0], np.cumsum(d["tot"])[:-1]]).astype(int)
    co = np.round(d["co"], 5)
    return sorted(tuple(sorted(tuple(co[i]) for i in d["loops"][s:s + t]))
                  for s, t in zip(starts, d["tot"], strict=True))


def _stage(x, y, name: str) -> str:
    if x["co"].shape != y["co"].shape or x["tot"].shape != y["tot"].shape:
        return (f"{name}: {len(x['co'])}/{len(y['co'])} vertices, "
                f"{len(x['tot'])}/{len(y['tot'])} faces")
    same_v = np.array_equal(x["co"], y["co"])
    vert = "v=" if same_v else f"v~{np.abs(x['co'] - y['co']).max():.1e}"
    same_f = np.array_equal(x["loops"], y["loops"]) and np.array_equal(x["tot"], y["tot"])
    face = "f=" if same_f else ("f set=" if _faces(x) == _faces(y) else "fX")
    out = f"{name}: {vert} {face} m{'=' if np.array_equal(x['mat'], y['mat']) else 'X'}"
    if "uv" in x:
        out += f" uv{'=' if np.array_equal(x['uv'], y['uv']) else 'X'}"
    return out


def compare(a: Path, b: Path) -> list[str]:
    rows = []
    for da in sorted(p for p in a.iterdir() if (p / "model.glb").is_file()):
        db = b / da.name
        if not (db / "model.glb").is_file():
            continue
        cells = [da.name] + [_stage(np.load(da / f"{s}.npz"), np.load(db / f"{s}.npz"), s)
                             for s in ("join", "dec", "uv")]
        cells.append("px=" if np.array_equal(np.load(da / "px.npy"), np.load(db / "px.npy"))
                     else "pxX")
        same = (da / "model.glb").read_bytes() == (db / "model.glb").read_bytes()
        cells.append("glb=" if same else "glbX")
        rows.append(" | ".join(cells))
    return rows


if __name__ == "__main__":
    rows = compare(Path(sys.argv[1]), Path(sys.argv[2]))
    print("\n".join(rows))
    print(f"{sum('glb=' in r for r in rows)} of {len(rows)} models the same GLB bytes")

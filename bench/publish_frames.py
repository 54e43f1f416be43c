"""What publish stores of the frames, what readers need to load it, and whether two publications
give the same rows.

    python -m bench.publish_frames sizes artifacts/publish
    python -m bench.publish_frames memory artifacts/publish [--config sft --split train]
    python -m bench.publish_frames compare /work/main/artifacts/publish artifacts/publish

`sizes`: every Parquet file's bytes beside the distinct frame bytes it holds (each distinct frame
of the file counted once), the sum of those over the files, and the distinct frame bytes of the
whole publication (a frame that several configs hold counted once). `memory`: the peak resident
memory of a fresh process reading one split with `datasets` (load_dataset, and streaming),
pyarrow, polars and DuckDB (those three read the card's `data_files` without its `filters`: for
`sft`, a view of `sft_full`'s files, all of `sft_full`'s rows). `compare`: every config and
split of the two cards, loaded with `datasets` streaming (images undecoded, so their bytes are
compared), row by row.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import subprocess
import sys
from pathlib import Path

import pyarrow.parquet as pq
import yaml


def _frames(table) -> list[bytes]:
    if "images" in table.column_names:
        return [im["bytes"] for row in table.column("images").to_pylist() for im in row]
    if "image" in table.column_names:
        return [im["bytes"] for im in table.column("image").to_pylist()]
    return []


def sizes(root: Path) -> dict:
    files, everywhere = {}, {}
    for path in sorted(root.glob("data/*/*.parquet")):
        pf = pq.ParquetFile(path)
        columns = [c for c in ("image", "images") if c in pf.schema_arrow.names]
        distinct: dict[bytes, int] = {}
        for g in range(pf.num_row_groups):
            for data in _frames(pf.read_row_group(g, columns=columns)) if columns else []:
                distinct[hashlib.sha256(data).digest()] = len(data)
        everywhere.update(distinct)
        files[path.relative_to(root).as_posix()] = {
            "bytes": path.stat().st_size, "distinct_frame_bytes": sum(distinct.values())}
    published = sum(f["bytes"] for f in files.values())
    held = sum(f["distinct_frame_bytes"] for f in files.values())
    return {"files": files, "published_bytes": published,
            "distinct_frame_bytes_per_file": held,
            "distinct_frame_bytes_overall": sum(everywhere.values()),
            "ratio_per_file": round(published / held, 3) if held else None,
            "ratio_overall": round(published / sum(everywhere.values()), 3) if everywhere else None}


def _card_files(root: Path) -> dict[str, dict[str, str]]:
    meta = yaml.safe_load((root / "README.md").read_text().split("---\n")[1])
    return {c["config_name"]: {d["split"]: str(root / d["path"]) for d in c["data_files"]}
            for c in meta["configs"]}


_UNDECODED = ("import datasets\n"
              "def undecoded(d):\n"
              "    for name, f in d.features.items():\n"
              "        if isinstance(f, datasets.Image):\n"
              "            d = d.cast_column(name, datasets.Image(decode=False))\n"
              "        elif isinstance(f, datasets.List) and \\\n"
              "                isinstance(f.feature, datasets.Image):\n"
              "            d = d.cast_column(name, datasets.List(datasets.Image(decode=False)))\n"
              "    return d\n")
READERS = {
    "datasets": "import datasets; d = datasets.load_dataset('{root}', '{config}', "
                "split='{split}', cache_dir='{cache}'); n = d.num_rows",
    "datasets-streaming": _UNDECODED + "d = undecoded(datasets.load_dataset('{root}', "
                          "'{config}', split='{split}', streaming=True)); n = sum(1 for _ in d)",
    "pyarrow": "import glob, pyarrow.parquet as pq; n = sum(pq.read_table(f).num_rows for f in "
               "sorted(glob.glob('{glob}')))",
    "pyarrow-dictionary": "import glob, pyarrow.parquet as pq; n = sum(pq.read_table(f, "
                          "read_dictionary=['{leaf}']).num_rows for f in "
                          "sorted(glob.glob('{glob}')))",
    "polars": "import polars as pl; n = pl.read_parquet('{glob}').height",
    "duckdb": "import duckdb; n = duckdb.sql(\"SELECT count(*), sum(len({image})) FROM "
              "read_parquet('{glob}')\").fetchall()",
}


def memory(root: Path, config: str, split: str, cache: Path) -> dict[str, int]:
    """Peak RSS (MiB) of a fresh process per reader, reading the whole split."""
    glob = _card_files(root)[config][split]
    image = "images" if config.startswith("sft") else "image"
    peaks = {}
    for name, code in READERS.items():
        leaf = f"{image}.list.element.bytes" if image == "images" else f"{image}.bytes"
        script = code.format(root=root, config=config, split=split, glob=glob, image=image,
                             leaf=leaf, cache=cache / name)
        done = subprocess.run([sys.executable, "-c", script + "\nimport resource; print("
                               "resource.getrusage(resource.RUSAGE_SELF).ru_maxrss)"],
                              capture_output=True, text=True, check=False)
        if done.returncode:
            peaks[name] = f"failed: {done.stderr.strip().splitlines()[-1]}"
            continue
        peaks[name] = int(done.stdout.split()[-1]) // 1024
    return peaks


def compare(old: Path, new: Path) -> dict[str, str]:
    a, b = _card_files(old), _card_files(new)
    assert sorted(a) == sorted(b), (sorted(a), sorted(b))
    result = {}
    for config in sorted(a):
        assert sorted(a[config]) == sorted(b[config]), config
        for split in sorted(a[config]):
            rows = [undecoded_rows(root, config, split) for root in (old, new)]
            n = 0
            for n, (x, y) in enumerate(zip(*rows, strict=True), start=1):
                assert x == y, (config, split, n)
            result[f"{config}/{split}"] = f"{n} rows identical"
    return result


def undecoded_rows(root: Path, config: str, split: str, streaming: bool = True):
    """A published split's rows through `datasets`, images as their stored bytes."""
    import datasets

    d = datasets.load_dataset(str(root), config, split=split, streaming=streaming)
    for name, feature in d.features.items():
        if isinstance(feature, datasets.Image):
            d = d.cast_column(name, datasets.Image(decode=False))
        elif isinstance(feature, datasets.List) and isinstance(feature.feature, datasets.Image):
            d = d.cast_column(name, datasets.List(datasets.Image(decode=False)))
    return iter(d)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="bench.publish_frames")
    parser.add_argument("what", choices=["sizes", "memory", "compare"])
    parser.add_argument("roots", nargs="+", type=Path)
    parser.add_argument("--config", default="sft")
    parser.add_argument("--split", default="train")
    parser.add_argument("--cache", type=Path, default=Path("/tmp/divscene-readers"))
    args = parser.parse_args(argv)
    if args.what == "sizes":
        out = sizes(args.roots[0])
    elif args.what == "memory":
        out = memory(args.roots[0].resolve(), args.config, args.split, args.cache)
    else:
        out = compare(*args.roots[:2])
    print(json.dumps(out, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

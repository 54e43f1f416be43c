"""Params profiles as overlays: a profile file (params-full.yaml) holds only the keys in which it
differs from params.yaml, merged over it section by section, so the two cannot drift apart.

`python -m pipeline.profile BASE OVERLAY` prints the merged params as YAML (the Makefile's
repro-full writes it over params.yaml for the run).
"""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import yaml

from pipeline.config import Params, ParamsError, parse_params, read_params_data


def deep_merge(base: dict[str, Any], overlay: dict[str, Any]) -> dict[str, Any]:
    """`base` with `overlay` merged in: nested sections merge, any other value replaces."""
    out = dict(base)
    for key, value in overlay.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = deep_merge(out[key], value)
        else:
            out[key] = value
    return out


def _read(path: Path) -> dict[str, Any]:
    data = read_params_data(path) or {}
    if not isinstance(data, dict):
        raise ParamsError(f"{path}: expected a mapping of sections")
    return data


def merged_data(base: Path | str, overlay: Path | str) -> dict[str, Any]:
    return deep_merge(_read(Path(base)), _read(Path(overlay)))


def load_overlaid(base: Path | str, overlay: Path | str) -> Params:
    """The params of `base` with the profile `overlay` merged over it, validated."""
    return parse_params(merged_data(base, overlay), f"{base} + {overlay}")


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 2:
        print("usage: python -m pipeline.profile BASE OVERLAY", file=sys.stderr)
        return 2
    try:
        load_overlaid(*args)  # validate before anything is written
        data = merged_data(*args)
    except ParamsError as exc:
        print(f"profile: {exc}", file=sys.stderr)
        return 2
    sys.stdout.write(yaml.safe_dump(data, sort_keys=False))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

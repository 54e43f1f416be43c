"""Where each stage reads and writes, under one artifacts root, and the one place a path that
params name under `artifacts/` is resolved: against the run's root, never the working directory,
so a build under `--artifacts elsewhere` reads only its own asset library and textures."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from pipeline.config import ARTIFACTS_PREFIX, REPO_ROOT, SimParams

PROMPTS_DIR = REPO_ROOT / "prompts"


@dataclass(frozen=True)
class RunAssets:
    """What a run's worlds are drawn from, resolved from its artifacts root (plain strings, so
    it travels to pool workers and Ray tasks with their work)."""

    library: str  # the asset library: index.parquet and models/ (the assets stage's outputs)
    textures: str | None  # the texture catalogue (sim.textures_dir); None: untextured


@dataclass(frozen=True)
class Artifacts:
    root: Path = REPO_ROOT / "artifacts"

    def stage_dir(self, stage: str) -> Path:
        path = self.root / stage
        path.mkdir(parents=True, exist_ok=True)
        return path

    def resolve(self, path: str) -> Path:
        """A path params name: `artifacts/...` lies under this root; an absolute one is kept
        (params validation allows no other)."""
        if Path(path).is_absolute():
            return Path(path)
        return self.root / path.removeprefix(ARTIFACTS_PREFIX)

    def run_assets(self, sim: SimParams) -> RunAssets:
        textures = self.resolve(sim.textures_dir) if sim.textures_dir else None
        return RunAssets(str(self.assets), None if textures is None else str(textures))

    @property
    def assets(self) -> Path:
        return self.root / "assets"

    @property
    def descriptions(self) -> Path:
        return self.root / "descriptions"

    @property
    def houses(self) -> Path:
        return self.root / "houses"

    @property
    def grid(self) -> Path:
        return self.root / "grid"

    @property
    def episodes(self) -> Path:
        return self.root / "episodes"

    @property
    def instruct(self) -> Path:
        return self.root / "instruct"

    @property
    def postprocess(self) -> Path:
        return self.root / "postprocess"

    @property
    def publish(self) -> Path:
        return self.root / "publish"

    @property
    def eval(self) -> Path:
        return self.root / "eval"

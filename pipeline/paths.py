"""Where each stage reads and writes, under one artifacts root, and the one place a path that
params name under `artifacts/` is resolved: against the run's root, never the working directory,
so a build under `--artifacts elsewhere` reads only its own asset library and textures."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import yaml

from pipeline.config import ARTIFACTS_PREFIX, REPO_ROOT, SimParams

PROMPTS_DIR = REPO_ROOT / "prompts"
DVC_YAML = REPO_ROOT / "dvc.yaml"

# The names every stage's directory uses for its metrics and the items it dropped, and the
# one place the stages' record files are named (the properties of Artifacts below).
METRICS_FILE = "metrics.json"
REJECTED_FILE = "rejected.parquet"
EPISODES_FILE = "episodes.parquet"  # the episodes stage's, and each eval agent's
SAMPLES_FILE = "samples.parquet"  # the instruct stage's, and postprocess's


def pipeline_stages(dvc_yaml: Path = DVC_YAML) -> tuple[str, ...]:
    """The DVC stages, in dvc.yaml's order: the one list of them (the CLI's `divscene repro`,
    the tests' tiny pipeline)."""
    return tuple(yaml.safe_load(dvc_yaml.read_text(encoding="utf-8"))["stages"])


@dataclass(frozen=True)
class RunAssets:
    """What a run's worlds are drawn from, resolved from its artifacts root (plain strings, so
    it travels to pool workers and Ray tasks with their work)."""

    library: str  # the asset library: index.parquet and models/ (the assets stage's outputs)
    textures: str | None  # the texture catalogue (sim.textures_dir); None: untextured


@dataclass(frozen=True)
class EpisodeInputs:
    """The files a reader of episodes needs (eval, the step API): the episodes, their houses
    and grids, and the run's assets; domain code gets these, never the artifacts root."""

    episodes: Path
    houses: Path
    grids: Path
    assets: RunAssets


@dataclass(frozen=True)
class PublishSources:
    """What the publish stage reads of a run (pipeline/publish/build.py gets these paths,
    never the artifacts root)."""

    houses: Path
    episodes: Path
    steps: Path  # the episodes stage's steps/ shards
    sft: Path  # postprocess's samples
    sft_full: Path  # instruct's samples
    house_pictures: Path
    episode_pictures: Path
    assets: Path  # the asset library (index, sources.json, textures)
    stages_root: Path  # <stages_root>/<stage>/metrics.json: the card's per-stage tables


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

    def episode_inputs(self, sim: SimParams) -> EpisodeInputs:
        return EpisodeInputs(self.episodes_file, self.houses_file, self.grids_file,
                             self.run_assets(sim))

    def publish_sources(self) -> PublishSources:
        return PublishSources(
            self.houses_file, self.episodes_file, self.episodes / "steps",
            self.postprocess_samples_file, self.instruct_samples_file, self.houses / "pictures",
            self.episodes / "pictures", self.assets, self.root)

    @property
    def assets(self) -> Path:
        return self.root / "assets"

    @property
    def descriptions(self) -> Path:
        return self.root / "descriptions"

    @property
    def accepted_file(self) -> Path:
        """The describe stage's accepted descriptions (Description)."""
        return self.descriptions / "accepted.parquet"

    @property
    def houses_file(self) -> Path:
        """The layout stage's houses (HouseRow)."""
        return self.houses / "houses.parquet"

    @property
    def grids_file(self) -> Path:
        """The grid stage's grids (GridRecord)."""
        return self.grid / "grids.parquet"

    @property
    def episodes_file(self) -> Path:
        """The episodes stage's episodes (Episode)."""
        return self.episodes / EPISODES_FILE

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

    def eval_episodes_file(self, agent: str) -> Path:
        """An eval agent's episodes (EvalEpisode)."""
        return self.eval / agent / EPISODES_FILE

    @property
    def instruct_samples_file(self) -> Path:
        """The instruct stage's samples (Sample), every one."""
        return self.instruct / SAMPLES_FILE

    @property
    def postprocess_samples_file(self) -> Path:
        """The samples postprocess kept (Sample)."""
        return self.postprocess / SAMPLES_FILE

    @property
    def publish(self) -> Path:
        return self.root / "publish"

    @property
    def eval(self) -> Path:
        return self.root / "eval"

"""The episodes stage's name, its error, and the records its parts hand each other."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from pipeline.sim.camera import Frame
from schemas.episode import Episode, Step
from schemas.rejection import Rejection

STAGE = "episodes"
IMAGE_EXTENSIONS = {"png": "png", "jpeg": "jpg"}
class EpisodeError(ValueError):
    """The inputs of the episodes stage do not fit together; the message names the house."""


@dataclass
class HouseEpisodes:
    """Everything one house gives: its episodes, their steps in order, what was dropped."""

    house_id: str
    split: str
    wanted: int
    episodes: list[Episode] = field(default_factory=list)
    steps: list[Step] = field(default_factory=list)
    rejections: list[Rejection] = field(default_factory=list)
    frames_rendered: int = 0
    done_target_pixels: list[int] = field(default_factory=list)  # per episode, in order
    done_target_cut: list[bool] = field(default_factory=list)  # touches the frame's edge
    done_target_share: list[float] = field(default_factory=list)  # of its silhouette shown
    done_target_contrast: list[float] = field(default_factory=list)  # outline_contrast
    # the target pool: objects in the height band, and the classes they fall in
    pool_in_band: int = 0
    pool_classes: int = 0
    # per step frame: (distinct colours, pure-white share), for the metrics
    frame_colours: list[tuple[int, float]] = field(default_factory=list)
    library_targets: int = 0  # episodes whose target is drawn with a library model
    # the strata its target draw drew, and those of them none of whose objects gave an
    # episode (pipeline/episodes/strata_plan.py fits the next waves' weights from them)
    strata_drawn: list[tuple[str, bool]] = field(default_factory=list)
    strata_exhausted: list[tuple[str, bool]] = field(default_factory=list)


@dataclass(frozen=True, eq=False)
class Goal:
    cell: tuple[int, int]
    heading: int
    frame: Frame  # the Done step's frame (the one the target was seen in, or drawn when read)
    target_pixels: int = 0
    cut_edges: int = 0  # how many of the frame's four edges the target touches
    target_share: float = 0.0  # of the target's whole silhouette, the share the frame shows
    target_contrast: float = 1.0  # the share of its outline seen as an edge (outline_contrast)

    @property
    def rgb(self) -> np.ndarray:
        return self.frame.rgb

    @property
    def cut_at_edge(self) -> bool:
        return self.cut_edges > 0


class ReplayFailure(Exception):
    def __init__(self, reason: str, detail: str) -> None:
        super().__init__(f"{reason}: {detail}")
        self.reason = reason
        self.detail = detail


"""A Gymnasium-style step API over a built dataset: `NavEnv`.

    from pipeline.env import NavEnv

    env = NavEnv("artifacts")                    # a built artifacts root (and params.yaml)
    obs, info = env.reset("house-000003-ep0")    # obs: rgb, image, instruction, images, pose
    for action in env.shortest_path:             # the episode's expert actions (imitation)
        obs, reward, terminated, truncated, info = env.step(action)
    env.close()

The rules are the evaluation's own: each step goes through `NavEpisode`
(pipeline/evaluate/run.py), the state `divscene eval` steps, over the same `World`, reachable
grid and `Camera` (collisions on the grid, visibility from the segmentation mask within
`sim.visibility_distance_m`, success as `eval` scores it). An episode terminates on Done and is
truncated after `eval.max_steps` steps or `eval.unparsable_limit` no-ops (`step(None)`) in a
row. The reward is sparse: 1.0 on the step that ends a successful attempt, else 0.0.

Observations (a dict): `rgb`, the (H, W, 3) uint8 frame of the current pose; `image`, the same
frame encoded as the episodes stage stores it (`episodes.image_format`), so replaying an
episode's actions gives its recorded step images byte for byte; `instruction`, the user turn
the `instruct` stage would write for this state (`<image>` where a frame goes) and `images`,
those frames' bytes; `pose` {x, z, rotation}; `step`, the steps taken.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from pipeline.config import Params, load_params
from pipeline.episodes.replay import encode_frame
from pipeline.evaluate.run import NavEpisode
from pipeline.grid import ReachableGrid
from pipeline.instruct.build import SampleBuilder
from pipeline.parquet import RecordFileError, iter_records, read_one
from pipeline.paths import Artifacts
from pipeline.pictures.show import load_grid, load_house
from pipeline.planning import ACTIONS
from pipeline.seeding import item_rng
from pipeline.sim.agent import Agent as SimAgent
from pipeline.sim.camera import Camera
from pipeline.sim.world import World
from schemas.episode import Episode
from schemas.eval import EvalEpisode

IMAGE_PLACEHOLDER = "<image>"


class NavEnv:
    """One episode at a time of a built dataset, stepped under the evaluation's rules. The
    world of a house is built once and kept while episodes of the same house follow."""

    actions: tuple[str, ...] = tuple(ACTIONS)
    metadata: dict[str, Any] = {"render_modes": ["rgb_array"]}

    def __init__(self, artifacts: Path | str | Artifacts = "artifacts",
                 params: Params | Path | str = "params.yaml") -> None:
        self.artifacts = artifacts if isinstance(artifacts, Artifacts) \
            else Artifacts(Path(artifacts))
        self.params = params if isinstance(params, Params) else load_params(Path(params))
        self._episodes_path = self.artifacts.episodes_file
        if not self._episodes_path.exists():
            raise RecordFileError(f"{self._episodes_path}: missing (run the episodes stage)")
        instruct = self.params.instruct
        self._builder = SampleBuilder(instruct.variant, instruct.history_steps,
                                      instruct.history_images, step_m=self.params.sim.step_m)
        self._world: World | None = None
        self._camera: Camera | None = None
        self._grid: ReachableGrid | None = None
        self._run: NavEpisode | None = None
        self._ids: list[str] | None = None
        self.episode: Episode | None = None

    # -- the episodes

    @property
    def episode_ids(self) -> list[str]:
        """Every episode of the dataset, in file order."""
        if self._ids is None:
            self._ids = [e.episode_id for e in iter_records(self._episodes_path, Episode)]
        return self._ids

    @property
    def shortest_path(self) -> list[str]:
        """The current episode's shortest-path actions (what the oracle and the training
        samples follow), Done last."""
        return list(self._current().episode.actions)

    def expert_action(self) -> str | None:
        """The shortest path's next action while the agent has followed it so far, else None."""
        run = self._current()
        taken, expert = run.actions, run.episode.actions
        if len(taken) < len(expert) and taken == list(expert[:len(taken)]):
            return expert[len(taken)]
        return None

    # -- Gymnasium's API

    def reset(self, episode_id: str | None = None, *, seed: int | None = None,
              options: dict | None = None) -> tuple[dict, dict]:
        """Start `episode_id` (or options["episode_id"]; else one drawn with `seed`)."""
        episode_id = episode_id or (options or {}).get("episode_id")
        if episode_id is None:
            rng = item_rng(self.params.seed if seed is None else seed, "env", "reset")
            episode_id = self.episode_ids[int(rng.integers(len(self.episode_ids)))]
        episode = read_one(self._episodes_path, Episode, "episode_id", episode_id, "episode")
        self._open_house(episode.house_id)
        missing = [i for i in [episode.target_object_id, *episode.target_object_ids]
                   if i not in self._world.objects]
        if missing:
            raise RecordFileError(f"episode {episode_id}: target {missing[0]!r} "
                                  f"is not an object of house {episode.house_id}")
        self.episode = episode
        agent = SimAgent(self._world, self._grid, episode.start, self._camera)
        self._run = NavEpisode(episode, agent, self.params, self._encode)
        return self._observation(), self._info()

    def step(self, action: str | int | None) -> tuple[dict, float, bool, bool, dict]:
        """Take one action (a name of `actions`, its index, or None for a no-op)."""
        run = self._current()
        if isinstance(action, int | np.integer):
            action = self.actions[int(action)]
        if action is not None and action not in self.actions:
            raise ValueError(f"unknown action {action!r}; choose one of {', '.join(self.actions)}")
        run.apply(action)
        success = run.finished and run.success(self._camera)
        terminated = run.end_reason == "done"
        truncated = run.finished and not terminated
        info = self._info()
        if run.finished:
            info["success"] = success
        return self._observation(), float(success), terminated, truncated, info

    def render(self) -> np.ndarray | None:
        """The current frame (rgb_array)."""
        return None if self._run is None else self._run.rgb

    def result(self, agent: str = "env") -> EvalEpisode:
        """The attempt so far as `divscene eval` records it (its episodes.parquet row)."""
        return self._current().result(agent, self._camera, self._world.house.category)

    def close(self) -> None:
        if self._world is not None:
            self._world.close()
        self._world = self._camera = self._grid = self._run = None

    def __enter__(self) -> NavEnv:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- inside

    def _current(self) -> NavEpisode:
        if self._run is None:
            raise RuntimeError("NavEnv: call reset(episode_id) first")
        return self._run

    def _encode(self, rgb: np.ndarray) -> bytes:
        ep = self.params.episodes
        return encode_frame(rgb, ep.image_format, ep.jpeg_quality)

    def _open_house(self, house_id: str) -> None:
        if self._world is not None and self._world.house.house_id == house_id:
            return
        self.close()
        house = load_house(house_id, self.artifacts)
        self._grid = ReachableGrid.from_record(load_grid(house_id, self.artifacts))
        self._world = World(house, self.params.sim,
                            assets=self.artifacts.run_assets(self.params.sim))
        self._camera = Camera(self._world)

    def _observation(self) -> dict:
        run = self._current()
        obs = run.observe(self._builder)
        text = "".join(IMAGE_PLACEHOLDER if part.type == "image" else (part.text or "")
                       for part in obs.parts or [])
        pose = obs.pose
        return {
            "rgb": run.rgb, "image": run.history_frame(), "instruction": text,
            "images": [image.bytes for image in obs.images or []],
            "pose": {"x": pose.x, "z": pose.z, "rotation": pose.rotation}, "step": obs.step,
        }

    def _info(self) -> dict:
        run = self._current()
        pose = run.sim.pose
        target = run.episode.target_object_id
        return {
            "episode_id": run.episode.episode_id, "target": run.episode.target_type,
            "action_success": run.last_success, "end_reason": run.end_reason,
            "target_visible": self._camera.is_visible(target, pose),  # as Step.target_visible
            "class_visible": run.class_visible(self._camera),  # any of target_object_ids
            "distance_m": round(self._camera.distance(target, pose.x, pose.z), 6),
        }

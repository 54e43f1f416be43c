"""The step API (pipeline/env.py NavEnv): replaying each recorded episode through it gives the
stored frames byte for byte, and an attempt scores as `divscene eval` scores it."""

from __future__ import annotations

import pytest

from pipeline.env import NavEnv
from pipeline.evaluate.agents import make_agent
from pipeline.evaluate.harness import house_tasks, run_house, select_episodes
from pipeline.grid import ReachableGrid
from pipeline.pictures.show import load_episode
from pipeline.planning import DONE, MOVE
from tests.support.tiny import make_params


@pytest.fixture(scope="module")
def env(tiny_run):
    with NavEnv(tiny_run.artifacts, tiny_run.params) as env:
        yield env


def test_replaying_every_episode_gives_its_stored_frames(env, tiny_run):
    assert len(env.episode_ids) >= 6
    for episode_id in env.episode_ids:
        _, steps = load_episode(episode_id, tiny_run.artifacts)
        obs, info = env.reset(episode_id)
        assert env.shortest_path == [s.action for s in steps]
        for n, step in enumerate(steps):
            assert obs["image"] == step.image.bytes, f"{episode_id} step {n}: frame differs"
            assert obs["pose"] == {"x": step.x, "z": step.z, "rotation": step.rotation}
            assert info["target_visible"] == step.target_visible
            assert env.expert_action() == step.action
            obs, reward, terminated, truncated, info = env.step(step.action)
            assert info["action_success"] == step.action_success
        assert terminated and not truncated
        assert reward == 1.0 and info["success"] is True


def test_the_observation_carries_the_instruction(env):
    obs, _ = env.reset(env.episode_ids[0])
    assert env.episode.target_type in obs["instruction"]
    assert obs["instruction"].count("<image>") == len(obs["images"]) == 1
    assert obs["images"][0] == obs["image"]
    assert obs["rgb"].shape == (128, 128, 3)


def test_an_attempt_scores_as_eval_scores_it(tiny_run):
    """The oracle and random agents through the harness, and the same actions through the
    env: the same EvalEpisode rows."""
    params, artifacts = tiny_run.params, tiny_run.artifacts
    episodes = select_episodes(artifacts.episodes / "episodes.parquet", ["train"], 3)
    task = house_tasks(artifacts.houses_file, artifacts.grids_file, episodes[:1])[0]
    agents = [make_agent(name, params, None) for name in ("oracle", "random")]
    rows = run_house(task.house.house(), ReachableGrid.from_record(task.grid), task.episodes,
                     agents, params, assets=artifacts.run_assets(params.sim))
    with NavEnv(artifacts, params) as env:
        for name, results in rows.items():
            for expected in results:
                env.reset(expected.episode_id)
                for action in expected.actions:
                    env.step(None if action == "Unparsable" else action)
                assert env.result(name) == expected


def test_a_blocked_move_leaves_the_agent_in_place(env):
    obs, _ = env.reset(env.episode_ids[0])
    for _ in range(80):  # straight ahead always ends at a wall or furniture
        before = obs["pose"]
        obs, _, _, _, info = env.step(MOVE)
        if not info["action_success"]:
            break
    assert not info["action_success"], "no MoveAhead was blocked in 80 steps"
    assert obs["pose"] == before
    assert env.result().n_failed_moves == 1


def test_no_ops_and_truncation(tiny_run):
    params = make_params(tiny_run.params.model_dump(), eval={"max_steps": 6,
                                                             "unparsable_limit": 3})
    with NavEnv(tiny_run.artifacts, params) as env:
        env.reset(env.episode_ids[0])
        pose = env.episode.start
        obs, reward, terminated, truncated, info = env.step(None)
        assert obs["pose"] == {"x": pose.x, "z": pose.z, "rotation": pose.rotation}
        assert not info["action_success"] and not terminated and not truncated
        env.step(None)
        _, reward, terminated, truncated, info = env.step(None)
        assert truncated and not terminated and info["end_reason"] == "unparsable"
        assert reward == 0.0 and info["success"] is False
        with pytest.raises(RuntimeError, match="over"):
            env.step(DONE)
        env.reset(env.episode_ids[0])
        for _ in range(6):
            _, _, terminated, truncated, info = env.step("RotateLeft")
        assert truncated and info["end_reason"] == "max_steps"


def test_unknown_action_and_missing_episode(env):
    env.reset(env.episode_ids[0])
    with pytest.raises(ValueError, match="unknown action 'Jump'"):
        env.step("Jump")
    with pytest.raises(Exception, match="no-such-episode"):
        env.reset("no-such-episode")

"""`divscene eval`: metric formulas, action parsing, the agents, and the harness end to end on a
small dataset made by the upstream code (grid and episodes of two hand-built houses, one valid
and one test), including an OpenAI-compatible agent against a server on 127.0.0.1."""

from __future__ import annotations

import re

import pytest
from PIL import Image as PILImage

from pipeline.config import LLMParams, ParamsError, load_params
from pipeline.evaluate.agents import (
    Decision,
    EvalError,
    Observation,
    RandomAgent,
    chat_messages,
    make_agent,
    parse_action,
)
from pipeline.evaluate.harness import evaluate, run_house, summary_lines
from pipeline.evaluate.metrics import sel, spl, summarise
from pipeline.grid import ReachableGrid
from pipeline.instruct.build import SampleBuilder
from pipeline.paper import random_agent
from pipeline.parquet import read_records, write_records
from pipeline.paths import Artifacts, EpisodeInputs
from pipeline.pictures.show import show_eval
from pipeline.planning import ACTIONS, DONE, MOVE, RIGHT, plan_shortest_path
from pipeline.planning import Pose as GridPose
from schemas.base import Image
from schemas.episode import Episode, Pose, Step
from schemas.eval import EvalEpisode
from schemas.grid import GridRecord
from schemas.house import House, HouseRow
from stages import episodes as episodes_stage
from stages import eval as eval_stage
from stages import grid as grid_stage
from tests.grid.test_grid import furnished_objects, two_room_house
from tests.support.fake_openai_server import running_server
from tests.support.tiny import make_params

BASE = {"execution": {"workers": 1}, "episodes": {"per_eval_house": 2}}


def _inputs(artifacts: Artifacts) -> EpisodeInputs:
    """What evaluate reads of a built run (the default sim params: its assets)."""
    return artifacts.episode_inputs(make_params(BASE).sim)


# ---------------------------------------------------------------------------------------------
# Metrics on hand cases


def test_spl_uses_the_agents_own_path():
    assert spl(True, 2.0, 2.0) == 1.0
    assert spl(True, 2.0, 3.0) == pytest.approx(2.0 / 3.0)  # longer path: penalised
    assert spl(True, 2.0, 1.5) == 1.0  # shorter (ended elsewhere, target seen): capped at 1
    assert spl(False, 2.0, 2.0) == 0.0  # failure
    assert spl(True, 0.0, 0.0) == 1.0  # already at the goal, no move
    assert spl(True, 0.75, 0.25 * 3 + 1e-12) == 1.0  # float noise of summed steps
    with pytest.raises(ValueError, match="lengths"):
        spl(True, -1.0, 1.0)


def test_sel_uses_action_counts():
    assert sel(True, 10, 10) == 1.0
    assert sel(True, 10, 25) == pytest.approx(0.4)
    assert sel(True, 10, 4) == 1.0
    assert sel(False, 10, 10) == 0.0


def _row(split: str, category: str, success: bool, spl_: float, sel_: float) -> EvalEpisode:
    pose = Pose(x=0.0, z=0.0, rotation=0)
    return EvalEpisode(
        agent="random", episode_id=f"{split}-{category}-{spl_}", house_id="h", split=split,
        scene_type="kitchen", category=category, target_object_id="t", target_type="t",
        success=success, spl=spl_, sel=sel_, agent_actions=3, gt_actions=3, agent_path_m=0.5,
        shortest_path_length_m=0.5, n_failed_moves=1, n_unparsable=0, final_pose=pose,
        final_distance_m=1.0, target_visible=success, start_visible=split == "test",
        end_reason="done", actions=[DONE], trajectory=[pose, pose], unparsable_answers=[],
    )


def test_summary_per_split_and_category_in_percent():
    rows = [
        _row("validation", "home", True, 1.0, 0.5),
        _row("validation", "home", False, 0.0, 0.0),
        _row("validation", "store", True, 0.5, 1.0),
        _row("validation", "store", False, 0.0, 0.0),
        _row("test", "home", False, 0.0, 0.0),
    ]
    m = summarise("random", rows, 200)
    assert m["splits"]["validation"]["sr"] == 50.0
    assert m["splits"]["validation"]["spl"] == 37.5
    assert m["splits"]["validation"]["sel"] == 37.5
    assert m["splits"]["validation"]["by_category"]["home"]["sel"] == 25.0
    assert m["splits"]["validation"]["by_category"]["store"]["spl"] == 25.0
    assert m["splits"]["test"]["sr"] == 0.0
    splits = m["splits"]
    assert (splits["test"]["start_visible"], splits["validation"]["start_visible"]) == (1, 0)
    assert m["all"]["episodes"] == 5 and m["all"]["sr"] == 40.0
    assert m["paper_random"] == random_agent()
    assert "paper Random: SR 9.26" in summary_lines(m)[1]  # valid comes after test
    assert "paper_random" not in summarise("oracle", rows, 200)


# ---------------------------------------------------------------------------------------------
# Answers to actions


@pytest.mark.parametrize("answer, action", [
    ("1) In the direction ...\n2) There is no obstacle.\n3) MoveAhead", MOVE),
    ("Reasoning first.\nAction: RotateLeft", "RotateLeft"),
    ("3) rotate right.", RIGHT),
    ("**Done**\n\n  ", DONE),
    ("I should move ahead", MOVE),
    ("MOVE_AHEAD", MOVE),
])
def test_parse_action_reads_the_last_line(answer, action):
    assert parse_action(answer) == action


@pytest.mark.parametrize("answer", [
    None, "", "  \n ", "I am not sure where to go.",
    "3) MoveAhead or RotateLeft",  # two actions on the last line
    "3) MoveAhead\nI hope that helps!",  # the last line names none
    "3) RotateUp",
])
def test_unparsable_answers_give_none(answer):
    assert parse_action(answer) is None


# ---------------------------------------------------------------------------------------------
# Agents without a world


def _episode(episode_id: str = "h-ep0") -> Episode:
    pose = Pose(x=1.0, z=1.0, rotation=0)
    return Episode(
        episode_id=episode_id, house_id="h", scene_type="kitchen", category="home",
        split="validation", target_object_id="t", target_object_ids=["t"], target_type="cup",
        target_base_type="cup",
        target_position={"x": 1.0, "y": 0.5, "z": 2.0}, start=pose, goal=pose,
        actions=[DONE], path=[{"i": 0, "j": 0}], shortest_path_length_m=0.0, n_actions=1,
    )


def _random_actions(seed: int, episode_id: str, n: int = 60) -> list[str]:
    policy = RandomAgent(seed).start(_episode(episode_id))
    obs = Observation(step=0, pose=Pose(x=0.0, z=0.0, rotation=0), last_action=None,
                      last_success=True)
    return [policy.act(obs).action for _ in range(n)]


def test_random_agent_is_deterministic_by_seed_and_episode():
    first = _random_actions(0, "h-ep0")
    assert first == _random_actions(0, "h-ep0")
    assert set(first) == set(ACTIONS)  # uniform over all four
    assert first != _random_actions(1, "h-ep0")
    assert first != _random_actions(0, "h-ep1")


def test_chat_messages_put_frames_inline_where_their_parts_stand():
    parts = [{"type": "text", "text": "look: "}, {"type": "image"}, {"type": "text", "text": "!"}]
    from schemas.sample import ContentPart

    msgs = chat_messages([ContentPart(**p) for p in parts], [Image(bytes=b"\x89PNG-frame")])
    content = msgs[0]["content"]
    assert [c["type"] for c in content] == ["text", "image_url", "text"]
    assert content[1]["image_url"]["url"].startswith("data:image/png;base64,")
    with pytest.raises(ValueError, match="1 image parts but 0 frames"):
        chat_messages([ContentPart(**p) for p in parts], [])


# ---------------------------------------------------------------------------------------------
# A small dataset from the upstream grid and episodes code


def _house(house_id: str, split: str, category: str) -> House:
    return two_room_house(furnished_objects()).model_copy(
        update={"house_id": house_id, "split": split, "category": category})


@pytest.fixture(scope="module")
def dataset(tmp_path_factory) -> tuple[Artifacts, dict[str, tuple[House, ReachableGrid]]]:
    """Two hand-built houses through the real `grid` and `episodes` stages."""
    artifacts = Artifacts(tmp_path_factory.mktemp("artifacts"))
    params = make_params(BASE, grid={"n_pictures": 0}, episodes={"n_pictures": 0})
    houses = [_house("house-v", "validation", "home"), _house("house-t", "test", "store")]
    write_records(artifacts.houses / "houses.parquet", HouseRow,
                  [HouseRow.from_house(h) for h in houses])
    grid_stage.run(params, artifacts)
    made = episodes_stage.run(params, artifacts)
    assert made["episodes_per_split"] == {"test": 2, "validation": 2}, made
    grids = {g.house_id: ReachableGrid.from_record(g)
             for g in read_records(artifacts.grid / "grids.parquet", GridRecord)}
    return artifacts, {h.house_id: (h, grids[h.house_id]) for h in houses}


@pytest.fixture(scope="module")
def stage_metrics(dataset) -> dict:
    """The DVC stage on the dataset: oracle and random on valid and test."""
    artifacts, _ = dataset
    return eval_stage.run(make_params(BASE), artifacts)


def test_ending_in_view_of_the_targets_class_succeeds(dataset):
    """Success is any object of the target's class (Episode.target_object_ids) in view at the
    end: the oracle ends where the episode's target is seen; named a sibling of an object out
    of view, it succeeds; named an object of another class out of view, it fails."""
    from pipeline.sim.camera import Camera
    from pipeline.sim.world import World

    artifacts, houses = dataset
    params = make_params(BASE)
    episode = read_records(artifacts.episodes / "episodes.parquet", Episode)[0]
    house, grid = houses[episode.house_id]
    with World(house, params.sim) as world:
        unseen = [o.id for o in house.objects
                  if not Camera(world).is_visible(o.id, episode.goal)]
    assert unseen
    far = unseen[0]
    sibling = episode.model_copy(update={
        "target_object_id": far, "target_object_ids": sorted([far, episode.target_object_id])})
    other = episode.model_copy(update={"target_object_id": far, "target_object_ids": [far]})
    oracle = make_agent("oracle", params, None)
    rows = run_house(house, grid, [episode, sibling, other], [oracle], params)["oracle"]
    assert [r.end_reason for r in rows] == ["done"] * 3
    assert [r.success for r in rows] == [True, True, False]
    assert [r.target_visible for r in rows] == [True, True, False]


@pytest.mark.slow
def test_oracle_scores_100_on_every_split_and_category(dataset, stage_metrics):
    artifacts, _ = dataset
    oracle = stage_metrics["oracle"]
    assert set(oracle["splits"]) == {"validation", "test"}
    for split in oracle["splits"].values():
        assert split["episodes"] == 2
        assert (split["sr"], split["spl"], split["sel"]) == (100.0, 100.0, 100.0)
        for category in split["by_category"].values():
            assert (category["sr"], category["spl"], category["sel"]) == (100.0, 100.0, 100.0)
    rows = read_records(artifacts.eval / "oracle" / "episodes.parquet", EvalEpisode)
    episodes = read_records(artifacts.episodes / "episodes.parquet", Episode)
    assert [r.episode_id for r in rows] == [e.episode_id for e in episodes]
    for row, ep in zip(rows, episodes, strict=True):
        assert row.actions == ep.actions and row.end_reason == "done"
        assert row.agent_path_m == pytest.approx(ep.shortest_path_length_m)
        assert row.final_pose == ep.goal and row.final_distance_m <= 1.5
        assert len(row.trajectory) == len(ep.actions) + 1


@pytest.mark.slow
def test_random_agent_runs_are_reproducible(dataset, stage_metrics, tmp_path):
    artifacts, _ = dataset
    random = stage_metrics["random"]
    assert random["paper_random"]["test"]["sr"] == 6.79
    assert (artifacts.eval / "random" / "metrics.json").exists()
    first = read_records(artifacts.eval / "random" / "episodes.parquet", EvalEpisode)
    evaluate(make_params(BASE), _inputs(artifacts), ["random"], ["validation", "test"],
             out_root=tmp_path / "a")
    again = read_records(tmp_path / "a" / "random" / "episodes.parquet", EvalEpisode)
    assert again == first
    evaluate(make_params(BASE, seed=7), _inputs(artifacts), ["random"], ["validation", "test"],
             out_root=tmp_path / "b")
    other = read_records(tmp_path / "b" / "random" / "episodes.parquet", EvalEpisode)
    assert [r.actions for r in other] != [r.actions for r in first]
    for row in first:
        assert row.actions[-1] == DONE or len(row.actions) == 200
        assert row.spl <= 1.0 and (row.spl > 0) == row.success


@pytest.mark.slow
def test_forward_agent_walks_until_the_step_limit(dataset, tmp_path):
    artifacts, _ = dataset
    params = make_params(BASE, eval={"max_steps": 30})
    metrics = evaluate(params, _inputs(artifacts), ["forward"], ["validation"], limit=1,
                       out_root=tmp_path)
    assert metrics["forward"]["splits"]["validation"]["episodes"] == 1
    (row,) = read_records(tmp_path / "forward" / "episodes.parquet", EvalEpisode)
    assert row.end_reason == "max_steps" and len(row.actions) == 30
    assert DONE not in row.actions
    assert row.n_failed_moves >= 1  # it meets a wall within 30 steps in a 4 m room
    for n, action in enumerate(row.actions[1:], start=1):  # turns only right after a block
        if action != MOVE:
            assert row.actions[n - 1] == MOVE and row.trajectory[n] == row.trajectory[n - 1]
    assert row.agent_path_m == pytest.approx(0.25 * (row.actions.count(MOVE)
                                                     - row.n_failed_moves))


class _Scripted:
    """A test agent: each episode answers from a fixed script (None: unparsable)."""

    name = "scripted"
    sees = False

    def __init__(self, script: list[str | None]) -> None:
        self.script = script

    def start(self, episode):
        return self

    def decide(self, batch):
        return [Decision(self.script[obs.step] if obs.step < len(self.script) else DONE,
                         answer="?") for _, obs in batch]


@pytest.mark.slow
def test_unparsable_answers_are_counted_and_not_fatal(dataset):
    artifacts, worlds = dataset
    house, grid = worlds["house-v"]
    (episode,) = [e for e in read_records(artifacts.episodes / "episodes.parquet", Episode)
                  if e.house_id == "house-v"][:1]
    params = make_params(BASE, eval={"unparsable_limit": 3})
    script = [None, *episode.actions[:1], None, None, *episode.actions[1:]]
    stuck = [None, None, None, MOVE]
    results = run_house(house, grid, [episode, episode], [_Scripted(script)], params)
    row = results["scripted"][0]
    assert row.n_unparsable == 3 and row.unparsable_answers == ["?", "?", "?"]
    assert row.success and row.spl == 1.0  # no-ops do not move the agent
    gt = len(episode.actions) - 1
    assert row.sel == pytest.approx(gt / (gt + 3))  # but they spend steps
    assert row.trajectory[0] == row.trajectory[1] == episode.start
    strict = make_params(BASE, eval={"unparsable_limit": 3, "require_done": True})
    ended = run_house(house, grid, [episode], [_Scripted(stuck)], strict)["scripted"][0]
    assert ended.end_reason == "unparsable" and ended.actions == ["Unparsable"] * 3
    assert ended.final_pose == episode.start
    assert not ended.success  # whether or not the target is in view: no Done


@pytest.mark.slow
def test_bad_inputs_are_named(dataset, tmp_path):
    artifacts, _ = dataset
    with pytest.raises(EvalError, match="unknown agent 'walker'"):
        evaluate(make_params(BASE), _inputs(artifacts), ["walker"], ["validation"],
                 out_root=tmp_path)
    with pytest.raises(EvalError, match="no episodes in split"):
        evaluate(make_params(BASE), _inputs(artifacts), ["oracle"], ["train"], out_root=tmp_path)
    with pytest.raises(ParamsError, match="eval.agents"):
        make_params({"eval": {"agents": ["oracle", "walker"]}})
    broken = Artifacts(tmp_path / "broken")
    eps = read_records(artifacts.episodes / "episodes.parquet", Episode)
    write_records(broken.episodes / "episodes.parquet", Episode, eps)
    write_records(broken.houses / "houses.parquet", HouseRow,
                  read_records(artifacts.houses / "houses.parquet", HouseRow))
    write_records(broken.grid / "grids.parquet", GridRecord,
                  read_records(artifacts.grid / "grids.parquet", GridRecord)[:1])
    with pytest.raises(EvalError, match=r"grids.parquet: no house 'house-t'"):
        evaluate(make_params(BASE), _inputs(broken), ["oracle"], ["validation", "test"],
                 out_root=tmp_path)
    assert eval_stage.main(["--artifacts", str(broken)]) == 2


@pytest.mark.slow
def test_the_instruction_never_shows_the_current_action(dataset):
    artifacts, _ = dataset
    episode = read_records(artifacts.episodes / "episodes.parquet", Episode)[0]
    builder = SampleBuilder("cot", 8, 4, load_params().sim.step_m)

    def steps(current_action: str) -> list[Step]:
        return [Step(episode_id=episode.episode_id, house_id=episode.house_id, split="validation",
                     step=k, x=1.0, z=float(k), rotation=0, action=a, action_success=True,
                     target_visible=False, image=Image(bytes=b"frame%d" % k))
                for k, a in enumerate([MOVE, MOVE, current_action])]

    one = builder.user_turn(episode, steps(MOVE), 2)
    other = builder.user_turn(episode, steps("RotateLeft"), 2)
    assert one == other
    text = "".join(p.text or "" for p in one[0])
    assert text.rstrip().endswith("3) Decide the action.")


@pytest.mark.slow
def test_show_eval_draws_both_paths(dataset, stage_metrics, tmp_path):
    artifacts, _ = dataset
    episode = read_records(artifacts.episodes / "episodes.parquet", Episode)[0]
    (path,) = show_eval("oracle", episode.episode_id, artifacts, tmp_path)
    image = PILImage.open(path)
    assert path.name == f"{episode.episode_id}_oracle.png"
    assert image.width > image.height  # two panels side by side
    colours = {c for _, c in image.convert("RGB").getcolors(maxcolors=1 << 20)}
    assert (30, 100, 230) in colours and (220, 60, 30) in colours  # shortest and agent paths
    with pytest.raises(Exception, match="no episode 'nope'"):
        show_eval("oracle", "nope", artifacts, tmp_path)


# ---------------------------------------------------------------------------------------------
# An OpenAI-compatible agent against a local server

HERE = re.compile(r"Currently, you are at \(([-\d.]+), ([-\d.]+)\) with a rotation of (\d+)")
GOAL = re.compile(r"move to the position \(([-\d.]+), ([-\d.]+)\) with a rotation of (\d+)")


def planner_responder(grid: ReachableGrid, garbage_first: int):
    """Answers like a CoT model that knows the planner: its next action on the last line."""
    seen = {"n": 0}

    def respond(body: dict) -> str:
        seen["n"] += 1
        if seen["n"] <= garbage_first:
            return "I cannot decide from these images."
        text = " ".join(p.get("text", "") for p in body["messages"][-1]["content"]
                        if p.get("type") == "text")
        x, z, rotation = HERE.search(text).groups()
        gx, gz, grot = GOAL.search(text).groups()
        start = GridPose(*grid.cell_of(float(x), float(z)), int(rotation))
        plan = plan_shortest_path(grid.reachable, start, grid.cell_of(float(gx), float(gz)),
                                  int(grot))
        return ("1) Consider my rotation and position.\n2) No obstacle in front of me.\n"
                f"3) {plan.actions[0]}")

    return respond


@pytest.mark.slow
def test_openai_agent_runs_an_episode_against_a_local_server(dataset, tmp_path, monkeypatch):
    artifacts, worlds = dataset
    _, grid = worlds["house-v"]
    monkeypatch.delenv("DIVSCENE_TEST_EVAL_KEY", raising=False)
    with running_server(planner_responder(grid, garbage_first=1)) as server:
        llm = LLMParams(backend="openai", base_url=server.base_url, model="fake-vlm",
                        temperature=0.0, max_tokens=64, api_key_env="DIVSCENE_TEST_EVAL_KEY",
                        max_retries=0, backoff_s=0.0, cache_dir=str(tmp_path / "cache"))
        params = make_params(BASE, eval={"llm": llm.model_dump()})
        metrics = evaluate(params, _inputs(artifacts), ["openai"], ["validation"], limit=1,
                           out_root=tmp_path / "out", cache_dir=tmp_path / "cache")
        requests = [r.body for r in server.requests]
    (row,) = read_records(tmp_path / "out" / "openai" / "episodes.parquet", EvalEpisode)
    assert row.success and row.end_reason == "done" and row.spl == 1.0
    assert row.n_unparsable == 1 and metrics["openai"]["splits"]["validation"]["n_unparsable"] == 1
    assert len(requests) == len(row.actions) == row.gt_actions + 2  # + the no-op and Done
    for n, body in enumerate(requests):
        assert body["model"] == "fake-vlm"
        content = body["messages"][0]["content"]
        urls = [c["image_url"]["url"] for c in content if c["type"] == "image_url"]
        assert urls and all(u.startswith("data:image/png;base64,") for u in urls)
        history = max(0, n - 1)  # the unparsable first answer adds no history line
        assert len(urls) == min(4, history + 1)
        text = "".join(c.get("text", "") for c in content if c["type"] == "text")
        assert text.count("Position:") == min(9, history + 1)


@pytest.mark.slow
def test_cli_eval_and_show_eval(dataset, tmp_path):
    from typer.testing import CliRunner

    from pipeline.cli import app

    artifacts, _ = dataset
    params = tmp_path / "params.yaml"
    params.write_text("execution:\n  workers: 1\n")
    runner = CliRunner()
    out = tmp_path / "eval"
    result = runner.invoke(app, ["eval", "--agent", "oracle", "--split", "test", "--params",
                                 str(params), "--artifacts", str(artifacts.root), "--out",
                                 str(out)])
    assert result.exit_code == 0, result.output
    assert "oracle test: 2 episodes, SR 100.00, SPL 100.00, SEL 100.00" in result.output
    assert {r.split for r in read_records(out / "oracle" / "episodes.parquet", EvalEpisode)} == {
        "test"}
    bad = runner.invoke(app, ["eval", "--agent", "walker", "--params", str(params),
                              "--artifacts", str(artifacts.root), "--out", str(out)])
    assert bad.exit_code == 2 and "unknown agent 'walker'" in bad.output
    episode_id = read_records(out / "oracle" / "episodes.parquet", EvalEpisode)[0].episode_id
    # `show eval` reads <artifacts>/eval/<agent>: a root whose eval is the results just written
    # (not whatever another test left in the shared dataset's eval)
    root = tmp_path / "artifacts"
    root.mkdir()
    for child in artifacts.root.iterdir():
        if child.name != "eval":
            (root / child.name).symlink_to(child)
    (root / "eval").symlink_to(out)
    shown = runner.invoke(app, ["show", "eval", "oracle", episode_id, "--artifacts",
                                str(root), "--out", str(tmp_path / "pics")])
    assert shown.exit_code == 0, shown.output
    assert (tmp_path / "pics" / f"{episode_id}_oracle.png").exists()

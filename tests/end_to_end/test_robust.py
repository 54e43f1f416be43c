"""Nothing lost, nothing leaked: metrics as numbers, params rules as a whole, one-line errors."""

from __future__ import annotations

import json

from pipeline.progress import numeric_metrics, write_metrics


def test_metrics_files_hold_numbers_only(tmp_path) -> None:
    data = {"agent": "random", "sr": 5.0, "done": True, "paper_random": {"test": {"sr": 6.79}},
            "splits": {"test": {"sr": 1, "note": "x", "paper": 3}, "empty": {"name": "y"}},
            "missing": None}
    assert numeric_metrics(data) == {"sr": 5.0, "done": 1, "splits": {"test": {"sr": 1}}}
    written = write_metrics(tmp_path / "m.json", data)
    assert json.loads((tmp_path / "m.json").read_text()) == written == numeric_metrics(data)


# --- bad inputs: one line naming the key or the thing, a non-zero exit, no traceback --------

import subprocess  # noqa: E402
import sys  # noqa: E402
from pathlib import Path  # noqa: E402

import pytest  # noqa: E402
import yaml  # noqa: E402

from pipeline.config import DEFAULT_PARAMS, ParamsError, parse_params  # noqa: E402

BAD_PARAMS = [
    ({"layout": {"min_side_m": 8.0, "max_side_m": 3.0}},
     "layout.min_side_m: must not exceed layout.max_side_m (3), got 8"),
    ({"layout": {"mean_rooms": 6.0, "max_rooms": 3}},
     "layout.mean_rooms: must not exceed layout.max_rooms"),
    ({"episodes": {"target_min_height_m": 2.5, "target_max_height_m": 2.0}},
     "episodes.target_min_height_m: must not exceed episodes.target_max_height_m"),
    ({"episodes": {"min_steps": 13, "max_steps": 12}},
     "episodes.min_steps: must not exceed episodes.max_steps (12), got 13"),
    ({"sim": {"eye_height_m": 2.0, "agent_height_m": 1.8}},
     "sim.eye_height_m: must not exceed sim.agent_height_m"),
    ({"layout": {"split": {"test_scene_types": 90}}}, "layout.split.test_scene_types: must be"),
    ({"describe": {"n_houses": True}}, "describe.n_houses: input should be a valid integer"),
    ({"seed": "3"}, "seed: input should be a valid integer"),
    ({"eval": {"require_done": 1}}, "eval.require_done: input should be a valid boolean"),
    ({"execution": {"workers": -1}}, "execution.workers: must be between 0 and 256"),
    ({"execution": {"backend": "slurm"}}, "execution.backend: input should be 'local'"),
    ({"extras": {"a": 1}}, "extras: unknown key"),
    ({"describe": {"llm": {"base_url": "http://user:sk-secret@example.com/v1"}}},
     "describe.llm.base_url: must not hold credentials"),
    ({"eval": {"llm": {"base_url": "ftp://example.com"}}},
     "eval.llm.base_url: must be an http(s) URL"),
]


def _merged(overlay: dict) -> dict:
    data = yaml.safe_load(DEFAULT_PARAMS.read_text())

    def merge(base: dict, over: dict) -> dict:
        for key, value in over.items():
            base[key] = merge(base.get(key, {}), value) if isinstance(value, dict) else value
        return base

    return merge(data, overlay)


@pytest.mark.parametrize(("overlay", "message"), BAD_PARAMS)
def test_every_broken_param_rule_is_one_line_naming_the_key(overlay: dict, message: str) -> None:
    with pytest.raises(ParamsError) as info:
        parse_params(_merged(overlay))
    text = str(info.value)
    assert text.startswith(message) and "\n" not in text, text
    assert "sk-secret" not in text


def test_several_broken_rules_give_one_line_each() -> None:
    with pytest.raises(ParamsError) as info:
        parse_params(_merged({"layout": {"min_side_m": 8.0, "max_side_m": 3.0},
                              "episodes": {"min_steps": 20}}))
    lines = str(info.value).splitlines()
    assert [line.split(":")[0] for line in lines] == ["layout.min_side_m", "episodes.min_steps"]


def test_the_shipped_profiles_pass_every_rule() -> None:
    from pipeline.profile import merged_data

    parse_params(yaml.safe_load(DEFAULT_PARAMS.read_text()))
    parse_params(merged_data(DEFAULT_PARAMS, DEFAULT_PARAMS.parent / "params-full.yaml"),
                 "params-full.yaml")


def _cli(args: list[str], cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pipeline.cli", *args], cwd=cwd,
                          capture_output=True, text=True, timeout=120)


def _one_line(done: subprocess.CompletedProcess, *needles: str) -> None:
    assert done.returncode != 0
    # pybullet's C module prints its build date on import (the simulator's, not an error)
    lines = [line for line in done.stderr.strip().splitlines()
             if not line.startswith("pybullet build time")]
    assert len(lines) == 1, done.stderr
    assert "Traceback" not in done.stderr
    for needle in needles:
        assert needle in lines[0], lines[0]


@pytest.mark.slow
def test_a_bad_params_file_stops_a_stage_with_one_line(tmp_path: Path) -> None:
    params = tmp_path / "params.yaml"
    params.write_text(yaml.safe_dump(_merged({"episodes": {"min_steps": 13}})))
    done = _cli(["run", "describe", "--params", str(params), "--artifacts",
                 str(tmp_path / "artifacts")], tmp_path)
    _one_line(done, "describe: episodes.min_steps: must not exceed episodes.max_steps")
    assert not (tmp_path / "artifacts").exists()


@pytest.mark.parametrize(("args", "needles"), [
    (["show", "house", "house-999999"], ("show house:", "houses.parquet", "missing")),
    (["show", "grid", "house-999999"], ("show grid:", "grids.parquet")),
    (["show", "episode", "nope"], ("show episode:", "episodes.parquet")),
    (["show", "eval", "random", "nope"], ("show eval:", "episodes.parquet")),
    (["eval", "--agent", "oracle", "--params", "missing.yaml"], ("eval:", "missing.yaml")),
])
@pytest.mark.slow
def test_cli_errors_are_one_line(tmp_path: Path, args: list[str], needles: tuple) -> None:
    _one_line(_cli([*args, "--artifacts", str(tmp_path / "none")], tmp_path), *needles)


@pytest.mark.slow
def test_show_an_unknown_house_of_a_real_run_is_one_line(tmp_path: Path) -> None:
    from pipeline.parquet import write_records
    from schemas.house import HouseRow
    from tests.support.houses import real_houses

    artifacts = tmp_path / "artifacts"
    rows = [HouseRow.from_house(h) for h in real_houses(1, "house-t")]
    write_records(artifacts / "houses" / "houses.parquet", HouseRow, rows)
    done = _cli(["show", "house", "house-999999", "--artifacts", str(artifacts)], tmp_path)
    _one_line(done, "show house:", "no house 'house-999999'")


@pytest.mark.slow
def test_download_into_a_file_is_one_line(tmp_path: Path) -> None:
    (tmp_path / "src").mkdir()
    (tmp_path / "src" / "manifest.json").write_text(
        '{"params_hash": "x", "code_version": "y", "files": []}')
    (tmp_path / "dest").write_text("not a directory")
    _one_line(_cli(["download", str(tmp_path / "src"), str(tmp_path / "dest")], tmp_path),
              "download:", "dest", "not a directory")


def test_version() -> None:
    from pipeline.cli import package_version

    done = _cli(["--version"], Path.cwd())
    assert done.returncode == 0 and done.stdout.strip() == f"divscene {package_version()}"
    assert package_version()[0].isdigit()


def test_readme_commands_work_in_a_plain_shell() -> None:
    """README activates the venv before its first `dvc`/`divscene` command, and after that a
    shell with only the system PATH runs the python DVC's stage commands need."""
    from pipeline.config import REPO_ROOT

    venv = Path(sys.executable).parent.parent
    readme = (REPO_ROOT / "README.md").read_text()
    activate = readme.index(". .venv/bin/activate")
    for command in ("\ndvc repro", "  dvc pull", "\ndivscene --version"):
        assert activate < readme.index(command), command
    script = (f". {venv}/bin/activate && python -c 'import rich, pipeline.config' && "
              "divscene --version && dvc --version")
    done = subprocess.run(["bash", "-c", script], cwd=REPO_ROOT, capture_output=True, text=True,
                          env={"PATH": "/usr/bin:/bin", "HOME": str(Path.home())}, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("divscene ")


@pytest.mark.slow
def test_export_llava_writes_every_frame_llava_json_names(tmp_path: Path) -> None:
    from pipeline.instruct.export import export_llava
    from pipeline.parquet import ShardedRecordWriter, write_records
    from schemas.episode import Step
    from schemas.sample import Sample
    from tests.instruct.test_instruct import OPEN, builder, make_episode

    episode, steps = make_episode((0.0, 0.0, 90), ["MoveAhead", "MoveAhead", "Done"], 90)
    samples = list(builder().samples(episode, steps, "office", OPEN))
    write_records(tmp_path / "samples.parquet", Sample, samples)
    steps_dir = tmp_path / "episodes" / "steps"
    with ShardedRecordWriter(steps_dir, Step, rows_per_shard=2) as writer:
        writer.write_all(steps)
    report = export_llava(tmp_path / "samples.parquet", steps_dir, tmp_path / "out")
    files = {s: json.loads((tmp_path / "out" / f"{s}.json").read_text())
             for s in ("train", "validation", "test")}
    assert files["train"] and not files["validation"] and not files["test"]  # a train episode
    records = files["train"]
    assert report.samples == len(records) == len(samples)
    assert report.per_split == {"train": len(samples), "validation": 0, "test": 0}
    frames = {s.image.path: s.image.bytes for s in steps}
    named = {p for r in records for p in r["image"]}
    assert named and report.frames == len(named)
    for path in named:
        assert (tmp_path / "out" / path).read_bytes() == frames[path]
    (tmp_path / "file").write_text("x")
    done = _cli(["export", "llava", str(tmp_path / "file"), "--artifacts", str(tmp_path)],
                tmp_path)
    _one_line(done, "export llava:", "not a directory")
    # the samples' frames are the steps': one missing is one line naming sample and frame
    write_records(tmp_path / "postprocess" / "samples.parquet", Sample, samples)
    with ShardedRecordWriter(steps_dir, Step) as writer:
        writer.write_all(steps[:2])
    done = _cli(["export", "llava", str(tmp_path / "again"), "--artifacts", str(tmp_path)],
                tmp_path)
    _one_line(done, "export llava:", f"sample {samples[2].sample_id}: frame ep/002.png is "
              "missing in")

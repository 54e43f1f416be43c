"""What DVC shows a researcher comparing experiments: `dvc exp show` of two experiments keeps every
headline number, with Experiment and Created, within 120 columns (DVC pipes the full table into
`less -S`, so those are what a 120-column terminal shows first), `dvc exp show --drop '.*[./]'`
fits in 120 columns whole, `dvc metrics diff` is a few short lines, and `dvc plots show` draws
the eval plot as an image (no script from a CDN needed).

Real DVC and git in a test repository whose dvc.yaml is the project's, each stage's command
replaced by a copy of the files it declares as metrics and plots from the session's tiny build
(the stages' own outputs), its params declarations kept: the columns are the real ones.
"""

from __future__ import annotations

import json
import re
import shutil
import sys
from pathlib import Path

import pytest
import yaml

from pipeline.config import REPO_ROOT
from pipeline.headline import EVAL_SPLIT, HEADLINE_NAME, HEADLINES
from pipeline.paths import Artifacts
from tests.support.dvc_repo import dvc, isolated_env, run
from tests.support.tiny import make_params

pytestmark = pytest.mark.slow
WIDTH = 120
NAMES = [h.name for hs in HEADLINES.values() for h in hs] + ["sr_random"]

COPY = '''import shutil, sys
from pathlib import Path
for rel in sys.argv[1:]:
    Path(rel).parent.mkdir(parents=True, exist_ok=True)
    shutil.copyfile(Path({src!r}) / rel, rel)
'''


def _declared(entries: list) -> list[str]:
    return [next(iter(e)) if isinstance(e, dict) else e for e in entries]


@pytest.fixture(scope="module")
def repo(tiny_run, tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict[str, str]]:
    tmp = tmp_path_factory.mktemp("views")
    src = tmp / "build"
    shutil.copytree(tiny_run.artifacts.root, src / "artifacts")
    import stages.eval

    stages.eval.run(make_params(tiny_run.params.model_dump(mode="json"),
                                eval={"max_steps": 30}), Artifacts(src / "artifacts"))
    env = isolated_env(tmp)
    work = tmp / "repo"
    work.mkdir()
    shutil.copy(REPO_ROOT / "params.yaml", work / "params.yaml")
    (work / "copy.py").write_text(COPY.format(src=str(src)))
    project = yaml.safe_load((REPO_ROOT / "dvc.yaml").read_text())
    stages_ = {}
    for name, stage in project["stages"].items():
        files = _declared(stage.get("metrics", [])) + _declared(stage.get("plots", []))
        if not files or name == "publish":  # the tiny build has no publish
            continue
        stages_[name] = {"cmd": f"{sys.executable} copy.py {' '.join(files)}",
                         "params": stage["params"],
                         **{k: stage[k] for k in ("metrics", "plots") if k in stage}}
    (work / "dvc.yaml").write_text(yaml.safe_dump({"stages": stages_}, sort_keys=False))
    run(["git", "init", "-q", "-b", "main"], work, env)
    dvc(["init", "-q"], work, env)
    dvc(["repro", "-q"], work, env)
    run(["git", "add", "-A"], work, env)
    run(["git", "commit", "-q", "-m", "baseline"], work, env)
    dvc(["exp", "run", "-q", "-n", "seed-1", "-S", "seed=1"], work, env)
    dvc(["exp", "run", "-q", "-n", "keep-half", "-S", "postprocess.moveahead_keep=0.5"],
        work, env)
    return work, env


def _show(work: Path, env: dict[str, str], columns: int, *args: str) -> list[str]:
    out = run([str(Path(sys.executable).parent / "dvc"), "exp", "show", "--no-pager", *args],
              work, {**env, "COLUMNS": str(columns)})
    return [line.rstrip() for line in out.splitlines() if line.strip()]


def test_every_headline_number_is_in_the_first_120_columns(repo) -> None:
    work, env = repo
    lines = _show(work, env, 1024)  # what DVC hands `less -S` in a terminal
    header = next(line for line in lines if "Experiment" in line)
    assert len(header) > WIDTH  # the params and deps follow, off the first screen
    for name in NAMES:
        match = re.search(rf"(?<![\w.]){re.escape(name)}(?![\w.])", header)
        assert match, (name, header[:200])
        assert match.end() <= WIDTH, (name, match.end(), header[:WIDTH + 20])
    rows = [line for line in lines if re.search(r"workspace|main|seed-1|keep-half", line)]
    assert len(rows) == 4, lines
    for row in rows:  # each number right-aligned under its name, inside the 120 columns
        for name in NAMES:
            end = re.search(rf"(?<![\w.]){re.escape(name)}(?![\w.])", header).end()
            assert row[end - 1].strip() and not row[end:end + 1].strip(), (name, row[:WIDTH])


def test_the_headline_view_fits_in_120_columns(repo) -> None:
    work, env = repo
    lines = _show(work, env, WIDTH, "--drop", ".*[./]")
    assert max(len(line) for line in lines) <= WIDTH, "\n".join(lines)
    header = next(line for line in lines if "Experiment" in line)
    assert "…" not in "\n".join(lines)  # nothing collapsed
    assert set(NAMES) <= set(header.split()), header
    assert set(header.split()) == {"Experiment", "Created", "seed", *NAMES}


def test_metrics_diff_is_a_few_short_lines(repo) -> None:
    work, env = repo
    run(["git", "checkout", "-q", "-b", "other"], work, env)
    dvc(["exp", "apply", "keep-half"], work, env)
    out = dvc(["metrics", "diff", "--all"], work, env)
    lines = [line for line in out.splitlines() if line.strip()]
    assert max(len(line) for line in lines) <= WIDTH, out
    assert len(lines) <= len(NAMES) + 2, out
    assert all(name in out for name in NAMES)
    shown = json.loads(dvc(["metrics", "show", "--json"], work, env))
    files = next(iter(shown.values()))["data"]
    assert all(Path(p).name == HEADLINE_NAME for p in files)
    values = {k: v for f in files.values() for k, v in f["data"].items()}
    assert set(values) == set(NAMES) and all(isinstance(v, int | float) for v in values.values())
    assert all(isinstance(values[k], int) for k in ("houses", "episodes", "targets", "sft"))
    assert EVAL_SPLIT == "test"


def test_plots_show_draws_the_eval_plot_with_no_network(repo) -> None:
    work, env = repo
    dvc(["plots", "show", "-o", "plots_html"], work, env)
    html = (work / "plots_html" / "index.html").read_text()
    images = re.findall(r'<img src="([^"]+)"', html)
    assert any(src.endswith("sr.png") for src in images), images
    for src in images:
        assert not src.startswith("http") and (work / "plots_html" / src).is_file(), src
    assert "cdn.jsdelivr.net" in html  # the vega plot (sr.json) needs its scripts from a CDN

"""make bench's full-scale projection: the fit of a stage's CPU through two sample sizes, and
publish's configs scheduled side by side over the workers."""

from __future__ import annotations

import pytest

from bench.bench_pipeline import PipelineRun, StageRun, fit_line, fit_pair, side_by_side_seconds
from bench.common import Measurement


def stage_run(samples: int, cpu_s: float, parts: dict[str, float], workers: int = 2
              ) -> StageRun:
    measurement = Measurement(wall_s=cpu_s, cpu_s=cpu_s, peak_process_mb=0.0, peak_main_mb=0.0,
                              peak_tree_mb=0.0, processes=1)
    return StageRun("publish", workers, {"samples": samples}, "samples", measurement, 0, parts)


def test_a_line_through_two_sizes_keeps_the_fixed_cost_fixed() -> None:
    assert fit_line((300, 7.0), (100, 3.0)) == (1.0, 0.02, "two sizes")
    # a slope the noise made negative: an upper bound, the start-up cost held out
    fixed, per_item, how = fit_line((300, 7.0), (100, 8.0), startup_cpu=1.0)
    assert (fixed, per_item * 300, how) == (1.0, 6.0, "upper bound")


def test_each_stage_is_fitted_through_its_two_largest_samples(tmp_path) -> None:
    """layout's own larger sample (360 houses) takes its fit's larger point, the large sample
    (72) the other; a stage the layout sample did not run keeps the large and the sample."""
    def run(houses: int, stages: tuple[str, ...]) -> PipelineRun:
        out = PipelineRun(tmp_path / str(houses), 2)
        for stage in stages:
            measurement = Measurement(wall_s=1.0, cpu_s=houses / 10, peak_process_mb=0.0,
                                      peak_main_mb=0.0, peak_tree_mb=0.0, processes=1)
            out.stages.append(StageRun(stage, 2, {"houses": houses}, "houses", measurement, 0))
        return out

    both = ("layout", "grid")
    small, sample, large, layout = run(8, both), run(24, both), run(72, both), run(360, ("layout",))
    sizes = {stage: tuple(r.items["houses"] for r in fit_pair(stage, sample, small,
                                                              [large, layout]))
             for stage in both}
    assert sizes == {"layout": (360, 72), "grid": (72, 24)}
    big, smaller = fit_pair("grid", sample, small)
    assert (big.items["houses"], smaller.items["houses"]) == (24, 8)


def test_configs_side_by_side_add_the_rest_and_the_longest_lane() -> None:
    # CPU s per config at n samples: steps 0.5 + 0.01 n, sft_full 0.5 + 0.02 n, sft 0.01 n,
    # episodes and houses 0.1 + 0.0001 n; the rest (start, card, manifest) 2 + 0.001 n
    def parts(n: int) -> dict[str, float]:
        return {"steps": 0.5 + 0.01 * n, "sft_full": 0.5 + 0.02 * n, "sft": 0.01 * n,
                "episodes": 0.1 + 0.0001 * n, "houses": 0.1 + 0.0001 * n}

    big = stage_run(1000, 2 + 0.001 * 1000 + sum(parts(1000).values()), parts(1000))
    small = stage_run(100, 2 + 0.001 * 100 + sum(parts(100).values()), parts(100))
    n = 10_000
    rest = 2 + 0.001 * n
    steps, sft_full, sft, small_config = 0.5 + 0.01 * n, 0.5 + 0.02 * n, 0.01 * n, 1.1
    # lane 1: steps, then sft (steps ends first: 100.5 < 200.5), then episodes (the lanes
    # tie at 200.5: the first); lane 2: sft_full, then houses
    lanes = (steps + sft + small_config, sft_full + small_config)
    assert side_by_side_seconds(big, small, n) == pytest.approx(rest + max(lanes), rel=1e-3)
    one = stage_run(1000, big.measurement.cpu_s, parts(1000), workers=1)  # one after another
    serial = rest + steps + sft_full + sft + 2 * small_config
    assert side_by_side_seconds(one, small, n) == pytest.approx(serial, rel=1e-3)


def test_episodes_cpu_per_frame_all_in_and_marginal() -> None:
    """bench_episodes: all-in is the larger sample's CPU over its frames, marginal the slope
    between the two samples (the fixed start-up cost drops out)."""
    from bench.bench_episodes import per_frame

    got = per_frame({"cpu_s": 5.0, "frames": 200}, {"cpu_s": 11.0, "frames": 800})
    assert (got["all_in_ms"], got["marginal_ms"]) == (13.75, 10.0)


def test_episodes_baseline_tree_is_the_commits_files(tmp_path, monkeypatch) -> None:
    """The older code is the commit's own files (git archive), extracted once."""
    import subprocess

    import bench.bench_episodes as be

    repo = tmp_path / "repo"
    repo.mkdir()
    git = ["git", "-c", "user.name=t", "-c", "user.email=t@t", "-C", str(repo)]
    subprocess.run(["git", "init", "-q", str(repo)], check=True)
    (repo / "stages").mkdir()
    (repo / "stages" / "x.py").write_text("old\n")
    subprocess.run([*git, "add", "."], check=True)
    subprocess.run([*git, "commit", "-qm", "old"], check=True)
    (repo / "stages" / "x.py").write_text("new\n")
    monkeypatch.setattr(be, "REPO_ROOT", repo)
    tree = be.baseline_tree("HEAD")
    assert (tree / "stages" / "x.py").read_text() == "old\n"
    assert be.baseline_tree("HEAD") == tree and tree.parent == repo / ".cache" / "bench"


def test_episodes_cpu_figure_is_the_least_of_the_repeats_marginal(tmp_path, monkeypatch) -> None:
    """bench_episodes reports the figure issue 25 bounds as this code's marginal CPU a frame,
    from the least CPU of each side's repeated runs (load only adds), says whether it is within
    the bound, and refuses two runs of one side that gave different outputs."""
    import bench.bench_episodes as be

    cpu = {("new", 8): [6.0, 5.0], ("new", 24): [12.0, 11.2], ("old", 8): [7.0, 7.5],
           ("old", 24): [16.0, 15.0]}
    frames = {8: 200, 24: 1000}

    def fake_run(tree, params, inputs, out):
        side, size = out.name.split("-")
        n = {"small": 8, "big": 24}[size] if size in ("small", "big") else 1
        if n == 1:
            return {"cpu_s": 1.0, "frames": 10, "digests": {}}
        return {"cpu_s": cpu[(side, n)].pop(0), "frames": frames[n], "digests": {"a": n}}

    monkeypatch.setattr(be, "run_once", fake_run)
    monkeypatch.setattr(be, "baseline_tree", lambda ref: tmp_path)
    monkeypatch.setattr(be, "stage_params", lambda tree: None)
    monkeypatch.setattr(be, "sample_root", lambda source, work, n: tmp_path / str(n))
    result = be.run(24, 8, "HEAD", tmp_path, tmp_path, repeats=2)
    assert result["cpu_ms_per_frame"] == result["new"]["marginal_ms"] == 7.75  # 6.2 s / 800
    assert result["old"]["marginal_ms"] == 10.0 and not result["within_target"]
    assert "7.75 ms (marginal" in be.summary(result) and "NOT met" in be.summary(result)
    cpu.update({("new", 8): [5.0, 5.0], ("new", 24): [10.0, 10.0], ("old", 8): [7.0, 7.0],
                ("old", 24): [15.0, 15.0]})
    assert be.run(24, 8, "HEAD", tmp_path, tmp_path, repeats=2)["within_target"]

    def unstable(tree, params, inputs, out):
        got = fake_run(tree, params, inputs, out)
        got["digests"] = {"a": got["cpu_s"]}
        return got

    cpu.update({("new", 8): [5.0, 4.0], ("new", 24): [10.0, 10.0], ("old", 8): [7.0, 7.0],
                ("old", 24): [15.0, 15.0]})
    monkeypatch.setattr(be, "run_once", unstable)
    with pytest.raises(RuntimeError, match="different outputs"):
        be.run(24, 8, "HEAD", tmp_path, tmp_path, repeats=2)


def test_episodes_cpu_sides_run_at_the_same_moment(tmp_path, monkeypatch) -> None:
    """bench_episodes runs the older code and this tree's at once on each sample (a barrier
    both must reach), so the machine's load hits both alike; the summary shows them side by
    side."""
    import threading

    import bench.bench_episodes as be

    together = threading.Barrier(2, timeout=20)

    def fake_run(tree, params, inputs, out):
        side, size = out.name.split("-")
        if size in ("small", "big"):
            together.wait()  # broken (an error) unless the other side runs meanwhile
            return {"cpu_s": {"small": 4.0, "big": 10.0}[size] * (1.5 if side == "old" else 1),
                    "frames": {"small": 200, "big": 1000}[size], "digests": {"a": size}}
        return {"cpu_s": 1.0, "frames": 10, "digests": {}}

    monkeypatch.setattr(be, "run_once", fake_run)
    monkeypatch.setattr(be, "baseline_tree", lambda ref: tmp_path)
    monkeypatch.setattr(be, "stage_params", lambda tree: None)
    monkeypatch.setattr(be, "sample_root", lambda source, work, n: tmp_path / str(n))
    result = be.run(24, 8, "HEAD", tmp_path, tmp_path, repeats=1)
    assert (result["old"]["marginal_ms"], result["new"]["marginal_ms"]) == (11.25, 7.5)
    text = be.summary(result)
    assert "HEAD (before)" in text and "this tree" in text and "1.50x" in text


def test_episodes_older_tree_gets_its_own_params_keys(tmp_path) -> None:
    """An older tree's stage reads its own params.yaml as written (one worker, no pictures):
    not through this tree's Params, whose newer keys it refuses (make bench failed so on
    f7cf05a's code: `assets.sources.0.seeds_of: unknown key`)."""
    import yaml

    import bench.bench_episodes as be

    (tmp_path / "params.yaml").write_text(yaml.safe_dump(
        {"execution": {"workers": 0}, "episodes": {"n_pictures": 4, "old_only": 1}}))
    got = be.stage_params(tmp_path)
    assert got == {"execution": {"workers": 1}, "episodes": {"n_pictures": 0, "old_only": 1}}

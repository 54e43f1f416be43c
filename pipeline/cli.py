"""The `divscene` command line."""

from __future__ import annotations

# isort: off
from pipeline import interrupt  # first: a Ctrl-C while importing the rest is one line
# isort: on

import importlib
import os
import sys
import traceback
from collections.abc import Iterator
from contextlib import contextmanager
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import click
import typer

from pipeline.config import ParamsError
from pipeline.parquet import RecordFileError
from pipeline.paths import Artifacts, pipeline_stages
from schemas.vocab import EVAL_SPLITS, SPLITS, SplitNameError, check_split

app = typer.Typer(help="Build, inspect and fetch DivScene-style navigation datasets.",
                  no_args_is_help=True, pretty_exceptions_show_locals=False)
show_app = typer.Typer(help="Write pictures of houses, grids and episodes.", no_args_is_help=True)
app.add_typer(show_app, name="show")

STAGES = list(pipeline_stages())  # every DVC stage, in dvc.yaml's order
ArtifactsOpt = typer.Option(Path("artifacts"), "--artifacts", help="The artifacts root.")
OutOpt = typer.Option(Path("pictures"), "--out", "-o", help="Where to write the pictures.")


def package_version() -> str:
    try:
        return version("divscene")
    except PackageNotFoundError:  # run from a checkout that was never installed
        return "unknown"


def _print_version(value: bool) -> None:
    if value:
        typer.echo(f"divscene {package_version()}")
        raise typer.Exit()


_DEBUG = {"on": False}


@app.callback()
def main(
    show_version: bool = typer.Option(False, "--version", callback=_print_version,
                                      is_eager=True, help="Print the version and exit."),
    debug: bool = typer.Option(False, "--debug", help="Print the traceback of a failure "
                               "(or set DIVSCENE_DEBUG=1)."),
) -> None:
    """Build, inspect and fetch DivScene-style navigation datasets."""
    _DEBUG["on"] = debug


_USER_ERRORS = (ParamsError, RecordFileError, FileNotFoundError, NotADirectoryError,
                IsADirectoryError, PermissionError, FileExistsError)


@contextmanager
def one_line_errors(command: str) -> Iterator[None]:
    """Every failure as one line on stderr, not a traceback (that with --debug): what the user
    can fix (a missing file or record, a bad param or path) exits 2, Ctrl-C 130, the rest 1."""
    from stages.common import EXIT_INPUT, debug_enabled, describe_failure, one_line

    # the command's imports are done (some libraries swallow an exception raised inside their
    # own imports, a KeyboardInterrupt too): from here Ctrl-C is KeyboardInterrupt, one line
    interrupt.started()
    try:
        yield
    except (typer.Exit, typer.Abort, click.exceptions.Exit, click.exceptions.ClickException,
            click.exceptions.Abort):
        raise
    except (Exception, KeyboardInterrupt) as exc:  # noqa: BLE001 - every failure is one line
        if debug_enabled(_DEBUG["on"]):
            traceback.print_exception(exc, file=sys.stderr)
        if isinstance(exc, _USER_ERRORS):
            message = f"{exc.filename}: {exc.strerror}" if isinstance(exc, OSError) \
                and exc.filename and exc.strerror else str(exc)
            code = EXIT_INPUT
        else:
            message, code = describe_failure(exc)
        typer.echo(f"{command}: {one_line(message)}", err=True)
        raise typer.Exit(code) from None


@app.command()
def run(
    stage: str = typer.Argument(..., help=f"One of: {', '.join(STAGES)}"),
    params: Path = typer.Option(Path("params.yaml"), "--params"),
    artifacts: Path = ArtifactsOpt,
) -> None:
    """Run one stage outside DVC (DVC runs them with `dvc repro`)."""
    if stage not in STAGES:
        raise typer.BadParameter(f"unknown stage {stage!r}; choose one of {', '.join(STAGES)}")
    module = importlib.import_module(f"stages.{stage}")  # run_stage then takes Ctrl-C over
    debug = ["--debug"] if _DEBUG["on"] else []
    raise typer.Exit(module.main(["--params", str(params), "--artifacts", str(artifacts),
                                  *debug]))


def _splits(command: str, names: list[str]) -> list[str]:
    """The --split values, each one of SPLITS; any other name stops with one line."""
    try:
        return [check_split(name) for name in names]
    except SplitNameError as exc:
        typer.echo(f"{command}: --split: {exc}", err=True)
        raise typer.Exit(2) from None


SplitHelp = f"One of {', '.join(SPLITS)}."


def _report(paths: list[Path]) -> None:
    for path in paths:
        typer.echo(str(path))


@show_app.command("house")
def show_house(
    house_id: str,
    artifacts: Path = ArtifactsOpt,
    out: Path = OutOpt,
) -> None:
    """A top-down PNG (rooms, doors, windows, labelled objects) and a GLB of one house (its
    library models from the artifacts' assets/)."""
    from pipeline.pictures.show import show_house as _show

    with one_line_errors("show house"):
        _report(_show(house_id, Artifacts(artifacts), out))


@show_app.command("grid")
def show_grid(house_id: str, artifacts: Path = ArtifactsOpt, out: Path = OutOpt) -> None:
    """The reachable grid over the top-down plan, as a PNG."""
    from pipeline.pictures.show import show_grid as _show

    with one_line_errors("show grid"):
        _report(_show(house_id, Artifacts(artifacts), out))


@show_app.command("episode")
def show_episode(episode_id: str, artifacts: Path = ArtifactsOpt, out: Path = OutOpt) -> None:
    """The path on the top-down grid beside a strip of the episode's frames."""
    from pipeline.pictures.show import show_episode as _show

    with one_line_errors("show episode"):
        _report(_show(episode_id, Artifacts(artifacts), out))


@show_app.command("frames")
def show_frames(
    artifacts: Path = ArtifactsOpt,
    out: Path = OutOpt,
    n: int = typer.Option(24, "--episodes", "-n", min=1, help="How many Done frames."),
    split: str | None = typer.Option(None, "--split", help=f"Only this split. {SplitHelp}"),
    params: Path = typer.Option(Path("params.yaml"), "--params"),
) -> None:
    """A contact sheet of episodes' Done frames, each target outlined and named (frames.png)."""
    from pipeline.config import load_params
    from pipeline.pictures.frames import show_frames as _show

    if split is not None:
        split = _splits("show frames", [split])[0]
    with one_line_errors("show frames"):
        _report(_show(Artifacts(artifacts), out, load_params(params).sim, n, split))


@app.command("eval")
def eval_agent(
    agent: str = typer.Option(..., "--agent", help="oracle | random | forward | openai"),
    split: list[str] = typer.Option(list(EVAL_SPLITS), "--split",
                                    help=f"Repeat for several. {SplitHelp}"),
    episodes: int | None = typer.Option(None, "--episodes", min=1,
                                        help="Only the first N episodes of each split."),
    params: Path = typer.Option(Path("params.yaml"), "--params"),
    artifacts: Path = ArtifactsOpt,
    out: Path | None = typer.Option(None, "--out", help="Results root (default <artifacts>/eval)."),
    model: str | None = typer.Option(None, "--model", help="openai: overrides eval.llm.model."),
    base_url: str | None = typer.Option(None, "--base-url",
                                        help="openai: overrides eval.llm.base_url."),
) -> None:
    """Run an agent on episodes and write <out>/<agent>/episodes.parquet and metrics.json."""
    from pipeline.config import load_params
    from pipeline.evaluate.harness import EvalError, evaluate_command, summary_lines
    from pipeline.llm.base import LLMServiceError
    from stages.common import one_line

    split = _splits("eval", split)
    with one_line_errors("eval"):
        if out is not None and out.exists() and not out.is_dir():
            raise NotADirectoryError(20, "--out exists and is not a directory", str(out))
        try:
            run_params, root = load_params(params), Artifacts(artifacts)
            metrics = evaluate_command(run_params, root.episode_inputs(run_params.sim), agent,
                                       split, episodes, out or root.eval, model, base_url)
        except (EvalError, LLMServiceError) as exc:
            typer.echo(f"eval: {one_line(str(exc))}", err=True)
            raise typer.Exit(2) from None
    for line in summary_lines(metrics):
        typer.echo(line)


@show_app.command("eval")
def show_eval(agent: str, episode_id: str, artifacts: Path = ArtifactsOpt,
              out: Path = OutOpt) -> None:
    """The agent's path beside the shortest path on the top-down grid, as a PNG."""
    from pipeline.pictures.show import show_eval as _show

    with one_line_errors("show eval"):
        _report(_show(agent, episode_id, Artifacts(artifacts), out))


export_app = typer.Typer(help="Write the dataset in other tools' formats.",
                         no_args_is_help=True)
app.add_typer(export_app, name="export")


@export_app.command("llava")
def export_llava(
    dest: Path = typer.Argument(..., help="Where to write <split>.json and the frames."),
    artifacts: Path = ArtifactsOpt,
    postprocessed: bool = typer.Option(True, "--postprocessed/--full",
                                       help="The downsampled samples (default) or all."),
    split: list[str] = typer.Option(list(SPLITS), "--split",
                                    help=f"Only this split (repeat). {SplitHelp}"),
) -> None:
    """One JSON per split, train.json, validation.json and test.json (the DivScene release's
    LLaVA conversation format, each record naming its split), and the frames they point at, at
    the relative paths their `image` entries name."""
    from pipeline.instruct.export import ExportError
    from pipeline.instruct.export import export_llava as _export

    splits = tuple(dict.fromkeys(_splits("export llava", split)))
    root = Artifacts(artifacts)
    samples = root.postprocess_samples_file if postprocessed else root.instruct_samples_file
    with one_line_errors("export llava"):
        try:
            report = _export(samples, root.episodes / "steps", dest, splits)
        except ExportError as exc:
            typer.echo(f"export llava: {exc}", err=True)
            raise typer.Exit(2) from None
    for name, path in report.paths.items():
        typer.echo(f"{path}: {report.per_split[name]} samples")
    typer.echo(f"{dest}: {report.samples} samples, {report.frames} frames")


@show_app.command("site")
def show_site(
    dest: Path = typer.Argument(..., help="Where to write the site (replaced as a whole)."),
    artifacts: Path = ArtifactsOpt,
    params: Path = typer.Option(Path("params.yaml"), "--params"),
) -> None:
    """A static HTML site of the built dataset that opens from disk (no server, no network):
    an index of houses and episodes, a page per episode with its plan, every frame with the
    target outlined, and its instruction samples."""
    from pipeline.config import load_params
    from pipeline.pictures.site import write_site

    with one_line_errors("show site"):
        report = write_site(Artifacts(artifacts), dest, load_params(params).sim)
    typer.echo(f"{dest / 'index.html'}: {report.houses} houses, {report.episodes} episodes, "
               f"{report.frames} frames ({report.outlined} outlined, "
               f"{report.rerender_mismatch} re-rendered differently), {report.samples} "
               f"samples, {report.bytes / 2**20:.1f} MiB")


@export_app.command("thor")
def export_thor(
    dest: Path = typer.Argument(..., help="Where to write <house_id>.json (replaced)."),
    artifacts: Path = ArtifactsOpt,
    params: Path = typer.Option(Path("params.yaml"), "--params"),
) -> None:
    """Every house as an AI2-THOR / ProcTHOR house JSON (schema 1.0.0), each validated against
    schemas/thor/procthor-house-1.0.0.schema.json."""
    from pipeline.config import load_params
    from pipeline.export.thor import ThorExportError
    from pipeline.export.thor import export_thor as _export

    with one_line_errors("export thor"):
        sim = load_params(params).sim
        try:
            report = _export(Artifacts(artifacts), dest, sim.horizon_deg, sim.eye_height_m)
        except ThorExportError as exc:
            typer.echo(f"export thor: {exc}", err=True)
            raise typer.Exit(2) from None
    typer.echo(f"{dest}: {report.houses} houses validated, {report.objects} objects "
               f"({report.library_objects} library models, the rest procedural shapes)")


@export_app.command("habitat")
def export_habitat(
    dest: Path = typer.Argument(..., help="Where to write objectnav/ and scenes/ (replaced)."),
    artifacts: Path = ArtifactsOpt,
    params: Path = typer.Option(Path("params.yaml"), "--params"),
    axes: str = typer.Option("house", "--axes",
                             help="house: the GLB in the house JSON's axes (a mirror image for "
                             "glTF readers); gltf: z negated, no mirror."),
) -> None:
    """The episodes as habitat-lab ObjectNav-v1 datasets (objectnav/<split>/<split>.json.gz)
    and the houses as GLB scenes (scenes/<house_id>.glb)."""
    from pipeline.config import load_params
    from pipeline.export.habitat import export_habitat as _export

    if axes not in ("house", "gltf"):
        typer.echo(f"export habitat: --axes: must be house or gltf, got {axes!r}", err=True)
        raise typer.Exit(2)
    with one_line_errors("export habitat"):
        report = _export(Artifacts(artifacts), dest, load_params(params).sim.step_m, axes)
    splits = ", ".join(f"{k} {v}" for k, v in report.splits.items())
    typer.echo(f"{dest}: {report.episodes} episodes ({splits}), {report.scenes} scenes")


@app.command()
def download(
    source: str = typer.Argument(..., help="A published dataset root: a directory, an "
                                 "http(s):// URL or any fsspec URL."),
    dest: Path = typer.Argument(..., help="Where to write the dataset."),
    config: list[str] = typer.Option([], "--config", "-c", help="Only this config (repeat)."),
    split: list[str] = typer.Option([], "--split", "-s",
                                    help=f"Only this split (repeat). {SplitHelp}"),
    workers: int = typer.Option(4, "--workers", "-w", min=1, help="Parallel transfers."),
) -> None:
    """Fetch a published dataset by its manifest: parallel, resumable, every file verified."""
    from pipeline.download.errors import DownloadError, DownloadInterrupted, mask_url_credentials
    from pipeline.download.run import download as _download
    from pipeline.download.run import transfers_running
    from pipeline.manifest import PARTIAL_DIR
    from stages.common import EXIT_INTERRUPTED, one_line

    split = _splits("download", split)
    with one_line_errors("download"):
        try:
            report = _download(source, dest, configs=config or None, splits=split or None,
                               workers=workers)
        except DownloadInterrupted as exc:
            print(f"download: {one_line(mask_url_credentials(str(exc)))}", file=sys.stderr,
                  flush=True)
            if transfers_running():  # a transfer blocked on a stalled server: do not wait
                sys.stdout.flush()
                os._exit(EXIT_INTERRUPTED)
            raise typer.Exit(EXIT_INTERRUPTED) from None
        except DownloadError as exc:
            typer.echo(f"download: {one_line(mask_url_credentials(str(exc)))}", err=True)
            raise typer.Exit(1) from None
        except KeyboardInterrupt:  # before or after the transfers: nothing half-written
            print(f"download: interrupted (Ctrl-C); partial files, if any, are in "
                  f"{dest / PARTIAL_DIR}; rerun the same command to resume", file=sys.stderr,
                  flush=True)
            raise typer.Exit(EXIT_INTERRUPTED) from None
    typer.echo(f"{dest}: {report.files} files verified ({report.fetched} fetched, "
               f"{report.bytes:,} bytes; {report.skipped} already there)")


if __name__ == "__main__":
    app()

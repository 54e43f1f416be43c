"""The `divscene` command line."""

from __future__ import annotations

import importlib
from collections.abc import Iterator
from contextlib import contextmanager
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

import typer

from pipeline.config import ParamsError
from pipeline.parquet import RecordFileError
from pipeline.paths import Artifacts

app = typer.Typer(help="Build, inspect and fetch DivScene-style navigation datasets.",
                  no_args_is_help=True, pretty_exceptions_show_locals=False)
show_app = typer.Typer(help="Write pictures of houses, grids and episodes.", no_args_is_help=True)
app.add_typer(show_app, name="show")

STAGES = [
    "describe", "layout", "grid", "episodes", "instruct", "postprocess", "publish", "eval",
]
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


@app.callback()
def main(
    show_version: bool = typer.Option(False, "--version", callback=_print_version,
                                      is_eager=True, help="Print the version and exit."),
) -> None:
    """Build, inspect and fetch DivScene-style navigation datasets."""


@contextmanager
def one_line_errors(command: str) -> Iterator[None]:
    """What the user can fix (a missing file or record, a bad param or path) as one line on
    stderr and exit status 2, not a traceback."""
    try:
        yield
    except (ParamsError, RecordFileError, FileNotFoundError, NotADirectoryError,
            IsADirectoryError, PermissionError, FileExistsError) as exc:
        message = f"{exc.filename}: {exc.strerror}" if isinstance(exc, OSError) \
            and exc.filename and exc.strerror else str(exc)
        typer.echo(f"{command}: {' '.join(message.split())}", err=True)
        raise typer.Exit(2) from None


@app.command()
def run(
    stage: str = typer.Argument(..., help=f"One of: {', '.join(STAGES)}"),
    params: Path = typer.Option(Path("params.yaml"), "--params"),
    artifacts: Path = ArtifactsOpt,
) -> None:
    """Run one stage outside DVC (DVC runs them with `dvc repro`)."""
    if stage not in STAGES:
        raise typer.BadParameter(f"unknown stage {stage!r}; choose one of {', '.join(STAGES)}")
    module = importlib.import_module(f"stages.{stage}")
    raise typer.Exit(module.main(["--params", str(params), "--artifacts", str(artifacts)]))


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
    split: str | None = typer.Option(None, "--split", help="Only this split."),
    params: Path = typer.Option(Path("params.yaml"), "--params"),
) -> None:
    """A contact sheet of episodes' Done frames, each target outlined and named (frames.png)."""
    from pipeline.config import ParamsError, load_params
    from pipeline.parquet import RecordFileError
    from pipeline.pictures.frames import show_frames as _show

    try:
        _report(_show(Artifacts(artifacts), out, load_params(params).sim, n, split))
    except (ParamsError, RecordFileError) as exc:
        typer.echo(f"show frames: {exc}", err=True)
        raise typer.Exit(2) from None


@app.command("eval")
def eval_agent(
    agent: str = typer.Option(..., "--agent", help="oracle | random | forward | openai"),
    split: list[str] = typer.Option(["valid", "test"], "--split", help="Repeat for several."),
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

    try:
        metrics = evaluate_command(load_params(params), Artifacts(artifacts), agent, split,
                                   episodes, out, model, base_url)
    except (ParamsError, EvalError, RecordFileError, LLMServiceError) as exc:
        typer.echo(f"eval: {exc}", err=True)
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
    dest: Path = typer.Argument(..., help="Where to write llava.json and the frames."),
    artifacts: Path = ArtifactsOpt,
    postprocessed: bool = typer.Option(True, "--postprocessed/--full",
                                       help="The downsampled samples (default) or all."),
) -> None:
    """llava.json (the DivScene release's conversation format) and the frames it points at,
    at the relative paths its `image` entries name."""
    from pipeline.instruct.export import ExportError
    from pipeline.instruct.export import export_llava as _export

    root = Artifacts(artifacts)
    samples = (root.postprocess if postprocessed else root.instruct) / "samples.parquet"
    with one_line_errors("export llava"):
        try:
            report = _export(samples, root.episodes / "steps", dest)
        except ExportError as exc:
            typer.echo(f"export llava: {exc}", err=True)
            raise typer.Exit(2) from None
    typer.echo(f"{dest / 'llava.json'}: {report.samples} samples, {report.frames} frames")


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
    split: list[str] = typer.Option([], "--split", "-s", help="Only this split (repeat)."),
    workers: int = typer.Option(4, "--workers", "-w", min=1, help="Parallel transfers."),
) -> None:
    """Fetch a published dataset by its manifest: parallel, resumable, every file verified."""
    from pipeline.download import DownloadError
    from pipeline.download import download as _download

    with one_line_errors("download"):
        try:
            report = _download(source, dest, configs=config or None, splits=split or None,
                               workers=workers)
        except DownloadError as exc:
            typer.echo(f"download: {exc}", err=True)
            raise typer.Exit(1) from None
    typer.echo(f"{dest}: {report.files} files verified ({report.fetched} fetched, "
               f"{report.bytes:,} bytes; {report.skipped} already there)")


if __name__ == "__main__":
    app()

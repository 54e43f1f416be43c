"""The publish stage on a small synthetic run: layout, card, manifest, determinism, and loading
the shards with datasets, pyarrow, polars and DuckDB."""

from __future__ import annotations

import hashlib
import io
import json
import re
from collections.abc import Iterator
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq
import pytest
import yaml
from PIL import Image as PILImage

from bench.publish_frames import undecoded_rows
from pipeline.config import EpisodesParams, Params, PublishParams
from pipeline.io import sha256_file, write_json
from pipeline.parquet import ShardedRecordWriter, read_records, write_records
from pipeline.paths import Artifacts
from pipeline.postprocess import Postprocessor
from pipeline.publish.build import LONGEST_FIRST, PLOTS_DIR, TIMINGS_ENV, publish_dataset
from pipeline.publish.manifest import params_hash
from pipeline.publish.shards import ShardError
from schemas.base import Image
from schemas.description import Attribute
from schemas.episode import Episode, Step
from schemas.house import House, HouseObject, HouseRow, Point, Room, Vec3
from schemas.sample import Sample
from stages.common import StageError
from stages.publish import run as run_stage
from tests.instruct.test_instruct import OPEN, builder, make_episode

HOUSES = [  # id, scene type, category, split
    ("house-000001", "office", "working place", "train"),
    ("house-000002", "bakery", "store", "train"),
    ("house-000003", "bedroom", "home", "validation"),
    ("house-000004", "arcade", "leisure", "test"),
]
ROUTES = [
    ((0.0, 0.0, 90), ["MoveAhead", "MoveAhead", "RotateLeft", "MoveAhead", "Done"], 0),
    ((0.5, 0.5, 180), ["RotateRight", "MoveAhead", "MoveAhead", "MoveAhead", "Done"], 270),
]
TARGETS = ["rustic oak bread rack", "blue ceramic vase", "label marker"]
SMALL = PublishParams(shard_size_mb=0.012, image_rows_per_group=4, rows_per_group=3)
VERSION = "test-version"


def publish_run(params: Params, artifacts: Artifacts) -> dict:
    """The publish stage's call on a built run, with the test's code version."""
    return publish_dataset(params, artifacts.publish_sources(), artifacts.publish,
                           artifacts.root / PLOTS_DIR, version=VERSION)


def png(seed: int, size: int = 24) -> bytes:
    """A small, deterministic, decodable PNG whose pixels depend on the seed."""
    image = PILImage.new("RGB", (size, size), ((seed * 37) % 256, (seed * 91) % 256, 128))
    for k in range(size):
        image.putpixel((k, (k * seed) % size), (255, 255, 255))
    buf = io.BytesIO()
    image.save(buf, format="PNG")
    return buf.getvalue()


def make_house(house_id: str, scene: str, category: str, split: str, n: int) -> House:
    objects = [HouseObject(id=f"obj-{k}", object_type=["chair", "table", "lamp"][k % 3],
                           name=f"object {k}", room_id="room-0",
                           position=Vec3(x=1.0 + k * 0.3, y=0.5, z=1.0), yaw_deg=0,
                           size=Vec3(x=0.5, y=1.0, z=0.5), support="floor", placement="floor",
                           shape="box", material="wood", rgb=(0.5, 0.4, 0.3))
               for k in range(3 + n)]
    room = Room(id="room-0", room_type=scene,
                floor_polygon=[Point(x=0, z=0), Point(x=5, z=0), Point(x=5, z=4 + n),
                               Point(x=0, z=4 + n)],
                floor_material="oak", floor_rgb=(0.6, 0.5, 0.4), wall_material="paint",
                wall_rgb=(0.9, 0.9, 0.9))
    return House(house_id=house_id, description_id=f"desc-{n:06d}", scene_type=scene,
                 category=category, split=split, description=f"a {scene}",
                 attributes=[Attribute(name="Room Style", value="rustic")],
                 unmatched_attributes=[], rooms=[room], walls=[], doors=[], windows=[],
                 objects=objects)


def episodes_for(n: int, house_id: str, scene: str, category: str, split: str
                 ) -> list[tuple[Episode, list[Step]]]:
    out = []
    for k, (start, actions, goal) in enumerate(ROUTES[: 2 if split == "train" else 1]):
        episode, steps = make_episode(start, actions, goal, target=TARGETS[(n + k) % 3])
        episode_id = f"{house_id}-ep{k}"
        episode = episode.model_copy(update={
            "episode_id": episode_id, "house_id": house_id, "scene_type": scene,
            "category": category, "split": split,
            "shortest_path_length_m": 0.25 * actions.count("MoveAhead") + 0.25 * k})
        steps = [s.model_copy(update={
            "episode_id": episode_id, "house_id": house_id, "split": split,
            "image": Image(bytes=png(100 * n + 10 * k + s.step),
                           path=f"{episode_id}/{s.step}.png")})
            for s in steps]
        out.append((episode, steps))
    return out


def make_run(root: Path, bad_split: bool = False) -> Artifacts:
    """Every record file and metrics.json `publish` reads, for four houses in three splits."""
    artifacts = Artifacts(root)
    houses, episodes, steps, samples = [], [], [], []
    for n, (house_id, scene, category, split) in enumerate(HOUSES):
        houses.append(HouseRow.from_house(make_house(house_id, scene, category, split, n)))
        for episode, episode_steps in episodes_for(n, house_id, scene, category, split):
            episodes.append(episode)
            steps.extend(episode_steps)
            samples.extend(builder().samples(episode, episode_steps, scene, OPEN))
    if bad_split:
        episodes[1] = episodes[1].model_copy(update={"split": "dev"})
    write_records(artifacts.houses / "houses.parquet", HouseRow, houses)
    write_records(artifacts.episodes / "episodes.parquet", Episode, episodes)
    with ShardedRecordWriter(artifacts.episodes / "steps", Step, rows_per_shard=10,
                             rows_per_group=5) as writer:
        writer.write_all(steps)
    write_records(artifacts.instruct / "samples.parquet", Sample, samples, rows_per_group=7)
    kept = [s for s in Postprocessor(0.25).process(samples) if isinstance(s, Sample)]
    write_records(artifacts.postprocess / "samples.parquet", Sample, kept)
    (artifacts.houses / "pictures").mkdir(parents=True)
    (artifacts.houses / "pictures" / "house-000001.png").write_bytes(png(7, size=64))
    (artifacts.episodes / "pictures").mkdir(parents=True)
    (artifacts.episodes / "pictures" / "house-000003-ep0.png").write_bytes(png(8, size=64))
    write_json(artifacts.descriptions / "metrics.json", {"accepted": 4, "rejected": 2,
                                                         "reasons": {"near_duplicate": 2}})
    write_json(artifacts.houses / "metrics.json", {"houses": 4, "mean_rooms": 1.0})
    write_json(artifacts.instruct / "metrics.json", {"samples": len(samples), "variant": "cot"})
    (artifacts.postprocess / "metrics.json").write_text("{not json")
    # grid and episodes metrics are missing on purpose: the card shows n/a.
    return artifacts


def small_params(**publish: object) -> Params:
    """SMALL's shards; `steps` (cut by the episodes stage's params) cut alike."""
    shards = SMALL.model_copy(update=publish)
    steps = EpisodesParams(steps_rows_per_group=shards.image_rows_per_group,
                           steps_shard_size_mb=shards.shard_size_mb)
    return Params(publish=shards, episodes=steps)


def tree_digest(root: Path) -> dict[str, str]:
    return {p.relative_to(root).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.fixture(scope="module")
def published(tmp_path_factory: pytest.TempPathFactory) -> Artifacts:
    artifacts = make_run(tmp_path_factory.mktemp("run"))
    publish_run(small_params(), artifacts)
    return artifacts


def shard_files(artifacts: Artifacts, config: str) -> list[Path]:
    """The config's shards as the manifest lists them (a split shared with another config's
    files included)."""
    manifest = json.loads((artifacts.publish / "manifest.json").read_text())
    return sorted(artifacts.publish / f["path"] for f in manifest["files"]
                  if config in [f.get("config"), *f.get("shared_with", [])])


def card_configs(root: Path) -> dict[str, dict]:
    """The card's `configs` entries by name."""
    meta = yaml.safe_load((root / "README.md").read_text().split("---\n")[1])
    return {c["config_name"]: c for c in meta["configs"]}


def config_rows(artifacts: Artifacts, config: str, path: Path) -> list[dict]:
    """A shard's rows of `config`, as the card's `filters` and `columns` for it select them
    (pyarrow takes the card's list form as it is)."""
    entry = card_configs(artifacts.publish)[config]
    return pq.read_table(path, filters=entry.get("filters"),
                         columns=entry.get("columns")).to_pylist()


def test_layout_names_and_row_counts(published: Artifacts) -> None:
    root = published.publish
    names = {p.relative_to(root).as_posix() for p in root.rglob("*.parquet")}
    pattern = re.compile(r"^data/(houses|episodes|steps|sft|sft_full)/"
                         r"(train|validation|test)-(\d{5})-of-(\d{5})\.parquet$")
    assert names and all(pattern.match(n) for n in names), sorted(names)
    assert not list(root.rglob("*.tmp")) and not list(root.rglob(".*.tmp"))
    for name in names:  # indexes run 0..count-1 for each split
        config, split, index, count = pattern.match(name).groups()
        assert int(index) < int(count)
        siblings = [n for n in names if n.startswith(f"data/{config}/{split}-")]
        assert len(siblings) == int(count)
    sources = {
        "houses": read_records(published.houses / "houses.parquet", HouseRow),
        "episodes": read_records(published.episodes / "episodes.parquet", Episode),
        "sft": read_records(published.postprocess / "samples.parquet", Sample),
        "sft_full": read_records(published.instruct / "samples.parquet", Sample),
    }
    for config, records in sources.items():
        for split, published_split in [("train", "train"), ("validation", "validation"),
                                       ("test", "test")]:
            files = [f for f in shard_files(published, config) if
                     f.name.startswith(published_split + "-")]
            rows = sum(len(config_rows(published, config, f)) for f in files)
            assert rows == sum(r.split == split for r in records), (config, split)


def test_shards_and_row_groups_respect_the_params(published: Artifacts) -> None:
    limit = SMALL.shard_size_mb * 1024 * 1024
    multi = 0
    for config, group in [("episodes", 3), ("houses", 3)]:
        files = shard_files(published, config)
        for split in ("train", "validation", "test"):
            split_files = [f for f in files if f.name.startswith(split + "-")]
            groups = [pq.ParquetFile(f).metadata.row_group(i).num_rows
                      for f in split_files for i in range(pq.ParquetFile(f).num_row_groups)]
            # Full groups everywhere but at the very end of the split.
            assert all(g == group for g in groups[:-1]), (config, split, groups)
            for f in split_files:
                n_groups = pq.ParquetFile(f).num_row_groups
                multi += n_groups > 1
                assert f.stat().st_size <= limit or n_groups == 1, (f, f.stat().st_size)
        meta = pq.read_schema(files[0]).metadata
        assert meta[b"divscene.schema"] and b"huggingface" in meta
        assert pq.ParquetFile(files[0]).metadata.row_group(0).column(0).compression == "ZSTD"
    for path in shard_files(published, "steps"):  # groups of whole houses: the limit holds
        n_groups = pq.ParquetFile(path).num_row_groups
        multi += n_groups > 1
        assert path.stat().st_size <= limit or n_groups == 1, (path, path.stat().st_size)
    assert multi > 0  # the limit packs several groups into a shard where they fit
    assert len(shard_files(published, "steps")) > 3


def group_frames(artifacts: Artifacts, config: str) -> Iterator[tuple[Path, int, pa.Table,
                                                                     list[bytes], object]]:
    """(file, group index, its ids, the frames its rows hold, the frames' column chunk) of
    every row group of a config with frames."""
    column, leaf = ("image", "image.bytes") if config == "steps" else (
        "images", "images.list.element.bytes")
    for path in shard_files(artifacts, config):
        parquet_file = pq.ParquetFile(path)
        for g in range(parquet_file.num_row_groups):
            group = parquet_file.read_row_group(g, columns=["house_id", "episode_id", column])
            values = group.column(column).to_pylist()
            frames = [im["bytes"] for im in values] if config == "steps" else [
                im["bytes"] for row in values for im in row]
            meta = parquet_file.metadata.row_group(g)
            chunk = next(meta.column(c) for c in range(meta.num_columns)
                         if meta.column(c).path_in_schema == leaf)
            yield path, g, group, frames, chunk


def test_frame_groups_hold_whole_episodes_and_each_frame_once(published: Artifacts) -> None:
    """A sample repeats up to three earlier frames of its episode: the groups of steps, sft
    and sft_full end only where a house (in a house longer than a group, an episode) ends,
    and their frame bytes are stored once per group (a dictionary page), not once per row."""
    for config in ("steps", "sft", "sft_full"):
        seen: dict[Path, set[str]] = {}
        for path, g, group, frames, chunk in group_frames(published, config):
            episodes = set(group.column("episode_id").to_pylist())
            assert not episodes & seen.setdefault(path, set()), (path, g)  # none spans two
            seen[path] |= episodes
            distinct = sum(len(b) for b in set(frames))
            assert "RLE_DICTIONARY" in chunk.encodings, (path, g, chunk.encodings)
            if config != "steps":
                assert len(frames) > len(set(frames)), (path, g)  # the rows do repeat frames
            # each distinct frame once, plus the indices and page headers
            assert chunk.total_compressed_size <= distinct + 64 * len(frames) + 512, \
                (path, g, chunk.total_compressed_size, distinct, len(frames))


def test_a_frame_two_episodes_of_a_house_show_is_stored_once(tmp_path: Path) -> None:
    """Two episodes of one house that pass the same pose hold the same frame: with row groups
    of whole houses, steps and sft_full store it once."""
    artifacts = make_run(tmp_path)
    steps = list(_steps_by_key(artifacts).values())
    first = {s.step: s.image for s in steps if s.episode_id == "house-000001-ep0"}
    steps = [s.model_copy(update={"image": Image(bytes=first[s.step].bytes, path=s.image.path)})
             if s.episode_id == "house-000001-ep1" and s.step in first else s for s in steps]
    _rewrite_steps(artifacts, steps)
    # groups of up to 12 rows: the house's 10 rows, not the next house's with them
    publish_run(small_params(image_rows_per_group=12, shard_size_mb=1), artifacts)
    for config in ("steps", "sft_full"):
        groups = [(group, frames, chunk) for _, _, group, frames, chunk
                  in group_frames(artifacts, config)
                  if "house-000001" in group.column("house_id").to_pylist()]
        assert len(groups) == 1, config  # the house in one group
        ((group, frames, chunk),) = groups
        assert set(group.column("house_id").to_pylist()) == {"house-000001"}
        assert len(set(group.column("episode_id").to_pylist())) == 2
        distinct = sum(len(b) for b in set(frames))
        assert distinct < sum(len(b) for b in set(frames[:len(frames) // 2])) * 1.5
        assert chunk.total_compressed_size <= distinct + 64 * len(frames) + 512, config


def test_sft_is_a_filtered_view_of_sft_full(published: Artifacts, hf_offline: Path) -> None:
    """sft's rows are sft_full's that post-processing kept: sft has no files of its own, the
    card names sft_full's files for it with `filters` on the `in_sft` column those files
    carry, and `columns` in both entries hide the flag; `datasets` gives each config its rows,
    in the record files' order, streaming too."""
    import datasets

    root = published.publish
    assert not (root / "data/sft").exists(), "sft's rows stored twice"
    manifest = json.loads((root / "manifest.json").read_text())
    samples = [f for f in manifest["files"] if f.get("schema_name") == "sample"]
    assert {(f["config"], tuple(f.get("shared_with", []))) for f in samples} == {
        ("sft_full", ("sft",))}
    assert {f["split"] for f in samples} == {"train", "validation", "test"}
    entries = card_configs(root)
    assert {d["split"]: d["path"] for d in entries["sft"]["data_files"]} == {
        s: f"data/sft_full/{s}-*.parquet" for s in ("train", "validation", "test")}
    assert entries["sft"]["data_files"] == entries["sft_full"]["data_files"]
    assert entries["sft"]["filters"] == [["in_sft", "==", True]]
    assert "filters" not in entries["sft_full"]
    names = list(pq.read_schema(next(iter(shard_files(published, "sft_full")))).names)
    assert names[-1] == "in_sft"
    assert entries["sft"]["columns"] == entries["sft_full"]["columns"] == names[:-1]
    meta = yaml.safe_load((root / "README.md").read_text().split("---\n")[1])
    for info in meta["dataset_info"]:
        assert "in_sft" not in [f["name"] for f in info["features"]], info["config_name"]
    for config, source in (("sft", published.postprocess), ("sft_full", published.instruct)):
        records = read_records(source / "samples.parquet", Sample)
        loaded = datasets.load_dataset(str(root), config, cache_dir=str(hf_offline))
        for split in ("train", "validation", "test"):
            want = [s.sample_id for s in records if s.split == split]
            assert "in_sft" not in loaded[split].features
            assert loaded[split]["sample_id"] == want, (config, split)
            streamed = datasets.load_dataset(str(root), config, split=split, streaming=True)
            assert [r["sample_id"] for r in streamed] == want, (config, split)
            assert "in_sft" not in next(iter(streamed))
    counts = {i["config_name"]: {s["name"]: s["num_examples"] for s in i["splits"]}
              for i in meta["dataset_info"]}
    kept = read_records(published.postprocess / "samples.parquet", Sample)
    assert counts["sft"] == {s: sum(k.split == s for k in kept)
                             for s in ("train", "validation", "test")}


def test_the_cards_filters_survive_yaml(published: Artifacts) -> None:
    """YAML holds no tuples: the card's `filters` come back as a list of lists. pyarrow reads
    a list whose first item starts with a column name as one conjunction (AND of its
    predicates), a list of such lists as DNF (OR of conjunctions): the card's form and its DNF
    spelling both mean `in_sft == true`; a flat predicate is refused, not misread."""
    import pyarrow.dataset as pads

    text = (published.publish / "README.md").read_text()
    assert "filters:\n  - - in_sft\n    - ==\n    - true\n" in text  # the YAML as written
    filters = card_configs(published.publish)["sft"]["filters"]
    assert filters == [["in_sft", "==", True]] and isinstance(filters[0][2], bool)
    wanted = pads.field("in_sft") == True  # noqa: E712 - an Arrow expression, not a test
    assert pq.filters_to_expression(filters).equals(wanted)
    assert pq.filters_to_expression([filters]).equals(wanted)  # the DNF spelling
    assert pq.filters_to_expression([("in_sft", "==", True)]).equals(wanted)  # tuples
    with pytest.raises((TypeError, ValueError)):
        pq.filters_to_expression(filters[0])  # one level too few: not a filter
    # a quoted "true" (a YAML string) would fail loudly on the boolean column, not select
    shard = next(iter(shard_files(published, "sft_full")))
    with pytest.raises(pa.ArrowNotImplementedError):
        pq.read_table(shard, filters=[["in_sft", "==", "true"]])


def test_manifest_lists_every_file(published: Artifacts) -> None:
    root = published.publish
    manifest = json.loads((root / "manifest.json").read_text())
    assert manifest["params_hash"] == params_hash(small_params())
    assert manifest["code_version"] == VERSION
    listed = {f["path"]: f for f in manifest["files"]}
    on_disk = {p.relative_to(root).as_posix() for p in root.rglob("*") if p.is_file()}
    assert set(listed) == on_disk - {"manifest.json"}
    assert [f["path"] for f in manifest["files"]] == sorted(listed)
    for path, entry in listed.items():
        assert entry["size"] == (root / path).stat().st_size
        assert entry["sha256"] == sha256_file(root / path)
        if path.endswith(".parquet"):
            assert entry["rows"] == pq.ParquetFile(root / path).metadata.num_rows
            assert entry["schema_name"] in {"house", "episode", "step", "sample"}
            versions = {r.SCHEMA_NAME: r.SCHEMA_VERSION for r in (HouseRow, Episode, Step, Sample)}
            assert entry["schema_version"] == versions[entry["schema_name"]]
            assert path.startswith(f"data/{entry['config']}/{entry['split']}-")
        else:
            assert "rows" not in entry
    assert {"README.md", ".gitattributes", "images/house-top-down.png"} <= set(listed)


def test_params_hash_ignores_execution_and_eval_only() -> None:
    base = small_params()
    assert params_hash(base) == params_hash(base.model_copy(update={
        "execution": base.execution.model_copy(update={"workers": 7}),
        "eval": base.eval.model_copy(update={"max_steps": 17})}))
    assert params_hash(base) != params_hash(base.model_copy(update={"seed": 1}))
    assert params_hash(base) != params_hash(small_params(license="cc-by-4.0"))


def test_identical_params_give_identical_bytes(tmp_path: Path, published: Artifacts,
                                              monkeypatch: pytest.MonkeyPatch) -> None:
    artifacts = make_run(tmp_path / "again")
    params = small_params()
    params = params.model_copy(update={"execution": params.execution.model_copy(
        update={"workers": 3})})
    timings = tmp_path / "timings.json"  # what make bench reads: times beside, not in, the run
    monkeypatch.setenv(TIMINGS_ENV, str(timings))
    publish_run(params, artifacts)
    first = tree_digest(artifacts.publish)
    assert first == tree_digest(published.publish)
    written = json.loads(timings.read_text())
    assert written["order"] == list(LONGEST_FIRST)  # the order the pool is handed them
    assert all(written["config_cpu_s"][name] > 0 for name in LONGEST_FIRST)
    publish_run(params, artifacts)  # republish over the previous one
    assert tree_digest(artifacts.publish) == first
    assert tree_digest(artifacts.root / "publish_plots") == tree_digest(
        published.root / "publish_plots")


def test_card_front_matter_and_body(published: Artifacts) -> None:
    text = (published.publish / "README.md").read_text()
    assert text.startswith("---\n")
    header = yaml.safe_load(text.split("---\n")[1])
    configs = {c["config_name"]: c for c in header["configs"]}
    assert set(configs) == {"houses", "episodes", "steps", "sft", "sft_full"}
    assert configs["sft"].get("default") is True
    assert sum(bool(c.get("default")) for c in configs.values()) == 1
    assert {f["split"] for f in configs["steps"]["data_files"]} == {"train", "validation", "test"}
    infos = {i["config_name"]: i for i in header["dataset_info"]}
    steps_rows = len(list((published.episodes / "steps").glob("*.parquet")))
    assert steps_rows > 0
    assert {"name": "image", "dtype": "image"} in infos["steps"]["features"]
    assert {"name": "images", "sequence": "image"} in infos["sft"]["features"]
    episodes = read_records(published.episodes / "episodes.parquet", Episode)
    split_rows = {s["name"]: s["num_examples"] for s in infos["episodes"]["splits"]}
    assert split_rows == {"train": 4, "validation": 1, "test": 1} == {
        "train": sum(e.split == "train" for e in episodes), "validation": 1, "test": 1}
    assert header["license"] == ["mit"]  # procedural houses: the project's own only
    body = text.split("---\n", 2)[2]
    for paper_number in ["2.35", "30.15", "111.42", "32.17", "77.94", "6.89", "49.32", "19.24"]:
        assert paper_number in body
    assert params_hash(small_params()) in body and VERSION in body
    assert "no readable `grid/metrics.json`" in body  # missing metrics: n/a, no crash
    assert "no readable `postprocess/metrics.json`" in body  # unreadable JSON: n/a
    assert "| accepted | 4 |" in body and "| reasons.near_duplicate | 2 |" in body
    assert "arXiv:2410.02730" in body
    for snippet in ["load_dataset(", "pyarrow.dataset", "pl.scan_parquet", "read_parquet("]:
        assert snippet in body
    for ref in re.findall(r"\]\((images/[^)]+)\)", body):
        assert (published.publish / ref).is_file(), ref
    assert "images/frame-0.png" in body and "images/plot-actions.png" in body
    # The frames shown are those of the episode the episodes stage drew a picture of.
    assert "Frames of episode `house-000003-ep0` (steps 0, 1, 3, 4)" in body
    assert "Episode `house-000003-ep0` on the top-down grid" in body
    assert "House `house-000001` from above" in body


def test_plot_data_for_dvc(published: Artifacts) -> None:
    plots = published.root / "publish_plots"
    actions = json.loads((plots / "actions.json").read_text())
    full = read_records(published.instruct / "samples.parquet", Sample)
    share = 100 * sum(s.action == "MoveAhead" for s in full) / len(full)
    ours = [r for r in actions if r["series"] == "before (this run)" and r["action"] == "MoveAhead"]
    assert ours[0]["share_pct"] == round(share, 2)
    paper = [r for r in actions if r["series"] == "after, train (paper)" and r["action"] == "Done"]
    assert paper[0]["share_pct"] == 19.24
    scenes = json.loads((plots / "scene_types.json").read_text())
    assert {r["category"] for r in scenes} == {"working place", "store", "home", "leisure"}
    lengths = json.loads((plots / "path_length.json").read_text())
    assert sum(r["episodes"] for r in lengths) == 6
    targets = json.loads((plots / "target_types.json").read_text())
    assert sum(r["episodes"] for r in targets) == 6
    for name in ["plot-actions.png", "plot-scene-types.png", "plot-target-types.png",
                 "plot-path-length.png"]:
        with PILImage.open(published.publish / "images" / name) as image:
            assert image.width == 900 and image.height > 100


def test_drawn_top_down_picture_when_layout_wrote_none(tmp_path: Path) -> None:
    artifacts = make_run(tmp_path)
    for path in (artifacts.houses / "pictures").iterdir():
        path.unlink()
    publish_run(small_params(), artifacts)
    with PILImage.open(artifacts.publish / "images" / "house-top-down.png") as image:
        assert image.width > 50


def test_bad_split_names_file_and_row(tmp_path: Path) -> None:
    artifacts = make_run(tmp_path, bad_split=True)
    with pytest.raises(ShardError, match=r"episodes\.parquet: row 1: split 'dev'"):
        publish_run(small_params(), artifacts)
    assert not artifacts.publish.exists()
    assert not list(tmp_path.glob(".publish*"))


def _frames(artifacts: Artifacts) -> dict[tuple[str, str], bytes]:
    return {(s.episode_id, s.image.path): s.image.bytes
            for s in _steps_by_key(artifacts).values()}


def test_samples_hold_references_and_the_published_rows_the_steps_frames(published: Artifacts
                                                                          ) -> None:
    frames = _frames(published)
    for config, source in [("sft", published.postprocess), ("sft_full", published.instruct)]:
        samples = {s.sample_id: s for s in read_records(source / "samples.parquet", Sample)}
        assert all(im.bytes is None for s in samples.values() for im in s.images)
        rows = [r for f in shard_files(published, config)
                for r in config_rows(published, config, f)]
        assert sorted(r["sample_id"] for r in rows) == sorted(samples)
        for row in rows:
            sample = samples[row["sample_id"]]
            assert [im["path"] for im in row["images"]] == [im.path for im in sample.images]
            assert [im["bytes"] for im in row["images"]] == [
                frames[(sample.episode_id, im.path)] for im in sample.images]
            assert row["input_hash"] == sample.input_hash


def _rewrite_steps(artifacts: Artifacts, steps: list[Step]) -> None:
    with ShardedRecordWriter(artifacts.episodes / "steps", Step, rows_per_shard=10,
                             rows_per_group=5) as writer:
        writer.write_all(steps)


def test_a_missing_frame_stops_publish_with_one_line(tmp_path: Path) -> None:
    artifacts = make_run(tmp_path)
    steps = list(_steps_by_key(artifacts).values())
    # the last step of house-000002-ep1 (its Done): steps config publishes, sft cannot
    gone = next(k for k, s in enumerate(steps) if s.episode_id == "house-000002-ep1"
                and s.action == "Done")
    lost = steps.pop(gone)
    _rewrite_steps(artifacts, steps)
    with pytest.raises(StageError) as failure:
        run_stage(small_params(), artifacts)
    message = str(failure.value)
    assert "\n" not in message
    assert message == (f"sample house-000002-ep1-s{lost.step:03d}: frame {lost.image.path} is "
                       f"missing in {artifacts.episodes / 'steps'} (episode house-000002-ep1)")
    assert not artifacts.publish.exists() and not list(tmp_path.glob(".publish*"))


def test_samples_in_another_order_than_the_steps_stop_publish(tmp_path: Path) -> None:
    artifacts = make_run(tmp_path)
    steps = list(_steps_by_key(artifacts).values())
    ep0 = [s for s in steps if s.episode_id == "house-000001-ep0"]
    ep1 = [s for s in steps if s.episode_id == "house-000001-ep1"]
    _rewrite_steps(artifacts, ep1 + ep0 + steps[len(ep0) + len(ep1):])
    with pytest.raises(StageError, match=r"^sample house-000001-ep1-s000: frame "
                       r"house-000001-ep1/0\.png: .* passed episode house-000001-ep1 already "
                       r"\(the samples are not in the steps' episode order\)$"):
        run_stage(small_params(), artifacts)


def test_stage_reports_missing_inputs(tmp_path: Path) -> None:
    artifacts = make_run(tmp_path)
    (artifacts.postprocess / "samples.parquet").unlink()
    with pytest.raises(StageError, match=r"postprocess/samples\.parquet: missing"):
        run_stage(small_params(), artifacts)


def test_stage_writes_metrics_outside_the_dataset(tmp_path: Path) -> None:
    artifacts = make_run(tmp_path)
    metrics = run_stage(small_params(), artifacts)
    saved = json.loads((tmp_path / "publish_metrics.json").read_text())
    assert saved == json.loads(json.dumps(metrics))
    assert saved["configs"]["steps"]["validation"]["rows"] == 5
    assert saved["episodes"] == 6 and saved["houses"] == 4
    assert not (artifacts.publish / "metrics.json").exists()
    assert "code_version" not in saved and "params_hash" not in saved  # numbers only


# --- loading the shards as users will -------------------------------------------------------

def _steps_by_key(artifacts: Artifacts) -> dict[tuple[str, int], Step]:
    from pipeline.parquet import iter_sharded_records

    return {(s.episode_id, s.step): s
            for s in iter_sharded_records(artifacts.episodes / "steps", Step)}


@pytest.fixture()
def hf_offline(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("HF_DATASETS_OFFLINE", "1")
    monkeypatch.setenv("HF_HUB_OFFLINE", "1")
    monkeypatch.setenv("HF_HOME", str(tmp_path / "hf"))
    import datasets

    monkeypatch.setattr(datasets.config, "HF_HUB_OFFLINE", True, raising=False)
    monkeypatch.setattr(datasets.config, "HF_DATASETS_OFFLINE", True, raising=False)
    datasets.disable_progress_bars()
    return tmp_path / "hf-cache"


def test_datasets_loads_parquet_with_images(published: Artifacts, hf_offline: Path) -> None:
    import datasets

    root = published.publish
    ds = datasets.load_dataset(
        "parquet", cache_dir=str(hf_offline),
        data_files={"train": str(root / "data/steps/train-*.parquet"),
                    "validation": str(root / "data/steps/validation-*.parquet")})
    assert isinstance(ds["train"].features["image"], datasets.Image)
    source = _steps_by_key(published)
    assert len(ds["train"]) == sum(s.split == "train" for s in source.values())
    for row in ds["validation"]:
        image = row["image"]
        assert isinstance(image, PILImage.Image)
        expected = source[(row["episode_id"], row["step"])]
        with PILImage.open(io.BytesIO(expected.image.bytes)) as original:
            assert image.size == original.size
            assert image.tobytes() == original.convert(image.mode).tobytes()
        assert row["split"] == "validation" and row["action"] == expected.action


def test_datasets_loads_the_repository_by_its_card(published: Artifacts, hf_offline: Path
                                                   ) -> None:
    import datasets

    sft = datasets.load_dataset(str(published.publish), "sft", cache_dir=str(hf_offline))
    kept = read_records(published.postprocess / "samples.parquet", Sample)
    assert set(sft) == {"train", "validation", "test"}
    assert sum(len(sft[s]) for s in sft) == len(kept)
    row = sft["train"][0]
    first = next(s for s in kept if s.split == "train")
    assert row["sample_id"] == first.sample_id
    assert all(isinstance(im, PILImage.Image) for im in row["images"])
    assert len(row["images"]) == len(first.images)
    assert row["messages"][0]["role"] == "user"
    default = datasets.load_dataset(str(published.publish), cache_dir=str(hf_offline))
    assert len(default["train"]) == len(sft["train"])  # sft is the default config
    houses = datasets.load_dataset(str(published.publish), "houses", cache_dir=str(hf_offline))
    assert sorted(houses["train"]["house_id"]) == ["house-000001", "house-000002"]


def test_pyarrow_dataset_reads_the_same_rows(published: Artifacts) -> None:
    import pyarrow.dataset as ds

    table = ds.dataset(str(published.publish / "data/episodes"), format="parquet").to_table()
    source = read_records(published.episodes / "episodes.parquet", Episode)
    rows = sorted(table.to_pylist(), key=lambda r: r["episode_id"])
    assert [Episode.model_validate(r) for r in rows] == sorted(source, key=lambda e: e.episode_id)


def test_polars_reads_the_same_rows(published: Artifacts) -> None:
    import polars as pl

    # sft_full's validation and test are sft's files: its files are the manifest's
    frame = pl.read_parquet([str(p) for p in shard_files(published, "sft_full")])
    source = read_records(published.instruct / "samples.parquet", Sample)
    assert sorted(frame["sample_id"].to_list()) == sorted(s.sample_id for s in source)
    by_id = {s.sample_id: s for s in source}
    frames = _frames(published)
    for row in frame.head(5).to_dicts():
        expected = by_id[row["sample_id"]]
        assert row["action"] == expected.action
        assert [im["bytes"] for im in row["images"]] == [
            frames[(expected.episode_id, im.path)] for im in expected.images]


def test_duckdb_sql_reads_the_same_rows(published: Artifacts) -> None:
    import duckdb

    # sft's rows are sft_full's with in_sft (the card's filters say so; DuckDB reads no card)
    glob = str(published.publish / "data/sft_full/*.parquet")
    got = dict(duckdb.sql(f"SELECT action, count(*) FROM read_parquet('{glob}') "
                          "WHERE in_sft GROUP BY action").fetchall())
    kept = read_records(published.postprocess / "samples.parquet", Sample)
    expected: dict[str, int] = {}
    for s in kept:
        expected[s.action] = expected.get(s.action, 0) + 1
    assert got == expected
    steps_glob = str(published.publish / "data/steps/*.parquet")
    ((n_valid,),) = duckdb.sql(f"SELECT count(*) FROM read_parquet('{steps_glob}') "
                               "WHERE split = 'validation'").fetchall()
    assert n_valid == 5


def test_the_cards_after_column_is_train_only_like_the_papers(published: Artifacts) -> None:
    """The paper's after-post-processing shares (MoveAhead 49.32%) count the train split only;
    the card's and the plot's after-column count the same split."""
    kept = read_records(published.postprocess / "samples.parquet", Sample)
    train = [s for s in kept if s.split == "train"]
    share = round(100 * sum(s.action == "MoveAhead" for s in train) / len(train), 2)
    every = round(100 * sum(s.action == "MoveAhead" for s in kept) / len(kept), 2)
    assert share != every  # the evaluation splits keep every MoveAhead
    card = (published.publish / "README.md").read_text()
    row = next(line for line in card.splitlines() if line.startswith("| MoveAhead |"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    assert cells[4:] == [f"{len([s for s in train if s.action == 'MoveAhead']):,}",
                         f"{share:.2f}", "49.32"], row
    plot = json.loads((published.root / "publish_plots" / "actions.json").read_text())
    ours = [r for r in plot if r["series"] == "after, train (this run)"
            and r["action"] == "MoveAhead"]
    assert ours[0]["share_pct"] == share


def test_every_config_and_split_loads_the_rows_of_the_plain_layout(
        published: Artifacts, tmp_path: Path, hf_offline: Path,
        monkeypatch: pytest.MonkeyPatch) -> None:
    """Row for row, with every image's bytes, `datasets` (and its streaming) reads what it read
    from the layout before deduplication: fixed row groups, frames stored plainly in every row,
    no split shared between configs, sft in files of its own (no view of sft_full's)."""
    import shutil

    from pipeline.publish import build, shards

    class PlainWriter(shards.SplitWriter):
        def __init__(self, *args: object, whole_houses: bool = False, **kwargs: object
                     ) -> None:
            super().__init__(*args, whole_houses=False, **kwargs)

    plain = Artifacts(tmp_path / "plain")
    shutil.copytree(published.root, plain.root, ignore=shutil.ignore_patterns("publish*"))
    monkeypatch.setattr(shards, "SplitWriter", PlainWriter)
    monkeypatch.setattr(build, "share_identical_splits", lambda results, root: None)
    monkeypatch.setattr(build, "plan_views", lambda run: {})
    params = small_params().model_copy(update={"execution": Params().execution.model_copy(
        update={"workers": 1})})  # in this process, so the plain writer is used
    publish_run(params, plain)
    assert list((plain.publish / "data/sft_full").glob("validation-*"))  # the old layout
    assert list((plain.publish / "data/sft").glob("train-*"))
    meta = yaml.safe_load((published.publish / "README.md").read_text().split("---\n")[1])
    for config in [c["config_name"] for c in meta["configs"]]:
        for split in ("train", "validation", "test"):
            for streaming in (False, True):
                before = list(undecoded_rows(plain.publish, config, split, streaming))
                after = list(undecoded_rows(published.publish, config, split, streaming))
                assert before, (config, split)
                assert after == before, (config, split, streaming)

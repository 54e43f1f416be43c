"""`divscene show site DEST`: a static HTML site of a built dataset that opens from disk (file://)
with no server and no network.

    DEST/index.html                  houses and episodes, filtered by split, scene type and
                                     target in plain JavaScript over an index embedded in the page
    DEST/houses/<house_id>.html      the house's top-down picture, its description, its episodes
    DEST/houses/<house_id>.png
    DEST/episodes/<episode_id>.html  the plan with the path, the house picture, the frame of
                                     every step with the target outlined, and each instruction
                                     sample: the user's text and the chain of thought answered
    DEST/episodes/<episode_id>/map.png, NNN.jpg

The plans are pipeline/pictures' own (the house picture, the grid picture with the episode's
path), written as 256-colour palette PNGs.
The frames are the stored step images with the target's outline drawn over them; the outline
comes from the target's segmentation, which is not stored, so each house's world is rebuilt and
every step whose target was within the visibility distance is rendered again with its mask (the
renderer is deterministic; a re-rendered frame that differs from the stored one is counted and
said on its page). Frames are written as JPEG (`FRAME_QUALITY`) to keep the site small: the
dataset's own frames are the lossless ones in the steps files.
"""

from __future__ import annotations

import html
import json
from collections import defaultdict
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np
import pyarrow.parquet as pq
from PIL import Image

from pipeline.config import SimParams
from pipeline.grid import ReachableGrid
from pipeline.hf_shards import shard_paths
from pipeline.io import atomic_dir
from pipeline.parquet import RecordFileError, check_schema, iter_records
from pipeline.paths import Artifacts
from pipeline.pictures.episode import episode_map
from pipeline.pictures.frames import OUTLINE_RGB, outline
from pipeline.pictures.grid import grid_picture
from pipeline.pictures.house import draw_top_down
from pipeline.pictures.show import load_grid
from pipeline.sim.camera import Camera
from pipeline.sim.world import World
from schemas.episode import Episode, Step
from schemas.house import House, HouseRow
from schemas.sample import Sample

FRAME_QUALITY = 85
STYLE = """
body{font:14px/1.4 system-ui,sans-serif;margin:1.2em;color:#222}
table{border-collapse:collapse}td,th{padding:2px 8px;border-bottom:1px solid #ddd;text-align:left}
.frames{display:flex;flex-wrap:wrap;gap:8px}.frame{width:240px}.frame img{width:240px}
.frame p{margin:2px 0;font-size:12px}.seen{color:#a000a0;font-weight:bold}
.sample{border:1px solid #ccc;margin:8px 0;padding:6px}pre{white-space:pre-wrap;margin:4px 0}
.plans{display:flex;flex-wrap:wrap;gap:12px;align-items:flex-start}.plans img{width:460px}
.plans figure{margin:0}
label{margin-right:1em}
"""


@dataclass
class SiteReport:
    houses: int = 0
    episodes: int = 0
    frames: int = 0
    outlined: int = 0  # frames with the target's outline drawn
    rerender_mismatch: int = 0  # re-rendered frames that differ from the stored ones
    samples: int = 0
    bytes: int = 0
    missing_steps: list[str] = field(default_factory=list)


def _page(title: str, body: str, up: str = "") -> str:
    return (f"<!doctype html><html><head><meta charset=utf-8><title>{html.escape(title)}"
            f"</title><style>{STYLE}</style></head><body>{body}</body></html>\n")


def _esc(value: object) -> str:
    return html.escape(str(value))


def _save_png(rgb: np.ndarray, path: Path) -> None:
    """A plan as a 256-colour palette PNG: a quarter of the RGB file's size, as fast."""
    Image.fromarray(rgb).quantize(256, method=Image.Quantize.FASTOCTREE).save(path)


def _save_jpeg(rgb: np.ndarray, path: Path) -> None:
    ok, data = cv2.imencode(".jpg", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR),
                            [cv2.IMWRITE_JPEG_QUALITY, FRAME_QUALITY])
    if not ok:
        raise RuntimeError(f"{path}: OpenCV could not encode the frame")
    path.write_bytes(data.tobytes())


def _decode(step: Step) -> np.ndarray:
    bgr = cv2.imdecode(np.frombuffer(step.image.bytes or b"", np.uint8), cv2.IMREAD_COLOR)
    if bgr is None:
        raise RecordFileError(f"episode {step.episode_id}: step {step.step}'s frame does not "
                              "decode")
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)


# ---------------------------------------------------------------------------------------------
# Reading the dataset, a house at a time


def steps_by_house(artifacts: Artifacts) -> Iterator[tuple[str, dict[str, list[Step]]]]:
    """Each house's steps, per episode in step order, shard by shard (a house's episodes are
    written together by the episodes stage)."""
    current: str | None = None
    group: dict[str, list[Step]] = defaultdict(list)
    for shard in shard_paths(artifacts.episodes / "steps"):
        check_schema(shard, Step)
        for batch in pq.ParquetFile(shard).iter_batches(batch_size=256):
            for row in batch.to_pylist():
                step = Step.model_validate(row)
                if step.house_id != current and current is not None:
                    yield current, group
                    group = defaultdict(list)
                current = step.house_id
                group[step.episode_id].append(step)
    if current is not None:
        yield current, group


def samples_by_episode(artifacts: Artifacts) -> dict[str, list[Sample]]:
    """The instruction samples (without their frame references' bytes), per episode."""
    path = artifacts.instruct_samples_file
    out: dict[str, list[Sample]] = defaultdict(list)
    if path.exists():
        for sample in iter_records(path, Sample):
            out[sample.episode_id].append(sample)
    return out


def kept_samples(artifacts: Artifacts) -> set[str] | None:
    """The sample ids post-processing kept (None when it has not run)."""
    path = artifacts.postprocess_samples_file
    if not path.exists():
        return None
    return set(pq.read_table(path, columns=["sample_id"]).column("sample_id").to_pylist())


# ---------------------------------------------------------------------------------------------
# Pages


def house_page(house: House, episodes: list[Episode]) -> str:
    rows = "".join(
        f"<tr><td><a href='../episodes/{_esc(e.episode_id)}.html'>{_esc(e.episode_id)}</a></td>"
        f"<td>{_esc(e.target_type)}</td><td>{e.n_actions}</td></tr>" for e in episodes)
    body = (f"<p><a href='../index.html'>index</a></p><h1>{_esc(house.house_id)}</h1>"
            f"<p>{_esc(house.scene_type)} ({_esc(house.category)}), split {_esc(house.split)},"
            f" {len(house.rooms)} rooms, {len(house.objects)} objects</p>"
            f"<p>{_esc(house.description)}</p>"
            f"<img id=house-picture src='{_esc(house.house_id)}.png' alt='top-down plan'>"
            f"<h2>Episodes</h2><table><tr><th>episode</th><th>target</th><th>actions</th></tr>"
            f"{rows}</table>")
    return _page(house.house_id, body)


def _sample_html(sample: Sample, kept: set[str] | None) -> str:
    parts = []
    for message in sample.messages:
        text = "".join("[image]" if c.type == "image" else (c.text or "")
                       for c in message.content)
        role = "instruction" if message.role == "user" else "chain of thought and action"
        parts.append(f"<div class={_esc(message.role)}><b>{role}</b><pre>{_esc(text)}</pre>"
                     "</div>")
    note = "" if kept is None else (" (kept by post-processing)" if sample.sample_id in kept
                                    else " (dropped by post-processing)")
    return (f"<div class=sample id='{_esc(sample.sample_id)}'><b>{_esc(sample.sample_id)}</b>: "
            f"step {sample.step}, {_esc(sample.action)}, {_esc(sample.scenario)}{note}"
            f"{''.join(parts)}</div>")


def episode_page(episode: Episode, steps: list[Step], samples: list[Sample],
                 kept: set[str] | None, mismatched: set[int]) -> str:
    ep = episode
    frames = []
    for step in steps:
        seen = " <span class=seen>target visible</span>" if step.target_visible else ""
        note = " (re-rendered frame differs; outline may be off)" if step.step in mismatched \
            else ""
        frames.append(
            f"<div class=frame><img src='{_esc(ep.episode_id)}/{step.step:03d}.jpg' "
            f"alt='step {step.step}'><p>step {step.step}: <b>{_esc(step.action)}</b>"
            f"{'' if step.action_success else ' (blocked)'}{seen}{note}<br>"
            f"({step.x:g}, {step.z:g}) facing {step.rotation}</p></div>")
    sample_html = "".join(_sample_html(s, kept) for s in samples) or "<p>no samples</p>"
    body = (
        f"<p><a href='../index.html'>index</a> | <a href='../houses/{_esc(ep.house_id)}.html'>"
        f"house {_esc(ep.house_id)}</a></p><h1>{_esc(ep.episode_id)}</h1>"
        f"<p>find <b>{_esc(ep.target_type)}</b> ({_esc(ep.target_object_id)}) in a "
        f"{_esc(ep.scene_type)}, split {_esc(ep.split)}: {ep.n_actions} actions, shortest path "
        f"{ep.shortest_path_length_m:g} m. Start ({ep.start.x:g}, {ep.start.z:g}) facing "
        f"{ep.start.rotation}, goal ({ep.goal.x:g}, {ep.goal.z:g}) facing {ep.goal.rotation}."
        f"</p><div class=plans><figure><img id=plan src='{_esc(ep.episode_id)}/map.png' "
        f"alt='plan and path'><figcaption>the path on the reachable grid: start blue, goal "
        f"magenta, target red</figcaption></figure><figure><img id=house-picture "
        f"src='../houses/{_esc(ep.house_id)}.png' alt='house'><figcaption>the house"
        f"</figcaption></figure></div>"
        f"<h2>Frames</h2><p>the frame the agent saw before each action, the target outlined in "
        f"magenta where it is in view</p><div class=frames id=frames>{''.join(frames)}</div>"
        f"<h2>Samples</h2><div id=samples>{sample_html}</div>")
    return _page(ep.episode_id, body)


INDEX_SCRIPT = """
const I = window.DIVSCENE_INDEX;
function fill(id, values){const s=document.getElementById(id);
  for(const v of values){const o=document.createElement('option');o.value=v;o.textContent=v;
  s.appendChild(o);}}
fill('split', I.splits); fill('scene', I.scene_types);
function cell(tr, text, href){const td=document.createElement('td');
  if(href){const a=document.createElement('a');a.href=href;a.textContent=text;td.appendChild(a);}
  else td.textContent=text; tr.appendChild(td);}
function render(){
  const sp=document.getElementById('split').value, sc=document.getElementById('scene').value;
  const tg=document.getElementById('target').value.trim().toLowerCase();
  const ok=r=>(!sp||r.split===sp)&&(!sc||r.scene_type===sc);
  const eps=I.episodes.filter(e=>ok(e)&&(!tg||e.target.toLowerCase().includes(tg)));
  const hs=new Set(eps.map(e=>e.house_id));
  const houses=I.houses.filter(h=>ok(h)&&(!tg||hs.has(h.house_id)));
  const et=document.getElementById('episodes-body'); et.replaceChildren();
  for(const e of eps){const tr=document.createElement('tr');
    cell(tr,e.episode_id,'episodes/'+e.episode_id+'.html');cell(tr,e.target);
    cell(tr,e.scene_type);cell(tr,e.split);cell(tr,String(e.n_actions));
    cell(tr,String(e.samples));et.appendChild(tr);}
  const ht=document.getElementById('houses-body'); ht.replaceChildren();
  for(const h of houses){const tr=document.createElement('tr');
    cell(tr,h.house_id,'houses/'+h.house_id+'.html');cell(tr,h.scene_type);cell(tr,h.split);
    cell(tr,String(h.rooms));cell(tr,String(h.episodes));ht.appendChild(tr);}
  document.getElementById('count').textContent=eps.length+' of '+I.episodes.length+
    ' episodes, '+houses.length+' of '+I.houses.length+' houses';}
for(const id of ['split','scene']){document.getElementById(id).addEventListener('change', render);}
document.getElementById('target').addEventListener('input', render);
render();
"""


def index_page(index: dict) -> str:
    data = json.dumps(index, sort_keys=True, separators=(",", ":")).replace("</", "<\\/")
    body = (
        "<h1>divscene dataset</h1>"
        "<p><label>split <select id=split><option value=''>all</option></select></label>"
        "<label>scene type <select id=scene><option value=''>all</option></select></label>"
        "<label>target <input id=target placeholder='e.g. lamp'></label>"
        "<span id=count></span></p>"
        "<h2>Episodes</h2><table><thead><tr><th>episode</th><th>target</th><th>scene type</th>"
        "<th>split</th><th>actions</th><th>samples</th></tr></thead>"
        "<tbody id=episodes-body></tbody></table>"
        "<h2>Houses</h2><table><thead><tr><th>house</th><th>scene type</th><th>split</th>"
        "<th>rooms</th><th>episodes</th></tr></thead><tbody id=houses-body></tbody></table>"
        f"<script>window.DIVSCENE_INDEX={data};</script><script>{INDEX_SCRIPT}</script>")
    return _page("divscene dataset", body)


# ---------------------------------------------------------------------------------------------
# The whole site


def _houses(artifacts: Artifacts) -> dict[str, House]:
    return {row.house_id: row.house() for row in iter_records(artifacts.houses_file,
                                                               HouseRow)}


def outlined_frames(world: World, camera: Camera, episode: Episode, steps: list[Step]
                    ) -> Iterator[tuple[Step, np.ndarray, bool | None]]:
    """(step, the stored frame with the target outlined, whether the re-render matched; None
    when the target was out of range and nothing was re-rendered)."""
    body = world.object_to_body[episode.target_object_id]
    for step in steps:
        rgb = _decode(step)
        if not step.target_pixels:
            yield step, rgb, None
            continue
        frame = camera.render(step, with_segmentation=True)
        picture = rgb.copy()
        picture[outline(frame.segmentation == body)] = OUTLINE_RGB
        yield step, picture, bool(np.array_equal(frame.rgb, rgb))


def _write_episode(out: Path, world: World, camera: Camera, house: House, grid: ReachableGrid,
                   base: np.ndarray, episode: Episode, steps: list[Step],
                   samples: list[Sample], kept: set[str] | None, report: SiteReport) -> None:
    folder = out / "episodes" / episode.episode_id
    folder.mkdir(parents=True, exist_ok=True)
    _save_png(episode_map(house, grid, episode, base), folder / "map.png")
    mismatched = set()
    for step, picture, same in outlined_frames(world, camera, episode, steps):
        _save_jpeg(picture, folder / f"{step.step:03d}.jpg")
        report.frames += 1
        if same is not None:
            report.outlined += 1
            if not same:
                mismatched.add(step.step)
    report.rerender_mismatch += len(mismatched)
    report.samples += len(samples)
    (out / "episodes" / f"{episode.episode_id}.html").write_text(
        episode_page(episode, steps, samples, kept, mismatched))


def write_site(artifacts: Artifacts, dest: Path, sim: SimParams) -> SiteReport:
    """The whole site in DEST, written into a temporary folder and renamed (a failed run leaves
    the last good site)."""
    episodes_path = artifacts.episodes_file
    if not episodes_path.exists():
        raise RecordFileError(f"{episodes_path}: missing (run the episodes stage first)")
    episodes = list(iter_records(episodes_path, Episode))
    by_house: dict[str, list[Episode]] = defaultdict(list)
    for ep in episodes:
        by_house[ep.house_id].append(ep)
    houses = _houses(artifacts)
    samples = samples_by_episode(artifacts)
    kept = kept_samples(artifacts)
    report = SiteReport()
    with atomic_dir(Path(dest)) as out:
        (out / "houses").mkdir()
        (out / "episodes").mkdir()
        for house in houses.values():
            _save_png(draw_top_down(house), out / "houses" / f"{house.house_id}.png")
            (out / "houses" / f"{house.house_id}.html").write_text(
                house_page(house, by_house.get(house.house_id, [])))
            report.houses += 1
        seen: set[str] = set()
        for house_id, steps in steps_by_house(artifacts):
            _write_house_episodes(out, artifacts, sim, houses[house_id], by_house[house_id],
                                  steps, samples, kept, report)
            seen.add(house_id)
        report.missing_steps = sorted(e.episode_id for e in episodes if e.house_id not in seen)
        if report.missing_steps:
            raise RecordFileError(f"{artifacts.episodes / 'steps'}: no steps for episode "
                                  f"{report.missing_steps[0]} "
                                  f"({len(report.missing_steps)} episodes)")
        (out / "index.html").write_text(index_page(site_index(houses, episodes, samples)))
    report.episodes = len(episodes)
    report.bytes = sum(p.stat().st_size for p in Path(dest).rglob("*") if p.is_file())
    return report


def _write_house_episodes(out: Path, artifacts: Artifacts, sim: SimParams, house: House,
                          episodes: list[Episode], steps: dict[str, list[Step]],
                          samples: dict[str, list[Sample]], kept: set[str] | None,
                          report: SiteReport) -> None:
    grid = ReachableGrid.from_record(load_grid(house.house_id, artifacts))
    base = grid_picture(house, grid)
    with World(house, sim, assets=artifacts.run_assets(sim)) as world:
        camera = Camera(world)
        for episode in episodes:
            ep_steps = sorted(steps.get(episode.episode_id, []), key=lambda s: s.step)
            if len(ep_steps) != episode.n_actions:
                raise RecordFileError(f"{artifacts.episodes / 'steps'}: episode "
                                      f"{episode.episode_id} has {len(ep_steps)} steps, "
                                      f"expected {episode.n_actions}")
            _write_episode(out, world, camera, house, grid, base, episode, ep_steps,
                           sorted(samples.get(episode.episode_id, []), key=lambda s: s.step),
                           kept, report)


def site_index(houses: dict[str, House], episodes: list[Episode],
               samples: dict[str, list[Sample]]) -> dict:
    counts: dict[str, int] = defaultdict(int)
    for ep in episodes:
        counts[ep.house_id] += 1
    return {
        "splits": sorted({h.split for h in houses.values()}),
        "scene_types": sorted({h.scene_type for h in houses.values()}),
        "houses": [{"house_id": h.house_id, "scene_type": h.scene_type, "split": h.split,
                    "rooms": len(h.rooms), "episodes": counts[h.house_id]}
                   for h in houses.values()],
        "episodes": [{"episode_id": e.episode_id, "house_id": e.house_id,
                      "scene_type": e.scene_type, "split": e.split, "target": e.target_type,
                      "n_actions": e.n_actions, "samples": len(samples.get(e.episode_id, []))}
                     for e in episodes],
    }

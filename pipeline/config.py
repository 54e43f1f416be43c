"""params.yaml as a typed model: a wrong type, an unknown key or a value out of range stops the
run before any work, with one line that names the key.

params.yaml is the one source of defaults: every field's default below is `_d("<its key>")`,
its value in the repository's params.yaml (tests/runtime/test_params_defaults.py holds that no field
spells a value of its own), so a key a partial params file leaves out takes params.yaml's
value. The three LLM sections share one model, LLMParams, each with its own section's
defaults."""

from __future__ import annotations

import copy
import math
import re
from pathlib import Path
from typing import Any, Literal, get_args
from urllib.parse import unquote, urlsplit

import yaml
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    ValidationInfo,
    field_validator,
    model_validator,
)
from pydantic_core import PydanticUndefined

from pipeline.registry import (
    AGENT_NAMES,
    EXECUTION_BACKEND_NAMES,
    LLM_BACKEND_NAMES,
    RENDERER_NAMES,
    renderer,
)

REPO_ROOT = Path(__file__).resolve().parent.parent
ARTIFACTS_PREFIX = "artifacts/"  # a params path starting so lies under the run's artifacts root
DEFAULT_PARAMS = REPO_ROOT / "params.yaml"


class ParamsError(ValueError):
    """params.yaml is missing, unreadable or invalid; the message names the key."""


def _read_defaults(path: Path) -> dict:
    """params.yaml as the repository holds it: the one source of every default below. A file
    that cannot be read gives none (each key is then required, and loading that file names
    what is wrong with it, one line per key)."""
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, yaml.YAMLError):
        return {}
    return data if isinstance(data, dict) else {}


_DEFAULTS = _read_defaults(DEFAULT_PARAMS)


def _d(key: str) -> Any:
    """The default of dotted `key`: params.yaml's value (validated like any value: Section's
    validate_default), or PydanticUndefined, a required key, where params.yaml has none."""
    node: Any = _DEFAULTS
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            return PydanticUndefined
        node = node[part]
    return copy.deepcopy(node)


def _over_defaults(key: str, value: object) -> object:
    """A partial section (`layout.llm: {base_url: ...}`, say) over its own defaults, not over
    another section's that shares its model (the LLM sections share LLMParams)."""
    defaults = _d(key)
    if isinstance(value, dict) and isinstance(defaults, dict):
        return {**defaults, **value}
    return value


class Section(BaseModel):
    # allow_inf_nan: every float param is finite (`.nan`, `.inf` are refused, in lists too)
    # validate_default: the defaults read from params.yaml are checked and converted (a tuple,
    # a float, a nested model) like any value
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, validate_default=True)

    @field_validator("*", mode="before")
    @classmethod
    def _numbers_are_numbers(cls, value: object, info: ValidationInfo) -> object:
        """`n_houses: true` or `seed: "3"` is an error, not a quiet 1 or 3 (YAML gives bools
        and strings as such; pydantic's lax mode would turn them into numbers)."""
        annotation = cls.model_fields[info.field_name].annotation
        kinds = {k for k in (annotation, *get_args(annotation)) if isinstance(k, type)}
        if value is None or kinds - {int, float, bool, type(None)}:
            return value  # not a plain number or flag: pydantic's own rules
        if bool in kinds and not isinstance(value, bool):
            raise ValueError(f"input should be a valid boolean, got {value!r}")
        if kinds & {int, float} and isinstance(value, bool | str):
            kind = "integer" if int in kinds else "number"
            raise ValueError(f"input should be a valid {kind}, got {value!r}")
        return value


class ExecutionParams(Section):
    workers: int = Field(_d("execution.workers"), ge=0, le=256)  # 0: all cores
    backend: Literal[EXECUTION_BACKEND_NAMES] = _d("execution.backend")
    ray_address: str | None = _d("execution.ray_address")


class LLMParams(Section):
    backend: Literal[LLM_BACKEND_NAMES] = _d("describe.llm.backend")
    base_url: str = _d("describe.llm.base_url")
    model: str = _d("describe.llm.model")
    temperature: float = Field(_d("describe.llm.temperature"), ge=0.0, le=2.0)
    max_tokens: int = Field(_d("describe.llm.max_tokens"), ge=16, le=8192)
    api_key_env: str = _d("describe.llm.api_key_env")
    concurrency: int = Field(_d("describe.llm.concurrency"), ge=1, le=256)
    timeout_s: float = Field(_d("describe.llm.timeout_s"), gt=0, le=3600)
    max_retries: int = Field(_d("describe.llm.max_retries"), ge=0, le=50)
    backoff_s: float = Field(_d("describe.llm.backoff_s"), ge=0.0, le=600)
    # answers in a row that give nothing usable (errors, garbage): the run stops with one line
    max_consecutive_failures: int = Field(_d("describe.llm.max_consecutive_failures"), ge=1,
                                          le=100_000)
    cache_dir: str = _d("describe.llm.cache_dir")


class DescribeParams(Section):
    n_houses: int = Field(_d("describe.n_houses"), ge=1, le=1_000_000)
    # spare descriptions for houses the layout stage cannot make valid (a share of n_houses)
    spare_fraction: float = Field(_d("describe.spare_fraction"), ge=0.0, le=1.0)
    rouge_threshold: float = Field(_d("describe.rouge_threshold"), ge=0.0, le=1.0)
    attributes_weights: list[float] = _d("describe.attributes_weights")
    n_exemplars: int = Field(_d("describe.n_exemplars"), ge=0, le=20)
    # 0: 20 x n_houses; the run fails if it is exhausted
    max_candidates: int = Field(_d("describe.max_candidates"), ge=0)
    batch_size: int = Field(_d("describe.batch_size"), ge=1, le=10_000)
    llm: LLMParams = Field(default_factory=LLMParams)

    @field_validator("attributes_weights")
    @classmethod
    def _three_weights(cls, v: list[float]) -> list[float]:
        if len(v) != 3 or any(w < 0 for w in v) or sum(v) <= 0:
            raise ValueError(f"need three non-negative weights for 1/2/3 attributes, got {v}")
        return v


class SplitParams(Section):
    # one test house for each of this many types
    test_scene_types: int = Field(_d("layout.split.test_scene_types"), ge=0, le=81)
    # houses of distinct scene types
    valid_houses: int = Field(_d("layout.split.valid_houses"), ge=0, le=81)


class MatchParams(Section):
    """Library models in place of procedural shapes (pipeline/layout/matching.py)."""

    enabled: bool = _d("layout.match.enabled")  # false: every object keeps its procedural mesh
    # a model scoring less is not used
    threshold: float = Field(_d("layout.match.threshold"), ge=0.0, le=1.0)
    # proportions change at most this much
    max_stretch: float = Field(_d("layout.match.max_stretch"), ge=1.0, le=4.0)
    # doors and windows get the libraries' door frames and windows
    openings: bool = _d("layout.match.openings")
    # the share of the types without a library model a room leaves out (holders stay); the
    # rest of the draw prefers the types with one (0: no preference)
    prefer_library: float = Field(_d("layout.match.prefer_library"), ge=0.0, le=1.0)
    # with the preference on, a small type (on surfaces) a model draws takes up to this many
    # times its catalogue maximum copies, within the room's budgets
    library_copies: float = Field(_d("layout.match.library_copies"), ge=1.0, le=10.0)
    # but never more than this many copies of one type in a room (the catalogue's largest
    # quantity): no office of 96 mugs
    library_max_copies: int = Field(_d("layout.match.library_max_copies"), ge=1)
    # and a holder (a shelf, a table) a model draws up to this many times its catalogue
    # maximum: room for more of the small objects
    holder_copies: float = Field(_d("layout.match.holder_copies"), ge=1.0, le=10.0)
    # and a wall object (a picture, a clock, a mirror) a model draws up to this many times
    wall_copies: float = Field(_d("layout.match.wall_copies"), ge=1.0, le=10.0)
    # and a room raises the counts of the types without one only while the share of its
    # objects a model draws stays at least this
    library_share: float = Field(_d("layout.match.library_share"), ge=0.0, le=1.0)
    # and a type without one (not a holder, not named, not placed around another) starts at
    # one copy rather than its catalogue minimum (false: the minimum)
    unmatched_single: bool = _d("layout.match.unmatched_single")
    # the good matches of a type: every model scoring at least the threshold and this share of
    # the best one's score (1: the best alone); objects wear one of them (matching.py)
    variety: float = Field(_d("layout.match.variety"), gt=0.0, le=1.0)
    # of a type's good matches, how many one display name wears (each name its own subset,
    # spread over the good models); an object wears one of its name's by its seed
    models_per_name: int = Field(_d("layout.match.models_per_name"), ge=1, le=32)
    # the same for a small type (on surfaces): a shelf of one name's cans or books shows more looks
    small_models_per_name: int = Field(_d("layout.match.small_models_per_name"), ge=1, le=32)


class LayoutParams(Section):
    wall_height_m: float = Field(_d("layout.wall_height_m"), ge=2.0, le=4.5)
    wall_thickness_m: float = Field(_d("layout.wall_thickness_m"), gt=0.0, le=0.5)
    min_side_m: float = Field(_d("layout.min_side_m"), ge=2.0, le=8.0)
    max_side_m: float = Field(_d("layout.max_side_m"), ge=3.0, le=20.0)
    mean_rooms: float = Field(_d("layout.mean_rooms"), ge=1.0, le=8.0)
    max_rooms: int = Field(_d("layout.max_rooms"), ge=1, le=12)
    # a medium room; the size knob scales it
    mean_room_m2: float = Field(_d("layout.mean_room_m2"), ge=9.0, le=200.0)
    # of rooms large enough for an L
    l_shape_fraction: float = Field(_d("layout.l_shape_fraction"), ge=0.0, le=1.0)
    objects_per_m2: float = Field(_d("layout.objects_per_m2"), gt=0.0, le=10.0)
    max_floor_coverage: float = Field(_d("layout.max_floor_coverage"), gt=0.0, le=0.8)
    door_clearance_m: float = Field(_d("layout.door_clearance_m"), ge=0.0, le=3.0)
    max_house_attempts: int = Field(_d("layout.max_house_attempts"), ge=1, le=50)
    n_pictures: int = Field(_d("layout.n_pictures"), ge=0, le=10_000)
    match: MatchParams = Field(default_factory=MatchParams)
    split: SplitParams = Field(default_factory=SplitParams)
    # catalogue: the keyword catalogue plans every house; llm: a language model plans the rooms,
    # materials, objects and constraints (pipeline/layout/planner/), the catalogue fills the rest
    planner: Literal["catalogue", "llm"] = _d("layout.planner")
    # the planner's server: a chat model, not the offline sampler (layout.llm's defaults)
    llm: LLMParams = _d("layout.llm")

    @field_validator("llm", mode="before")
    @classmethod
    def _llm_over_its_defaults(cls, v: object) -> object:
        return _over_defaults("layout.llm", v)


class AssetSource(Section):
    """One place models come from (pipeline/assets/sources.py)."""

    kind: Literal["debian", "sh3f", "objathor", "infinigen"]
    package: str | None = None  # debian: the package name
    version: str | None = None  # debian: the exact version apt-get downloads
    sha256: str | None = Field(None, pattern=r"^[0-9a-f]{64}$")  # debian: of the .deb
    path: str | None = None  # sh3f: a folder of .sh3f files; objathor: a version's folder
    max_assets: int = Field(0, ge=0)  # objathor: the first N uids in sorted order; 0: all
    # infinigen (pipeline/assets/factories.py): factories of prompts/assets/infinigen.yaml
    # (empty: all of them), seeds 1..seeds of each (1..seeds_of[name] of those it names), a time
    # limit per model, the bake's size
    factories: list[str] = Field(default_factory=list)
    seeds: int = Field(0, ge=0)
    seeds_of: dict[str, int] = Field(default_factory=dict)
    timeout_s: float = Field(180.0, gt=0.0)
    bake_px: int = Field(256, ge=8, le=4096)

    @model_validator(mode="after")
    def _fields_of_kind(self) -> AssetSource:
        needed = {"debian": ("package", "version", "sha256"), "sh3f": ("path",),
                  "objathor": ("path",), "infinigen": ()}[self.kind]
        missing = [name for name in needed if getattr(self, name) is None]
        if missing:
            raise ValueError(f"a {self.kind} source needs {', '.join(missing)}")
        odd = [f"{k}: {v}" for k, v in self.seeds_of.items() if v < 0]
        if odd:
            raise ValueError(f"seeds_of: {', '.join(odd)}: seeds are 0 or more")
        unasked = sorted(set(self.seeds_of) - set(self.factories)) if self.factories else []
        if unasked:
            raise ValueError(f"seeds_of: {', '.join(unasked)} not in factories")
        return self


class AssetsParams(Section):
    # sources: models from assets.sources; procedural: no library, today's procedural shapes
    library: Literal["sources", "procedural"] = _d("assets.library")
    sources: list[AssetSource] = _d("assets.sources")
    cache_dir: str = _d("assets.cache_dir")  # fetched packages, kept across runs
    # per model, after decimation
    max_triangles: int = Field(_d("assets.max_triangles"), ge=12, le=1_000_000)
    # smaller models get proportionally fewer: max_triangles from this largest side up
    full_budget_side_m: float = Field(_d("assets.full_budget_side_m"), gt=0.0, le=100.0)
    # the fewest a model is given
    min_triangles: int = Field(_d("assets.min_triangles"), ge=12, le=1_000_000)
    # longest side of a model's texture atlas
    texture_px: int = Field(_d("assets.texture_px"), ge=1, le=8192)
    # floor / wall textures
    catalogue_texture_px: int = Field(_d("assets.catalogue_texture_px"), ge=1, le=8192)

    @model_validator(mode="after")
    def _budget_order(self) -> AssetsParams:
        if self.min_triangles > self.max_triangles:
            raise ValueError(f"min_triangles ({self.min_triangles}) exceeds max_triangles "
                             f"({self.max_triangles})")
        return self


class SimParams(Section):
    width: int = Field(_d("sim.width"), ge=16, le=4096)
    height: int = Field(_d("sim.height"), ge=16, le=4096)
    fov_deg: float = Field(_d("sim.fov_deg"), gt=10.0, lt=170.0)
    eye_height_m: float = Field(_d("sim.eye_height_m"), gt=0.2, le=3.0)
    horizon_deg: float = Field(_d("sim.horizon_deg"), ge=-60.0, le=60.0)  # tilted down
    agent_radius_m: float = Field(_d("sim.agent_radius_m"), gt=0.0, le=1.0)
    agent_height_m: float = Field(_d("sim.agent_height_m"), gt=0.2, le=3.0)
    step_m: float = Field(_d("sim.step_m"), gt=0.0, le=2.0)
    visibility_distance_m: float = Field(_d("sim.visibility_distance_m"), gt=0.0, le=20.0)
    min_visible_pixels: int = Field(_d("sim.min_visible_pixels"), ge=1)
    renderer: Literal[RENDERER_NAMES] = _d("sim.renderer")  # bench/bench_renderers.py
    # raster only: textured (textures, sun and ambient light, sky and ground) or flat
    # (TinyRenderer's flat colours on white, as tiny and egl draw)
    shading: Literal["textured", "flat"] = _d("sim.shading")
    # the assets stage's catalogue; `artifacts/...` is under the run's artifacts root
    textures_dir: str | None = _d("sim.textures_dir")
    # the light when a house has no lighting record: towards the sun (house frame, y up)
    sun_direction: tuple[float, float, float] = _d("sim.sun_direction")
    light_ambient: float = Field(_d("sim.light_ambient"), ge=0.0, le=2.0)
    light_sun: float = Field(_d("sim.light_sun"), ge=0.0, le=2.0)

    @property
    def draws_textures(self) -> bool:
        """Whether frames show the floor and wall textures: a renderer that can draw them, and
        `shading: textured`."""
        return renderer(self.renderer).textures and self.shading == "textured"

    @field_validator("textures_dir")
    @classmethod
    def _textures_under_the_root(cls, v: str | None) -> str | None:
        if v is None or v.startswith(ARTIFACTS_PREFIX) or Path(v).is_absolute():
            return v
        raise ValueError(f"must be null, an absolute path or one under {ARTIFACTS_PREFIX} (the "
                         f"run's artifacts root), got {v!r}")

    @field_validator("sun_direction")
    @classmethod
    def _sun_is_a_direction(cls, v: tuple[float, float, float]) -> tuple[float, float, float]:
        if sum(c * c for c in v) <= 0.0:
            raise ValueError(f"needs a non-zero direction, got {list(v)}")
        return v


class GridParams(Section):
    cell_size_m: float = Field(_d("grid.cell_size_m"), gt=0.0, le=2.0)
    min_room_cells: int = Field(_d("grid.min_room_cells"), ge=0)
    # objects no taller are walked over (rugs)
    step_over_m: float = Field(_d("grid.step_over_m"), ge=0.0, le=0.5)
    n_pictures: int = Field(_d("grid.n_pictures"), ge=0, le=10_000)


class EpisodesParams(Section):
    per_train_house: int = Field(_d("episodes.per_train_house"), ge=0, le=1000)
    per_eval_house: int = Field(_d("episodes.per_eval_house"), ge=0, le=1000)
    target_min_height_m: float = Field(_d("episodes.target_min_height_m"), ge=0.0)
    target_max_height_m: float = Field(_d("episodes.target_max_height_m"), gt=0.0)
    min_steps: int = Field(_d("episodes.min_steps"), ge=1)
    max_steps: int = Field(_d("episodes.max_steps"), ge=1)
    max_retries: int = Field(_d("episodes.max_retries"), ge=0, le=100)
    # a start farther than sim.visibility_distance_m from every object of the target's class
    start_beyond_class_range: bool = _d("episodes.start_beyond_class_range")
    goal_candidates: int = Field(_d("episodes.goal_candidates"), ge=1, le=200)
    # the houses, in order, draw their targets in this many waves, each wave's strata weights
    # fitted to what the houses before it gave (pipeline/episodes/strata_plan.py)
    strata_waves: int = Field(_d("episodes.strata_waves"), ge=1, le=1000)
    # the least target area a Done frame shows
    min_target_pixels: int = Field(_d("episodes.min_target_pixels"), ge=1)
    # the least share of the target's whole silhouette (alone, unoccluded, uncut) it shows
    min_target_share: float = Field(_d("episodes.min_target_share"), ge=0.0, le=1.0)
    # a Done frame must show the target wholly inside it
    whole_target_in_frame: bool = _d("episodes.whole_target_in_frame")
    # ... and so must a target whose box's largest side is under this (m)
    whole_in_frame_under_m: float = Field(_d("episodes.whole_in_frame_under_m"), ge=0.0)
    # ... and so must a wall object
    whole_in_frame_on_walls: bool = _d("episodes.whole_in_frame_on_walls")
    # the least height and width (pixels) of the target's silhouette in a Done frame
    min_target_side_px: int = Field(_d("episodes.min_target_side_px"), ge=0)
    # goal cells see at least this share of the target's widest side (sight.face_share)
    min_face_share: float = Field(_d("episodes.min_face_share"), ge=0.0, le=1.5)
    # a target whose box's top is above this (m) shows its top in a Done frame
    top_in_frame_above_m: float = Field(_d("episodes.top_in_frame_above_m"), ge=0.0)
    # the least share of the target's outline a Done frame shows standing out from what lies
    # round it (sight.outline_contrast)
    min_target_contrast: float = Field(_d("episodes.min_target_contrast"), ge=0.0, le=1.0)
    # a Done frame in which the target's pixels' mean CIELab lightness is under this shows
    # at least dark_target_min_pixels of them
    dark_target_lightness: float = Field(_d("episodes.dark_target_lightness"), ge=0.0, le=100.0)
    dark_target_min_pixels: int = Field(_d("episodes.dark_target_min_pixels"), ge=0)
    # of the Done views with the target wholly inside the frame, those with its silhouette
    # this many pixels clear of every edge are preferred
    edge_clearance_px: int = Field(_d("episodes.edge_clearance_px"), ge=1, le=100)
    # a target that must be wholly inside the frame is used only from a view that clear
    edge_clearance_required: bool = _d("episodes.edge_clearance_required")
    # with a library: targets only among objects drawn with a model (not procedural stand-ins)
    targets_with_model_only: bool = _d("episodes.targets_with_model_only")
    # no target among objects whose model does not read as their name
    # (prompts/episodes/unrecognisable_targets.yaml)
    exclude_unrecognisable_models: bool = _d("episodes.exclude_unrecognisable_models")
    # with Done (the DivScene release: 20)
    max_actions: int = Field(_d("episodes.max_actions"), ge=2, le=10_000)
    image_format: Literal["png", "jpeg"] = _d("episodes.image_format")
    jpeg_quality: int = Field(_d("episodes.jpeg_quality"), ge=1, le=100)
    n_pictures: int = Field(_d("episodes.n_pictures"), ge=0, le=10_000)
    # the steps files (publish's steps config is these files): row groups of whole houses of up
    # to this many rows, shards of at most this size
    steps_rows_per_group: int = Field(_d("episodes.steps_rows_per_group"), ge=1, le=100_000)
    steps_shard_size_mb: float = Field(_d("episodes.steps_shard_size_mb"), gt=0.0, le=100_000)


class InstructParams(Section):
    history_steps: int = Field(_d("instruct.history_steps"), ge=1, le=64)
    history_images: int = Field(_d("instruct.history_images"), ge=0, le=64)
    variant: Literal["cot", "no_cot", "gold_diff", "diff_equation"] = _d("instruct.variant")


class PostprocessParams(Section):
    moveahead_keep: float = Field(_d("postprocess.moveahead_keep"), ge=0.0, le=1.0)


class PublishParams(Section):
    shard_size_mb: float = Field(_d("publish.shard_size_mb"), gt=0.0, le=100_000)
    image_rows_per_group: int = Field(_d("publish.image_rows_per_group"), ge=1, le=100_000)
    rows_per_group: int = Field(_d("publish.rows_per_group"), ge=1, le=10_000_000)
    # the licence of what the pipeline generates and of its code (a Hub licence identifier);
    # the card lists it with the licences of the library models and textures the frames show
    license: str = Field(_d("publish.license"), pattern=r"^[a-z0-9][a-z0-9.\-]*$")
    # this project's home page, linked from the card; None: the card names it without a link
    project_url: str | None = Field(_d("publish.project_url"), pattern=r"^https?://[^\s@]+$")


class EvalParams(Section):
    # decisions per episode, Done included
    max_steps: int = Field(_d("eval.max_steps"), ge=1, le=10_000)
    # the agents the `eval` stage runs (the CLI runs any of them)
    agents: list[Literal[AGENT_NAMES]] = _d("eval.agents")
    require_done: bool = _d("eval.require_done")  # success also needs the agent to have said Done
    # in a row, then the episode ends
    unparsable_limit: int = Field(_d("eval.unparsable_limit"), ge=1, le=10_000)
    llm: LLMParams = _d("eval.llm")  # the openai agent's server (eval.llm's defaults)

    @field_validator("llm", mode="before")
    @classmethod
    def _llm_over_its_defaults(cls, v: object) -> object:
        return _over_defaults("eval.llm", v)


class Params(Section):
    seed: int = Field(_d("seed"), ge=0, le=2**63 - 1)
    execution: ExecutionParams = Field(default_factory=ExecutionParams)
    describe: DescribeParams = Field(default_factory=DescribeParams)
    assets: AssetsParams = Field(default_factory=AssetsParams)
    layout: LayoutParams = Field(default_factory=LayoutParams)
    sim: SimParams = Field(default_factory=SimParams)
    grid: GridParams = Field(default_factory=GridParams)
    episodes: EpisodesParams = Field(default_factory=EpisodesParams)
    instruct: InstructParams = Field(default_factory=InstructParams)
    postprocess: PostprocessParams = Field(default_factory=PostprocessParams)
    publish: PublishParams = Field(default_factory=PublishParams)
    eval: EvalParams = Field(default_factory=EvalParams)


def _describe_error(err: dict) -> str:
    key = ".".join(str(p) for p in err["loc"])
    kind = err["type"]
    got = err.get("input")
    if kind == "extra_forbidden":
        return f"{key}: unknown key"
    if kind == "missing":
        return f"{key}: required key is missing"
    if kind in ("greater_than_equal", "less_than_equal", "greater_than", "less_than"):
        lo = _first_bound(key, ("ge", "gt"))
        hi = _first_bound(key, ("le", "lt"))
        if lo is not None and hi is not None:
            return f"{key}: must be between {lo:g} and {hi:g}, got {got}"
        return f"{key}: {err['msg'].lower()}, got {got}"
    msg = err["msg"]
    if msg.startswith("Value error, "):
        return f"{key}: {msg[len('Value error, ') :]}"
    return f"{key}: {msg[0].lower() + msg[1:]}, got {got!r}"


def _first_bound(key: str, names: tuple[str, ...]) -> float | None:
    for name in names:
        value = _bound(key, name)
        if value is not None:
            return value
    return None


def _bound(key: str, which: str) -> float | None:
    """The ge/le/gt/lt bound declared on the field at dotted `key`, if any."""
    model: type[BaseModel] = Params
    parts = key.split(".")
    for part in parts[:-1]:
        info = model.model_fields.get(part)
        if info is None or not isinstance(info.annotation, type):
            return None
        model = info.annotation
    info = model.model_fields.get(parts[-1])
    if info is None:
        return None
    for meta in info.metadata:
        value = getattr(meta, which, None)
        if value is not None:
            return value
    return None


def _not_above(low_key: str, low: float, high_key: str, high: float) -> str | None:
    if low > high:
        return f"{low_key}: must not exceed {high_key} ({high:g}), got {low:g}"
    return None


# What a secret looks like inside a URL's path, query or fragment: an OpenAI-style key, a
# bearer token, or a parameter named like one (api_key=, key=, token=, secret=, password=...).
_SECRET_IN_URL = re.compile(
    r"(sk-[A-Za-z0-9_\-]{8,}|(?:^|[?&;#/])(?:api[_-]?key|apikey|key|token|access[_-]?token"
    r"|auth|authorization|secret|password|passwd|pwd|sig|signature|bearer)=)",
    re.IGNORECASE)


def url_secret_error(key: str, url: str) -> str | None:
    """Why a URL-like param must not be written anywhere as it is (dvc.lock, the card, a DVC
    cache object): user info, or a key-like part in its path, query or fragment. None if clean."""
    parts = urlsplit(url)
    authority = url.split("://", 1)[-1].split("/", 1)[0]  # `user:key@host:port`, any scheme
    if parts.username is not None or parts.password is not None or "@" in authority:
        return f"{key}: must not hold credentials (user:key@); the key comes from the " \
               "environment"
    rest = unquote(f"{parts.path}?{parts.query}#{parts.fragment}")
    if _SECRET_IN_URL.search(rest):
        return f"{key}: must not hold a key or token in its path, query or fragment; the key " \
               "comes from the environment"
    return None


def _url_error(key: str, url: str) -> str | None:
    parts = urlsplit(url)
    if parts.scheme not in ("http", "https") or not parts.hostname:
        return f"{key}: must be an http(s) URL with a host"
    return url_secret_error(key, url)


# The grid holds a few arrays of every cell of a house's bounding box (~100 bytes a cell with
# the points shapely builds): 4 million cells is ~400 MB, the most a worker may take.
MAX_GRID_CELLS = 4_000_000


def _grid_cells_error(p: Params) -> str | None:
    span = p.layout.max_rooms * p.layout.max_side_m  # the widest a house can be, either axis
    per_side = math.ceil(span / p.grid.cell_size_m) + 1
    if per_side * per_side <= MAX_GRID_CELLS:
        return None
    smallest = span / (math.isqrt(MAX_GRID_CELLS) - 1)
    return (f"grid.cell_size_m: {p.grid.cell_size_m:g} m cells give up to {per_side * per_side:,} "
            f"cells a house (layout.max_rooms x layout.max_side_m = {span:g} m a side), more "
            f"than the {MAX_GRID_CELLS:,} a grid may hold in memory; use at least "
            f"{math.ceil(smallest * 1000) / 1000:g}")


def scene_type_count(path: Path = REPO_ROOT / "prompts" / "describe" / "scene_types.yaml") -> int:
    data = yaml.safe_load(path.read_text())
    return sum(len(c["scene_types"]) for c in data["categories"])


def cross_field_errors(p: Params) -> list[str]:
    """The rules that tie one key to another or to the vocabulary, one line each."""
    lay, ep, split = p.layout, p.episodes, p.layout.split
    types = scene_type_count()
    errors = [
        _not_above("layout.min_side_m", lay.min_side_m, "layout.max_side_m", lay.max_side_m),
        _not_above("layout.mean_rooms", lay.mean_rooms, "layout.max_rooms", lay.max_rooms),
        _not_above("episodes.target_min_height_m", ep.target_min_height_m,
                   "episodes.target_max_height_m", ep.target_max_height_m),
        _not_above("episodes.min_steps", ep.min_steps, "episodes.max_steps", ep.max_steps),
        _not_above("sim.eye_height_m", p.sim.eye_height_m, "sim.agent_height_m",
                   p.sim.agent_height_m),
        _not_above("layout.split.test_scene_types", split.test_scene_types,
                   "the scene types in prompts/describe/scene_types.yaml", types),
        _not_above("layout.split.valid_houses", split.valid_houses,
                   "the scene types in prompts/describe/scene_types.yaml", types),
        _url_error("describe.llm.base_url", p.describe.llm.base_url),
        _url_error("eval.llm.base_url", p.eval.llm.base_url),
        _url_error("layout.llm.base_url", p.layout.llm.base_url),
        url_secret_error("execution.ray_address", p.execution.ray_address)
        if p.execution.ray_address else None,
        _grid_cells_error(p),
        *(url_secret_error(f"assets.sources[{i}].path", src.path)
          for i, src in enumerate(p.assets.sources) if src.path and "://" in src.path),
        "layout.llm.backend: the planner needs a chat model (openai), not the offline sampler"
        if p.layout.planner == "llm" and p.layout.llm.backend != "openai" else None,
    ]
    return [e for e in errors if e]


def parse_params(data: object, source: str = "params.yaml") -> Params:
    """Validate params as a whole: every section (execution included), unknown sections, types,
    ranges, then the rules across keys. Raises ParamsError, one line per broken key."""
    if data is None:
        data = {}
    if not isinstance(data, dict):
        raise ParamsError(f"{source}: the top level must be a mapping of sections")
    try:
        params = Params.model_validate(data)
    except ValidationError as exc:
        lines = [_describe_error(e) for e in exc.errors()]
        raise ParamsError("\n".join(lines)) from None
    errors = cross_field_errors(params)
    if errors:
        raise ParamsError("\n".join(errors))
    return params


MAX_PARAMS_BYTES = 1 << 20  # a params file is a few KB; 1 MiB is far beyond any real one
MAX_PARAMS_NODES = 100_000  # YAML nodes after aliases are expanded (params.yaml: ~500)


class _BoundedLoader(yaml.SafeLoader):
    """yaml.SafeLoader that refuses a document whose aliases expand beyond MAX_PARAMS_NODES
    (a "billion laughs" bomb: 1 KB of anchors that expands to gigabytes) or whose mappings
    repeat a key (YAML says keys are unique; PyYAML keeps the last silently). Both are checked
    on the composed node graph, where an alias is a shared node, before anything expands."""

    def get_single_data(self) -> object:
        node = self.get_single_node()
        if node is None:
            return None
        _check_nodes(node)
        return self.construct_document(node)


def _check_nodes(root: yaml.Node) -> None:
    """Expanded size (memoised per shared node) and unique keys; raises yaml.YAMLError, which
    the caller turns into one line naming the file."""
    sizes: dict[int, int] = {}
    active: set[int] = set()

    def size(node: yaml.Node, path: str) -> int:
        if id(node) in sizes:
            return sizes[id(node)]
        if id(node) in active:
            raise yaml.YAMLError(f"{path or 'top level'}: an alias refers to itself")
        active.add(id(node))
        total = 1
        if isinstance(node, yaml.MappingNode):
            _unique_keys(node, path)
            for key, value in node.value:
                total += size(key, path) + size(value, _child(path, key))
        elif isinstance(node, yaml.SequenceNode):
            for i, item in enumerate(node.value):
                total += size(item, f"{path}[{i}]")
        active.discard(id(node))
        if total > MAX_PARAMS_NODES:
            raise yaml.YAMLError(
                f"{path or 'top level'}: expands to more than {MAX_PARAMS_NODES:,} values "
                "through aliases (a YAML bomb?); refused")
        sizes[id(node)] = total
        return total

    size(root, "")


def _child(path: str, key: yaml.Node) -> str:
    name = key.value if isinstance(key, yaml.ScalarNode) else "?"
    return f"{path}.{name}" if path else str(name)


def _unique_keys(node: yaml.MappingNode, path: str) -> None:
    seen: dict[tuple[str, str], int] = {}
    for key, _ in node.value:
        if not isinstance(key, yaml.ScalarNode) or key.value == "<<":
            continue
        ident = (key.tag, key.value)
        line = key.start_mark.line + 1
        if ident in seen:
            raise yaml.YAMLError(f"{_child(path, key)}: duplicate key (lines {seen[ident]} and "
                                 f"{line}); each key may appear once")
        seen[ident] = line


def read_params_data(path: Path | str) -> object:
    """The YAML data of a params file, bounded: at most MAX_PARAMS_BYTES, UTF-8, no duplicate
    keys, aliases expanding to at most MAX_PARAMS_NODES values. ParamsError, one line, else."""
    path = Path(path)
    if not path.exists():
        raise ParamsError(f"{path}: no such params file")
    if path.is_dir():
        raise ParamsError(f"{path}: is a directory, not a params file")
    if not path.is_file():  # a FIFO or a device would block or never end
        raise ParamsError(f"{path}: not a regular file, not a params file")
    try:
        with open(path, "rb") as f:
            raw = f.read(MAX_PARAMS_BYTES + 1)
    except OSError as exc:
        raise ParamsError(f"{path}: cannot read: {exc.strerror or exc}") from None
    if len(raw) > MAX_PARAMS_BYTES:
        raise ParamsError(f"{path}: larger than {MAX_PARAMS_BYTES:,} bytes; not a params file")
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ParamsError(f"{path}: not UTF-8 text (byte 0x{raw[exc.start]:02x} at offset "
                          f"{exc.start})") from None
    try:
        return yaml.load(text, Loader=_BoundedLoader)  # noqa: S506 - a SafeLoader subclass
    except RecursionError:
        raise ParamsError(f"{path}: nested too deeply to be params") from None
    except yaml.YAMLError as exc:
        detail = " ".join(str(exc).replace('in "<unicode string>", ', "").split())
        raise ParamsError(f"{path}: not valid YAML: {detail}") from None


def load_params(path: Path | str = DEFAULT_PARAMS) -> Params:
    path = Path(path)
    return parse_params(read_params_data(path), str(path))

"""params.yaml as a typed model: a wrong type, an unknown key or a value out of range stops the
run before any work, with one line that names the key."""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Literal, get_args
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

REPO_ROOT = Path(__file__).resolve().parent.parent
ARTIFACTS_PREFIX = "artifacts/"  # a params path starting so lies under the run's artifacts root
DEFAULT_PARAMS = REPO_ROOT / "params.yaml"


class ParamsError(ValueError):
    """params.yaml is missing, unreadable or invalid; the message names the key."""


class Section(BaseModel):
    # allow_inf_nan: every float param is finite (`.nan`, `.inf` are refused, in lists too)
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)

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
    workers: int = Field(0, ge=0, le=256)  # 0: all cores
    backend: Literal["local", "ray"] = "local"
    ray_address: str | None = None


class LLMParams(Section):
    backend: Literal["offline", "openai"] = "offline"
    base_url: str = "http://127.0.0.1:8000/v1"
    model: str = "offline-sampler"
    temperature: float = Field(1.4, ge=0.0, le=2.0)
    max_tokens: int = Field(256, ge=16, le=8192)
    api_key_env: str = "OPENAI_API_KEY"
    concurrency: int = Field(4, ge=1, le=256)
    timeout_s: float = Field(60.0, gt=0, le=3600)
    max_retries: int = Field(5, ge=0, le=50)
    backoff_s: float = Field(1.0, ge=0.0, le=600)
    # answers in a row that give nothing usable (errors, garbage): the run stops with one line
    max_consecutive_failures: int = Field(20, ge=1, le=100_000)
    cache_dir: str = ".cache/llm"


class DescribeParams(Section):
    n_houses: int = Field(100, ge=1, le=1_000_000)
    # spare descriptions for houses the layout stage cannot make valid (a share of n_houses)
    spare_fraction: float = Field(0.01, ge=0.0, le=1.0)
    rouge_threshold: float = Field(0.8, ge=0.0, le=1.0)
    attributes_weights: list[float] = Field(default_factory=lambda: [0.4, 0.5, 0.1])
    n_exemplars: int = Field(5, ge=0, le=20)
    max_candidates: int = Field(0, ge=0)  # 0: 20 x n_houses; the run fails if it is exhausted
    batch_size: int = Field(64, ge=1, le=10_000)
    llm: LLMParams = Field(default_factory=LLMParams)

    @field_validator("attributes_weights")
    @classmethod
    def _three_weights(cls, v: list[float]) -> list[float]:
        if len(v) != 3 or any(w < 0 for w in v) or sum(v) <= 0:
            raise ValueError(f"need three non-negative weights for 1/2/3 attributes, got {v}")
        return v


class SplitParams(Section):
    test_scene_types: int = Field(16, ge=0, le=81)  # one test house for each of this many types
    valid_houses: int = Field(8, ge=0, le=81)  # houses of distinct scene types


class MatchParams(Section):
    """Library models in place of procedural shapes (pipeline/layout/matching.py)."""

    enabled: bool = True  # false: every object keeps its procedural mesh
    threshold: float = Field(0.5, ge=0.0, le=1.0)  # a model scoring less is not used
    max_stretch: float = Field(1.5, ge=1.0, le=4.0)  # proportions change at most this much
    openings: bool = True  # doors and windows get the libraries' door frames and windows
    # the share of the types without a library model a room leaves out (holders stay); the
    # rest of the draw prefers the types with one (0: no preference)
    prefer_library: float = Field(0.2, ge=0.0, le=1.0)
    # with the preference on, a small type (on surfaces) a model draws takes up to this many
    # times its catalogue maximum copies, within the room's budgets
    library_copies: float = Field(8.0, ge=1.0, le=10.0)
    # but never more than this many copies of one type in a room (the catalogue's largest
    # quantity): no office of 96 mugs
    library_max_copies: int = Field(30, ge=1)
    # and a holder (a shelf, a table) a model draws up to this many times its catalogue
    # maximum: room for more of the small objects
    holder_copies: float = Field(5.0, ge=1.0, le=10.0)
    # and a room raises the counts of the types without one only while the share of its
    # objects a model draws stays at least this
    library_share: float = Field(0.4, ge=0.0, le=1.0)
    # the good matches of a type: every model scoring at least the threshold and this share of
    # the best one's score (1: the best alone); objects wear one of them (matching.py)
    variety: float = Field(0.75, gt=0.0, le=1.0)
    # of a type's good matches, how many one display name wears (each name its own subset,
    # spread over the good models); an object wears one of its name's by its seed
    models_per_name: int = Field(2, ge=1, le=32)


class LayoutLLMParams(LLMParams):
    """The layout planner's server (layout.planner: llm): a chat model, not the offline
    sampler; its own defaults, so an overlay that sets only base_url keeps them."""

    backend: Literal["offline", "openai"] = "openai"
    model: str = "qwen2.5-7b-instruct"
    temperature: float = Field(0.0, ge=0.0, le=2.0)
    max_tokens: int = Field(1024, ge=16, le=8192)


class LayoutParams(Section):
    wall_height_m: float = Field(2.7, ge=2.0, le=4.5)
    wall_thickness_m: float = Field(0.1, gt=0.0, le=0.5)
    min_side_m: float = Field(3.0, ge=2.0, le=8.0)
    max_side_m: float = Field(8.0, ge=3.0, le=20.0)
    mean_rooms: float = Field(2.35, ge=1.0, le=8.0)
    max_rooms: int = Field(5, ge=1, le=12)
    mean_room_m2: float = Field(30.0, ge=9.0, le=200.0)  # a medium room; the size knob scales it
    l_shape_fraction: float = Field(0.25, ge=0.0, le=1.0)  # of rooms large enough for an L
    objects_per_m2: float = Field(2.2, gt=0.0, le=10.0)
    max_floor_coverage: float = Field(0.4, gt=0.0, le=0.8)
    door_clearance_m: float = Field(1.0, ge=0.0, le=3.0)
    max_house_attempts: int = Field(3, ge=1, le=50)
    n_pictures: int = Field(6, ge=0, le=10_000)
    match: MatchParams = Field(default_factory=MatchParams)
    split: SplitParams = Field(default_factory=SplitParams)
    # catalogue: the keyword catalogue plans every house; llm: a language model plans the rooms,
    # materials, objects and constraints (pipeline/layout/planner/), the catalogue fills the rest
    planner: Literal["catalogue", "llm"] = "catalogue"
    llm: LayoutLLMParams = Field(default_factory=LayoutLLMParams)


class AssetSource(Section):
    """One place models come from (pipeline/assets/sources.py)."""

    kind: Literal["debian", "sh3f", "objathor", "infinigen"]
    package: str | None = None  # debian: the package name
    version: str | None = None  # debian: the exact version apt-get downloads
    sha256: str | None = Field(None, pattern=r"^[0-9a-f]{64}$")  # debian: of the .deb
    path: str | None = None  # sh3f: a folder of .sh3f files; objathor: a version's folder
    max_assets: int = Field(0, ge=0)  # objathor: the first N uids in sorted order; 0: all
    # infinigen (pipeline/assets/factories.py): factories of prompts/assets/infinigen.yaml
    # (empty: all of them), seeds 1..seeds of each, a time limit per model, the bake's size
    factories: list[str] = Field(default_factory=list)
    seeds: int = Field(0, ge=0)
    timeout_s: float = Field(180.0, gt=0.0)
    bake_px: int = Field(256, ge=8, le=4096)

    @model_validator(mode="after")
    def _fields_of_kind(self) -> AssetSource:
        needed = {"debian": ("package", "version", "sha256"), "sh3f": ("path",),
                  "objathor": ("path",), "infinigen": ()}[self.kind]
        missing = [name for name in needed if getattr(self, name) is None]
        if missing:
            raise ValueError(f"a {self.kind} source needs {', '.join(missing)}")
        return self


def _default_asset_sources() -> list[AssetSource]:
    return [
        AssetSource(kind="debian", package="sweethome3d-furniture", version="1.8-1",
                    sha256="3ccb90c63f9525e887a767b9cd5c8b6933b8b6b2973a615a5359ee68a2118668"),
        AssetSource(kind="debian", package="sweethome3d", version="7.0.2+dfsg-3",
                    sha256="54bce4394ae763da1ffccff8f025565ce7161dc6934371e07480034ef155c411"),
        AssetSource(kind="infinigen", factories=list(DEFAULT_FACTORIES), seeds=4),
    ]


DEFAULT_FACTORIES = (
    "BottleFactory", "BowlFactory", "CanFactory", "CupFactory", "FoodBagFactory",
    "FoodBoxFactory", "JarFactory", "PanFactory", "PlateFactory", "PotFactory",
    "WineglassFactory", "ChairFactory", "BarChairFactory", "SofaFactory", "ArmChairFactory",
    "PillowFactory", "TableDiningFactory", "CoffeeTableFactory", "SideTableFactory",
    "SimpleBookcaseFactory", "LargeShelfFactory", "SingleCabinetFactory",
    "SimpleDeskFactory", "DeskLampFactory", "FloorLampFactory",
    "BeverageFridgeFactory", "DishwasherFactory", "OvenFactory",
    "TVFactory", "ToiletFactory", "BathroomSinkFactory", "BathtubFactory", "VaseFactory",
    "BookStackFactory", "WallArtFactory", "MirrorFactory", "SnakePlantFactory",
    "SpiderPlantFactory")


class AssetsParams(Section):
    # sources: models from assets.sources; procedural: no library, today's procedural shapes
    library: Literal["sources", "procedural"] = "sources"
    sources: list[AssetSource] = Field(default_factory=_default_asset_sources)
    cache_dir: str = ".cache/assets"  # fetched packages, kept across runs
    max_triangles: int = Field(2000, ge=12, le=1_000_000)  # per model, after decimation
    # smaller models get proportionally fewer: max_triangles from this largest side up
    full_budget_side_m: float = Field(1.5, gt=0.0, le=100.0)
    min_triangles: int = Field(200, ge=12, le=1_000_000)  # the fewest a model is given
    texture_px: int = Field(256, ge=1, le=8192)  # longest side of a model's texture atlas
    catalogue_texture_px: int = Field(512, ge=1, le=8192)  # floor / wall textures

    @model_validator(mode="after")
    def _budget_order(self) -> AssetsParams:
        if self.min_triangles > self.max_triangles:
            raise ValueError(f"min_triangles ({self.min_triangles}) exceeds max_triangles "
                             f"({self.max_triangles})")
        return self


class SimParams(Section):
    width: int = Field(300, ge=16, le=4096)
    height: int = Field(300, ge=16, le=4096)
    fov_deg: float = Field(90.0, gt=10.0, lt=170.0)
    eye_height_m: float = Field(1.5, gt=0.2, le=3.0)
    horizon_deg: float = Field(30.0, ge=-60.0, le=60.0)  # tilted down
    agent_radius_m: float = Field(0.2, gt=0.0, le=1.0)
    agent_height_m: float = Field(1.8, gt=0.2, le=3.0)
    step_m: float = Field(0.25, gt=0.0, le=2.0)
    visibility_distance_m: float = Field(1.5, gt=0.0, le=20.0)
    min_visible_pixels: int = Field(10, ge=1)
    renderer: Literal["tiny", "egl", "raster"] = "raster"  # bench/bench_renderers.py
    # raster only: textured (textures, sun and ambient light, sky and ground) or flat
    # (TinyRenderer's flat colours on white, as tiny and egl draw)
    shading: Literal["textured", "flat"] = "textured"
    # the assets stage's catalogue; `artifacts/...` is under the run's artifacts root
    textures_dir: str | None = "artifacts/assets/textures"
    # the light when a house has no lighting record: towards the sun (house frame, y up)
    sun_direction: tuple[float, float, float] = (0.36, 0.8, 0.48)
    light_ambient: float = Field(0.55, ge=0.0, le=2.0)
    light_sun: float = Field(0.5, ge=0.0, le=2.0)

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
    cell_size_m: float = Field(0.25, gt=0.0, le=2.0)
    min_room_cells: int = Field(5, ge=0)
    step_over_m: float = Field(0.05, ge=0.0, le=0.5)  # objects no taller are walked over (rugs)
    n_pictures: int = Field(6, ge=0, le=10_000)


class EpisodesParams(Section):
    per_train_house: int = Field(5, ge=0, le=1000)
    per_eval_house: int = Field(4, ge=0, le=1000)
    target_min_height_m: float = Field(0.3, ge=0.0)
    target_max_height_m: float = Field(2.0, gt=0.0)
    min_steps: int = Field(5, ge=1)
    max_steps: int = Field(12, ge=1)
    max_retries: int = Field(5, ge=0, le=100)
    goal_candidates: int = Field(30, ge=1, le=200)
    min_target_pixels: int = Field(450, ge=1)  # the least target area a Done frame shows
    # the least share of the target's whole silhouette (alone, unoccluded, uncut) it shows
    min_target_share: float = Field(0.6, ge=0.0, le=1.0)
    whole_target_in_frame: bool = False  # a Done frame must show the target wholly inside it
    # with a library: targets only among objects drawn with a model (not procedural stand-ins)
    targets_with_model_only: bool = True
    max_actions: int = Field(20, ge=2, le=10_000)  # with Done (the DivScene release: 20)
    image_format: Literal["png", "jpeg"] = "png"
    jpeg_quality: int = Field(90, ge=1, le=100)
    n_pictures: int = Field(6, ge=0, le=10_000)


class InstructParams(Section):
    history_steps: int = Field(8, ge=1, le=64)
    history_images: int = Field(4, ge=0, le=64)
    variant: Literal["cot", "no_cot", "gold_diff", "diff_equation"] = "cot"


class PostprocessParams(Section):
    moveahead_keep: float = Field(0.25, ge=0.0, le=1.0)


class PublishParams(Section):
    shard_size_mb: float = Field(256.0, gt=0.0, le=100_000)
    image_rows_per_group: int = Field(100, ge=1, le=100_000)
    rows_per_group: int = Field(10_000, ge=1, le=10_000_000)
    # the licence of what the pipeline generates and of its code (a Hub licence identifier);
    # the card lists it with the licences of the library models and textures the frames show
    license: str = Field("mit", pattern=r"^[a-z0-9][a-z0-9.\-]*$")
    # this project's home page, linked from the card; None: the card names it without a link
    project_url: str | None = Field(None, pattern=r"^https?://[^\s@]+$")


class EvalLLMParams(LLMParams):
    """The openai eval agent's server: its own defaults, so a partial `eval.llm` section (only
    base_url, say) keeps them instead of falling back to the offline sampler at 1.4."""

    backend: Literal["offline", "openai"] = "openai"
    model: str = "gpt-4o"
    temperature: float = Field(0.0, ge=0.0, le=2.0)
    max_tokens: int = Field(512, ge=16, le=8192)


class EvalParams(Section):
    max_steps: int = Field(200, ge=1, le=10_000)  # decisions per episode, Done included
    # the agents the `eval` stage runs (the CLI runs any of them)
    agents: list[Literal["oracle", "random", "forward", "openai"]] = Field(
        default_factory=lambda: ["oracle", "random"])
    require_done: bool = False  # success also needs the agent to have said Done
    unparsable_limit: int = Field(3, ge=1, le=10_000)  # in a row, then the episode ends
    llm: EvalLLMParams = Field(default_factory=EvalLLMParams)  # the openai agent's server


class Params(Section):
    seed: int = Field(0, ge=0, le=2**63 - 1)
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

"""The assets stage: catalogue parsing, model conversion (size, axes, origin, budget, colours),
the stage's outputs and rejections, licences and credits, the package cache and its errors,
and the real Sweet Home 3D libraries."""

from __future__ import annotations

import gzip
import io
import json
import pickle
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
import trimesh
from PIL import Image

from pipeline.assets import sources as sources_mod
from pipeline.assets.catalogue import licence_id, parse_catalogue, placement_of
from pipeline.assets.convert import (
    TargetBox,
    TriangleBudget,
    convert,
    glb_bytes,
    load_obj_from_zip,
)
from pipeline.assets.sources import SourceError, fetch_deb
from pipeline.config import AssetSource
from pipeline.io import sha256_file
from pipeline.parquet import read_records
from pipeline.paths import Artifacts
from pipeline.scene.assets import credits, credits_markdown, load_index, load_model
from schemas.rejection import Rejection
from stages.assets import run
from stages.common import StageError
from tests.support.tiny import make_params

# A raw box 2 x 4 x 1 (x, y, z) in arbitrary units, z up as many exporters write it: the top
# face (raw +y end, y=4) is made of metal, the rest of textured wood.
BOX_OBJ = """mtllib box.mtl
v 10 0 0
v 12 0 0
v 12 4 0
v 10 4 0
v 10 0 1
v 12 0 1
v 12 4 1
v 10 4 1
vt 0 0
vt 1 0
vt 1 1
vt 0 1
usemtl wood
f 1/1 2/2 6/3 5/4
f 1/1 5/2 8/3 4/4
f 2/1 3/2 7/3 6/4
f 1/1 4/2 3/3 2/4
f 5/1 6/2 7/3 8/4
usemtl metal
f 4/1 8/2 7/3 3/4
"""
BOX_MTL = """newmtl wood
Kd 1 1 1
map_Kd wood.png
newmtl metal
Kd 1 0 0
"""
FLAT_OBJ = "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"  # all on one line: no area


def _png() -> bytes:
    image = Image.new("RGB", (4, 4), (30, 160, 40))
    buf = io.BytesIO()
    image.save(buf, format="PNG")
    return buf.getvalue()


def _properties(licence: str, models: list[dict[str, str]]) -> bytes:
    lines = ["# a test catalogue", "id=Test#lib", "name=Test catalogue", f"license={licence}"]
    for n, model in enumerate(models, start=1):
        lines += [f"{key}#{n}={value}" for key, value in model.items()]
    return ("\n".join(lines) + "\n").encode("latin-1")


def _model(ident: str, name: str, obj: str, **extra: str) -> dict[str, str]:
    return {"id": f"Test#{ident}", "name": name, "category": "Living room",
            "tags": "Wooden, Box", "model": obj, "width": "50", "depth": "40", "height": "80",
            "doorOrWindow": "false", "creator": "Ann Author", **extra}


# x' = x, y' = -z, z' = y: the raw +y end becomes the front (+z), raw z-up becomes y-up.
Z_UP_TO_Y_UP = "1 0 0 0 0 -1 0 1 0"


def make_sh3f(path: Path, licence: str = "Creative Commons Attribution 3.0 license") -> Path:
    models = [
        _model("box", "Wooden box", "/test/box/box.obj", modelRotation=Z_UP_TO_Y_UP,
               elevation="0"),
        _model("missing", "Missing model", "/test/nothing/nothing.obj"),
        _model("flat", "Flat thing", "/test/flat/flat.obj"),
        _model("window", "Small window", "/test/box/box.obj", doorOrWindow="true",
               elevation="90", creator="Bo Builder"),
    ]
    with zipfile.ZipFile(path, "w") as zf:
        zf.writestr("PluginFurnitureCatalog.properties", _properties(licence, models))
        zf.writestr("test/box/box.obj", BOX_OBJ)
        zf.writestr("test/box/box.mtl", BOX_MTL)
        zf.writestr("test/box/wood.png", _png())
        zf.writestr("test/flat/flat.obj", FLAT_OBJ)
    return path


def _params(folder: Path, **assets: object):
    return make_params(execution={"workers": 1},
                       assets={"sources": [{"kind": "sh3f", "path": str(folder)}], **assets})


@pytest.fixture()
def library(tmp_path: Path) -> Path:
    folder = tmp_path / "libs"
    folder.mkdir()
    make_sh3f(folder / "TestLib.sh3f")
    make_sh3f(folder / "NonFree.sh3f", licence="Creative Commons Attribution-NonCommercial 3.0")
    return folder


# ---- catalogue parsing ----------------------------------------------------------------------

def test_properties_escapes_unicode_and_continuation_lines() -> None:
    text = (b"license=Public domain\n"
            b"id#1=A#chair\n"
            b"name#1=Caf\\u00e9 chair \\\n    deluxe\n"
            b"tags#1=caf\xe9, wood\\, oak\n"
            b"category#1 : Kitchen\n"
            b"id#3=A#table\n")
    catalogue = parse_catalogue(io.BytesIO(text), "test")
    assert catalogue.header == {"license": "Public domain"}
    assert [e["id"] for e in catalogue.entries] == ["A#chair", "A#table"]
    chair = catalogue.entries[0]
    assert chair["name"] == "Café chair deluxe"
    assert chair["tags"] == "café, wood, oak"  # ISO-8859-1 and an escaped comma
    assert chair["category"] == "Kitchen"


@pytest.mark.parametrize(("text", "ident"), [
    ("Public domain", "cc0-1.0"),
    ("Creative Commons Attribution 3.0 license", "cc-by-3.0"),
    ("Creative Commons Attribution 3.0 United States license  Copyright 2008", "cc-by-3.0-us"),
    ("GNU GPL / CC-BY 3.0  © Emmanuel Puybaret / eTeks", "cc-by-3.0"),
    ("Creative Commons Attribution-NonCommercial 3.0", None),
    ("CC BY-ND 4.0", None),
    ("All rights reserved", None),
])
def test_licence_identifiers(text: str, ident: str | None) -> None:
    assert licence_id(text) == ident


def test_placement_from_size_and_elevation() -> None:
    assert placement_of(0.9, 0.3, 1.3, 0.9, True) == "opening"
    assert placement_of(0.6, 0.6, 0.8, 1.7, False, "Lights") == "ceiling"  # a pendant lamp
    assert placement_of(1.3, 1.3, 1.7, 1.3, False, "Living room") == "ceiling"  # deep: hung
    assert placement_of(0.6, 0.4, 0.86, 1.45, False, "Kitchen") == "wall"  # an upper cabinet
    assert placement_of(0.1, 0.1, 0.2, 0.0, False) == "surface"  # a cup
    assert placement_of(2.0, 0.9, 0.8, 0.0, False) == "floor"  # a sofa


# ---- conversion -----------------------------------------------------------------------------

def _box_meshes(tmp_path: Path) -> list[trimesh.Trimesh]:
    archive = zipfile.ZipFile(make_sh3f(tmp_path / "one.sh3f"))
    return load_obj_from_zip(archive, "/test/box/box.obj")


def test_conversion_fits_the_box_with_y_up_front_z_and_bottom_centre_origin(
        tmp_path: Path) -> None:
    meshes = _box_meshes(tmp_path)
    rotation = [[1, 0, 0], [0, 0, -1], [0, 1, 0]]
    mesh, n_textures = convert(meshes, TargetBox(0.5, 0.8, 0.4, rotation), 1000, 64)
    assert n_textures == 1
    np.testing.assert_allclose(mesh.bounds, [[-0.25, 0.0, -0.2], [0.25, 0.8, 0.2]], atol=1e-9)
    # the metal (red) face, raw +y, is now the front: every red texel sits at z = +depth/2
    image = np.asarray(mesh.visual.material.image.convert("RGB"))
    h, w = image.shape[:2]
    uv = mesh.visual.uv
    texel = image[((1 - uv[:, 1]) * h).astype(int).clip(0, h - 1),
                  (uv[:, 0] * w).astype(int).clip(0, w - 1)]
    red = (texel[:, 0] > 200) & (texel[:, 1] < 50)
    assert red.any() and np.allclose(mesh.vertices[red, 2], 0.2)
    green = (texel[:, 1] > 120) & (texel[:, 0] < 60)  # the wood texture kept too
    assert green.any()


def test_conversion_decimates_to_the_budget_and_is_byte_deterministic(tmp_path: Path) -> None:
    sphere = trimesh.creation.icosphere(subdivisions=5)  # 20,480 triangles
    sphere.visual = trimesh.visual.TextureVisuals(
        uv=np.c_[sphere.vertices[:, 0] * 0.5 + 0.5, sphere.vertices[:, 1] * 0.5 + 0.5],
        material=trimesh.visual.material.SimpleMaterial(image=Image.new("RGB", (512, 512),
                                                                         (9, 9, 200))))
    box = TargetBox(1.0, 2.0, 0.5)
    first, _ = convert([sphere.copy()], box, 500, 64)
    second, _ = convert([sphere.copy()], box, 500, 64)
    assert len(first.faces) <= 500
    assert max(first.visual.material.image.size) <= 64
    # scaled from the source's box: decimation moves the extremes by a little
    np.testing.assert_allclose(first.extents, [1.0, 2.0, 0.5], rtol=0.02)
    np.testing.assert_allclose(first.bounds[0][1], 0.0)
    assert glb_bytes(first) == glb_bytes(second)


# ---- the stage ------------------------------------------------------------------------------

def test_stage_writes_models_index_and_rejections(library: Path, tmp_path: Path) -> None:
    artifacts = Artifacts(tmp_path / "artifacts")
    metrics = run(_params(library), artifacts)
    out = artifacts.root / "assets"
    records = load_index(out)
    assert [r.asset_id for r in records] == ["testlib.box", "testlib.window"]
    box, window = records
    assert (box.library, box.name, box.category, box.tags) == (
        "TestLib", "Wooden box", "Living room", ["Wooden", "Box"])
    assert (box.width_m, box.depth_m, box.height_m) == (0.5, 0.4, 0.8)
    assert (box.licence, box.creator, box.placement) == ("cc-by-3.0", "Ann Author", "floor")
    assert box.source_sha256 == sha256_file(library / "TestLib.sh3f")
    assert (window.door_or_window, window.placement, window.elevation_m) == (True, "opening", 0.9)
    mesh = load_model(out, "testlib.box")
    assert isinstance(mesh.visual, trimesh.visual.TextureVisuals)
    assert mesh.visual.material.image is not None
    np.testing.assert_allclose(mesh.bounds, [[-0.25, 0, -0.2], [0.25, 0.8, 0.2]], atol=1e-6)
    assert load_model(out, "testlib.box") is mesh  # cached per process
    rejected = {r.item_id: r.reason for r in read_records(out / "rejected.parquet", Rejection)}
    assert rejected == {"testlib.missing": "unreadable", "testlib.flat": "degenerate",
                        "nonfree.box": "not_free_licence", "nonfree.missing": "not_free_licence",
                        "nonfree.flat": "not_free_licence", "nonfree.window": "not_free_licence"}
    assert metrics["models"] == 2 and metrics["rejected_by_reason"]["not_free_licence"] == 4
    glb = (out / "models" / "testlib.box.glb").read_bytes()
    run(_params(library), artifacts)  # a second run: the same bytes
    assert (out / "models" / "testlib.box.glb").read_bytes() == glb


def test_procedural_library_writes_empty_outputs(tmp_path: Path) -> None:
    artifacts = Artifacts(tmp_path / "artifacts")
    params = make_params({"assets": {"library": "procedural",
                                      "sources": [{"kind": "sh3f", "path": "/nonexistent"}]}})
    metrics = run(params, artifacts)
    assert metrics["models"] == 0
    assert load_index(artifacts.root / "assets") == []
    from pipeline.scene.textures import catalogue_or_none

    assert catalogue_or_none(str(artifacts.root / "assets" / "textures")) is None  # flat


def test_credits_list_libraries_and_the_creators_of_models_used(library: Path,
                                                                tmp_path: Path) -> None:
    artifacts = Artifacts(tmp_path / "artifacts")
    run(_params(library), artifacts)
    records = load_index(artifacts.root / "assets")
    used = credits(records, used=["testlib.window"])
    assert [(c.library, c.licence, c.models_used, c.creators) for c in used] == [
        ("TestLib", "cc-by-3.0", 1, ["Bo Builder"])]
    table = credits_markdown(credits(records))
    assert "| TestLib | cc-by-3.0" in table and "Ann Author, Bo Builder" in table


# ---- sources: cache, checksums, errors ------------------------------------------------------

def _deb_source(sha: str) -> AssetSource:
    return AssetSource(kind="debian", package="some-pkg", version="1.0-1", sha256=sha)


def test_a_cached_package_is_not_fetched_again(tmp_path: Path,
                                               monkeypatch: pytest.MonkeyPatch) -> None:
    deb = tmp_path / "some-pkg_1.0-1_all.deb"
    deb.write_bytes(b"package bytes")
    calls: list[str] = []
    monkeypatch.setattr(sources_mod, "_apt_download", lambda *a: calls.append("fetch"))
    assert fetch_deb(_deb_source(sha256_file(deb)), tmp_path) == deb
    assert calls == []


def test_a_checksum_mismatch_is_one_clear_line(tmp_path: Path) -> None:
    (tmp_path / "some-pkg_1.0-1_all.deb").write_bytes(b"tampered")
    with pytest.raises(SourceError) as err:
        fetch_deb(_deb_source("0" * 64), tmp_path)
    message = str(err.value)
    assert "\n" not in message and "does not match the pinned" in message


def test_no_apt_stops_the_stage_with_how_to_fetch(tmp_path: Path,
                                                  monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(sources_mod.shutil, "which", lambda name: None)
    params = make_params({"assets": {"cache_dir": str(tmp_path / "cache")}})
    with pytest.raises(StageError) as err:
        run(params, Artifacts(tmp_path / "artifacts"))
    message = str(err.value)
    assert "\n" not in message
    assert ".sh3f" in message and "assets.library: procedural" in message


def test_a_folder_without_libraries_is_one_clear_line(tmp_path: Path) -> None:
    with pytest.raises(StageError, match="no .sh3f file in"):
        run(_params(tmp_path), Artifacts(tmp_path / "artifacts"))


# ---- the real libraries ---------------------------------------------------------------------

@pytest.mark.slow
# it fetches and unpacks into the repository's assets.cache_dir: one such test at a time under
# `make test` (tests/conftest.py)
@pytest.mark.xdist_group("libraries")
def test_real_sweethome3d_libraries(tmp_path: Path) -> None:
    """The pinned Debian packages (fetched into the project's cache like `make repro` does):
    the catalogues hold the models the issue counts, and the first models of each convert."""
    from pipeline.assets.build import convert_job, plan_sweethome3d
    from pipeline.assets.sources import library_files
    from pipeline.config import REPO_ROOT, load_params

    settings = load_params(REPO_ROOT / "params.yaml").assets
    files = library_files(settings.sources, REPO_ROOT / settings.cache_dir)
    plan = plan_sweethome3d(files)
    per_library: dict[str, int] = {}
    for job in plan.jobs:
        per_library[job.library] = per_library.get(job.library, 0) + 1
    assert per_library == {"BlendSwap-CC-0": 175, "BlendSwap-CC-BY": 135, "KatorLegaz": 90,
                           "Reallusion": 25, "Scopia": 395, "SweetHome3D-default": 100}
    assert len(plan.textures) == 26
    # every texture the renderer's finishes name is in the catalogue
    import yaml

    finishes = yaml.safe_load((REPO_ROOT / "prompts/render/textures.yaml").read_text())
    def textures_named(node: object) -> set[str]:
        if not isinstance(node, dict):
            return set()
        own = {node["texture"]} if isinstance(node.get("texture"), str) else set()
        return own.union(*(textures_named(v) for v in node.values()))

    named = textures_named(finishes)
    assert named and named <= {record.texture_id for record, _, _ in plan.textures}
    converted = {}  # the first model of each library the view check keeps
    for job in plan.jobs:
        if job.library in converted:
            continue
        record = convert_job(job, TriangleBudget(500, 12, 1.0), 64, tmp_path)
        if isinstance(record, Rejection) and record.reason == "seen_from_behind":
            continue  # drawn hollow by the renderer (tests/test_asset_views.py)
        assert not isinstance(record, Rejection), record
        converted[job.library] = (job, record)
    assert set(converted) == set(per_library)
    for job, record in converted.values():
        mesh = trimesh.load(tmp_path / f"{record.asset_id}.glb", force="mesh")
        np.testing.assert_allclose(mesh.extents, [record.width_m, record.height_m,
                                                  record.depth_m], atol=1e-4)
        assert abs(mesh.bounds[0][1]) < 1e-6
        assert len(mesh.faces) <= 500 * 8  # thin parts keep at most 8 times their share
        want = [float(job.entry[k]) / 100 for k in ("width", "height", "depth")]
        np.testing.assert_allclose(mesh.extents, want, rtol=0.05)  # decimation kept the shape


# ---- objathor -------------------------------------------------------------------------------

def _objathor_asset(folder: Path, uid: str, x_offset: float) -> None:
    """A 0.4 x 0.9 x 0.3 m box in Unity's frame, with a small bump on its forward (+z) face."""
    box = trimesh.creation.box(extents=[0.4, 0.9, 0.3])
    bump = trimesh.creation.box(extents=[0.1, 0.1, 0.1])
    bump.apply_translation([0.0, 0.0, 0.2])
    mesh = trimesh.util.concatenate([box, bump])
    mesh.apply_translation([x_offset, 0.45, 0.0])
    mesh.vertices[:, 0] *= -1  # to Unity's left-handed frame: a mirror image...
    mesh.invert()  # ...whose clockwise front faces keep the right-hand normals outward
    asset = {"name": uid,
             "vertices": [{"x": v[0], "y": v[1], "z": v[2]} for v in mesh.vertices.tolist()],
             "triangles": mesh.faces.reshape(-1).tolist(),
             "uvs": [{"x": 0.5, "y": 0.5} for _ in range(len(mesh.vertices))],
             "albedoTexturePath": f"./{uid}/albedo.png"}
    target = folder / "assets" / uid
    target.mkdir(parents=True)
    with gzip.open(target / f"{uid}.pkl.gz", "wb") as fh:
        pickle.dump(asset, fh, protocol=4)
    Image.new("RGB", (8, 8), (200, 30, 30)).save(target / "albedo.png")


def make_objathor(folder: Path) -> Path:
    annotations = {
        "aaa111": {"uid": "aaa111", "category": "cabinet", "onFloor": True,
                   "license_info": {"license": "by", "creator_display_name": "Cy Creator"}},
        "bbb222": {"uid": "bbb222", "category": "wall clock", "onWall": True,
                   "license_info": {"license": "by-nc", "creator_username": "someone"}},
        "ccc333": {"uid": "ccc333", "category": "lamp", "onFloor": True,
                   "license_info": {"license": "cc0"}},
    }
    folder.mkdir(parents=True)
    with gzip.open(folder / "annotations.json.gz", "wt") as fh:
        json.dump(annotations, fh)
    _objathor_asset(folder, "aaa111", 1.0)
    _objathor_asset(folder, "bbb222", 0.0)
    (folder / "assets" / "ccc333").mkdir(parents=True)  # annotated, but no asset file
    return folder


def test_objathor_folder(tmp_path: Path) -> None:
    folder = make_objathor(tmp_path / "objathor" / "2023_09_23")
    params = make_params({"execution": {"workers": 1},
                           "assets": {"sources": [{"kind": "objathor", "path": str(folder)}]}})
    artifacts = Artifacts(tmp_path / "artifacts")
    run(params, artifacts)
    out = artifacts.root / "assets"
    (record,) = load_index(out)
    assert (record.asset_id, record.library, record.name, record.placement) == (
        "objathor.aaa111", "objathor", "cabinet", "floor")
    assert (record.licence, record.creator) == ("cc-by-4.0", "Cy Creator")
    assert (record.width_m, record.height_m) == (0.4, 0.9)
    assert record.depth_m == pytest.approx(0.4)  # the box and its bump
    mesh = load_model(out, "objathor.aaa111")
    np.testing.assert_allclose(mesh.bounds[0][1], 0.0, atol=1e-9)  # bottom at the origin
    np.testing.assert_allclose(mesh.bounds.mean(axis=0)[[0, 2]], 0.0, atol=1e-9)
    front = mesh.vertices[np.isclose(mesh.vertices[:, 2], 0.2)]
    assert len(front) and np.abs(front[:, 0]).max() == pytest.approx(0.05)  # the bump: +z
    assert mesh.volume > 0  # outward faces after the change of handedness
    rejected = {r.item_id: r.reason for r in read_records(out / "rejected.parquet", Rejection)}
    assert rejected == {"objathor.bbb222": "not_free_licence", "objathor.ccc333": "unreadable"}


def test_objathor_pickles_that_name_code_are_refused(tmp_path: Path) -> None:
    from pipeline.assets.convert import ConversionError
    from pipeline.assets.objathor import load_asset

    target = tmp_path / "assets" / "evil"
    target.mkdir(parents=True)
    with gzip.open(target / "evil.pkl.gz", "wb") as fh:
        pickle.dump({"vertices": Path("x")}, fh)  # a class the loader must not import
    with pytest.raises(ConversionError, match="refusing to load"):
        load_asset(tmp_path, "evil")


def test_card_credits_and_manifest_sources(library: Path, tmp_path: Path) -> None:
    from pipeline.publish.manifest import build_manifest
    from pipeline.scene.assets import card_credits, source_checksums

    artifacts = Artifacts(tmp_path / "artifacts")
    run(_params(library), artifacts)
    out = artifacts.root / "assets"
    card = card_credits(out, used=["testlib.box"], textures_used=True)
    assert "| TestLib | cc-by-3.0" in card and "Ann Author" in card
    assert "Bo Builder" not in card  # the window model appears in no house
    assert "No library 3D models" in card_credits(tmp_path / "none", [], True)
    sources = source_checksums(out)
    assert [(s["source"], s["sha256"]) for s in sources] == [
        ("NonFree.sh3f", sha256_file(library / "NonFree.sh3f")),
        ("TestLib.sh3f", sha256_file(library / "TestLib.sh3f"))]
    (tmp_path / "pub").mkdir()
    manifest = build_manifest(tmp_path / "pub", "p", "v", {}, sources)
    assert [s.sha256 for s in manifest.asset_sources] == [s["sha256"] for s in sources]


@pytest.mark.skipif(shutil.which("dpkg-deb") is None, reason="needs dpkg-deb (Debian/Ubuntu)")
def test_a_debian_package_is_unpacked_once_and_its_libraries_found(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from pipeline.assets.sources import library_files

    root = tmp_path / "pkg"
    (root / "DEBIAN").mkdir(parents=True)
    (root / "DEBIAN" / "control").write_text(
        "Package: some-pkg\nVersion: 1.0-1\nArchitecture: all\nMaintainer: t <t@t>\n"
        "Description: test\n")
    furniture = root / "usr/share/sweethome3d/furniture"
    furniture.mkdir(parents=True)
    make_sh3f(furniture / "TestLib.sh3f")
    cache = tmp_path / "cache"
    cache.mkdir()
    deb = cache / "some-pkg_1.0-1_all.deb"
    subprocess.run(["dpkg-deb", "--build", "--root-owner-group", str(root), str(deb)],
                   check=True, capture_output=True)
    monkeypatch.setattr(sources_mod, "_apt_download", lambda *a: pytest.fail("fetched"))
    source = _deb_source(sha256_file(deb))
    (lib,) = library_files([source], cache)
    assert (lib.kind, lib.path.name, lib.source_sha256) == ("sh3f", "TestLib.sh3f", source.sha256)
    stamp = cache / "some-pkg_1.0-1_all" / ".unpacked"
    before = stamp.stat().st_mtime_ns
    assert library_files([source], cache) == [lib]
    assert stamp.stat().st_mtime_ns == before  # not unpacked again


def test_a_decimated_vertex_thrown_far_away_is_snapped_back() -> None:
    from pipeline.assets.convert import _snap_strays

    points = np.array([[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 1.0]])
    new_points = np.array([[0.5, 0.5, 0.2], [2.0e6, 0.0, 0.0]])  # the second: a stray
    mapping = np.array([0, 1, 1, 0])  # source vertices 1 and 2 collapsed into new vertex 1
    fixed = _snap_strays(points, new_points, mapping)
    np.testing.assert_allclose(fixed[0], [0.5, 0.5, 0.2])  # inside: kept where it was
    np.testing.assert_allclose(fixed[1], [1, 1, 0])  # back on a source vertex it replaced


def test_triangle_budget_scales_with_the_largest_side() -> None:
    budget = TriangleBudget(2000, 200, 1.5)
    assert budget.of(TargetBox(2.0, 0.9, 0.9)) == 2000  # a sofa: the whole budget
    assert budget.of(TargetBox(0.75, 0.4, 0.3)) == 1000  # half the full side: half of it
    assert budget.of(TargetBox(0.08, 0.1, 0.08)) == 200  # a cup: the floor


def test_small_model_is_decimated_to_its_budget() -> None:
    sphere = trimesh.creation.icosphere(subdivisions=4, radius=0.05)  # 5,120 triangles
    box = TargetBox(0.1, 0.1, 0.1)
    mesh, _ = convert([sphere], box, TriangleBudget(2000, 200, 1.5).of(box), 64)
    assert len(mesh.faces) <= 400


def test_thinning_keeps_whole_parts_and_leaves_no_holes() -> None:
    """What decimation cannot reduce is thinned by dropping the smallest parts whole: the big
    part stays closed (an evenly spaced subset of triangles left holes in a desk)."""
    from pipeline.assets.convert import _thin

    body = trimesh.creation.icosphere(subdivisions=3)  # 1,280 faces, one closed part
    bits = [trimesh.creation.box((0.05, 0.05, 0.05)).apply_translation((1.5 + 0.1 * i, 0, 0))
            for i in range(100)]  # 1,200 faces in 100 small parts
    mesh = trimesh.util.concatenate([*bits, body])
    out = _thin(mesh, 1500)
    assert len(out.faces) <= 1500
    parts = out.split(only_watertight=False)
    assert max(len(p.faces) for p in parts) == 1280 and all(p.is_watertight for p in parts)
    assert len(parts) == 1 + (1500 - 1280) // 12

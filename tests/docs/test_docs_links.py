"""The docs hold together: README.md stays a front door (at most about 200 lines), every relative
link of README.md and docs/*.md resolves to a file and, with a #fragment, to a heading of it
(GitHub's anchor rules), every doc is linked from README.md, and every test file the docs name
exists."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from pipeline.config import REPO_ROOT

DOCS = [REPO_ROOT / "README.md", *sorted((REPO_ROOT / "docs").glob("*.md"))]
README_MAX_LINES = 200
FENCE = re.compile(r"^[ \t]*```.*?^[ \t]*```[ \t]*$", re.S | re.M)
CODE = re.compile(r"(`+)(?:(?!\1).)+?\1", re.S)
LINK = re.compile(r"!?\[(?:[^\]\[]|\[[^\]]*\])*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
HEADING = re.compile(r"^(#{1,6})[ \t]+(.+?)[ \t#]*$", re.M)
TEST_PATH = re.compile(r"\btests/[\w/]+\.py\b")


def prose(text: str) -> str:
    """The text without fenced blocks (their lines kept blank, so line numbers hold)."""
    return FENCE.sub(lambda m: "\n" * m[0].count("\n"), text)


def anchor(heading: str) -> str:
    """GitHub's anchor of a heading: its text without markup, lower case, punctuation but `-`
    and `_` removed, each space a `-`."""
    text = re.sub(r"\[([^\]]*)\]\([^)]*\)", r"\1", heading)  # a link: its text
    text = re.sub(r"<[^>]+>", "", text).replace("`", "").replace("*", "")
    return re.sub(r"[^\w\- ]", "", text.strip().lower()).replace(" ", "-")


def anchors(path: Path) -> set[str]:
    """Every heading's anchor, the second of a name suffixed -1, the third -2 and so on."""
    seen: dict[str, int] = {}
    out = set()
    for m in HEADING.finditer(prose(path.read_text())):
        base = anchor(m[2])
        n = seen.get(base, 0)
        seen[base] = n + 1
        out.add(base if n == 0 else f"{base}-{n}")
    return out


def links(path: Path) -> list[tuple[int, str]]:
    """(line, target) of every relative link of a markdown file, code spans and blocks left out."""
    text = prose(path.read_text())
    text = CODE.sub(lambda m: re.sub(r"[^\n]", " ", m[0]), text)
    return [(text[:m.start()].count("\n") + 1, m[1]) for m in LINK.finditer(text)
            if not re.match(r"[a-z][\w+.-]*:", m[1])]


def test_the_anchor_rules_are_githubs() -> None:
    assert anchor("3D model libraries (stage `assets`)") == "3d-model-libraries-stage-assets"
    assert anchor("Library models in the houses (`layout.match`)") == (
        "library-models-in-the-houses-layoutmatch")
    assert anchor("DVC's views: headline metrics and plots") == (
        "dvcs-views-headline-metrics-and-plots")
    assert anchor("`divscene download`") == "divscene-download"


def test_readme_is_a_front_door() -> None:
    lines = (REPO_ROOT / "README.md").read_text().count("\n")
    assert lines <= README_MAX_LINES, f"README.md: {lines} lines, at most {README_MAX_LINES}"


def test_every_doc_is_linked_from_the_readme() -> None:
    linked = {(REPO_ROOT / t.split("#")[0]).resolve() for _, t in links(REPO_ROOT / "README.md")}
    missing = [p.name for p in DOCS[1:] if p.resolve() not in linked]
    assert not missing, f"docs not linked from README.md: {missing}"


@pytest.mark.parametrize("doc", DOCS, ids=[p.name for p in DOCS])
def test_every_relative_link_resolves(doc: Path) -> None:
    broken = []
    for line, target in links(doc):
        file, _, fragment = target.partition("#")
        dest = (doc.parent / file).resolve() if file else doc
        where = f"{doc.relative_to(REPO_ROOT)}:{line}: {target}"
        if not dest.exists():
            broken.append(f"{where}: no file {dest.relative_to(REPO_ROOT)}")
        elif fragment and (dest.suffix != ".md" or fragment not in anchors(dest)):
            broken.append(f"{where}: no heading #{fragment} in {dest.name}")
    assert not broken, "\n".join(broken)


@pytest.mark.parametrize("doc", DOCS, ids=[p.name for p in DOCS])
def test_every_test_file_the_docs_name_exists(doc: Path) -> None:
    text = doc.read_text()
    missing = sorted({p for p in TEST_PATH.findall(text) if not (REPO_ROOT / p).is_file()})
    assert not missing, f"{doc.relative_to(REPO_ROOT)} names missing test files: {missing}"


def test_a_broken_link_is_found(tmp_path: Path) -> None:
    """The checker sees a missing file, a missing heading, and skips code and URLs."""
    (tmp_path / "b.md").write_text("# A title\n\n## Second `part`\n")
    doc = tmp_path / "a.md"
    doc.write_text("[ok](b.md#second-part) [no](c.md) [bad](b.md#third)\n"
                   "`[code](x.md)` [web](https://example.com/x.md)\n```\n[in](fence.md)\n```\n")
    assert links(doc) == [(1, "b.md#second-part"), (1, "c.md"), (1, "b.md#third")]
    assert anchors(tmp_path / "b.md") == {"a-title", "second-part"}

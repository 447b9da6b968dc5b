"""References in the repository's text resolve inside the repository.

Code, reports and tests cite the project's own pages, ``docs/equations.md``
(the equation catalogue, entries ``### <ID>``, sections ``## N.`` and
``### N.M``) and ``docs/api.md`` (conventions, data model, entry points),
and repository files such as ``tests/oracles/paper_forms_variable.py``.  The
scanner below fails with ``file:line`` on

* a bare mention of the team's reading aids (the upper-case ``*.md`` names
  outside ``docs/``) or a path into the team's shared folder or up out of the
  repository;
* a ``docs/<name>.md`` that does not exist, or an ID or section cited right
  after ``docs/equations.md`` (``docs/equations.md BR-EQ-1``,
  ``docs/equations.md (TH-EQ-4-8..4-10 [T/R])``, ``docs/equations.md §4.1``,
  ``docs/equations.md GL-EQ-*``) that the catalogue does not have (ranges:
  both ends; ``*``: at least one entry with the prefix), or a section phrase
  after ``docs/api.md`` (``docs/api.md units``) that is no heading there;
* a relative path under a top folder (``symrv/``, ``derivations/``, ``tests/``,
  ``reports/``, ``docs/``, ``benchmarks/``) ending ``.py``, ``.md``, ``.toml`` or
  ``.tex`` that does not exist.

Every catalogue-style ID cited anywhere else (a bare ``X-9`` in a docstring too) must be
an entry of the catalogue. The self-tests plant bad references to show the scanner can
fail.
"""

from __future__ import annotations

import re
from functools import cache
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

#: Folders (and files) whose text is scanned, and what is left out.
SCANNED = ("symrv", "derivations", "tests", "docs", "benchmarks", "README.md")
SUFFIXES = {".py", ".md", ".toml", ".tex", ".txt", ".cfg", ".ini", ".rst"}
EXCLUDED = ("benchmarks/results", "reports/data")

# --- the patterns -------------------------------------------------------------------------

#: Upper-case reading-aid names not preceded by ``docs/`` (case-sensitive).
BARE_AID = re.compile(r"(?<!docs/)(?<![\w.-])(?:EQUATIONS|API|DESIGN)\.md\b")
#: A path into the team's shared folder.
SHARED = re.compile(r"(?<![\w.-])(?:/work/)?shared/[\w.-]")
#: Going up out of the repository into a named folder or to a Markdown file (in Markdown
#: files any step up counts; code may build such paths on purpose, e.g. path-escape tests).
UP_CODE = re.compile(r"(?<![\w.])\.\./(?:\.\./)*(?:[A-Za-z_][\w.-]*/|[\w.-]+\.md\b)")
UP_MD = re.compile(r"(?<![\w.])\.\./")
#: ``docs/<name>.md``.
DOCS_REF = re.compile(r"(?<![\w./-])docs/([\w.-]+?)\.md\b")
#: A relative repository path with a checked extension.
REPO_PATH = re.compile(
    r"(?<![\w./\\-])((?:symrv|derivations|tests|reports|docs|benchmarks)/[\w./-]*?\.(?:py|md|toml|tex))"
    r"(?![\w/*{-])"
)

#: One catalogue ID: prefix, then dash-separated components (``TH-EQ-4-8``, ``BR-V3``,
#: ``HC-EQ-5a``, ``X-9``, ``GL-EQ-*``).
_COMP = r"(?:[A-Z]?\d+[a-z]?|[A-Z]\d*)"
ID_TOKEN = re.compile(
    rf"(?:GL|HC|TH|BR|H4)-(?:EQ|V|T|Q)(?:-\*|-?{_COMP}(?:-{_COMP})*"
    rf"(?:(?:\.\.|/|,)(?:{_COMP}(?:-{_COMP})*))*)"
    r"|(?:X|OI|IC)-\d+(?:(?:\.\.|/|,)\d+)*"
)
WILDCARD = re.compile(r"^(?:GL|HC|TH|BR|H4)-(?:EQ|V|T|Q)-\*$")
#: What may stand between ``docs/equations.md`` and the cited IDs / section.
EQ_CITE = re.compile(r"docs/equations\.md(?:'s)?:?\s*\(?\s*")
SECTION = re.compile(r"§\s*(\d+(?:\.\d+)?)|section\s+(\d+(?:\.\d+)?)\b")
LIST_SEP = re.compile(r"\s*(?:,|…|\.\.\.|and)\s*")
#: A section phrase after ``docs/api.md``: lower-case words up to punctuation, or the
#: colon form ``docs/api.md: ``--json`` output``.
API_PHRASE = re.compile(r"docs/api\.md\s+([a-z][a-z -]*?)\s*[).;,]")
PROSE = {"for", "and", "or", "the", "is", "has", "which", "to", "in", "with", "as", "of"}
API_COLON = re.compile(r"docs/api\.md:\s*((?:``)?--[\w-]+(?:``)?\s+[a-z]+)")


# --- the catalogue ------------------------------------------------------------------------


def _parts(token: str) -> list[str]:
    """Split an ID or range into its end points, each a full ID.

    ``TH-EQ-4-8..4-10`` → ``TH-EQ-4-8``, ``TH-EQ-4-10``; ``GL-EQ-19,20`` → ``GL-EQ-19``,
    ``GL-EQ-20``; ``BR-T1/T2`` → ``BR-T1``, ``BR-T2``: a later part replaces as many
    trailing components of the first as it has.
    """
    pieces = re.split(r"\.\.|/|,", token)
    first = pieces[0]
    comps = first.split("-")
    out = [first]
    for piece in pieces[1:]:
        n = len(piece.split("-"))
        out.append("-".join([*comps[:-n], piece]) if n < len(comps) else piece)
    return out


def _number(comp: str) -> tuple[str, int, str] | None:
    m = re.fullmatch(r"([A-Z]?)(\d+)([a-z]?)", comp)
    return (m[1], int(m[2]), m[3]) if m else None


def _expand(token: str) -> set[str]:
    """Every single ID a catalogue heading covers (ranges ``a..b`` filled in)."""
    ends = _parts(token)
    out = set(ends)
    if ".." in token and len(ends) == 2:
        a, b = ends[0].split("-"), ends[1].split("-")
        na, nb = _number(a[-1]), _number(b[-1])
        if a[:-1] == b[:-1] and na and nb and na[0] == nb[0] and na[1] <= nb[1]:
            out |= {"-".join([*a[:-1], f"{na[0]}{k}"]) for k in range(na[1], nb[1] + 1)}
    return out


@cache
def catalogue() -> tuple[frozenset[str], frozenset[str]]:
    """The IDs (``### <ID>`` headings) and section numbers of docs/equations.md."""
    ids: set[str] = set()
    sections: set[str] = set()
    path = ROOT / "docs" / "equations.md"
    if not path.exists():
        return frozenset(), frozenset()
    for line in path.read_text(encoding="utf-8").splitlines():
        m = re.match(r"###\s+(\S+)", line)
        if m and ID_TOKEN.fullmatch(m[1]):
            ids |= _expand(m[1])
            continue
        m = re.match(r"#{2,3}\s+(\d+(?:\.\d+)?)\.?\s", line)
        if m:
            sections.add(m[1])
    return frozenset(ids), frozenset(sections)


@cache
def api_headings() -> tuple[str, ...]:
    path = ROOT / "docs" / "api.md"
    if not path.exists():
        return ()
    return tuple(
        line.lstrip("#").strip().lower().replace("`", "")
        for line in path.read_text(encoding="utf-8").splitlines()
        if line.startswith("#")
    )


def _id_resolves(token: str, ids: frozenset[str]) -> bool:
    token = token.rstrip(",.")
    if WILDCARD.match(token):
        prefix = token[:-1]
        return any(i.startswith(prefix) for i in ids)
    return all(end in ids for end in _parts(token))


# --- the scanner --------------------------------------------------------------------------


def check_line(line: str, suffix: str, root: Path = ROOT) -> list[str]:
    """Problems of one line of a file with ``suffix`` (empty: all references resolve)."""
    problems: list[str] = []
    if "/" not in line and ".md" not in line:
        return problems  # every pattern needs one of them
    for m in BARE_AID.finditer(line):
        problems.append(f"{m[0]} outside the repository (cite docs/equations.md or docs/api.md)")
    for m in SHARED.finditer(line):
        problems.append(f"path into the shared folder: {line[m.start() : m.start() + 40]!r}")
    for m in (UP_MD if suffix == ".md" else UP_CODE).finditer(line):
        problems.append(f"path out of the repository: {line[m.start() : m.start() + 40]!r}")
    for m in DOCS_REF.finditer(line):
        if not (root / "docs" / f"{m[1]}.md").is_file():
            problems.append(f"docs/{m[1]}.md does not exist")
    ids, sections = catalogue()
    for m in EQ_CITE.finditer(line):
        rest = line[m.end() :]
        s = SECTION.match(rest)
        if s:
            sec = s[1] or s[2]
            if sec not in sections:
                problems.append(f"docs/equations.md has no section {sec}")
            continue
        pos = 0
        while True:
            t = ID_TOKEN.match(rest, pos)
            if not t:
                break
            if not _id_resolves(t[0], ids):
                problems.append(f"docs/equations.md has no entry {t[0]}")
            sep = LIST_SEP.match(rest, t.end())
            if not sep or not ID_TOKEN.match(rest, sep.end()):
                break
            pos = sep.end()
    headings = api_headings()
    for m in [*API_PHRASE.finditer(line), *API_COLON.finditer(line)]:
        phrase = m[1].replace("`", "").strip()
        if phrase.split()[0] in PROSE:
            continue
        if not any(phrase in h for h in headings):
            problems.append(f"docs/api.md has no heading with {phrase!r}")
    for m in REPO_PATH.finditer(line):
        if not (root / m[1]).exists():
            problems.append(f"{m[1]} does not exist")
    return problems


def _files() -> list[Path]:
    out = [ROOT / "README.md"] if (ROOT / "README.md").exists() else []
    for top in SCANNED[:-1]:
        out += [p for p in (ROOT / top).rglob("*") if p.suffix in SUFFIXES and p.is_file()]
    out += sorted((ROOT / "reports").glob("*.md"))
    rel = [p.relative_to(ROOT).as_posix() for p in out]
    return [
        p
        for p, r in zip(out, rel, strict=True)
        if not r.startswith(EXCLUDED) and "__pycache__" not in r and ".egg-info" not in r
    ]


def scan() -> list[str]:
    found = []
    for path in sorted(_files()):
        rel = path.relative_to(ROOT).as_posix()
        text = path.read_text(encoding="utf-8", errors="replace")
        for n, line in enumerate(text.splitlines(), 1):
            found += [f"{rel}:{n}: {p}" for p in check_line(line, path.suffix)]
    return found


# --- the tests ----------------------------------------------------------------------------


def test_every_reference_resolves():
    problems = scan()
    assert not problems, "unresolved references:\n" + "\n".join(problems)


#: IDs the catalogue carries as entries (quantitative claims ``*-Q*`` and ``IC-*`` it does not).
CATALOGUE_ID = re.compile(r"^(?:(?:GL|HC|TH|BR|H4)-(?:EQ|V|T)|X-|OI-)")


def cited_ids() -> list[str]:
    """``file:line: ID`` of every catalogue ID cited anywhere that is not an entry."""
    ids, _ = catalogue()
    own = {"docs/equations.md", "tests/unit/test_references.py"}
    found = []
    for path in sorted(_files()):
        rel = path.relative_to(ROOT).as_posix()
        if rel in own:
            continue
        text = path.read_text(encoding="utf-8", errors="replace")
        for n, line in enumerate(text.splitlines(), 1):
            found += [f"{rel}:{n}: {t}" for t in unknown_ids(line, ids)]
    return found


def unknown_ids(line: str, ids: frozenset[str]) -> list[str]:
    """Catalogue-style IDs in ``line`` that are not entries of ``ids``."""
    if "-" not in line:
        return []
    out = []
    for m in ID_TOKEN.finditer(line):
        before = line[m.start() - 1 : m.start()]
        bound = not before or not (before.isalnum() or before in "-_")
        if bound and CATALOGUE_ID.match(m[0]) and not _id_resolves(m[0], ids):
            out.append(m[0])
    return out


def test_every_cited_id_is_in_the_catalogue():
    """Not only after ``docs/equations.md``: a bare ``X-9`` or ``GL-EQ-16`` in a docstring too."""
    missing = cited_ids()
    assert not missing, "IDs without an entry in docs/equations.md:\n" + "\n".join(missing)


def test_bare_id_scan_can_fail():
    ids, _ = catalogue()
    assert unknown_ids("as in X-99 and GL-EQ-11, HC-EQ-2..7", ids) == ["X-99"]
    assert unknown_ids("see TH-EQ-4-8..4-99 or BR-Q6, IC-2, FOO-X-9", ids) == ["TH-EQ-4-8..4-99"]


def test_catalogue_and_api_exist_with_the_cited_sections():
    ids, sections = catalogue()
    assert len(ids) > 100
    assert {"4.1", "3", "4"} <= sections
    for phrase in ("data model", "units", "names", "--json output", "entry point"):
        assert any(phrase in h for h in api_headings()), phrase


# Planted references are built from pieces so that this file itself scans clean.
_EQ = "docs/" + "equations.md"
_AID = "EQUATIONS" + ".md"


@pytest.mark.parametrize(
    ("line", "suffix", "expect"),
    [
        (f"see {_AID} BR-EQ-1", ".py", "outside the repository"),
        ("see " + "API" + ".md", ".md", "outside the repository"),
        ("from /work/" + "shared/" + "seeds", ".py", "shared folder"),
        ("cite ../" + "shared" + "/x.md", ".py", "out of the repository"),
        ("cite ../" + "shared" + "/x.md", ".py", "shared folder"),
        ("[aid](" + ".." + "/notes.md)", ".md", "out of the repository"),
        (f"{_EQ} BR-EQ-99", ".py", "no entry BR-EQ-99"),
        (f"({_EQ} (TH-EQ-4-8..4-99 [T/R]))", ".py", "no entry TH-EQ-4-8..4-99"),
        (f"{_EQ} §9.9", ".md", "no section 9.9"),
        (f"{_EQ} ZZ-EQ-1", ".py", ""),  # not an ID: nothing cited
        (f"{_EQ} GL-EQ-1, QQ-EQ-2", ".py", ""),
        ("docs/" + "nowhere.md", ".py", "nowhere.md does not exist"),
        ("docs/" + "api.md nonsense)", ".py", "no heading with 'nonsense'"),
        ("tests/oracles/" + "no_such_oracle.py", ".py", "no_such_oracle.py does not exist"),
        ("symrv/" + "nothing.toml", ".md", "nothing.toml does not exist"),
    ],
)
def test_scanner_flags_planted_bad_references(line, suffix, expect):
    problems = check_line(line, suffix)
    if expect:
        assert any(expect in p for p in problems), problems
    else:
        assert not problems, problems


@pytest.mark.parametrize(
    "line",
    [
        f"{_EQ} BR-EQ-1 and {_EQ} (TH-EQ-4-8..4-10 [T/R])",
        f"{_EQ} §4.1, {_EQ} X-9, {_EQ} H4-EQ-35..38, {_EQ} TH-EQ-3-3/3-4",
        f"{_EQ} GL-EQ-*, HC-EQ-*, X-3",
        "docs/" + "api.md data model; docs/" + "api.md: ``--json`` output",
        "tests/oracles/paper_forms_variable.py, derivations/thesis_ball.py, reports/errata.md",
        "tests/reference/test_*.py and symrv/vehicles/{name}.toml are patterns",
        "Path('..') and '../thesis.tex' in a path-escape test",
    ],
)
def test_scanner_accepts_good_references(line):
    assert check_line(line, ".py") == []


def test_ranges_expand_and_resolve():
    assert _parts("TH-EQ-4-8..4-10") == ["TH-EQ-4-8", "TH-EQ-4-10"]
    assert _parts("GL-EQ-19,20") == ["GL-EQ-19", "GL-EQ-20"]
    assert _parts("BR-T1/T2") == ["BR-T1", "BR-T2"]
    assert _parts("TH-EQ-C-1..C-6") == ["TH-EQ-C-1", "TH-EQ-C-6"]
    assert _expand("H4-EQ-35..38") == {f"H4-EQ-{k}" for k in range(35, 39)}
    assert "TH-EQ-4-9" in _expand("TH-EQ-4-8..4-10")

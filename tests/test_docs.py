"""The README is a front door and the manual in docs/ tells the current code, not its past.

- README.md has at most 200 lines and starts with the two commands a newcomer pastes;
- neither README.md nor docs/*.md tells the project's history (that is CHANGELOG.md's);
- every relative link and image in README.md, CHANGELOG.md and docs/*.md points to a
  file that exists, and so does every repository path they name in backticks;
- every option the README's command table shows is one its sub-command takes.
"""

from __future__ import annotations

import contextlib
import io
import pathlib
import re

import pytest

from cosim.cli import build_parser

ROOT = pathlib.Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
MANUAL = sorted((ROOT / "docs").glob("*.md"))
MAX_README_LINES = 200

RUN_COMMAND = (
    "python3 -m venv .venv && . .venv/bin/activate && pip install -e . "
    "&& cosim run scenarios/pairwise.yaml"
)
TEST_COMMAND = "python3 -m venv .venv && . .venv/bin/activate && pip install -e '.[test]' && pytest"

# Words that tell what changed rather than what is: they belong in CHANGELOG.md.
HISTORY = [
    r"\bissues? #?\d+",
    r"\b(this|last|previous|next|that) round\b",
    r"\bprevious (main|branch|version|code)\b",
    r"\b(final|old|untouched) main\b",
    r"\bmain branch\b",
    r"\bbefore/after\b",
    r"\bbefore and after\b",
    r"\bre-?measured\b",
    r"\bmeasured again\b",
    r"\bnew:",
    r"\bwas\b[^.\n|]{1,40}\bnow\b",
    r"\bused to\b",
    r"\bat the start of this\b",
]

LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def _pages() -> list[pathlib.Path]:
    return [README, *MANUAL]


def test_the_readme_is_at_most_200_lines():
    n = len(README.read_text().splitlines())
    assert n <= MAX_README_LINES, f"README.md has {n} lines (at most {MAX_README_LINES})"


def test_the_readme_starts_with_the_two_commands():
    text = README.read_text()
    blocks = re.findall(r"```sh\n(.*?)\n```", text, re.S)
    assert blocks[:2] == [RUN_COMMAND, TEST_COMMAND]
    before = text[: text.index("```sh")]
    assert [line for line in before.splitlines() if line.strip()] == [before.splitlines()[0]], (
        "only the title comes before the two commands"
    )


@pytest.mark.parametrize("page", _pages(), ids=lambda p: str(p.relative_to(ROOT)))
def test_no_history_in_the_readme_and_the_manual(page):
    found = []
    for number, line in enumerate(page.read_text().splitlines(), 1):
        for pattern in HISTORY:
            for match in re.finditer(pattern, line, re.I):
                found.append(f"{page.name}:{number}: {match.group(0)!r} in {line.strip()!r}")
    assert not found, "history belongs in CHANGELOG.md:\n" + "\n".join(found)


def test_the_history_patterns_catch_history():
    """The patterns above would fail a page that tells its past (and pass one that does not)."""
    told = [
        "Measured in issue 17.",
        "this round's figures",
        "before (the previous main) and after",
        "new: a faster loop",
        "the log was 11 us a step, now 6",
        "Re-measured on the final main",
    ]
    for line in told:
        assert any(re.search(p, line, re.I) for p in HISTORY), line
    stated = [
        "The log costs about 6 us a step.",
        "refused before the work starts",
        "a new report arrives",
        "a doStep longer than the timeout is a fault",
    ]
    for line in stated:
        assert not any(re.search(p, line, re.I) for p in HISTORY), line


@pytest.mark.parametrize(
    "page", [*_pages(), ROOT / "CHANGELOG.md"], ids=lambda p: str(p.relative_to(ROOT))
)
def test_relative_links_point_to_files_that_exist(page):
    text = re.sub(r"```.*?```", "", page.read_text(), flags=re.S)  # code is not a link
    broken = []
    for target in LINK.findall(text):
        if re.match(r"[a-z][a-z0-9+.-]*:", target) or target.startswith("#"):
            continue  # a URL or an anchor on the same page
        path = (page.parent / target.split("#", 1)[0]).resolve()
        if not path.exists():
            broken.append(target)
    assert not broken, f"{page.relative_to(ROOT)}: links to missing files: {broken}"


REPO_PATH = re.compile(
    r"`((?:cosim|guidance|plant|tests|docs|benchmarks|scenarios|examples)/[^`\s<>*]*)`"
)


@pytest.mark.parametrize("page", _pages(), ids=lambda p: str(p.relative_to(ROOT)))
def test_repository_paths_named_exist(page):
    """`cosim/lookahead/verify.py`, `tests/cosim/flight/` and the like: files a reader
    would open. Built artefacts (.fmu, .mcap) and placeholders are not checked."""
    missing = []
    for name in REPO_PATH.findall(page.read_text()):
        path = name.split(":", 1)[0].rstrip(".,;)")
        if "..." in path or path.endswith((".fmu", ".mcap")):
            continue
        if not (ROOT / path).exists():
            missing.append(name)
    assert not missing, f"{page.relative_to(ROOT)} names paths that do not exist: {missing}"


def test_the_readme_links_every_manual_page():
    text = README.read_text()
    missing = [p.name for p in MANUAL if f"(docs/{p.name})" not in text]
    assert not missing, f"README.md does not link these manual pages: {missing}"


def _help(words: list[str]) -> str:
    out = io.StringIO()
    with contextlib.redirect_stdout(out), pytest.raises(SystemExit):
        build_parser().parse_args([*words, "--help"])
    return out.getvalue()


def _table_commands() -> list[str]:
    text = README.read_text()
    section = text[text.index("## Commands\n") :]
    section = section[: section.index("\n## ", 1)]
    return re.findall(r"^\| `(cosim [^`]+)` \|", section, re.M)


def test_the_readme_command_table_matches_the_cli():
    rows = _table_commands()
    assert len(rows) >= 9, rows
    shown = set()
    for row in rows:
        words = row.split()[1:]
        sub = [w for w in words[:2] if re.fullmatch(r"[a-z][a-z-]*", w)]
        shown.add(sub[0])
        help_text = _help(sub)
        for flag in re.findall(r"(?<![\w-])--[a-z][a-z-]*", row):
            assert re.search(rf"(?<![\w-]){flag}\b", help_text), f"{row}: {flag} is not an option"
    listed = re.findall(r"^    ([a-z][a-z-]+)\s", _help([]), re.M)
    assert set(listed) <= shown, f"sub-commands missing from the README: {set(listed) - shown}"

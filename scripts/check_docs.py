#!/usr/bin/env python3
"""Checks that everything the README and the book (docs/) name exists.

* every relative link resolves to a file of the repository, and a link to a heading of a page
  (``page.md#heading``) to a heading that page has (mdBook's anchors);
* every page of docs/ is in docs/SUMMARY.md, and every page SUMMARY.md lists exists;
* every repository path named in code (``scripts/...``, ``examples/...``, ``src/...``, ...)
  exists (globs allowed);
* every command named in code exists: ``cargo bench --bench NAME`` names a bench of Cargo.toml,
  ``cargo test --test NAME`` a file tests/NAME.rs, ``cargo xtask SUB`` a subcommand of xtask,
  ``.venv/bin/NAME`` a program of the venv.

Run by scripts/docs (in scripts/test); prints each problem as FILE:LINE: what, and exits 1 if any.
"""

from __future__ import annotations

import glob
import pathlib
import re
import sys
import tomllib

ROOT = pathlib.Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
LINK = re.compile(r"\]\(([^)\s]+)\)")
CODE = re.compile(r"`([^`\n]+)`")
PATH = re.compile(r"(?<![\w./-])((?:scripts|examples|tests|src|benches|docs|xtask|python|modelDescription|test-support)"
                  r"/[\w./*-]*[\w*/])")
# The subcommands xtask's main dispatches on: the `Some("name")` arms of its match on the first
# argument.
_XTASK_MAIN = (ROOT / "xtask/src/main.rs").read_text()
XTASK_COMMANDS = set(re.findall(r'Some\("(\w+)"\)', _XTASK_MAIN[_XTASK_MAIN.index("match args.first()"):]))


def pages() -> list[pathlib.Path]:
    return [ROOT / "README.md", *sorted(DOCS.glob("*.md"))]


def slug(heading: str) -> str:
    """mdBook's anchor of a heading: lower case, spaces to dashes, punctuation dropped."""
    text = re.sub(r"`|\*\*|\*", "", heading.strip()).lower()
    return re.sub(r"[^\w\- ]", "", text).replace(" ", "-")


def anchors(page: pathlib.Path) -> set[str]:
    return {slug(line.lstrip("#")) for line in page.read_text().splitlines() if line.startswith("#")}


def code_spans(text: str) -> list[tuple[int, str]]:
    """(line, text) of every inline code span and every line of a fenced code block."""
    spans, fenced = [], False
    for number, line in enumerate(text.splitlines(), 1):
        if line.startswith("```"):
            fenced = not fenced
            continue
        if fenced:
            # A shell comment is prose: only the command before it names things.
            spans.append((number, line.split(" # ")[0]))
        else:
            spans.extend((number, span) for span in CODE.findall(line))
    return spans


def check_links(page: pathlib.Path, text: str) -> list[str]:
    problems = []
    for number, line in enumerate(text.splitlines(), 1):
        for target in LINK.findall(line):
            if re.match(r"^[a-z]+:", target):
                continue
            file, _, anchor = target.partition("#")
            resolved = (page.parent / file).resolve() if file else page
            where = f"{page.relative_to(ROOT)}:{number}"
            if not resolved.exists():
                problems.append(f"{where}: link to {target}: no such file")
            elif anchor and resolved.suffix == ".md" and anchor not in anchors(resolved):
                problems.append(f"{where}: link to {target}: {file or page.name} has no heading #{anchor}")
    return problems


def benches() -> set[str]:
    manifest = tomllib.loads((ROOT / "Cargo.toml").read_text())
    return {b["name"] for b in manifest.get("bench", [])}


def check_code(page: pathlib.Path, text: str) -> list[str]:
    problems = []
    bench_names = benches()
    for number, span in code_spans(text):
        where = f"{page.relative_to(ROOT)}:{number}"
        for path in PATH.findall(span):
            # A path with a placeholder (<Name>) names no one file.
            if "<" not in path and not glob.glob(str(ROOT / path)):
                problems.append(f"{where}: names {path}, which does not exist")
        for name in re.findall(r"cargo bench --bench (\w+)", span):
            if name not in bench_names:
                problems.append(f"{where}: cargo bench --bench {name}: no such bench in Cargo.toml")
        for name in re.findall(r"cargo test (?:[-\w ]*? )?--test (\w+)", span):
            if not (ROOT / "tests" / f"{name}.rs").exists():
                problems.append(f"{where}: cargo test --test {name}: no tests/{name}.rs")
        for sub in re.findall(r"cargo xtask (\w+)", span):
            if sub not in XTASK_COMMANDS:
                problems.append(f"{where}: cargo xtask {sub}: no such subcommand")
        for program in re.findall(r"\.venv/bin/([\w.-]+)", span):
            if not (ROOT / ".venv/bin" / program).exists():
                problems.append(f"{where}: .venv/bin/{program} does not exist (after scripts/setup)")
    return problems


def check_summary() -> list[str]:
    summary = DOCS / "SUMMARY.md"
    listed = {(DOCS / target).resolve() for target in LINK.findall(summary.read_text())}
    problems = [f"docs/SUMMARY.md: lists {p.name}, which does not exist" for p in listed if not p.exists()]
    for page in DOCS.glob("*.md"):
        if page.name != "SUMMARY.md" and page.resolve() not in listed:
            problems.append(f"docs/{page.name}: not in docs/SUMMARY.md, so not in the book")
    return problems


def main() -> int:
    problems = check_summary()
    for page in pages():
        text = page.read_text()
        problems += check_links(page, text) + check_code(page, text)
    for problem in problems:
        print(problem)
    print(f"check_docs: {len(pages())} pages, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

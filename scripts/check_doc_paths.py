#!/usr/bin/env python3
"""Every repository path the docs name exists: docs/*.md and README.md are read for paths under the
project's top folders (src/, include/, tests/, ...), so a moved or deleted file cannot leave a doc
pointing at nothing. Globs (src/cli/mpi_*.cpp) must match at least one file. Exit 1 naming each
missing path with its file and line."""
import glob
import pathlib
import re
import sys

TOP = ("src", "include", "tests", "scripts", "bench", "python", "cmake", "datasets", "fuzz", "docs",
       "examples", "data")
# A path: a top folder, then path characters; stops at spaces, backticks, quotes, brackets, commas.
PATH = re.compile(r"(?<![\w./-])((?:%s)/[\w.*/+-]*(?:\{[\w,]+\})?[\w*/}]?)" % "|".join(TOP))
# A placeholder segment in capitals (src/registry/NAME_entry.cpp) stands for any name.
PLACEHOLDER = re.compile(r"(^|/)[A-Z]{2,}(_|\.|/|$)")


def expand_braces(path: str):
    """src/a.{hpp,cpp} -> src/a.hpp, src/a.cpp (one brace group, as the docs write them)."""
    match = re.search(r"\{([\w,]+)\}", path)
    if not match:
        return [path]
    return [path[:match.start()] + part + path[match.end():] for part in match.group(1).split(",")]
# Generated or per-run locations that docs describe but a checkout does not hold.
GENERATED = ("datasets/generated", "datasets/sph/generated", "docs/figures/generated")


def example_files(root: pathlib.Path):
    """Files the route examples (tests/examples/*.patch) create: the docs name them as the example's."""
    made = set()
    for patch in (root / "tests" / "examples").glob("*.patch"):
        lines = patch.read_text(encoding="utf-8").splitlines()
        for before, after in zip(lines, lines[1:]):
            if before == "--- /dev/null" and after.startswith("+++ b/"):
                made.add(after[len("+++ b/"):])
    return made


def missing_paths(root: pathlib.Path):
    docs = sorted((root / "docs").glob("*.md")) + [root / "README.md"]
    made = example_files(root)
    for doc in docs:
        for number, line in enumerate(doc.read_text(encoding="utf-8").splitlines(), 1):
            for match in PATH.finditer(line):
                path = match.group(1).rstrip("/.")
                if path.startswith(GENERATED):
                    continue
                if PLACEHOLDER.search(path):
                    path = PLACEHOLDER.sub(lambda m: m.group(1) + "*" + m.group(2), path)
                for one in expand_braces(path):
                    if one not in made and not glob.glob(str(root / one)):
                        yield doc, number, one


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    missing = list(missing_paths(root))
    for doc, number, path in missing:
        print(f"{doc.relative_to(root)}:{number}: names {path}, which does not exist")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Format knowledge lives in one table (src/io/core/format_table.cpp, include/brink/formats.hpp): no
other source file compares or lists a file extension as a string literal. Comments are not code and are
skipped; tests may name extensions freely. Exit 1 naming each file:line."""
import pathlib
import re
import sys

EXTENSIONS = ("xyz|txt|dat|csv|ply|vtk|vtu|vtp|pvtu|pvd|h5|hdf5|bgeo|bgeo\\.gz|gz|npz|raw3f|obj|stl|svg|out")
LITERAL = re.compile(r'"\.(%s)"' % EXTENSIONS, re.IGNORECASE)
TABLE = {"src/io/core/format_table.cpp", "include/brink/formats.hpp"}
FOLDERS = ("src", "include", "python/src", "python/brink")


def code_part(line):
    """The line without a // comment (a // inside a string literal ends nothing here: none has one)."""
    at = line.find("//")
    return line if at < 0 else line[:at]


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    found = []
    for folder in FOLDERS:
        for path in sorted((root / folder).rglob("*")):
            if path.suffix not in (".cpp", ".hpp", ".h", ".py", ".pyi") or not path.is_file():
                continue
            name = path.relative_to(root).as_posix()
            if name in TABLE:
                continue
            in_docstring = False
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                python = path.suffix in (".py", ".pyi")
                if python and line.count('"""') % 2 == 1:
                    in_docstring = not in_docstring
                    continue
                if in_docstring:
                    continue  # prose, like a comment
                code = line.split("#")[0] if python else code_part(line)
                if LITERAL.search(code):
                    found.append(f"{name}:{number}: {line.strip()}")
    for f in found:
        print(f"{f}\n  -> a file extension outside the format table (brink/formats.hpp)")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())

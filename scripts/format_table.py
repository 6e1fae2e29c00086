#!/usr/bin/env python3
"""Writes the table of docs/formats.md from brink's own format table (brink.formats()), between its
<!-- format-table --> markers; --check exits 1 when the file differs (python/tests/test_formats.py
runs that). Usage: PYTHONPATH=build/python scripts/format_table.py [--check] [docs/formats.md]"""
import pathlib
import sys

import brink

BEGIN, END = "<!-- format-table begin -->", "<!-- format-table end -->"


def mark(value):
    return "✓" if value is True else ("" if value is False else value)


def table():
    rows = ["| extension | read as | particles written as | mesh | curves | normals | .pvd frame | MPI shares | also read as .gz | what |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for f in brink.formats():
        written = f["particles_as"] + (f" (as .{f['alias_of']})" if f["alias_of"] else "")
        rows.append("| `{}` | {} | {} | {} | {} | {} | {} | {} | {} | {} |".format(
            f["extension"], f["reads_as"], written, f["mesh_as"], f["curves_as"], mark(f["normals"]),
            mark(f["in_collection"]), mark(f["ranges"]), mark(f["gzip"]), f["what"]))
    return "\n".join(rows)


def render(text):
    start, end = text.index(BEGIN) + len(BEGIN), text.index(END)
    return text[:start] + "\n" + table() + "\n" + text[end:]


def main(argv):
    check = "--check" in argv
    paths = [a for a in argv if a != "--check"]
    path = pathlib.Path(paths[0] if paths else pathlib.Path(__file__).parent.parent / "docs" / "formats.md")
    text = path.read_text(encoding="utf-8")
    new = render(text)
    if check:
        if new != text:
            print(f"{path}: its format table is not brink.formats(); run scripts/format_table.py")
            return 1
        return 0
    path.write_text(new, encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

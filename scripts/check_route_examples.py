#!/usr/bin/python3
"""The routes docs/architecture.md gives a newcomer, kept true: each example in tests/examples/ is the
route done once (a patch against this tree, made in a branch where it built and its tests passed), and
this check fails when the patch no longer applies to the tree or when the files it touches are not the
ones the route lists (the paragraph's "Files:" line). Exit 1 naming what drifted.

    /usr/bin/python3 scripts/check_route_examples.py [SOURCE_DIR]
"""
import os
import re
import subprocess
import sys

# The example, and the heading of the section of docs/architecture.md that gives its route.
EXAMPLES = {"tests/examples/add_format.patch": "## Adding a file format",
            "tests/examples/add_surface_method.patch": "**Adding a surface method**"}


def touched(patch_text):
    files = set()
    for line in patch_text.splitlines():
        match = re.match(r"\+\+\+ b/(\S+)", line)
        if match:
            files.add(match.group(1))
    return files


def route_files(architecture, heading):
    section = architecture.split(heading, 1)[1].split("\n## ", 1)[0]
    match = re.search(r"Files(?: touched)? \((\d+)\):(.*?)\.\s", section, re.S)  # to the sentence end
    if not match:
        raise SystemExit(f"docs/architecture.md: '{heading}' has no 'Files (N): ...' line")
    listed = set(re.findall(r"`([^`]+\.[a-zA-Z]+)`", match.group(2)))
    return int(match.group(1)), listed


def applies(root, patch):
    if os.path.isdir(os.path.join(root, ".git")) or os.path.isfile(os.path.join(root, ".git")):
        command = ["git", "-C", root, "apply", "--check", patch]
    else:
        command = ["patch", "-p1", "--dry-run", "-d", root, "-i", patch]
    run = subprocess.run(command, capture_output=True, text=True)
    return run.returncode == 0, (run.stderr or run.stdout).strip()


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), ".."))
    with open(os.path.join(root, "docs", "architecture.md")) as f:
        architecture = f.read()
    failures = []
    for example, heading in EXAMPLES.items():
        path = os.path.join(root, example)
        with open(path) as f:
            files = touched(f.read())
        count, listed = route_files(architecture, heading)
        if files != listed or count != len(files):
            failures.append(f"{example} touches {sorted(files)}; docs/architecture.md '{heading}' lists "
                            f"{count}: {sorted(listed)}")
        ok, why = applies(root, path)
        if not ok:
            failures.append(f"{example} no longer applies to the tree (redo the route in a branch and "
                            f"regenerate it with git diff): {why}")
    for failure in failures:
        print(failure)
    if failures:
        sys.exit(1)
    print(f"{len(EXAMPLES)} route example(s) apply and touch the files their routes list")


if __name__ == "__main__":
    main()

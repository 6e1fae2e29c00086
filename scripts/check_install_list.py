#!/usr/bin/python3
"""Checks that scripts/install-deps.sh installs every Debian package the build and the tests use.

A package installed by hand hides a missing install step: the check resolves what brink really uses
to the Debian packages that own it, and fails unless each is installed by the list (or is a
dependency of a listed package, or essential):
- every header the compiler read (the build's .o.d dependency files) and every library the linker was
  given (link.txt), for the build folder given;
- every third-party Python module imported by the files that `make test` and `make bench` run
  (python/, tests/, examples/, bench/, datasets/tests/, datasets/brinkdata/, and setup.py, which
  python/tests/test_wheel.py runs through pip); an import that is
  guarded (try/except ImportError, pytest.importorskip("m"), find_spec("m")) may come from the
  --with-datasets list instead, as may every import of datasets/, scripts/ and fuzz/.

Usage: scripts/check_install_list.py BUILD_DIR [--install-script PATH]
Exit 0 when every package is covered; 1 with one line per missing package (what needs it).
"""
import argparse
import ast
import importlib.util
import os
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
# Folders whose Python files make test / make bench run, directly or as imports of the tests.
TESTED = ("python/", "tests/", "examples/", "bench/", "datasets/tests/", "datasets/brinkdata/", "setup.py")
GUARD_CALLS = {"importorskip", "find_spec"}


def listed_packages(script, with_datasets):
    args = [str(script), "--list"] + (["--with-datasets"] if with_datasets else [])
    return set(subprocess.run(args, check=True, capture_output=True, text=True).stdout.split())


def installed_packages():
    """name -> (depends: list of alternatives lists, essential) for every installed package."""
    out = subprocess.run(["dpkg-query", "-W", "-f=${Package}\t${Status}\t${Essential}\t${Pre-Depends}, ${Depends}\n"],
                         check=True, capture_output=True, text=True).stdout
    packages = {}
    for line in out.splitlines():
        name, status, essential, depends = line.split("\t")
        if not status.endswith("installed") or status.split()[-1] != "installed":
            continue
        alternatives = []
        for clause in depends.split(","):
            names = [re.sub(r"[\s(:].*", "", a.strip()) for a in clause.split("|") if a.strip()]
            if names:
                alternatives.append(names)
        packages[name] = (alternatives, essential == "yes")
    return packages


def closure(roots, packages):
    """The listed packages with everything they depend on (Depends, Pre-Depends), and the essential set."""
    seen = set()
    stack = [p for p in roots if p in packages] + [p for p, (_, essential) in packages.items() if essential]
    while stack:
        name = stack.pop()
        if name in seen:
            continue
        seen.add(name)
        for names in packages[name][0]:
            stack.extend(n for n in names if n in packages and n not in seen)
    return seen


def path_owners():
    """Installed path -> package, from dpkg's file lists (one read instead of a dpkg -S per path)."""
    owners = {}
    for listing in pathlib.Path("/var/lib/dpkg/info").glob("*.list"):
        package = listing.name[:-len(".list")].split(":")[0]
        for line in listing.read_text(errors="replace").splitlines():
            owners.setdefault(line, package)
    return owners


def owner_of(path, owners):
    """The package owning path, trying its spellings with and without merged /usr and symlinks."""
    resolved = os.path.realpath(path)
    for candidate in (path, resolved):
        for spelling in (candidate, candidate.removeprefix("/usr"), "/usr" + candidate):
            if spelling in owners:
                return owners[spelling]
    return None


def build_inputs(build_dir):
    """System headers and libraries the build used: {path: where it was seen}."""
    used = {}
    source, build = str(ROOT), str(pathlib.Path(build_dir).resolve())
    for depfile in pathlib.Path(build_dir).rglob("*.o.d"):
        for token in depfile.read_text(errors="replace").split():
            path = token.rstrip(":")
            if path.startswith("/") and not path.startswith((source, build, "/tmp")):
                used.setdefault(path, f"compiling {depfile.relative_to(build_dir)}")
    search = ["/usr/lib/x86_64-linux-gnu", "/usr/lib", "/lib/x86_64-linux-gnu"]
    for link in pathlib.Path(build_dir).rglob("link.txt"):
        text = link.read_text(errors="replace")
        where = f"linking {link.parent.relative_to(build_dir)}"
        for path in re.findall(r"(/usr/[^\s;]+\.(?:so[.0-9]*|a))", text):
            used.setdefault(path, where)
        for name in re.findall(r"(?:^|\s)-l([A-Za-z0-9_+.-]+)", text):
            for folder in search:
                for suffix in (".so", ".a"):
                    if os.path.exists(f"{folder}/lib{name}{suffix}"):
                        used.setdefault(f"{folder}/lib{name}{suffix}", where)
                        break
                else:
                    continue
                break
    return used


class Imports(ast.NodeVisitor):
    """Top-level module names imported by one file, each with whether the import is guarded."""

    def __init__(self):
        self.found = {}  # name -> (line, guarded)
        self.guarded_names = set()
        self.try_depth = 0

    def visit_Try(self, node):
        catches = any(isinstance(h.type, (ast.Name, ast.Tuple)) and
                      {"ImportError", "ModuleNotFoundError", "Exception"} & {n.id for n in ast.walk(h.type)
                                                                           if isinstance(n, ast.Name)}
                      for h in node.handlers if h.type is not None)
        self.try_depth += catches
        for child in node.body:
            self.visit(child)
        self.try_depth -= catches
        for child in node.handlers + node.orelse + node.finalbody:
            self.visit(child)

    def add(self, name, node):
        top = name.split(".")[0]
        line, guarded = self.found.get(top, (node.lineno, True))
        self.found[top] = (min(line, node.lineno), guarded and self.try_depth > 0)

    def visit_Import(self, node):
        for alias in node.names:
            self.add(alias.name, node)

    def visit_ImportFrom(self, node):
        if node.level == 0 and node.module:
            self.add(node.module, node)

    def visit_Call(self, node):
        name = getattr(node.func, "attr", getattr(node.func, "id", None))
        if name in GUARD_CALLS and node.args and isinstance(node.args[0], ast.Constant):
            top = str(node.args[0].value).split(".")[0]
            self.guarded_names.add(top)
            if name == "importorskip":  # an import too: the test runs only where it is installed
                line, guarded = self.found.get(top, (node.lineno, True))
                self.found[top] = (min(line, node.lineno), guarded)
        self.generic_visit(node)


def python_imports():
    """{module: [(file:line, needed_by_tests)]} for third-party modules in the repository's files."""
    files = subprocess.run(["git", "ls-files", "*.py"], cwd=ROOT, check=True, capture_output=True,
                           text=True).stdout.split()
    local = {pathlib.Path(f).stem for f in files} | {p for f in files for p in pathlib.Path(f).parts[:-1]}
    modules = {}
    for name in files:
        visitor = Imports()
        visitor.visit(ast.parse((ROOT / name).read_text(), name))
        tested = name.startswith(TESTED)
        for module, (line, guarded) in visitor.found.items():
            if module in sys.stdlib_module_names or module in local or module == "__future__":
                continue
            needed = tested and not guarded and module not in visitor.guarded_names
            modules.setdefault(module, []).append((f"{name}:{line}", needed))
    return modules


def module_path(module):
    try:
        spec = importlib.util.find_spec(module)
    except (ImportError, ValueError):
        return None
    if spec is None:
        return None
    if spec.origin and spec.origin not in ("built-in", "frozen", "namespace"):
        return spec.origin
    locations = list(spec.submodule_search_locations or [])
    return locations[0] if locations else None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build_dir")
    parser.add_argument("--install-script", default=str(ROOT / "scripts/install-deps.sh"))
    args = parser.parse_args()

    packages = installed_packages()
    default = closure(listed_packages(args.install_script, False), packages)
    everything = closure(listed_packages(args.install_script, True), packages)
    owners = path_owners()
    problems = {}

    for path, where in sorted(build_inputs(args.build_dir).items()):
        package = owner_of(path, owners)
        if package is None:
            problems.setdefault(f"(no package owns {path})", where)
        elif package not in default:
            problems.setdefault(package, f"{where}: {path}")

    for module, uses in sorted(python_imports().items()):
        needed = [where for where, need in uses if need]
        path = module_path(module)
        package = owner_of(path, owners) if path else None
        if package is None:
            if needed:  # a test imports it unconditionally: it must be installed from Debian
                problems.setdefault(f"(Python module {module!r} not installed from a Debian package)",
                                    needed[0])
            continue
        if needed and package not in default:
            problems.setdefault(package, f"Python module {module!r} imported by {needed[0]}")
        elif package not in everything:
            problems.setdefault(package, f"Python module {module!r} imported by {uses[0][0]} "
                                         "(not even in the --with-datasets list)")

    for package, where in sorted(problems.items()):
        print(f"missing from {os.path.relpath(args.install_script, ROOT)}: {package}  <- {where}")
    if problems:
        return 1
    print(f"install list covers the build ({len(default)} packages with their dependencies) "
          "and every Python import")
    return 0


if __name__ == "__main__":
    sys.exit(main())

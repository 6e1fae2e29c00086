#!/usr/bin/python3
"""The layering of src/, checked: a folder includes the internal headers of its own folder and of
folders in lower layers only (so no cycle between folders); the folder libraries of CMake
(brink_folder_library(NAME USES ...) in src/**/CMakeLists.txt, cmake/folder_library.cmake) use lower
layers only, so the build enforces the same rule for includes and symbols; and every public header
brink/X.hpp is implemented in src/X/ or names where in its first two lines ("Implemented in src/F/",
"this header alone"). Prints each breach and exits 1.

    /usr/bin/python3 scripts/check_layers.py [SOURCE_DIR]
"""
import os
import re
import sys

# Lowest first. A folder may include what its own layer's folder has and what lower layers have.
LAYERS = [
    ["."],                                     # src/*.hpp: what a left-out part says (not_built.hpp)
    ["validation"],                            # positions and option ranges, interrupts
    ["spatial"],                               # grids, neighbour cells
    ["hull", "implicit", "band", "sph", "io/core"],  # convex hulls; fields of oriented points; the band's
                                               # grid (2D and 3D); SPH kernels;
                                               # what the formats are made of (files, bytes, the table)
    ["hpr", "exact", "methods", "curve", "io"],  # the detectors; 2D curves; the formats (io/formats/)
    ["registry", "sampling", "surface"],       # every method by name; rho; 3D surfaces
    ["reconstruct"],                           # the Sec. 5 chain
    ["mpi"],                                   # MPI: shares, farms, pieces, the shared band surface
    ["cli"],                                   # the command line
]
LAYER_OF = {folder: level for level, folders in enumerate(LAYERS) for folder in folders}
INCLUDE = re.compile(r'\s*#\s*include\s+"([^"]+)"')


# Subfolders that are layers of their own (and folder libraries: brink_io_core); the rest of a folder,
# its other subfolders included (io/formats/), is the folder's layer.
SUBFOLDER_LAYERS = ("io/core",)


def layer_folder(relative):
    """The layer's folder name of a path relative to src/ ("io/core/gzip.hpp" -> "io/core")."""
    for sub in SUBFOLDER_LAYERS:
        if relative == sub or relative.startswith(sub + "/"):
            return sub
    return relative.split("/")[0]


def folder_of(source_root, path):
    return layer_folder(os.path.relpath(os.path.dirname(path), source_root).replace(os.sep, "/"))


def include_breaches(root):
    src = os.path.join(root, "src")
    breaches = []
    for directory, _, files in os.walk(src):
        for name in sorted(files):
            if not name.endswith((".cpp", ".hpp", ".h", ".c")):
                continue
            path = os.path.join(directory, name)
            folder = folder_of(src, path)
            if folder not in LAYER_OF:
                breaches.append(f"{os.path.relpath(path, root)}: folder src/{folder}/ has no layer in {__file__}")
                continue
            with open(path, errors="replace") as text:
                for number, line in enumerate(text, 1):
                    match = INCLUDE.match(line)
                    if not match or match.group(1).startswith("brink/"):
                        continue
                    included = match.group(1)
                    target = layer_folder(included) if "/" in included else "."
                    if not os.path.exists(os.path.join(src, included)):
                        continue  # a header beside the file, by its own name
                    if target == folder:
                        continue
                    if target not in LAYER_OF or LAYER_OF[target] >= LAYER_OF[folder]:
                        breaches.append(f"{os.path.relpath(path, root)}:{number}: src/{folder}/ (layer "
                                        f"{LAYER_OF[folder]}) includes {included} (src/{target}/, layer "
                                        f"{LAYER_OF.get(target, '?')}): only lower layers")
    return breaches


FOLDER_LIBRARY = re.compile(r"brink_folder_library\((\w+)([^)]*)\)")
# Folder libraries named otherwise than their folder: features is src/features.cpp (layer "."), io_core
# is src/io/core/.
LIBRARY_FOLDER = {"features": ".", "io_core": "io/core"}


def cmake_breaches(root):
    """Each brink_folder_library(NAME USES A B ...) of src/: every used library in a lower layer."""
    breaches = []
    src = os.path.join(root, "src")
    for directory, _, files in os.walk(src):
        if "CMakeLists.txt" not in files:
            continue
        path = os.path.join(directory, "CMakeLists.txt")
        with open(path) as text:
            for match in FOLDER_LIBRARY.finditer(text.read()):
                name, arguments = match.group(1), match.group(2).split()
                uses = arguments[arguments.index("USES") + 1:] if "USES" in arguments else []
                uses = uses[:next((i for i, w in enumerate(uses) if w.isupper()), len(uses))]
                folder = LIBRARY_FOLDER.get(name, name)
                where = os.path.relpath(path, root)
                if folder not in LAYER_OF:
                    breaches.append(f"{where}: folder library {name} has no layer in {__file__}")
                    continue
                for used in uses:
                    target = LIBRARY_FOLDER.get(used, used)
                    if target not in LAYER_OF or LAYER_OF[target] >= LAYER_OF[folder]:
                        breaches.append(f"{where}: {name} (layer {LAYER_OF[folder]}) uses {used} (layer "
                                        f"{LAYER_OF.get(target, '?')}): only lower layers")
    return breaches


def header_breaches(root):
    breaches = []
    include = os.path.join(root, "include", "brink")
    for name in sorted(os.listdir(include)):
        if not name.endswith(".hpp"):
            continue
        with open(os.path.join(include, name)) as text:
            head = text.readline() + text.readline()
        stem = name[:-4]
        named = re.findall(r"src/([a-z_]+)(/|\.cpp)", head)
        if named:
            for folder, end in named:
                where = os.path.join(root, "src", folder + (".cpp" if end == ".cpp" else ""))
                if not os.path.exists(where):
                    breaches.append(f"include/brink/{name}: names src/{folder}{end}, which does not exist")
        elif "this header alone" not in head and not os.path.isdir(os.path.join(root, "src", stem)):
            breaches.append(f"include/brink/{name}: no src/{stem}/, and its first two lines name no "
                            "'src/FOLDER/' it is implemented in (nor 'this header alone')")
    return breaches


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
    breaches = include_breaches(root) + cmake_breaches(root) + header_breaches(root)
    for breach in breaches:
        print(breach)
    if breaches:
        sys.exit(1)
    print(f"src/: {sum(len(l) for l in LAYERS)} folders in {len(LAYERS)} layers, no include upward; "
          "no folder library using its own or a higher layer; every public header's implementation named")


if __name__ == "__main__":
    main()

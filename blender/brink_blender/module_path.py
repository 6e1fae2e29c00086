"""Finding the Python module brink from inside Blender: the folder the add-on's preferences name, then
the one installed or built beside the add-on, then wherever Blender's Python looks (PYTHONPATH)."""
import glob
import importlib
import os
import sys

_error = None   # why the last import failed, for the panel
_module = None  # brink.blender_support once imported: Python keeps the first import anyway


def candidates(preferred=""):
    """The folders that may hold the package brink, in the order they are tried."""
    here = os.path.dirname(os.path.realpath(__file__))
    version = f"python{sys.version_info[0]}.{sys.version_info[1]}"
    found = [preferred] if preferred else []
    found.append(os.path.join(here, "..", "..", "python"))  # build tree: <build>/blender/brink_blender
    prefix = os.path.join(here, "..", "..", "..", "..")      # installed: <prefix>/share/brink/blender/brink_blender
    found += sorted(glob.glob(os.path.join(prefix, "lib*", version, "*-packages")))
    return [os.path.abspath(path) for path in found]


def support(preferred=""):
    """brink.blender_support, or None (error() says why). Looked for until found (every frame change
    and panel redraw asks), then kept."""
    global _error, _module
    if _module is not None:
        return _module
    for path in candidates(preferred):
        package = os.path.join(path, "brink")
        if os.path.isfile(os.path.join(package, "blender_support.py")) and glob.glob(os.path.join(package, "_brink*")):
            if path not in sys.path:
                sys.path.insert(0, path)
            break
    try:
        module = importlib.import_module("brink.blender_support")
    except ImportError as exception:
        _error = (f"Blender's Python {sys.version_info[0]}.{sys.version_info[1]} cannot import brink "
                  f"({exception}): set the folder that holds it in the add-on's preferences (the build "
                  "tree's build/python, or where cmake --install put it)")
        return None
    _error, _module = None, module
    return module


def error():
    return _error

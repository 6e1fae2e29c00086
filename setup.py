"""The wheel's one extension, _brink, and the Poisson plug-in beside it, built by brink's CMake.

pyproject.toml holds the metadata; this file only tells setuptools how to build the binaries. CMake
configures a build of the Python module alone (no CLI, tests or benchmarks) in the build folder, or
reuses the CMake build folder named by $BRINK_CMAKE_BUILD_DIR (the tests do: nothing is rebuilt).
"""
import os
import pathlib
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent
PLUGIN = "libbrink_open3d.so"


def cache_value(build_dir, name):
    """A CMakeCache.txt entry's value, or None."""
    cache = build_dir / "CMakeCache.txt"
    for line in cache.read_text().splitlines() if cache.exists() else []:
        if line.startswith(name + ":"):
            return line.split("=", 1)[1]
    return None


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = pathlib.Path(os.environ.get("BRINK_CMAKE_BUILD_DIR") or
                                 pathlib.Path(self.build_temp).resolve() / "cmake")
        if not (build_dir / "CMakeCache.txt").exists():
            subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
                            f"-DPython_EXECUTABLE={sys.executable}", "-DBUILD_TESTING=OFF",
                            "-DBRINK_BUILD_CLI=OFF", "-DBRINK_BUILD_BENCHMARKS=OFF",
                            "-DBRINK_BUILD_PYTHON=ON"], check=True)
        with_plugin = cache_value(build_dir, "BRINK_WITH_OPEN3D") not in ("OFF", "FALSE", "0")
        targets = ["_brink"] + (["brink_open3d"] if with_plugin else [])
        subprocess.run(["cmake", "--build", str(build_dir), "-j", str(os.cpu_count() or 1), "--target",
                        *targets], check=True)
        package = pathlib.Path(self.get_ext_fullpath(ext.name)).parent
        package.mkdir(parents=True, exist_ok=True)
        built = sorted((build_dir / "python/brink").glob("_brink*.so"))
        if len(built) != 1:
            sys.exit(f"setup.py: expected one _brink module in {build_dir}/python/brink, found {built}")
        shutil.copy2(built[0], self.get_ext_fullpath(ext.name))
        # The plug-in goes beside the module, where the library looks for it first (dladdr).
        if with_plugin:
            shutil.copy2(build_dir / "lib" / PLUGIN, package / PLUGIN)
        else:  # setuptools keeps its build folder between runs: no plug-in of an earlier build
            (package / PLUGIN).unlink(missing_ok=True)


# setuptools' own scratch (build/, brink.egg-info) in build-wheel/, clear of CMake's build/ folder.
SCRATCH = ROOT / "build-wheel"
SCRATCH.mkdir(exist_ok=True)
setup(ext_modules=[Extension("brink._brink", sources=[])], cmdclass={"build_ext": CMakeBuild},
      options={"build": {"build_base": str(SCRATCH / "setuptools")}, "egg_info": {"egg_base": str(SCRATCH)}})

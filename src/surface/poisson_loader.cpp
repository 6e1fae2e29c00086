// screened_poisson(): loads the Screened Poisson module on first use (see poisson_module.h) and
// calls it. Where it looks: $BRINK_POISSON_MODULE when set; else beside the file that holds this code
// (found with dladdr: the Python module _brink in a wheel or site-packages, libbrink.so, or the CLI)
// and in its brink/ folder (lib/brink/ beside an installed libbrink.so); then the build tree's lib/
// (a build run in place), lib/brink/ of the installation prefix and of the folder above the program.
#include <dlfcn.h>
#include <fmt/format.h>

#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "brink/error.hpp"
#include "surface/poisson.hpp"
#include "surface/poisson_module.h"

#ifndef BRINK_POISSON_MODULE_NAME
#define BRINK_POISSON_MODULE_NAME "libbrink_open3d.so"
#endif

namespace brink::surface {
namespace {

struct Module {
  brink_poisson_fn run = nullptr;
  brink_poisson_free_fn release = nullptr;
  brink_poisson_library_fn library = nullptr;
  std::string error;  // why it could not be loaded
};

// $BRINK_POISSON_MODULE alone when it is set (so that a wrong one is reported, not passed over).
std::vector<std::string> candidates() {
  if (const char* given = std::getenv("BRINK_POISSON_MODULE"); given && *given) return {given};
  std::vector<std::string> paths;
  Dl_info self{};
  if (dladdr(reinterpret_cast<const void*>(&candidates), &self) && self.dli_fname && *self.dli_fname) {
    std::error_code ec;
    const auto here = std::filesystem::weakly_canonical(self.dli_fname, ec).parent_path();
    if (!ec) {
      paths.push_back((here / BRINK_POISSON_MODULE_NAME).string());
      paths.push_back((here / "brink" / BRINK_POISSON_MODULE_NAME).string());
    }
  }
#ifdef BRINK_POISSON_BUILD_DIR
  paths.push_back(std::string(BRINK_POISSON_BUILD_DIR) + "/" + BRINK_POISSON_MODULE_NAME);
#endif
#ifdef BRINK_POISSON_INSTALL_DIR
  paths.push_back(std::string(BRINK_POISSON_INSTALL_DIR) + "/" + BRINK_POISSON_MODULE_NAME);
#endif
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec)
    paths.push_back((exe.parent_path().parent_path() / "lib" / "brink" / BRINK_POISSON_MODULE_NAME).string());
  return paths;
}

Module load() {
  Module m;
  std::string tried;
  for (const std::string& path : candidates()) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
      tried += "\n  " + path + " (missing)";
      continue;
    }
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      tried += "\n  " + path + " (" + dlerror() + ")";
      continue;
    }
    const auto version = reinterpret_cast<brink_poisson_version_fn>(dlsym(handle, "brink_poisson_version"));
    m.run = reinterpret_cast<brink_poisson_fn>(dlsym(handle, "brink_poisson"));
    m.release = reinterpret_cast<brink_poisson_free_fn>(dlsym(handle, "brink_poisson_free"));
    m.library = reinterpret_cast<brink_poisson_library_fn>(dlsym(handle, "brink_poisson_library"));
    if (version && version() == BRINK_POISSON_MODULE_VERSION && m.run && m.release && m.library) return m;
    tried += "\n  " + path + " (not a brink Poisson module of version " +
             std::to_string(BRINK_POISSON_MODULE_VERSION) + ")";
    dlclose(handle);
    m = {};
  }
  m.error = "tried:" + tried;
  return m;
}

const Module& module() {
  static std::once_flag once;
  static Module m;
  std::call_once(once, [] { m = load(); });
  return m;
}

}  // namespace

const char* poisson_library() {
  return module().library ? module().library() : "Open3D (module not loaded)";
}

SurfaceMesh screened_poisson(const std::vector<double>& points, const std::vector<double>& normals,
                             const PoissonSettings& settings) {
  const Module& m = module();
  // A missing or broken plug-in is the installation's fault, not brink's: an InputError (exit 1)
  // that says what is missing and how to get it.
  if (!m.run)
    throw InputError(fmt::format(
        "surface: Screened Poisson needs brink's plug-in {}, which was not found or did not load ({}); "
        "it is built with brink where libopen3d-dev is installed and installed beside the library "
        "(lib/brink/) and the Python module: reinstall brink with it, or set BRINK_POISSON_MODULE to "
        "its path",
        BRINK_POISSON_MODULE_NAME, m.error));
  brink_poisson_mesh out{};
  char error[512] = {};
  const int failed = m.run(points.data(), normals.data(), points.size() / 3, settings.depth, settings.scale,
                           settings.linear_fit ? 1 : 0, settings.threads, &out, error, sizeof error);
  SurfaceMesh mesh;
  if (!failed) {
    mesh.vertices.assign(out.vertices, out.vertices + 3 * out.vertex_count);
    mesh.triangles.assign(out.triangles, out.triangles + 3 * out.triangle_count);
  }
  m.release(&out);
  if (failed)
    throw InternalError(fmt::format("surface: Screened Poisson ({}) failed: {}", m.library(), error));
  return mesh;
}

}  // namespace brink::surface

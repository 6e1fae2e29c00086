// screened_poisson(): loads the Screened Poisson module on first use (see poisson_module.h) and
// calls it. Where it looks: $BRINK_POISSON_MODULE when set; else beside the file that holds this code
// (found with dladdr: the Python module _brink in a wheel or site-packages, libbrink.so, or the CLI)
// and in its brink/ folder (lib/brink/ beside an installed libbrink.so); then the build tree's lib/
// (a build run in place), lib/brink/ of the installation prefix and of the folder above the program.
#include <dlfcn.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <condition_variable>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "brink/error.hpp"
#include "surface/poisson.hpp"
#include "surface/poisson_module.h"
#include "validation/interrupt.hpp"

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

namespace {

// One solve, shared by the caller and the thread that runs it: whichever is last frees the result.
struct Solve {
  std::vector<double> points, normals;  // the thread's own copies: the caller may be gone
  PoissonSettings settings;
  brink_poisson_mesh out{};
  char error[512] = {};
  int failed = 0;
  std::mutex lock;
  std::condition_variable finished;
  bool done = false, abandoned = false;
};

// One solve at a time in the process, an abandoned one included (Open3D's solver was not made to
// run twice at once).
std::mutex& solver() {
  static std::mutex m;
  return m;
}

void run_solve(const Module& m, Solve& s, const std::vector<double>& points,
               const std::vector<double>& normals) {
  const std::lock_guard<std::mutex> one(solver());
  s.failed = m.run(points.data(), normals.data(), points.size() / 3, s.settings.depth, s.settings.scale,
                   s.settings.linear_fit ? 1 : 0, s.settings.threads, &s.out, s.error, sizeof s.error);
}

// Under a caller's interrupt poll (Python's Ctrl-C) Open3D's solve, which has no way to be stopped,
// runs on a thread of its own while the caller polls every 50 ms; on an interrupt the caller stops
// waiting and throws Interrupted at once, and the abandoned solve runs on to its end in the
// background (its CPU time is the price) and frees its own result. Without a poll it runs here.
std::shared_ptr<Solve> solve(const Module& m, const std::vector<double>& points,
                             const std::vector<double>& normals, const PoissonSettings& settings) {
  auto s = std::make_shared<Solve>();
  s->settings = settings;
  InterruptCheck stop;
  if (!stop.polled()) {
    run_solve(m, *s, points, normals);
    return s;
  }
  s->points = points;
  s->normals = normals;
  std::thread([&m, s] {
    run_solve(m, *s, s->points, s->normals);
    const std::lock_guard<std::mutex> guard(s->lock);
    s->done = true;
    if (s->abandoned) m.release(&s->out);
    s->finished.notify_all();
  }).detach();
  std::unique_lock<std::mutex> guard(s->lock);
  while (!s->done) {
    s->finished.wait_for(guard, std::chrono::milliseconds(50));
    if (s->done) break;
    guard.unlock();
    const bool interrupted = stop.requested();
    guard.lock();
    if (interrupted && !s->done) {
      s->abandoned = true;
      stop.throw_if_requested("surface: Screened Poisson");
    }
  }
  return s;
}

}  // namespace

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
  // The solver works in single precision: far from the origin (coordinates of 1e7 with a spacing of
  // 1) its octree could not tell the points apart and gave an open mesh. It gets them about the centre
  // of their box, and the mesh is moved back.
  std::array<double, 3> lo = {0.0, 0.0, 0.0}, hi = lo, centre = lo;
  for (std::size_t i = 0; i + 2 < points.size(); i += 3)
    for (int k = 0; k < 3; ++k) {
      lo[k] = i == 0 ? points[k] : std::min(lo[k], points[i + k]);
      hi[k] = i == 0 ? points[k] : std::max(hi[k], points[i + k]);
    }
  for (int k = 0; k < 3; ++k) centre[k] = 0.5 * (lo[k] + hi[k]);
  std::vector<double> centred(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) centred[i] = points[i] - centre[i % 3];
  const std::shared_ptr<Solve> s = solve(m, centred, normals, settings);
  SurfaceMesh mesh;
  if (!s->failed) {
    mesh.vertices.assign(s->out.vertices, s->out.vertices + 3 * s->out.vertex_count);
    mesh.triangles.assign(s->out.triangles, s->out.triangles + 3 * s->out.triangle_count);
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) mesh.vertices[i] += centre[i % 3];
  }
  m.release(&s->out);
  if (s->failed)
    throw InternalError(fmt::format("surface: Screened Poisson ({}) failed: {}", m.library(), s->error));
  return mesh;
}

}  // namespace brink::surface

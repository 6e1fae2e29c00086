// The Screened Poisson module: Open3D's CreateFromPointCloudPoisson (Kazhdan's PoissonRecon inside)
// behind the C interface of poisson_module.h. Built as its own shared module, the only code of brink
// that sees Open3D.
#include <omp.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/utility/Logging.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <memory>

#include "surface/poisson_module.h"

namespace {

// Open3D's log level and OpenMP's team settings, changed for one call and restored after it.
class CallSettings {
 public:
  CallSettings()
      : level_(open3d::utility::GetVerbosityLevel()),
        dynamic_(omp_get_dynamic()),
        threads_(omp_get_max_threads()) {
    open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
    omp_set_dynamic(0);
    omp_set_num_threads(1);
  }
  ~CallSettings() {
    open3d::utility::SetVerbosityLevel(level_);
    omp_set_dynamic(dynamic_);
    omp_set_num_threads(threads_);
  }
  CallSettings(const CallSettings&) = delete;
  CallSettings& operator=(const CallSettings&) = delete;

 private:
  open3d::utility::VerbosityLevel level_;
  int dynamic_;
  int threads_;
};

int fail(char* error, std::size_t size, const char* message) {
  if (size > 0) std::snprintf(error, size, "%s", message);
  return 1;
}

}  // namespace

extern "C" {

__attribute__((visibility("default"))) int brink_poisson_version() {
  return BRINK_POISSON_MODULE_VERSION;
}

__attribute__((visibility("default"))) const char* brink_poisson_library() {
  return "Open3D 0.16 (PoissonRecon)";
}

__attribute__((visibility("default"))) int brink_poisson(const double* points, const double* normals,
                                                         std::size_t count, int depth, double scale,
                                                         int linear_fit, int threads, brink_poisson_mesh* out,
                                                         char* error, std::size_t error_size) {
  *out = {};
  try {
    open3d::geometry::PointCloud cloud;
    cloud.points_.resize(count);
    cloud.normals_.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      cloud.points_[i] = {points[3 * i], points[3 * i + 1], points[3 * i + 2]};
      cloud.normals_[i] = {normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]};
    }
    // One thread, always: PoissonRecon's threaded splatting and solve add floating-point values in
    // whatever order the threads reach them, so 2 threads gave different meshes from run to run
    // (a 20K-point sphere at depth 7: two hashes in two runs; 1 thread: the same bytes every run, at
    // any load), and 4 threads crashed Open3D 0.16 ("elements bigger than block-size", then
    // SIGSEGV). The threads bought little: 14-18 s either way for 20K points at depth 8 here.
    // `threads` is brink's count for the other stages; the solve ignores it (docs/surfaces.md).
    (void)threads;
    const CallSettings call;
    const auto mesh = std::get<0>(open3d::geometry::TriangleMesh::CreateFromPointCloudPoisson(
        cloud, static_cast<std::size_t>(depth), 0.0f, static_cast<float>(scale), linear_fit != 0, 1));
    if (!mesh) return fail(error, error_size, "no mesh returned");
    out->vertex_count = mesh->vertices_.size();
    out->triangle_count = mesh->triangles_.size();
    out->vertices = static_cast<double*>(std::malloc(3 * sizeof(double) * (out->vertex_count + 1)));
    out->triangles = static_cast<unsigned*>(std::malloc(3 * sizeof(unsigned) * (out->triangle_count + 1)));
    if (!out->vertices || !out->triangles) return fail(error, error_size, "out of memory");
    for (std::size_t v = 0; v < out->vertex_count; ++v)
      for (int k = 0; k < 3; ++k) out->vertices[3 * v + k] = mesh->vertices_[v][k];
    for (std::size_t t = 0; t < out->triangle_count; ++t)
      for (int k = 0; k < 3; ++k) out->triangles[3 * t + k] = static_cast<unsigned>(mesh->triangles_[t][k]);
    return 0;
  } catch (const std::exception& e) {
    return fail(error, error_size, e.what());
  } catch (...) {
    return fail(error, error_size, "unknown exception");
  }
}

__attribute__((visibility("default"))) void brink_poisson_free(brink_poisson_mesh* mesh) {
  std::free(mesh->vertices);
  std::free(mesh->triangles);
  *mesh = {};
}

}  // extern "C"

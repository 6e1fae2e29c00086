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

// Open3D's log level and OpenMP's dynamic adjustment, changed for one call and restored after it.
class CallSettings {
 public:
  CallSettings() : level_(open3d::utility::GetVerbosityLevel()), dynamic_(omp_get_dynamic()) {
    open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
    omp_set_dynamic(1);
  }
  ~CallSettings() {
    open3d::utility::SetVerbosityLevel(level_);
    omp_set_dynamic(dynamic_);
  }
  CallSettings(const CallSettings&) = delete;
  CallSettings& operator=(const CallSettings&) = delete;

 private:
  open3d::utility::VerbosityLevel level_;
  int dynamic_;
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
    // PoissonRecon runs many short parallel loops. OpenMP threads spin between them unless
    // OMP_WAIT_POLICY=PASSIVE (read only at program start), and on a machine whose cores are busy a
    // spinning thread holds a core its partner needs: 2 threads took 71 s instead of 9 s here (40K
    // points, depth 8, load 10 on 2 cores). OpenMP's dynamic adjustment runs at most `threads`
    // threads, fewer when the load average says cores are busy: 9 s then, all cores when idle.
    const CallSettings call;
    const auto mesh = std::get<0>(open3d::geometry::TriangleMesh::CreateFromPointCloudPoisson(
        cloud, static_cast<std::size_t>(depth), 0.0f, static_cast<float>(scale), linear_fit != 0,
        threads > 0 ? threads : omp_get_max_threads()));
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

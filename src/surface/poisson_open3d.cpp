// screened_poisson() by Open3D's CreateFromPointCloudPoisson (Kazhdan's PoissonRecon inside).
#include <fmt/format.h>
#include <omp.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/TriangleMesh.h>
#include <open3d/utility/Logging.h>

#include <exception>

#include "brink/error.hpp"
#include "surface/poisson.hpp"

namespace brink::surface {
namespace {

// Open3D's log level and OpenMP's dynamic adjustment, changed for one call and restored after it.
class CallSettings {
 public:
  explicit CallSettings(bool dynamic)
      : level_(open3d::utility::GetVerbosityLevel()), dynamic_(omp_get_dynamic()) {
    open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
    omp_set_dynamic(dynamic);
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

}  // namespace

const char* poisson_library() {
  return "Open3D 0.16 (PoissonRecon)";
}

SurfaceMesh screened_poisson(const std::vector<double>& points, const std::vector<double>& normals,
                             const PoissonSettings& settings) {
  open3d::geometry::PointCloud cloud;
  const std::size_t n = points.size() / 3;
  cloud.points_.resize(n);
  cloud.normals_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    cloud.points_[i] = {points[3 * i], points[3 * i + 1], points[3 * i + 2]};
    cloud.normals_[i] = {normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]};
  }
  // PoissonRecon runs many short parallel loops. OpenMP threads spin between them unless
  // OMP_WAIT_POLICY=PASSIVE (read only at program start), and on a machine whose cores are busy a
  // spinning thread holds a core its partner needs: 2 threads took 71 s instead of 9 s here (40K
  // points, depth 8, load 10 on 2 cores). OpenMP's dynamic adjustment runs at most `threads` threads,
  // fewer when the load average says cores are busy: 9 s then, and all cores on an idle machine.
  const int threads = settings.threads > 0 ? settings.threads : omp_get_max_threads();
  std::shared_ptr<open3d::geometry::TriangleMesh> mesh;
  try {
    const CallSettings call(true);
    mesh = std::get<0>(open3d::geometry::TriangleMesh::CreateFromPointCloudPoisson(
        cloud, static_cast<std::size_t>(settings.depth), 0.0f, static_cast<float>(settings.scale),
        settings.linear_fit, threads));
  } catch (const std::exception& e) {
    throw InternalError(
        fmt::format("surface: Screened Poisson ({}) failed: {}", poisson_library(), e.what()));
  }
  if (!mesh)
    throw InternalError(fmt::format("surface: Screened Poisson ({}) returned no mesh", poisson_library()));
  SurfaceMesh out;
  out.vertices.resize(3 * mesh->vertices_.size());
  for (std::size_t v = 0; v < mesh->vertices_.size(); ++v)
    for (int k = 0; k < 3; ++k) out.vertices[3 * v + k] = mesh->vertices_[v][k];
  out.triangles.resize(3 * mesh->triangles_.size());
  for (std::size_t t = 0; t < mesh->triangles_.size(); ++t)
    for (int k = 0; k < 3; ++k) out.triangles[3 * t + k] = static_cast<std::uint32_t>(mesh->triangles_[t][k]);
  return out;
}

}  // namespace brink::surface

#include "mesh_distance.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace brink::test {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Triangle = Kernel::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Triangle>::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Point vertex(const brink::SurfaceMesh& m, std::uint32_t v) {
  return {m.vertices[3 * std::size_t(v)], m.vertices[3 * std::size_t(v) + 1],
          m.vertices[3 * std::size_t(v) + 2]};
}

}  // namespace

std::vector<std::array<double, 3>> sample_points(const brink::SurfaceMesh& m, std::size_t samples) {
  std::vector<std::array<double, 3>> points;
  for (std::size_t v = 0; v < m.vertex_count() && points.size() < samples; ++v)
    points.push_back({m.vertices[3 * v], m.vertices[3 * v + 1], m.vertices[3 * v + 2]});
  std::vector<double> cumulative;
  double total = 0.0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const Triangle tri(vertex(m, m.triangles[3 * t]), vertex(m, m.triangles[3 * t + 1]),
                       vertex(m, m.triangles[3 * t + 2]));
    total += std::sqrt(tri.squared_area());
    cumulative.push_back(total);
  }
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  while (points.size() < samples && total > 0) {
    const std::size_t t =
        std::lower_bound(cumulative.begin(), cumulative.end(), u(rng) * total) - cumulative.begin();
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Point p0 = vertex(m, m.triangles[3 * t]), p1 = vertex(m, m.triangles[3 * t + 1]),
                p2 = vertex(m, m.triangles[3 * t + 2]);
    const Point p = p0 + a * (p1 - p0) + b * (p2 - p0);
    points.push_back({p.x(), p.y(), p.z()});
  }
  return points;
}

DistanceStats distances(const brink::SurfaceMesh& from, const brink::SurfaceMesh& to, std::size_t samples) {
  return distances(sample_points(from, samples), to);
}

DistanceStats distances(const std::vector<std::array<double, 3>>& points, const brink::SurfaceMesh& to) {
  std::vector<Triangle> triangles;
  for (std::size_t t = 0; t < to.triangle_count(); ++t)
    triangles.emplace_back(vertex(to, to.triangles[3 * t]), vertex(to, to.triangles[3 * t + 1]),
                           vertex(to, to.triangles[3 * t + 2]));
  Tree tree(triangles.begin(), triangles.end());
  tree.accelerate_distance_queries();
  std::vector<double> d(points.size());
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::size_t i = 0; i < points.size(); ++i)
    d[i] = std::sqrt(tree.squared_distance(Point(points[i][0], points[i][1], points[i][2])));
  DistanceStats s;
  s.samples = d.size();
  if (d.empty()) return s;
  for (const double x : d) s.mean += x / static_cast<double>(d.size());
  std::sort(d.begin(), d.end());
  s.p95 = d[static_cast<std::size_t>(0.95 * static_cast<double>(d.size() - 1))];
  s.max = d.back();
  return s;
}

brink::SurfaceMesh read_obj(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  brink::SurfaceMesh m;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "v") {
      double x, y, z;
      s >> x >> y >> z;
      m.vertices.insert(m.vertices.end(), {x, y, z});
    } else if (tag == "f") {
      std::vector<std::uint32_t> f;
      std::string word;
      while (s >> word)
        f.push_back(static_cast<std::uint32_t>(std::stoul(word.substr(0, word.find('/'))) - 1));
      for (std::size_t k = 1; k + 1 < f.size(); ++k)
        m.triangles.insert(m.triangles.end(), {f[0], f[k], f[k + 1]});
    }
  }
  return m;
}

}  // namespace brink::test

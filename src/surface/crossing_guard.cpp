#include "surface/crossing_guard.hpp"

#include <algorithm>
#include <cmath>

#include "surface/triangle_crossing.hpp"

namespace brink::surface {

EditMesh::P3 CrossingGuard::centroid(std::uint32_t t) const {
  const std::uint32_t* x = e_.triangle(t);
  P3 c = {0, 0, 0};
  for (int k = 0; k < 3; ++k)
    for (int d = 0; d < 3; ++d) c[d] += e_.position(x[k])[d] / 3.0;
  return c;
}

// The cube index of coordinate x along axis d, clamped to the box (a point outside lands in its
// border cube, where the query's range finds it too); truncation, as x - lo_ is clamped to >= 0.
std::int64_t CrossingGuard::cube_of(double x, int d) const {
  const double i = (x - lo_[d]) / cube_;
  return i <= 0.0 ? 0 : std::min(n_[d] - 1, static_cast<std::int64_t>(i));
}

std::uint64_t CrossingGuard::key(const P3& p) const {
  return static_cast<std::uint64_t>((cube_of(p[2], 2) * n_[1] + cube_of(p[1], 1)) * n_[0] + cube_of(p[0], 0));
}

// The largest squared distance of t's corners from c.
double CrossingGuard::reach2(std::uint32_t t, const P3& c) const {
  double r = 0.0;
  for (int k = 0; k < 3; ++k) {
    const P3 p = e_.position(e_.triangle(t)[k]);
    r = std::max(
        r, (p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) + (p[2] - c[2]) * (p[2] - c[2]));
  }
  return r;
}

void CrossingGuard::build() {
  built_ = true;
  P3 hi = {-INFINITY, -INFINITY, -INFINITY};
  lo_ = {INFINITY, INFINITY, INFINITY};
  for (std::uint32_t v = 0; v < e_.vertex_count(); ++v) {
    const P3 p = e_.position(v);
    for (int d = 0; d < 3; ++d) lo_[d] = std::min(lo_[d], p[d]), hi[d] = std::max(hi[d], p[d]);
  }
  if (!(cube_ > 0.0) || !std::isfinite(cube_))  // no grid cell given: a 64th of the box
    cube_ = std::max({hi[0] - lo_[0], hi[1] - lo_[1], hi[2] - lo_[2], 1e-300}) / 64.0;
  const auto most = static_cast<std::int64_t>(std::max<std::size_t>(1024, e_.triangle_count()));
  for (;; cube_ *= 1.26) {  // memory in proportion to the mesh, not to its box
    for (int d = 0; d < 3; ++d)
      n_[d] = std::max<std::int64_t>(1, static_cast<std::int64_t>((hi[d] - lo_[d]) / cube_) + 1);
    if (n_[0] * n_[1] * n_[2] <= most) break;
  }
  std::vector<std::uint32_t> keys(e_.triangle_count(), UINT32_MAX);
  start_.assign(static_cast<std::size_t>(n_[0] * n_[1] * n_[2]) + 1, 0);
  double reach = 0.0;
  const double inverse = 1.0 / cube_;
  for (std::uint32_t t = 0; t < e_.triangle_count(); ++t) {
    if (!e_.alive(t)) continue;
    const std::uint32_t* x = e_.triangle(t);
    const P3 p[3] = {e_.position(x[0]), e_.position(x[1]), e_.position(x[2])};
    std::int64_t id = 0;
    for (int d = 2; d >= 0; --d) {
      const double c = (p[0][d] + p[1][d] + p[2][d]) * (1.0 / 3.0);
      double r = 0.0;
      for (int k = 0; k < 3; ++k) r = std::max(r, std::abs(p[k][d] - c));
      reach = std::max(reach, r);
      const double i = (c - lo_[d]) * inverse;  // inside the box: >= 0
      id = id * n_[d] + std::min(n_[d] - 1, static_cast<std::int64_t>(i));
    }
    keys[t] = static_cast<std::uint32_t>(id);
    ++start_[keys[t] + 1];
  }
  reach *= std::sqrt(3.0);  // from the largest offset along an axis to a distance
  reach_ = std::max(reach_, reach);
  for (std::size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
  filed_.resize(start_.back());
  std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
  for (std::uint32_t t = 0; t < e_.triangle_count(); ++t)
    if (keys[t] != UINT32_MAX) filed_[next[keys[t]]++] = t;
}

void CrossingGuard::insert(std::span<const std::uint32_t> triangles) {
  if (!built_) return;  // build() will see them
  for (const std::uint32_t t : triangles) {
    if (!e_.alive(t)) continue;
    const P3 c = centroid(t);
    reach_ = std::max(reach_, std::sqrt(reach2(t, c)));
    extra_[key(c)].push_back(t);
  }
}

bool CrossingGuard::crossing(std::uint32_t t, std::uint32_t u) const {
  return triangles_cross(e_.triangle(t), e_.triangle(u), [&](std::uint32_t v) { return e_.position(v); });
}

bool CrossingGuard::crosses(std::span<const std::uint32_t> edited) {
  if (!built_) build();
  resize_with_room<std::uint32_t>(seen_, e_.triangle_count(), 0);  // a cut's caps add triangles
  ++stamp_;
  candidates_.clear();
  boxes_.clear();
  // The edited triangles' boxes and the box of them all; the filed triangles whose centroids lie
  // within reach_ (and kDrift, for those moved since they were filed) of it.
  P3 lo = {INFINITY, INFINITY, INFINITY}, hi = {-INFINITY, -INFINITY, -INFINITY};
  for (const std::uint32_t t : edited) {
    std::array<P3, 2> box = {P3{INFINITY, INFINITY, INFINITY}, P3{-INFINITY, -INFINITY, -INFINITY}};
    if (e_.alive(t))
      for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d) {
          const double x = e_.position(e_.triangle(t)[k])[d];
          box[0][d] = std::min(box[0][d], x), box[1][d] = std::max(box[1][d], x);
        }
    boxes_.push_back(box);
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], box[0][d]), hi[d] = std::max(hi[d], box[1][d]);
  }
  if (!(lo[0] <= hi[0])) return false;  // none alive
  const double margin = reach_ + kDrift * cube_;
  std::int64_t a[3], b[3];
  for (int d = 0; d < 3; ++d) a[d] = cube_of(lo[d] - margin, d), b[d] = cube_of(hi[d] + margin, d);
  auto consider = [&](std::uint32_t u) {
    if (seen_[u] == stamp_ || !e_.alive(u)) return;
    seen_[u] = stamp_;
    candidates_.push_back(u);
  };
  for (std::int64_t k = a[2]; k <= b[2]; ++k)
    for (std::int64_t j = a[1]; j <= b[1]; ++j)
      for (std::int64_t i = a[0]; i <= b[0]; ++i) {
        const auto cube = static_cast<std::uint64_t>((k * n_[1] + j) * n_[0] + i);
        for (std::uint32_t f = start_[cube]; f < start_[cube + 1]; ++f) consider(filed_[f]);
        if (const auto it = extra_.find(cube); it != extra_.end())
          for (const std::uint32_t u : it->second) consider(u);
      }
  for (const std::uint32_t u : edited)  // the edited ones among themselves too
    if (u < seen_.size()) consider(u);
  for (const std::uint32_t u : candidates_) {
    const std::uint32_t* y = e_.triangle(u);
    P3 ulo = e_.position(y[0]), uhi = ulo;
    for (int k = 1; k < 3; ++k)
      for (int d = 0; d < 3; ++d) {
        const double x = e_.position(y[k])[d];
        ulo[d] = std::min(ulo[d], x), uhi[d] = std::max(uhi[d], x);
      }
    for (std::size_t i = 0; i < edited.size(); ++i) {
      const std::uint32_t t = edited[i];
      if (t == u || !e_.alive(t)) continue;
      const auto& box = boxes_[i];
      bool apart = false;
      for (int d = 0; d < 3; ++d) apart = apart || uhi[d] < box[0][d] || ulo[d] > box[1][d];
      if (!apart && crossing(t, u)) return true;
    }
  }
  return false;
}

}  // namespace brink::surface

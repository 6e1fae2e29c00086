// Runs the README's library snippet. The ```cpp blocks under the README's "## Library" heading are,
// in order, one function body (their #include lines move to the top of this file); the body may use
//   xyz     std::vector<double>: a 3D point set, interleaved x y z, spaced 0.01 (so rho 0.012 suits it)
//   frames  std::vector<std::vector<double>>: the frames of a run, each like xyz
//   use(x)  takes any value; given labels (std::vector<std::uint8_t>), it keeps them for the checks below
// and may declare whatever else it needs. The snippet must run without throwing and hand use() at least
// one set of labels.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <type_traits>
#include <vector>

#include "snippet_includes.inc"

namespace {

struct Use {
  std::vector<std::vector<std::uint8_t>> labels;
  int calls = 0;

  template <class T>
  void operator()(const T& value) {
    ++calls;
    if constexpr (std::is_convertible_v<const T&, const std::vector<std::uint8_t>&>) labels.push_back(value);
  }
};

// A cube of 12 x 12 x 12 particles at spacing 0.01: its outer layer (728 particles) is the exact
// 0.012-boundary.
std::vector<double> lattice() {
  std::vector<double> xyz;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      for (int k = 0; k < 12; ++k) xyz.insert(xyz.end(), {0.01 * i, 0.01 * j, 0.01 * k});
  return xyz;
}

void readme_snippet([[maybe_unused]] const std::vector<double>& xyz,
                    [[maybe_unused]] const std::vector<std::vector<double>>& frames,
                    [[maybe_unused]] Use& use) {
#include "snippet_body.inc"
}

}  // namespace

int main() {
  const std::vector<double> xyz = lattice();
  const std::vector<std::vector<double>> frames = {xyz, xyz};
  Use use;
  try {
    readme_snippet(xyz, frames, use);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "README snippet threw: %s\n", e.what());
    return 1;
  }
  // The labels handed to use() (any method's) are one per particle of the lattice, and neither all
  // boundary nor all interior: the snippet's calls ran on its data.
  const std::size_t n = xyz.size() / 3;
  bool ok = !use.labels.empty();
  for (const auto& labels : use.labels) {
    std::size_t flagged = 0;
    for (std::uint8_t flag : labels) flagged += flag != 0;
    std::printf("use(): %zu labels, %zu boundary\n", labels.size(), flagged);
    ok &= labels.size() == n && flagged > 0 && flagged < n;
  }
  std::printf("README snippet: use() called %d times\n", use.calls);
  if (!ok) std::fprintf(stderr, "README snippet: use() got no labels, or not labels of this lattice\n");
  return ok ? 0 : 1;
}

// Interleaved coordinates as text rows, dim values a line, at full precision: the input files of the
// CLI tests.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace brink::test {

inline std::string coordinate_rows(const std::vector<double>& c, int dim, const std::string& sep = " ") {
  std::string s;
  char buf[64];
  for (std::size_t i = 0; i < c.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", c[i]);
    s += buf;
    s += (i % dim == static_cast<std::size_t>(dim - 1)) ? "\n" : sep;
  }
  return s;
}

}  // namespace brink::test

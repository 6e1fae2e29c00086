#include "io/core/write_plan.hpp"

#include <cstring>
#include <set>

#include "io/core/huge_pages.hpp"
#include "io/core/io_error.hpp"

namespace brink::io {

WritePlan make_write_plan(const std::filesystem::path& target, const ParticleData& data,
                          std::span<const LabelColumn> labels, std::span<const std::uint8_t> keep) {
  if (data.dim != 2 && data.dim != 3) throw_input(target, "cannot write {}-dimensional particles", data.dim);
  if (data.coordinates.size() % static_cast<std::size_t>(data.dim) != 0)
    throw_input(target, "{} coordinates are not a whole number of {}-D particles", data.coordinates.size(),
                data.dim);
  const std::size_t n = data.size();
  WritePlan plan;
  plan.data = &data;
  plan.labels = labels;

  std::set<std::string> used = {"x", "y"};
  if (data.dim == 3) used.insert("z");
  for (const LabelColumn& label : labels) {
    if (label.name.empty()) throw_input(target, "a label column has no name");
    if (label.values.size() != n)
      throw_input(target, "label column '{}' has {} values for {} particles", label.name, label.values.size(),
                  n);
    if (!used.insert(label.name).second)
      throw_input(target, "label column name '{}' is used twice", label.name);
  }
  if (!keep.empty() && keep.size() != n)
    throw_input(target, "the keep mask has {} entries for {} particles", keep.size(), n);

  if (data.attributes) {
    std::set<std::string> label_names;
    for (const LabelColumn& label : labels) label_names.insert(label.name);
    for (const Attribute& attribute : data.attributes->items) {
      if (attribute.count() != n || attribute.bytes.size() != n * attribute.value_bytes())
        throw_input(target, "attribute '{}' has {} values for {} particles", attribute.name,
                    attribute.count(), n);
      if (label_names.contains(attribute.name)) continue;  // the fresh label supersedes the old column
      std::string name = attribute.name.empty() ? "attribute" : attribute.name;
      for (int suffix = 2; used.contains(name); ++suffix)
        name = attribute.name + "_" + std::to_string(suffix);
      used.insert(name);
      plan.attributes.push_back({&attribute, std::move(name)});
    }
  }

  if (keep.empty()) {
    resize_huge(plan.rows, n);
    for (std::size_t i = 0; i < n; ++i) plan.rows[i] = i;
  } else {
    for (std::size_t i = 0; i < n; ++i)
      if (keep[i] != 0) plan.rows.push_back(i);
  }
  return plan;
}

}  // namespace brink::io

namespace brink::io {

void gather_rows(const Attribute& attribute, std::span<const std::size_t> rows, std::byte* out) {
  const std::size_t width = attribute.value_bytes();
  const std::byte* in = attribute.bytes.data();
  for (std::size_t r = 0; r < rows.size(); ++r) std::memcpy(out + r * width, in + rows[r] * width, width);
}

}  // namespace brink::io

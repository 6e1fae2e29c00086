// The table of methods and the calls that go through it: names, defaults, parameters, validation and
// find_boundary().
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>

#include "brink/error.hpp"
#include "brink/method.hpp"
#include "registry/entry.hpp"
#include "validation/option_ranges.hpp"

namespace brink {
namespace registry {
namespace {

// One line per method, in enum order.
constexpr std::array<const MethodEntry& (*)(), 6> kTable = {hpr_entry, exact_entry,    muller_entry,
                                                            he_entry,  orthmann_entry, marrone_entry};
static_assert(std::variant_size_v<MethodOptions> == kTable.size(), "one options type per method");

constexpr std::array<Method, kTable.size()> kMethods = {Method::hpr, Method::exact,    Method::muller,
                                                        Method::he,  Method::orthmann, Method::marrone};

std::string valid_names() {
  std::string out;
  for (Method m : kMethods) out += (out.empty() ? "" : ", ") + std::string(method_name(m));
  return out;
}

}  // namespace

const MethodEntry& entry(Method method) {
  const auto index = static_cast<std::size_t>(method);
  if (index >= kTable.size()) throw InputError(fmt::format("unknown method ({})", index));
  return kTable[index]();
}

}  // namespace registry

std::span<const Method> all_methods() {
  return registry::kMethods;
}

std::string_view method_name(Method method) {
  return registry::entry(method).name;
}

std::string_view method_summary(Method method) {
  return registry::entry(method).summary;
}

Method parse_method(std::string_view name) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  for (Method m : registry::kMethods)
    if (method_name(m) == lower) return m;
  throw InputError(fmt::format("unknown method '{}' (expected one of {})", name, registry::valid_names()));
}

Method method_of(const MethodOptions& options) {
  return static_cast<Method>(options.index());
}

MethodOptions default_options(Method method, double rho, int threads) {
  return registry::entry(method).defaults(rho, threads);
}

std::span<const ParameterInfo> parameters(Method method) {
  // The infos, split from the setters once per method, so callers get a plain span.
  static const auto infos = [] {
    std::array<std::vector<ParameterInfo>, registry::kMethods.size()> out;
    for (Method m : registry::kMethods)
      for (const auto& p : registry::entry(m).parameters) out[static_cast<std::size_t>(m)].push_back(p.info);
    return out;
  }();
  return infos[static_cast<std::size_t>(registry::entry(method).method)];
}

namespace {

const registry::Parameter& find_parameter(Method method, std::string_view name) {
  const registry::MethodEntry& e = registry::entry(method);
  for (const auto& p : e.parameters)
    if (p.info.name == name) return p;
  std::string names;
  for (const auto& p : e.parameters) names += (names.empty() ? "" : ", ") + p.info.name;
  throw InputError(fmt::format("{}: unknown parameter '{}' (valid: {})", e.name, name, names));
}

}  // namespace

void set_parameter(MethodOptions& options, std::string_view name, const ParameterValue& value) {
  const Method method = method_of(options);
  try {
    find_parameter(method, name).set(options, value);
  } catch (const InputError& e) {
    const std::string message = e.what();
    const std::string prefix = std::string(method_name(method)) + ": ";
    throw InputError(message.starts_with(prefix) ? message : prefix + message);
  }
}

ParameterValue get_parameter(const MethodOptions& options, std::string_view name) {
  return find_parameter(method_of(options), name).get(options);
}

void validate(const MethodOptions& options) {
  std::visit([](const auto& o) { brink::validate(o); }, options);
}

struct BoundaryFinder::State {
  registry::RunState run;
};

BoundaryFinder::BoundaryFinder() : state_(std::make_unique<State>()) {}
BoundaryFinder::~BoundaryFinder() = default;
BoundaryFinder::BoundaryFinder(BoundaryFinder&&) noexcept = default;
BoundaryFinder& BoundaryFinder::operator=(BoundaryFinder&&) noexcept = default;

MethodResult registry::run_method(RunState& state, const ValidatedPoints& points,
                                  const MethodOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  MethodResult result;
  result.method = method_of(options);
  entry(result.method).run(points, options, state, result);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (result.stages.empty()) result.stages = {{"total", result.seconds}};
  result.particle_count = result.is_boundary.size();
  result.boundary_count =
      static_cast<std::size_t>(std::count(result.is_boundary.begin(), result.is_boundary.end(), 1));
  return result;
}

MethodResult BoundaryFinder::run(std::span<const double> coordinates, int dim, const MethodOptions& options) {
  validate(options);
  const Method method = method_of(options);
  return registry::run_method(state_->run, check_points(coordinates, dim, method_name(method)), options);
}

MethodResult BoundaryFinder::run(const ValidatedPoints& points, const MethodOptions& options) {
  validate(options);
  return registry::run_method(state_->run, points, options);
}

MethodResult find_boundary(std::span<const double> coordinates, int dim, const MethodOptions& options) {
  return BoundaryFinder().run(coordinates, dim, options);
}

MethodResult find_boundary(const ValidatedPoints& points, const MethodOptions& options) {
  return BoundaryFinder().run(points, options);
}

}  // namespace brink

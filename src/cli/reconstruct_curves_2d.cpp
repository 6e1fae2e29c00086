#include "cli/reconstruct_curves_2d.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

#include "brink/error.hpp"
#include "brink/formats.hpp"
#include "brink/normals.hpp"

namespace brink::cli {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

CurveField parse_field(const std::string& name) {
  if (name == "imls") return CurveField::imls;
  if (name == "rbf") return CurveField::rbf;
  return CurveField::apss;
}

// NaN stands for "not given" in these options: a NaN typed in meant the default, silently (issue 27).
CLI::Validator finite_number() {
  return CLI::Validator(
      [](const std::string& text) -> std::string {
        double value = 0.0;
        try {
          value = std::stod(text);
        } catch (const std::out_of_range&) {
          return fmt::format("'{}' is not a finite number", text);
        } catch (const std::exception&) {
          return "";  // not a number at all: CLI11's conversion names it
        }
        return std::isfinite(value) ? "" : fmt::format("'{}' is not a finite number", text);
      },
      "FINITE");
}

}  // namespace

void add_curve_options(CLI::App* cmd, CurveArgs& args) {
  cmd->add_option("--curve-field", args.field,
                  "2D data: the implicit function whose zero level set is the curve: apss (circles fitted "
                  "locally, default), imls (tangent lines averaged) or rbf (the paper's global RBF, at most "
                  "4000 boundary particles)")
      ->check(CLI::IsMember({"apss", "imls", "rbf"}))
      ->capture_default_str();
  cmd->add_option(
      "--offset", args.offset,
      "Distance from the boundary particles' centres out to the curve or surface, in the data's unit "
      "(2D default: half the particle spacing, estimated; 3D apss and imls: 0, through the centres, as "
      "the paper)")
      ->check(finite_number());
  cmd->add_option("--curve-kernel", args.kernel_radius,
                  "2D data: width of the apss/imls Gaussian in units of rho (0: 1)")
      ->check(finite_number())
      ->capture_default_str();
}

bool is_curve_path(const std::filesystem::path& path) {
  const io::FileFormat* f = io::format_of(path);
  return f && !f->curves_as.empty();
}

std::string reconstruct_curves_2d(const io::ParticleData& data, std::span<const std::uint8_t> is_boundary,
                                  double rho, double normal_h, int threads, const CurveArgs& args,
                                  const std::filesystem::path& output, CurveSummary* summary) {
  if (!is_curve_path(output))
    throw InputError(fmt::format("{}: 2D data gives curves: write .vtk, .vtp or .svg (not '{}')",
                                 output.string(), output.extension().string()));
  auto t = std::chrono::steady_clock::now();
  const std::vector<double> normals =
      boundary_normals(data.coordinates, 2, is_boundary, {.rho = rho, .h = normal_h, .threads = threads});
  const double normal_seconds = seconds_since(t);
  CurveOptions o;
  o.rho = rho;
  o.field = parse_field(args.field);
  o.offset = args.offset;
  if (args.kernel_radius > 0.0) o.kernel_radius = args.kernel_radius * rho;
  o.threads = threads;
  t = std::chrono::steady_clock::now();
  const CurveSet set = reconstruct_curves(data.coordinates, is_boundary, normals, o);
  const double curve_seconds = seconds_since(t);
  SvgOptions svg;
  svg.coordinates = data.coordinates;
  svg.is_boundary = is_boundary;
  write_curves(set, output, svg);
  std::size_t holes = 0;
  for (const Curve& c : set.curves) holes += c.is_hole();
  if (summary) *summary = {set.curves.size(), holes, set.area(), set.offset, normal_seconds, curve_seconds};
  return fmt::format(
      "normals {:.3f} s, {} curves {:.3f} s; {} curve{} ({} hole{}), area {:.6g}, offset {:.4g}",
      normal_seconds, args.field, curve_seconds, set.curves.size(), set.curves.size() == 1 ? "" : "s", holes,
      holes == 1 ? "" : "s", set.area(), set.offset);
}

}  // namespace brink::cli

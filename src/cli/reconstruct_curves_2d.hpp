// brink reconstruct on 2D data: the free surface as closed curves (brink/curve.hpp) instead of a mesh.
// reconstruct_command.cpp hands each 2D frame here after detection.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <span>
#include <string>

#include "brink/curve.hpp"
#include "brink/io.hpp"

namespace brink::cli {

struct CurveArgs {
  std::string field = "apss";
  double offset = kCurveAuto;  // data length unit; NaN: half the particle spacing
  double kernel_radius = 0.0;  // in units of rho; 0: CurveOptions' default
};

// Adds --curve-field and --offset and --curve-kernel to the reconstruct subcommand.
void add_curve_options(CLI::App* cmd, CurveArgs& args);

// .vtk, .vtp and .svg take curves; .vtk takes meshes too.
bool is_curve_path(const std::filesystem::path& path);

// What reconstruct_curves_2d() made, for --json.
struct CurveSummary {
  std::size_t curves = 0;
  std::size_t holes = 0;
  double area = 0.0;
  double offset = 0.0;
  double normal_seconds = 0.0;
  double curve_seconds = 0.0;
};

// Normals, curves and the curve file of one 2D frame whose boundary is known. Returns the summary's
// middle part ("B boundary; normals ... s, curves ... s; C curves, ..."), and fills `summary` when
// given. Throws InputError when the output's extension takes no curves.
std::string reconstruct_curves_2d(const io::ParticleData& data, std::span<const std::uint8_t> is_boundary,
                                  double rho, double normal_h, int threads, const CurveArgs& args,
                                  const std::filesystem::path& output, CurveSummary* summary = nullptr);

}  // namespace brink::cli

// read_particles() and write_particles(): choose the format by name or extension, then hand over.
#include <algorithm>
#include <cctype>
#include <string>

#include "brink/formats.hpp"
#include "brink/io.hpp"
#include "io/core/atomic_file.hpp"
#include "io/core/compressed_input.hpp"
#include "io/core/file_bytes.hpp"
#include "io/core/io_error.hpp"
#include "io/core/write_plan.hpp"
#include "io/formats.hpp"

namespace brink::io {

namespace {

// Names a caller may give for a format beyond the table's own (vtu, vtp: VTK XML is one reader).
bool reads_by_name(const std::string& format) {
  const std::vector<std::string> names = format_names(&FileFormat::reads_as);
  return std::find(names.begin(), names.end(), format) != names.end();
}

bool writes_by_name(const std::string& format) {
  const std::vector<std::string> names = format_names(&FileFormat::particles_as);
  return std::find(names.begin(), names.end(), format) != names.end();
}

std::string listed_names(std::string_view FileFormat::*role) {
  return alternatives(format_names(role));
}

std::string read_format(const std::filesystem::path& path, const std::string& format) {
  if (!format.empty()) {
    if (reads_by_name(format)) return format;
    if (format == "vtu" || format == "vtp") return "vtkxml";
    throw_input(path, "unknown input format '{}' (expected {}; vtu and vtp name vtkxml)", format,
                listed_names(&FileFormat::reads_as));
  }
  const FileFormat* f = format_of(path);
  if (f && !f->reads_as.empty()) return std::string(f->reads_as);
  if (const FileFormat* packed = gzip_format_of(path)) return std::string(packed->reads_as);
  if (is_collection_path(path))
    throw_input(path,
                "a .pvd collection lists frames: read it with read_collection (the CLI takes it as inputs)");
  throw_input(path, "unknown file extension '{}' (expected {}; gzip-compressed {}; or name the format)",
              lower_extension(path), extensions_for(&FileFormat::reads_as), alternatives(gzip_extensions()));
}

std::string write_format(const std::filesystem::path& path, const std::string& format) {
  if (!format.empty()) {
    if (writes_by_name(format)) return format;
    throw_input(path, "unknown output format '{}' (expected {})", format,
                listed_names(&FileFormat::particles_as));
  }
  std::string chosen = output_format(path);
  if (chosen.empty())
    throw_input(path, "unknown output extension '{}' (expected {}, or name the format)",
                lower_extension(path), extensions_for(&FileFormat::particles_as));
  return chosen;
}

}  // namespace

std::string output_format(const std::filesystem::path& path) {
  const FileFormat* f = format_of(path);
  return f ? std::string(f->particles_as) : std::string();
}

std::vector<std::string> output_extensions() {
  std::vector<std::string> extensions;
  for (const FileFormat& f : file_formats())
    if (!f.particles_as.empty()) extensions.emplace_back(f.extension);
  return extensions;
}

namespace {

// The readers of one buffer: a file's bytes, or standard input's (`given`), inflated first when they
// are gzip-compressed.
ParticleData read_bytes(const std::filesystem::path& path, const std::string& format, std::string_view given,
                        const ReadOptions& options) {
  if (given.empty()) throw_input(path, "empty file");
  const std::optional<Inflated> inflated = inflate_input(path, format, given);
  const std::string_view bytes = inflated ? inflated->view() : given;
  if (bytes.empty()) throw_input(path, "empty file (once inflated)");
  if (format == "text") return read_text(path, bytes, options);
  if (format == "ply") return read_ply(path, bytes, options);
  if (format == "bgeo") return read_bgeo(path, bytes, options);
  if (format == "npz") return read_npz(path, bytes, options);
  if (format == "raw3f") return read_raw3f(path, bytes, options);
  if (format == "vtkxml") return read_vtk_xml(path, bytes, options);
  return read_vtk(path, bytes, options);
}

// `bytes`: standard input's, or nullptr to read the file at `path`.
ParticleData read_as(const std::filesystem::path& path, const std::string& format, const ReadOptions& options,
                     const std::string_view* bytes = nullptr) {
  if (bytes) {
    if (format == "hdf5" || format == "pvtu")
      throw_input(path, "{} input is read from a file, not from standard input", format);
    return read_bytes(path, format, *bytes, options);
  }
  if (format == "hdf5") {
    require_regular_file(path);
    return read_hdf5(path, options);
  }
  if (format == "pvtu") return read_pvtu(path, options);
  const FileBytes file(path);
  return read_bytes(path, format, file.view(), options);
}

bool axis_is_constant(const ParticleData& data, int axis) {
  const std::vector<double>& c = data.coordinates;
  for (std::size_t i = 1; i < data.size(); ++i)
    if (c[3 * i + axis] != c[axis]) return false;
  return true;
}

// --dim 2 on particles that are 3-D in the file. A constant z is dropped by the reader's own rules
// (the file is read again as 2-D); else a constant x or y is dropped here (DualSPHysics runs 2-D cases
// in the x-z plane); else z is dropped only with drop_z, and refused otherwise: a 2-D run would
// silently flatten the data.
ParticleData read_two_dimensional(const std::filesystem::path& path, const std::string& format,
                                  const ReadOptions& options, const std::string_view* bytes) {
  ReadOptions natural_options = options;
  natural_options.dim = 0;
  {
    ParticleData natural = read_as(path, format, natural_options, bytes);
    if (natural.dim == 2) return natural;
    if (!axis_is_constant(natural, 2)) {
      for (int flat = 0; flat < 2 && !options.drop_z; ++flat) {
        if (!axis_is_constant(natural, flat)) continue;
        const int a = 1 - flat;  // the varying one of x and y, then z
        std::vector<double> plane(2 * natural.size());
        for (std::size_t i = 0; i < natural.size(); ++i) {
          plane[2 * i] = natural.coordinates[3 * i + a];
          plane[2 * i + 1] = natural.coordinates[3 * i + 2];
        }
        natural.coordinates = std::move(plane);
        natural.dim = 2;
        return natural;
      }
      if (!options.drop_z) {
        const std::vector<double>& c = natural.coordinates;
        std::size_t i = 1;
        while (c[3 * i + 2] == c[2]) ++i;
        throw_input(
            path,
            "`dim` 2 would drop z, which is not constant (particle 0 has z = {}, particle {} has {}), "
            "and neither x nor y is; pass `drop_z` to drop it on purpose",
            c[2], i, c[3 * i + 2]);
      }
    }
  }
  return read_as(path, format, options, bytes);
}

ParticleData read_any(const std::filesystem::path& path, const ReadOptions& options,
                      const std::string_view* bytes) {
  if (options.dim != 0 && options.dim != 2 && options.dim != 3)
    throw_input(path, "dimension {} asked for; 0 (from the file), 2 or 3", options.dim);
  const std::string format = read_format(path, options.format);
  if (!options.columns.empty() && format != "text")
    throw_input(path, "`columns` applies to text files only (this is read as {})", format);
  if (options.dim == 2 && options.columns.empty()) return read_two_dimensional(path, format, options, bytes);
  return read_as(path, format, options, bytes);
}

}  // namespace

ParticleData read_particles(const std::filesystem::path& path, const ReadOptions& options) {
  return read_any(path, options, nullptr);
}

ParticleData read_particles_from(std::string_view bytes, const std::filesystem::path& name,
                                 const ReadOptions& options) {
  if (options.format.empty())
    throw_input(name, "the format must be named to read from standard input (`format` {})",
                alternatives(format_names(&FileFormat::reads_as)));
  return read_any(name, options, &bytes);
}

OutputSet::OutputSet() = default;
OutputSet::~OutputSet() = default;

void OutputSet::write(const std::filesystem::path& path, const ParticleData& data,
                      std::span<const LabelColumn> labels, const WriteOptions& options) {
  const std::string format = write_format(path, options.format);
  const WritePlan plan = make_write_plan(path, data, labels, options.keep);
  auto out = std::make_unique<AtomicFile>(path);
  if (format == "text") {
    write_text(*out, plan);
  } else if (format == "xyz") {
    write_xyz(*out, plan);
  } else if (format == "csv") {
    write_csv(*out, plan);
  } else if (format == "ply") {
    write_ply(*out, plan, options.label_colours);
  } else if (format == "vtu") {
    write_vtu(*out, plan, options.compress);
  } else if (format == "vtp") {
    write_vtp(*out, plan, options.compress);
  } else if (format == "bgeo" || format == "bgeo.gz") {
    write_bgeo(*out, plan, format == "bgeo.gz");
  } else {
    write_vtk(*out, plan);
  }
  out->finish();
  files_.push_back(std::move(out));
}

void OutputSet::commit() {
  for (const auto& file : files_) file->commit();
  files_.clear();
}

void write_particles(const std::filesystem::path& path, const ParticleData& data,
                     std::span<const LabelColumn> labels, const WriteOptions& options) {
  OutputSet outputs;
  outputs.write(path, data, labels, options);
  outputs.commit();
}

}  // namespace brink::io

// write_curves(): the curve format from the path (the format table's curves_as column), then that
// format's writer (src/io/formats/: vtk/, vtk_xml/, svg/).
#include <fmt/format.h>

#include <string>
#include <string_view>

#include "brink/curve.hpp"
#include "brink/error.hpp"
#include "brink/formats.hpp"

namespace brink {

void write_curves(const CurveSet& set, const std::filesystem::path& path, const SvgOptions& svg) {
  const io::FileFormat* f = io::format_of(path);
  const std::string_view format = f ? f->curves_as : std::string_view();
  if (format == "vtk") return write_curves_vtk(set, path);
  if (format == "vtp") return write_curves_vtp(set, path);
  if (format == "svg") return write_curves_svg(set, path, svg);
  throw InputError(fmt::format("{}: unknown curve format '{}' (use {})", path.string(),
                               io::lower_extension(path),
                               io::extensions_for(&io::FileFormat::curves_as, ", ")));
}

}  // namespace brink

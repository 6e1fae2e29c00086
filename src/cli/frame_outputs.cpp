#include "cli/frame_outputs.hpp"

#include <algorithm>
#include <numeric>
#include <vector>

#include "brink/error.hpp"
#include "brink/normals.hpp"
#include "cli/common_options.hpp"
#include "cli/extensions.hpp"
#include "cli/normal_columns.hpp"
#include "cli/paths.hpp"
#include "io/partial_read.hpp"

namespace brink::cli {

namespace fs = std::filesystem;

namespace {

// `data` with the attribute input_index (uint64), as the MPI ranks' pieces have it.
io::ParticleData with_input_index(const io::ParticleData& data, std::span<const std::uint64_t> index) {
  io::ParticleData out = data;
  const io::AttributeValues values{{"input_index", io::AttributeType::uint64, 1}, std::as_bytes(index)};
  io::set_attributes(out, std::span<const io::AttributeValues>(&values, 1));
  return out;
}

}  // namespace

void write_frame_outputs(const std::string& input, const fs::path& output, const io::ParticleData& data,
                         std::span<const std::uint8_t> is_boundary, double rho,
                         const FrameOutputOptions& options, const std::function<void(io::OutputSet&)>& also,
                         const ValidatedPoints* points) {
  const io::LabelColumn column{"boundary", is_boundary};
  const std::span<const io::LabelColumn> labels(&column, 1);
  io::WriteOptions write;
  write.compress = options.compress;
  write.label_colours = options.label_colours;
  if (options.boundary_only) write.keep = is_boundary;
  io::OutputSet written;
  if (is_pvtu(output)) {
    // One piece, as one MPI rank writes it, under a new name; the index only after the piece is in
    // place, the earlier run's pieces removed only after the index.
    std::vector<std::uint64_t> index(data.size());
    std::iota(index.begin(), index.end(), std::uint64_t{0});
    const io::ParticleData indexed = with_input_index(data, index);
    const fs::path piece = pvtu_piece(output, 0, next_piece_generation(output));
    const fs::path folder = piece.parent_path();
    std::error_code ec;
    const bool made = !fs::exists(folder, ec);
    create_output_dir(folder);
    // A failed write (a full disk, `ulimit -f`) leaves no empty folder behind, as the MPI driver does.
    const auto remove_folder = [&] {
      if (made) fs::remove(folder, ec);  // only when empty
    };
    try {
      written.write(piece, indexed, labels, write);
      if (also) also(written);
      written.commit();
    } catch (...) {
      remove_folder();
      throw;
    }
    test_kill_point("pvtu-pieces-written");
    try {
      const std::vector<io::PieceArray> arrays = io::piece_arrays(piece, indexed, labels);
      io::write_pvtu_index(output, std::span<const fs::path>(&piece, 1), arrays);
    } catch (...) {
      fs::remove(piece, ec);
      remove_folder();
      throw;
    }
    test_kill_point("pvtu-index-written");
    remove_stale_pieces(output, std::span<const fs::path>(&piece, 1));
    return;
  }
  if (options.normals) {
    const NormalOptions normal_options{.rho = rho, .threads = options.threads};
    const std::vector<double> normals = naming_file(input, [&] {
      return points ? boundary_normals(*points, is_boundary, normal_options)
                    : boundary_normals(data.coordinates, data.dim, is_boundary, normal_options);
    });
    written.write(output, with_normals(data, normals, output), labels, write);
  } else {
    written.write(output, data, labels, write);
  }
  if (also) also(written);
  written.commit();
}

}  // namespace brink::cli

// What detect writes for one frame: the particles with every attribute and the 'boundary' labels
// (with --normals also the normals; with --viewpoints the viewpoints beside them), all or none.
// Shared by the serial frame loop and the MPI driver's gathered output. A .pvtu output is an index
// over pieces in a folder beside it: OUT.pvtu lists OUT/OUT_<rank>_g<N>.vtu, one per MPI rank (one
// piece without MPI; cli/pvtu_output.hpp), each holding its particles plus 'input_index' (their place in the
// input).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>

#include "brink/io.hpp"
#include "brink/points.hpp"
#include "cli/pvtu_output.hpp"

namespace brink::cli {

struct FrameOutputOptions {
  bool boundary_only = false;
  bool normals = false;
  bool compress = false;
  bool label_colours = false;
  int threads = 0;  // for the normals
};

// Writes `output` for the particles of `input` (for messages) with their flags; `also` may add
// further outputs (the viewpoints) to the set, which is committed only once every one was written.
// `points`, when given, are the frame's positions already checked (the normals do not check again).
// Throws InputError naming the file.
void write_frame_outputs(const std::string& input, const std::filesystem::path& output,
                         const io::ParticleData& data, std::span<const std::uint8_t> is_boundary, double rho,
                         const FrameOutputOptions& options,
                         const std::function<void(io::OutputSet&)>& also = {},
                         const ValidatedPoints* points = nullptr);

}  // namespace brink::cli

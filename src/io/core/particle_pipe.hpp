// ParticleData across the pipe of run_in_child(): the child sends what its reader returned, the parent
// rebuilds it, byte for byte, reading each array straight into place.
#pragma once

#include "brink/io.hpp"
#include "io/core/child_process.hpp"

namespace brink::io {

void send_particles(ChildOutput& out, const ParticleData& data);
ParticleData receive_particles(ChildInput& in);

}  // namespace brink::io

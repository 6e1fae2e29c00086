// Every attribute of a particle packed into one fixed-size record, so that the attributes travel with
// the particle between ranks (the owner of a particle writes it with all of them), and the
// description of those records that the ranks agree on.
#pragma once

#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "brink/io.hpp"
#include "io/core/attribute_store.hpp"

namespace brink::mpi {

struct RecordLayout {
  int dim = 3;
  std::optional<double> time;
  std::vector<io::Attribute> columns;  // names, types, components and roles; no values
  std::size_t bytes = 0;               // per particle: the columns' values one after another
};

RecordLayout layout_of(const io::ParticleData& data);

// Collective: the layout of the lowest rank that holds particles, on every rank. Throws InputError
// (on every rank, via agree) naming `file` when a rank's particles have another dimension or other
// attributes (pieces of a .pvtu that do not match).
RecordLayout agree_layout(MPI_Comm comm, const io::ParticleData& data, const std::string& file);

// The records of particles [begin, end) of `data`, whose layout is `layout`.
std::vector<std::byte> pack_records(const io::ParticleData& data, const RecordLayout& layout,
                                    std::size_t begin, std::size_t end);

// Particles of `layout` from their coordinates and records (particle-major, layout.bytes each); with
// `input_index` (one per particle) also the attribute input_index (uint64) after the others, in place
// of one of that name among them.
io::ParticleData unpack_records(const RecordLayout& layout, std::vector<double> coordinates,
                                std::span<const std::byte> records,
                                const std::vector<std::uint64_t>* input_index = nullptr);

}  // namespace brink::mpi

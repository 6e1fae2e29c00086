// The per-format readers and writers (src/io/formats/FORMAT/) behind read_particles() /
// write_particles() (format_dispatch.cpp) and write_mesh() (mesh_writers.cpp).
#pragma once

#include <filesystem>
#include <string_view>

#include "brink/io.hpp"

namespace brink {
struct SurfaceMesh;
}

namespace brink::io {

class AtomicFile;
struct WritePlan;

// `bytes` is the whole file (non-empty); `path` names it in error messages.
ParticleData read_text(const std::filesystem::path& path, std::string_view bytes, const ReadOptions& options);
// first_vertex: the index in the whole file of the first vertex in `bytes`, for messages (a share of
// a file read by ply_range_reader.cpp is a PLY of its own).
ParticleData read_ply(const std::filesystem::path& path, std::string_view bytes, const ReadOptions& options,
                      std::size_t first_vertex = 0);
ParticleData read_vtk(const std::filesystem::path& path, std::string_view bytes, const ReadOptions& options);
// empty_ok: a file of no particles gives an empty set (a .pvtu piece, when another has particles).
ParticleData read_vtk_xml(const std::filesystem::path& path, std::string_view bytes,
                          const ReadOptions& options, bool empty_ok = false);
ParticleData read_hdf5(const std::filesystem::path& path, const ReadOptions& options);
ParticleData read_bgeo(const std::filesystem::path& path, std::string_view bytes, const ReadOptions& options);
ParticleData read_npz(const std::filesystem::path& path, std::string_view bytes, const ReadOptions& options);
// A .pvtu: its pieces read in order and joined (pvtu.cpp).
ParticleData read_pvtu(const std::filesystem::path& path, const ReadOptions& options);
ParticleData read_raw3f(const std::filesystem::path& path, std::string_view bytes,
                        const ReadOptions& options);

void write_text(AtomicFile& out, const WritePlan& plan);
void write_xyz(AtomicFile& out, const WritePlan& plan);
void write_csv(AtomicFile& out, const WritePlan& plan);
void write_ply(AtomicFile& out, const WritePlan& plan, bool label_colours);
void write_vtk(AtomicFile& out, const WritePlan& plan);
void write_bgeo(AtomicFile& out, const WritePlan& plan, bool compressed);
void write_vtu(AtomicFile& out, const WritePlan& plan, bool zlib);
void write_vtp(AtomicFile& out, const WritePlan& plan, bool zlib);

// Meshes whose arrays check_mesh_arrays() (core/mesh_arrays.hpp) has passed, each with the normals and
// attributes its format holds.
void write_mesh_ply(AtomicFile& out, const SurfaceMesh& mesh);  // binary little endian
void write_mesh_vtk(AtomicFile& out, const SurfaceMesh& mesh);  // binary, an unstructured grid
// VTK XML PolyData: Points Float64, Polys, PointData with "Normals" (set as the active normals) and
// every attribute, raw appended, little endian.
void write_mesh_vtp(AtomicFile& out, const SurfaceMesh& mesh);
void write_mesh_obj(AtomicFile& out, const SurfaceMesh& mesh);  // positions and normals only
void write_mesh_stl(AtomicFile& out, const SurfaceMesh& mesh);  // binary, positions only

}  // namespace brink::io

/* The C interface between brink and its Screened Poisson module (libbrink_open3d.so), which brink
 * loads with dlopen on first use: Open3D and the hundred libraries it pulls in (VTK among them)
 * then cost nothing to a run that makes no surface (40 MB of resident memory at start-up and their
 * loading time otherwise). Plain C types only, so the two sides need not share a C++ ABI. */
#ifndef BRINK_SURFACE_POISSON_MODULE_H
#define BRINK_SURFACE_POISSON_MODULE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define BRINK_POISSON_MODULE_VERSION 1

struct brink_poisson_mesh {
  double* vertices; /* 3 per vertex, allocated by the module */
  size_t vertex_count;
  unsigned* triangles; /* 3 per triangle, allocated by the module */
  size_t triangle_count;
};

/* BRINK_POISSON_MODULE_VERSION, so that a stale module is refused. */
typedef int (*brink_poisson_version_fn)(void);

/* Reconstructs the surface of `count` oriented points (3 doubles each). Returns 0 and fills `out`,
 * or writes a message (at most error_size bytes, terminated) and returns non-zero. */
typedef int (*brink_poisson_fn)(const double* points, const double* normals, size_t count, int depth,
                                double scale, int linear_fit, int threads, struct brink_poisson_mesh* out,
                                char* error, size_t error_size);

/* Frees what brink_poisson_fn allocated in `mesh`. */
typedef void (*brink_poisson_free_fn)(struct brink_poisson_mesh* mesh);

/* The library's name and version, for messages ("Open3D 0.16 (PoissonRecon)"). */
typedef const char* (*brink_poisson_library_fn)(void);

#ifdef __cplusplus
}
#endif

#endif

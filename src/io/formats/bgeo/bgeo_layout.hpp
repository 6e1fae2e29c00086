// The classic binary Houdini geometry (BGEO version 5) as partio reads and writes it, and so as
// SPlisHSPlasH writes and splashsurf reads it. Every number is big-endian:
//   "Bgeo" 'V' int32 version (5)
//   int32 points, primitives, point groups, primitive groups,
//         point attributes, vertex attributes, primitive attributes, detail attributes
//   each point attribute: uint16 name length, name, uint16 size (values per point), int32 type,
//     then for float/int/vector `size` 32-bit defaults, for index an int32 count of strings and that
//     many uint16-length strings
//   each point: float32 x y z w, then every attribute's `size` 32-bit values in definition order
//   primitive attribute definitions, primitives (particle systems: int32 0x8000, int32 vertex count,
//     the point indices as uint16 below 65536 points, else int32, then the primitive attribute values)
//   detail attribute definitions, then one set of their values
//   the end marker 0x00 0xff
#pragma once

#include <cstddef>
#include <cstdint>

namespace brink::io::bgeo {

inline constexpr char kMagic[4] = {'B', 'g', 'e', 'o'};
inline constexpr char kVersionChar = 'V';
inline constexpr std::int32_t kVersion = 5;
inline constexpr std::size_t kHeaderBytes = 4 + 1 + 4 * 9;
// Houdini 12 and later write a binary JSON geometry under the same extension.
inline constexpr char kJsonMagic[4] = {0x7f, 'N', 'S', 'J'};

enum AttributeType : std::int32_t { kFloat = 0, kInt = 1, kString = 2, kIndex = 4, kVector = 5 };

inline constexpr std::int32_t kParticleSystem = 0x8000;
inline constexpr unsigned char kEnd[2] = {0x00, 0xff};

}  // namespace brink::io::bgeo

// Number parsing for the text formats (plain text, ASCII PLY, ASCII VTK), on std::from_chars.
#pragma once

#include <cstddef>
#include <string_view>

#include "io/core/attribute_store.hpp"

namespace brink::io {

enum class ParseStatus : unsigned char { ok, not_a_number, out_of_range };

// Parses the whole of `token` as a double. A leading '+' is accepted, and values too small for a double
// become 0 or subnormal; "nan" and "inf" parse (callers decide whether they are allowed).
ParseStatus parse_double(std::string_view token, double& value);

// Parses the whole of `token` as a value of `type` and stores it, in host byte order, at `out`.
// Integer types take integers only, within their range.
ParseStatus parse_scalar(std::string_view token, AttributeType type, std::byte* out);

// The value of `type` at `value` (host byte order), as a double.
double scalar_to_double(AttributeType type, const std::byte* value);

// "not a number" / "out of range for int16" ...: the problem, for an error message.
std::string_view describe(ParseStatus status);

}  // namespace brink::io

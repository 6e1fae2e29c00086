#include "io/core/ascii_numbers.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

namespace brink::io {

namespace {

std::string_view without_plus(std::string_view token) {
  if (token.size() > 1 && token.front() == '+' && token[1] != '-' && token[1] != '+') token.remove_prefix(1);
  return token;
}

// from_chars reports underflow as out of range; strtod tells underflow (fine) from overflow (not).
ParseStatus resolve_range(std::string_view token, double& value) {
  const std::string copy(token);
  errno = 0;
  const double v = std::strtod(copy.c_str(), nullptr);
  if (std::isinf(v)) return ParseStatus::out_of_range;
  value = v;
  return ParseStatus::ok;
}

template <typename Int>
ParseStatus parse_integer(std::string_view token, std::byte* out) {
  using Wide = std::conditional_t<std::is_signed_v<Int>, std::int64_t, std::uint64_t>;
  Wide wide = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), wide);
  if (ec == std::errc::invalid_argument || end != token.data() + token.size())
    return ParseStatus::not_a_number;
  if (ec == std::errc::result_out_of_range || wide < static_cast<Wide>(std::numeric_limits<Int>::min()) ||
      wide > static_cast<Wide>(std::numeric_limits<Int>::max()))
    return ParseStatus::out_of_range;
  const Int narrow = static_cast<Int>(wide);
  std::memcpy(out, &narrow, sizeof narrow);
  return ParseStatus::ok;
}

template <typename T>
T load(const std::byte* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

}  // namespace

ParseStatus parse_double(std::string_view token, double& value) {
  token = without_plus(token);
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec == std::errc::invalid_argument || end != token.data() + token.size())
    return ParseStatus::not_a_number;
  if (ec == std::errc::result_out_of_range) return resolve_range(token, value);
  return ParseStatus::ok;
}

ParseStatus parse_scalar(std::string_view token, AttributeType type, std::byte* out) {
  token = without_plus(token);
  switch (type) {
    case AttributeType::int8:
      return parse_integer<std::int8_t>(token, out);
    case AttributeType::uint8:
      return parse_integer<std::uint8_t>(token, out);
    case AttributeType::int16:
      return parse_integer<std::int16_t>(token, out);
    case AttributeType::uint16:
      return parse_integer<std::uint16_t>(token, out);
    case AttributeType::int32:
      return parse_integer<std::int32_t>(token, out);
    case AttributeType::uint32:
      return parse_integer<std::uint32_t>(token, out);
    case AttributeType::int64:
      return parse_integer<std::int64_t>(token, out);
    case AttributeType::uint64:
      return parse_integer<std::uint64_t>(token, out);
    case AttributeType::float32: {
      float v = 0;
      const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
      if (ec == std::errc::invalid_argument || end != token.data() + token.size())
        return ParseStatus::not_a_number;
      if (ec == std::errc::result_out_of_range) {
        double wide = 0;
        if (resolve_range(token, wide) != ParseStatus::ok ||
            std::abs(wide) > std::numeric_limits<float>::max())
          return ParseStatus::out_of_range;
        v = static_cast<float>(wide);
      }
      std::memcpy(out, &v, sizeof v);
      return ParseStatus::ok;
    }
    case AttributeType::float64: {
      double v = 0;
      const ParseStatus status = parse_double(token, v);
      if (status == ParseStatus::ok) std::memcpy(out, &v, sizeof v);
      return status;
    }
  }
  return ParseStatus::not_a_number;
}

double scalar_to_double(AttributeType type, const std::byte* value) {
  switch (type) {
    case AttributeType::int8:
      return load<std::int8_t>(value);
    case AttributeType::uint8:
      return load<std::uint8_t>(value);
    case AttributeType::int16:
      return load<std::int16_t>(value);
    case AttributeType::uint16:
      return load<std::uint16_t>(value);
    case AttributeType::int32:
      return load<std::int32_t>(value);
    case AttributeType::uint32:
      return load<std::uint32_t>(value);
    case AttributeType::int64:
      return static_cast<double>(load<std::int64_t>(value));
    case AttributeType::uint64:
      return static_cast<double>(load<std::uint64_t>(value));
    case AttributeType::float32:
      return load<float>(value);
    case AttributeType::float64:
      return load<double>(value);
  }
  return 0.0;
}

std::string_view describe(ParseStatus status) {
  switch (status) {
    case ParseStatus::ok:
      return "ok";
    case ParseStatus::not_a_number:
      return "not a number";
    case ParseStatus::out_of_range:
      return "out of range";
  }
  return "?";
}

}  // namespace brink::io

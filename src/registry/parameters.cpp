#include "registry/parameters.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include "brink/error.hpp"

namespace brink::registry {
namespace {

std::string lower(std::string_view word) {
  std::string out(word);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

}  // namespace

double as_number(std::string_view name, const ParameterValue& value) {
  if (const double* d = std::get_if<double>(&value)) return *d;
  if (const std::string* s = std::get_if<std::string>(&value)) {
    double d = 0.0;
    const auto [end, error] = std::from_chars(s->data(), s->data() + s->size(), d);
    if (error == std::errc() && end == s->data() + s->size() && !s->empty()) return d;
    throw InputError(fmt::format("parameter {} expects a number (got '{}')", name, *s));
  }
  throw InputError(fmt::format("parameter {} expects a number (got a flag)", name));
}

int as_integer(std::string_view name, const ParameterValue& value) {
  const double d = as_number(name, value);
  if (!(d == std::floor(d) && std::abs(d) <= std::numeric_limits<int>::max()))
    throw InputError(fmt::format("parameter {} expects an integer (got {})", name, d));
  return static_cast<int>(d);
}

bool as_flag(std::string_view name, const ParameterValue& value) {
  if (const bool* b = std::get_if<bool>(&value)) return *b;
  if (const double* d = std::get_if<double>(&value)) {
    if (*d == 0.0 || *d == 1.0) return *d == 1.0;
    throw InputError(fmt::format("parameter {} expects true or false (got {})", name, *d));
  }
  const std::string word = lower(std::get<std::string>(value));
  if (word == "true" || word == "1" || word == "yes" || word == "on") return true;
  if (word == "false" || word == "0" || word == "no" || word == "off") return false;
  throw InputError(
      fmt::format("parameter {} expects true or false (got '{}')", name, std::get<std::string>(value)));
}

std::string as_word(std::string_view name, const ParameterValue& value) {
  if (const std::string* s = std::get_if<std::string>(&value)) return lower(*s);
  throw InputError(fmt::format("parameter {} expects a word", name));
}

void throw_unknown_choice(std::string_view name, std::string_view word,
                          const std::vector<std::string>& choices) {
  throw InputError(fmt::format("parameter {}: unknown value '{}' (expected one of {})", name, word,
                               fmt::join(choices, ", ")));
}

}  // namespace brink::registry

// Named access to the fields of a method's options: the building blocks of each entry's parameter
// list. A parameter reads its value from a number, a flag or a word, and a word from a command line
// ("0.3", "true", "spherical") is converted to the parameter's kind.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "brink/method.hpp"

namespace brink::registry {

struct Parameter {
  ParameterInfo info;
  std::function<void(MethodOptions&, const ParameterValue&)> set;
  std::function<ParameterValue(const MethodOptions&)> get;
};

// Conversions used by the setters; each throws InputError naming the parameter.
double as_number(std::string_view name, const ParameterValue& value);
int as_integer(std::string_view name, const ParameterValue& value);
bool as_flag(std::string_view name, const ParameterValue& value);
std::string as_word(std::string_view name, const ParameterValue& value);
[[noreturn]] void throw_unknown_choice(std::string_view name, std::string_view word,
                                       const std::vector<std::string>& choices);

template <class Options>
Parameter number(std::string name, double Options::*field, std::string description) {
  return {{name, ParameterInfo::Kind::number, {}, std::move(description)},
          [name, field](MethodOptions& o, const ParameterValue& v) {
            std::get<Options>(o).*field = as_number(name, v);
          },
          [field](const MethodOptions& o) -> ParameterValue { return std::get<Options>(o).*field; }};
}

template <class Options>
Parameter integer(std::string name, int Options::*field, std::string description) {
  return {{name, ParameterInfo::Kind::integer, {}, std::move(description)},
          [name, field](MethodOptions& o, const ParameterValue& v) {
            std::get<Options>(o).*field = as_integer(name, v);
          },
          [field](const MethodOptions& o) -> ParameterValue {
            return static_cast<double>(std::get<Options>(o).*field);
          }};
}

template <class Options>
Parameter flag(std::string name, bool Options::*field, std::string description) {
  return {{name, ParameterInfo::Kind::flag, {}, std::move(description)},
          [name, field](MethodOptions& o, const ParameterValue& v) {
            std::get<Options>(o).*field = as_flag(name, v);
          },
          [field](const MethodOptions& o) -> ParameterValue { return std::get<Options>(o).*field; }};
}

// An enum field chosen by word; `words` pairs each accepted word with its enumerator.
template <class Options, class Enum>
Parameter choice(std::string name, Enum Options::*field, std::vector<std::pair<std::string, Enum>> words,
                 std::string description) {
  std::vector<std::string> names;
  for (const auto& [word, value] : words) names.push_back(word);
  auto set = [name, field, words, names](MethodOptions& o, const ParameterValue& v) {
    const std::string word = as_word(name, v);
    for (const auto& [w, value] : words)
      if (w == word) {
        std::get<Options>(o).*field = value;
        return;
      }
    throw_unknown_choice(name, word, names);
  };
  auto get = [field, words](const MethodOptions& o) -> ParameterValue {
    for (const auto& [w, value] : words)
      if (value == std::get<Options>(o).*field) return w;
    return std::string("?");
  };
  return {{name, ParameterInfo::Kind::choice, names, std::move(description)}, set, get};
}

// The SPH kernel choice the four kernel methods share.
template <class Options>
Parameter kernel_choice(std::string description) {
  return choice<Options>("kernel", &Options::kernel,
                         {{"poly6", SphKernel::poly6},
                          {"cubic_spline", SphKernel::cubic_spline},
                          {"wendland_c2", SphKernel::wendland_c2}},
                         std::move(description));
}

}  // namespace brink::registry

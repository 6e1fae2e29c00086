// Shared helpers of the I/O tests: a scratch directory, files from bytes, binary builders and
// checks of InputError messages.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "brink/error.hpp"
#include "brink/io.hpp"
#include "io/core/attribute_store.hpp"

namespace brink::io::test {

// A fresh directory per test, removed with everything in it afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "brink-io-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::filesystem::path operator/(std::string_view name) const { return path_ / name; }
  const std::filesystem::path& path() const { return path_; }

  // Names of the entries in the directory, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(path_))
      names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::filesystem::path path_;
};

// Options with one field set (designated initializers would trip -Wmissing-field-initializers).
inline ReadOptions dim_option(int dim) {
  ReadOptions options;
  options.dim = dim;
  return options;
}
inline ReadOptions format_option(std::string format) {
  ReadOptions options;
  options.format = std::move(format);
  return options;
}
inline ReadOptions array_option(std::string array) {
  ReadOptions options;
  options.array = std::move(array);
  return options;
}
inline WriteOptions keep_option(std::span<const std::uint8_t> keep) {
  WriteOptions options;
  options.keep = keep;
  return options;
}
inline WriteOptions write_format_option(std::string format) {
  WriteOptions options;
  options.format = std::move(format);
  return options;
}

inline void write_file(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Builds binary file contents value by value in a chosen byte order.
class Bytes {
 public:
  explicit Bytes(bool big_endian) : big_(big_endian) {}

  Bytes& text(std::string_view text) {
    data_.append(text);
    return *this;
  }
  template <typename T>
  Bytes& put(T value) {
    char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    if (big_ == (std::endian::native == std::endian::little))
      for (std::size_t a = 0, b = sizeof(T) - 1; a < b; ++a, --b) std::swap(raw[a], raw[b]);
    data_.append(raw, sizeof(T));
    return *this;
  }
  const std::string& str() const { return data_; }

 private:
  bool big_;
  std::string data_;
};

inline const AttributeStore& store_of(const ParticleData& data) {
  static const AttributeStore empty;
  return data.attributes ? *data.attributes : empty;
}

inline const Attribute* find_attribute(const ParticleData& data, std::string_view name) {
  for (const Attribute& attribute : store_of(data).items)
    if (attribute.name == name) return &attribute;
  return nullptr;
}

// Fails unless `action` throws InputError whose message contains every one of `parts`.
template <typename Action>
void expect_input_error(Action&& action, std::initializer_list<std::string_view> parts) {
  try {
    action();
    ADD_FAILURE() << "no InputError thrown";
  } catch (const InputError& error) {
    const std::string message = error.what();
    for (std::string_view part : parts)
      EXPECT_NE(message.find(part), std::string::npos)
          << "message '" << message << "' lacks '" << part << "'";
  } catch (const std::exception& error) {
    ADD_FAILURE() << "expected InputError, got: " << error.what();
  }
}

// Fails unless both particle sets hold the same positions and the same attributes bit for bit.
inline void expect_same_particles(const ParticleData& a, const ParticleData& b) {
  EXPECT_EQ(a.dim, b.dim);
  EXPECT_EQ(a.coordinates, b.coordinates);
  const auto& left = store_of(a).items;
  const auto& right = store_of(b).items;
  ASSERT_EQ(left.size(), right.size());
  for (std::size_t i = 0; i < left.size(); ++i) {
    EXPECT_EQ(left[i].name, right[i].name);
    EXPECT_EQ(left[i].type, right[i].type) << left[i].name;
    EXPECT_EQ(left[i].components, right[i].components) << left[i].name;
    EXPECT_EQ(left[i].bytes, right[i].bytes) << left[i].name;
  }
}

}  // namespace brink::io::test

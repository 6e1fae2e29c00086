// A restricted reader of Python pickles (protocols 2 to 5), enough for what numpy writes into a .npy of
// objects, as PySPH's .npz dumps are: dicts, lists, tuples, strings, numbers and numpy arrays. Nothing
// is executed: a global names a symbol, and only numpy's array, dtype and scalar constructors are
// interpreted; any other call becomes an opaque value.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/npy_format.hpp"

namespace brink::io::pickle {

enum class Kind : std::uint8_t {
  none,
  boolean,
  integer,
  real,
  text,
  bytes,
  tuple,
  list,
  dict,
  global,
  ndarray,
  dtype,
  other
};

using Ref = std::uint32_t;

struct Value {
  Kind kind = Kind::none;
  std::int64_t integer = 0;  // boolean, integer
  double real = 0;
  std::string_view text;   // text, bytes; a global's module; an ndarray's raw values; a dtype's descr
  std::string_view name;   // a global's name
  std::vector<Ref> items;  // tuple, list, dict (key, value, key, value ...); an object ndarray's items
  std::vector<std::size_t> shape;  // ndarray
  Ref dtype = 0;                   // ndarray: its dtype value
  bool fortran_order = false;      // ndarray
  bool built = false;              // ndarray: its state was set
  char order = '|';                // dtype: '<', '>', '|' or '='
};

class Pickle {
 public:
  // Parses `bytes` (which must outlive the Pickle: strings and array values are views into it).
  // Throws InputError naming `path`, `entry` and the pickle byte for anything malformed or outside
  // the supported subset.
  Pickle(const std::filesystem::path& path, std::string_view entry, std::string_view bytes);

  Ref root() const { return root_; }
  const Value& operator[](Ref ref) const { return values_[ref]; }

  // The value under a string key of a dict (text or bytes keys alike); nullopt when absent or when
  // `dict` is not a dict.
  std::optional<Ref> find(Ref dict, std::string_view key) const;
  // The keys of a dict that are strings, in insertion order.
  std::vector<std::string_view> keys(Ref dict) const;
  // The string keys of a dict with their values, in insertion order, each key once (its first value,
  // as find() gives): one pass, where find() per key of keys() took time quadratic in the keys.
  std::vector<std::pair<std::string_view, Ref>> entries(Ref dict) const;
  // A numeric ndarray's values; nullopt for object arrays, other dtypes and non-arrays. Throws when the
  // array's bytes do not match its shape.
  std::optional<NumpyArray> array(Ref ref) const;
  // A number (Python int, float, bool or a numpy scalar or 0-d array).
  std::optional<double> number(Ref ref) const;

 private:
  const std::filesystem::path& path_;
  std::string entry_;
  std::vector<Value> values_;
  Ref root_ = 0;
};

}  // namespace brink::io::pickle

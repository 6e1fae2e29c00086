// A restricted reader of Python pickles (protocols 2 to 5), enough for what numpy writes into a .npy of
// objects, as PySPH's .npz dumps are: dicts, lists, tuples, strings, numbers and numpy arrays. Nothing
// is executed: a global names a symbol, and only numpy's array, dtype and scalar constructors are
// interpreted; any other call becomes an opaque value.
#pragma once

#include <cstdint>
#include <deque>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/formats/npz/npy_format.hpp"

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
inline constexpr Ref kNoList = ~Ref{0};

// 40 bytes: a pickle of many small values (a PySPH dict of 300K property keys makes 900K of them) is
// held in memory a few times its own size. What few values have (a container's items, an array's shape,
// a global's name) lies in the Pickle's side tables, reached by index (Pickle::items(), shape(), name()).
struct Value {
  Kind kind = Kind::none;
  char order = '|';            // dtype: '<', '>', '|' or '='
  bool fortran_order = false;  // ndarray
  bool built = false;          // ndarray: its state was set
  Ref dtype = 0;               // ndarray: its dtype value
  union {
    std::int64_t integer = 0;  // boolean, integer
    double real;
    Ref inline_items[2];  // tuple, list, dict of up to two items, while `list` is kNoList
  };
  std::string_view text;  // text, bytes; a global's module; an ndarray's raw values; a dtype's descr
  Ref list = kNoList;     // tuple, list, dict (key, value, key, value ...), an object ndarray: its items
  Ref extra = kNoList;    // ndarray: its shape; global: its name; tuple, list, dict: inline_items' count
};

class Pickle {
 public:
  // Parses `bytes` (which must outlive the Pickle: strings and array values are views into it).
  // Throws InputError naming `path`, `entry` and the pickle byte for anything malformed or outside
  // the supported subset.
  Pickle(const std::filesystem::path& path, std::string_view entry, std::string_view bytes);

  Ref root() const { return root_; }
  const Value& operator[](Ref ref) const { return values_[ref]; }
  // A tuple's, list's or dict's items (a dict's keys and values alternate), an object array's objects.
  std::span<const Ref> items(Ref ref) const;
  std::span<const std::size_t> shape(Ref ref) const;  // an ndarray's
  std::string_view name(Ref ref) const;               // a global's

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
  // Deques: they grow without copying what they hold, so a large pickle never needs twice its values.
  std::deque<Value> values_;
  std::deque<std::vector<Ref>> lists_;
  std::deque<std::vector<std::size_t>> shapes_;
  std::deque<std::string_view> names_;
  Ref root_ = 0;
};

}  // namespace brink::io::pickle

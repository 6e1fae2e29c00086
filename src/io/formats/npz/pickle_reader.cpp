#include "io/formats/npz/pickle_reader.hpp"

#include <array>
#include <cstring>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "io/core/ascii_numbers.hpp"
#include "io/core/io_error.hpp"

namespace brink::io::pickle {

namespace {

// A PySPH dump holds a few thousand values; a pickle of many more is not one (each value costs 40
// bytes here, and a container's items 4 bytes each more).
constexpr std::size_t kMostValues = std::size_t{1} << 21;

// A container's items: in the value itself (up to two, counted by `extra`) or in the side table.
std::span<const Ref> items_of(const Value& v, const std::deque<std::vector<Ref>>& lists) {
  if (v.list != kNoList) return lists[v.list];
  if (v.kind == Kind::tuple || v.kind == Kind::list || v.kind == Kind::dict) return {v.inline_items, v.extra};
  return {};
}

std::array<Ref, 256> filled(Ref ref) {
  std::array<Ref, 256> a;
  a.fill(ref);
  return a;
}

bool is_string(const Value& v) {
  return v.kind == Kind::text || v.kind == Kind::bytes;
}

bool is_numpy_global(const Value& v, const std::deque<std::string_view>& names, std::string_view name) {
  return v.kind == Kind::global && v.extra != kNoList && names[v.extra] == name &&
         v.text.substr(0, 5) == "numpy";
}

class Machine {
 public:
  Machine(const std::filesystem::path& path, std::string_view entry, std::string_view bytes,
          std::deque<Value>& values, std::deque<std::vector<Ref>>& lists,
          std::deque<std::vector<std::size_t>>& shapes, std::deque<std::string_view>& names)
      : path_(path),
        entry_(entry),
        bytes_(bytes),
        values_(values),
        lists_(lists),
        shapes_(shapes),
        names_(names) {}

  Ref run();

 private:
  template <typename... Args>
  [[noreturn]] void fail(fmt::format_string<Args...> format, Args&&... args) {
    throw_input(path_, "{}: pickle byte {}: {}", entry_, op_at_,
                fmt::format(format, std::forward<Args>(args)...));
  }
  std::string_view take(std::size_t n) {
    if (n > bytes_.size() - at_) fail("ends early (truncated)");
    const std::string_view piece = bytes_.substr(at_, n);
    at_ += n;
    return piece;
  }
  std::uint64_t little(std::size_t n) {
    const std::string_view b = take(n);
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i)
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(b[i])) << (8 * i);
    return v;
  }
  std::string_view line() {
    const std::size_t end = bytes_.find('\n', at_);
    if (end == std::string_view::npos) fail("ends early inside a global's name (truncated)");
    const std::string_view text = bytes_.substr(at_, end - at_);
    at_ = end + 1;
    return text;
  }
  Ref make(Kind kind) {
    if (values_.size() >= kMostValues) fail("more than {} objects: not a particle file", kMostValues);
    Value& v = values_.emplace_back();
    v.kind = kind;
    if (kind == Kind::tuple || kind == Kind::list || kind == Kind::dict) v.extra = 0;  // no items inline
    return static_cast<Ref>(values_.size() - 1);
  }
  void push(Ref ref) { stack_.push_back(ref); }
  Ref pop() {
    if (stack_.size() <= floor()) fail("stack underflow");
    const Ref ref = stack_.back();
    stack_.pop_back();
    return ref;
  }
  Ref top() {
    if (stack_.size() <= floor()) fail("stack underflow");
    return stack_.back();
  }
  std::size_t floor() const { return marks_.empty() ? 0 : marks_.back(); }
  // The items above the last mark, removed from the stack with the mark.
  std::vector<Ref> pop_mark() {
    if (marks_.empty()) fail("no mark to pop to");
    const std::size_t mark = marks_.back();
    marks_.pop_back();
    std::vector<Ref> items(stack_.begin() + static_cast<std::ptrdiff_t>(mark), stack_.end());
    stack_.resize(mark);
    return items;
  }
  Ref container(Kind kind, std::vector<Ref> items) {
    const Ref ref = make(kind);
    append(ref, items);
    return ref;
  }
  // Adds to the items of `ref`. A tuple, list or dict of up to two items keeps them in the value
  // itself (a PySPH property is a dict of one key and its value), more go to a list of the side table.
  void append(Ref ref, std::span<const Ref> more) {
    if (more.empty()) return;
    Value& v = values_[ref];
    if (v.list == kNoList && v.kind != Kind::ndarray && v.extra + more.size() <= 2) {
      for (const Ref item : more) v.inline_items[v.extra++] = item;
      return;
    }
    if (v.list == kNoList) {
      const std::span<const Ref> held = items(ref);
      lists_.emplace_back(held.begin(), held.end());
      v.list = static_cast<Ref>(lists_.size() - 1);
      if (v.kind != Kind::ndarray) v.extra = 0;
    }
    lists_[v.list].insert(lists_[v.list].end(), more.begin(), more.end());
  }
  std::span<const Ref> items(Ref ref) const { return items_of(values_[ref], lists_); }
  void memo_put(std::uint64_t key, Ref ref) {
    // Python numbers its memo entries 0, 1, 2 ...: a vector by key, unless a key is far beyond the
    // values made (a crafted one would size the vector).
    if (key < 2 * values_.size() + 1024) {
      if (key >= memo_.size()) memo_.resize(key + 1, kNoList);
      memo_size_ += memo_[key] == kNoList;
      memo_[key] = ref;
    } else {
      memo_size_ += sparse_memo_.insert_or_assign(key, ref).second;
    }
  }
  Ref memo_get(std::uint64_t key) {
    if (key < memo_.size() && memo_[key] != kNoList) return memo_[key];
    const auto found = sparse_memo_.find(key);
    if (found == sparse_memo_.end()) fail("memo entry {} was never stored", key);
    return found->second;
  }
  Value& expect(Ref ref, Kind kind, const char* op) {
    if (values_[ref].kind != kind) fail("{} on a value of the wrong kind", op);
    return values_[ref];
  }
  Ref string(Kind kind, std::size_t length) {
    const std::string_view text = take(length);
    const Ref ref = make(kind);
    values_[ref].text = text;
    return ref;
  }
  Ref integer(std::int64_t v) {
    // Small integers are made once (no operation changes an integer): a PySPH property's stride 1,
    // 300K times in a large dict, is then one value.
    const bool small = v >= 0 && v < static_cast<std::int64_t>(small_integers_.size());
    if (small && small_integers_[v] != kNoList) return small_integers_[v];
    const Ref ref = make(Kind::integer);
    values_[ref].integer = v;
    if (small) small_integers_[v] = ref;
    return ref;
  }
  Ref long_integer(std::size_t n) {
    if (n > 8) {
      take(n);
      return make(Kind::other);  // beyond 64 bits: no particle count or property needs it
    }
    std::uint64_t v = little(n);
    if (n > 0 && n < 8 && (v >> (8 * n - 1)) != 0) v |= ~std::uint64_t{0} << (8 * n);  // sign-extend
    return integer(static_cast<std::int64_t>(v));
  }
  // The opcodes by kind, each run on the stack.
  bool structure_op(unsigned char op);
  bool value_op(unsigned char op);
  bool container_op(unsigned char op);
  bool object_op(unsigned char op);
  bool memo_op(unsigned char op);
  Ref reduce(Ref callable, Ref arguments);
  void build(Ref object, Ref state);

  const std::filesystem::path& path_;
  std::string_view entry_;
  std::string_view bytes_;
  std::deque<Value>& values_;
  std::deque<std::vector<Ref>>& lists_;
  std::deque<std::vector<std::size_t>>& shapes_;
  std::deque<std::string_view>& names_;
  std::vector<Ref> stack_;
  std::vector<std::size_t> marks_;
  std::vector<Ref> memo_;  // by key; kNoList where none was stored
  std::array<Ref, 256> small_integers_ = filled(kNoList);
  std::unordered_map<std::uint64_t, Ref> sparse_memo_;
  std::size_t memo_size_ = 0;  // keys stored: MEMOIZE's next key, as Python's len(memo)
  std::size_t at_ = 0;
  std::size_t op_at_ = 0;
};

Ref Machine::reduce(Ref callable, Ref arguments) {
  const Value& f = values_[callable];
  const Value& args = values_[arguments];
  if (args.kind != Kind::tuple) fail("a call's arguments are not a tuple");
  const std::span<const Ref> arg = items(arguments);
  if (is_numpy_global(f, names_, "_reconstruct")) return make(Kind::ndarray);
  if (is_numpy_global(f, names_, "dtype") && !arg.empty() && is_string(values_[arg[0]])) {
    const std::string_view descr = values_[arg[0]].text;
    const Ref ref = make(Kind::dtype);
    values_[ref].text = descr;
    return ref;
  }
  if (is_numpy_global(f, names_, "scalar") && arg.size() == 2 && values_[arg[0]].kind == Kind::dtype &&
      is_string(values_[arg[1]])) {
    // A numpy scalar: its dtype and its bytes, as a 0-d array is.
    const Ref ref = make(Kind::ndarray);
    values_[ref].dtype = arg[0];
    values_[ref].text = values_[arg[1]].text;
    values_[ref].built = true;
    return ref;
  }
  return make(Kind::other);
}

void Machine::build(Ref object, Ref state) {
  Value& target = values_[object];
  const Value& s = values_[state];
  const std::span<const Ref> fields = items(state);
  if (target.kind == Kind::dtype && s.kind == Kind::tuple && fields.size() >= 2 &&
      is_string(values_[fields[1]]) && !values_[fields[1]].text.empty()) {
    target.order = values_[fields[1]].text[0];
    return;
  }
  if (target.kind != Kind::ndarray) return;  // state of an object brink does not model
  // numpy's ndarray state: ([version,] shape, dtype, is_fortran, values).
  if (s.kind != Kind::tuple || (fields.size() != 4 && fields.size() != 5))
    fail("an array's state is not a 4- or 5-tuple");
  const std::size_t first = fields.size() - 4;
  const Value& shape = values_[fields[first]];
  const Ref dtype = fields[first + 1];
  const Value& fortran = values_[fields[first + 2]];
  const Value& raw = values_[fields[first + 3]];
  if (shape.kind != Kind::tuple) fail("an array's shape is not a tuple");
  if (values_[dtype].kind != Kind::dtype) fail("an array's dtype is not a numpy dtype");
  if (fortran.kind != Kind::boolean && fortran.kind != Kind::integer)
    fail("an array's order flag is not a bool");
  std::vector<std::size_t> extents;
  for (const Ref e : items(fields[first])) {
    if (values_[e].kind != Kind::integer || values_[e].integer < 0)
      fail("an array extent is not a non-negative integer");
    extents.push_back(static_cast<std::size_t>(values_[e].integer));
  }
  std::string_view text;
  std::vector<Ref> objects_of;
  if (is_string(raw)) {
    text = raw.text;
  } else if (raw.kind == Kind::list) {
    const std::span<const Ref> objects = items(fields[first + 3]);  // an array of objects
    objects_of.assign(objects.begin(), objects.end());
  } else {
    fail("an array's values are neither bytes nor a list");
  }
  Value& array = values_[object];
  if (array.extra == kNoList) {
    array.extra = static_cast<Ref>(shapes_.size());
    shapes_.emplace_back();
  }
  shapes_[array.extra] = std::move(extents);
  array.dtype = dtype;
  array.fortran_order = fortran.integer != 0;
  array.text = text;
  if (array.list != kNoList) lists_[array.list].clear();
  append(object, objects_of);
  array.built = true;
}

// PROTO, FRAME and MARK: the stream's structure. False when `op` is not one of them.
bool Machine::structure_op(unsigned char op) {
  switch (op) {
    case 0x80:  // PROTO
      if (const auto protocol = little(1); protocol > 5) fail("pickle protocol {} is not known", protocol);
      break;
    case 0x95:  // FRAME: only a hint for buffered readers
      little(8);
      break;
    case '(':  // MARK
      marks_.push_back(stack_.size());
      break;
    default:
      return false;
  }
  return true;
}

// None, booleans, integers, floats and strings: a value pushed. False when `op` is not one of them.
bool Machine::value_op(unsigned char op) {
  switch (op) {
    case 'N':
      push(make(Kind::none));
      break;
    case 0x88:
    case 0x89: {  // NEWTRUE, NEWFALSE
      const Ref ref = make(Kind::boolean);
      values_[ref].integer = op == 0x88;
      push(ref);
      break;
    }
    case 'J':
      push(integer(static_cast<std::int32_t>(little(4))));
      break;
    case 'K':
      push(integer(static_cast<std::int64_t>(little(1))));
      break;
    case 'M':
      push(integer(static_cast<std::int64_t>(little(2))));
      break;
    case 0x8a:
      push(long_integer(little(1)));
      break;
    case 0x8b:
      push(long_integer(little(4)));
      break;
    case 'G': {  // BINFLOAT, big-endian
      std::uint64_t bits = 0;
      for (const char c : take(8)) bits = bits << 8 | static_cast<unsigned char>(c);
      const Ref ref = make(Kind::real);
      std::memcpy(&values_[ref].real, &bits, 8);
      push(ref);
      break;
    }
    case 'C':
      push(string(Kind::bytes, little(1)));
      break;
    case 'B':
      push(string(Kind::bytes, little(4)));
      break;
    case 0x8e:
      push(string(Kind::bytes, little(8)));
      break;
    case 'U':  // SHORT_BINSTRING, BINSTRING: Python 2 str
      push(string(Kind::bytes, little(1)));
      break;
    case 'T': {
      const auto length = static_cast<std::int32_t>(little(4));
      if (length < 0) fail("negative string length");
      push(string(Kind::bytes, static_cast<std::size_t>(length)));
      break;
    }
    case 0x8c:
      push(string(Kind::text, little(1)));
      break;
    case 'X':
      push(string(Kind::text, little(4)));
      break;
    case 0x8d:
      push(string(Kind::text, little(8)));
      break;
    default:
      return false;
  }
  return true;
}

// Tuples, lists and dicts: made, or items added to the one on top. False when `op` is not one of them.
bool Machine::container_op(unsigned char op) {
  switch (op) {
    case ')':
      push(container(Kind::tuple, {}));
      break;
    case 't':
      push(container(Kind::tuple, pop_mark()));
      break;
    case 0x85:
    case 0x86:
    case 0x87: {  // TUPLE1..3
      std::vector<Ref> items(op - 0x84);
      for (std::size_t i = items.size(); i-- > 0;) items[i] = pop();
      push(container(Kind::tuple, std::move(items)));
      break;
    }
    case ']':
      push(container(Kind::list, {}));
      break;
    case 'l':
      push(container(Kind::list, pop_mark()));
      break;
    case 'a': {
      const Ref item = pop();
      expect(top(), Kind::list, "APPEND");
      append(top(), {&item, 1});
      break;
    }
    case 'e': {
      std::vector<Ref> items = pop_mark();
      expect(top(), Kind::list, "APPENDS");
      append(top(), items);
      break;
    }
    case '}':
      push(container(Kind::dict, {}));
      break;
    case 'd': {
      std::vector<Ref> items = pop_mark();
      if (items.size() % 2 != 0) fail("DICT with an odd number of items");
      push(container(Kind::dict, std::move(items)));
      break;
    }
    case 's': {
      const Ref value = pop();
      const Ref key = pop();
      expect(top(), Kind::dict, "SETITEM");
      const Ref pair[2] = {key, value};
      append(top(), pair);
      break;
    }
    case 'u': {
      std::vector<Ref> items = pop_mark();
      if (items.size() % 2 != 0) fail("SETITEMS with an odd number of items");
      expect(top(), Kind::dict, "SETITEMS");
      append(top(), items);
      break;
    }
    default:
      return false;
  }
  return true;
}

// Globals and what is made from them: numpy's arrays and dtypes (reduce, build). False when `op` is not one
// of them.
bool Machine::object_op(unsigned char op) {
  switch (op) {
    case 'c': {  // GLOBAL "module\nname\n"
      const std::string_view module = line();
      const std::string_view name = line();
      const Ref ref = make(Kind::global);
      values_[ref].text = module;
      values_[ref].extra = static_cast<Ref>(names_.size());
      names_.push_back(name);
      push(ref);
      break;
    }
    case 0x93: {  // STACK_GLOBAL
      const Ref name = pop();
      const Ref module = pop();
      if (!is_string(values_[name]) || !is_string(values_[module])) fail("STACK_GLOBAL of non-strings");
      const Ref ref = make(Kind::global);
      values_[ref].text = values_[module].text;
      values_[ref].extra = static_cast<Ref>(names_.size());
      names_.push_back(values_[name].text);
      push(ref);
      break;
    }
    case 'R': {
      const Ref arguments = pop();
      const Ref callable = pop();
      push(reduce(callable, arguments));
      break;
    }
    case 0x81: {  // NEWOBJ: cls.__new__(cls, *args)
      pop();
      pop();
      push(make(Kind::other));
      break;
    }
    case 0x92: {  // NEWOBJ_EX
      pop();
      pop();
      pop();
      push(make(Kind::other));
      break;
    }
    case 'b': {
      const Ref state = pop();
      build(top(), state);
      break;
    }
    default:
      return false;
  }
  return true;
}

// The memo: values stored and fetched again. False when `op` is not one of them.
bool Machine::memo_op(unsigned char op) {
  switch (op) {
    case 'q':
      memo_put(little(1), top());
      break;
    case 'r':
      memo_put(little(4), top());
      break;
    case 0x94:  // MEMOIZE
      memo_put(memo_size_, top());
      break;
    case 'h':
    case 'j':
      push(memo_get(little(op == 'h' ? 1 : 4)));
      break;
    default:
      return false;
  }
  return true;
}

Ref Machine::run() {
  while (true) {
    op_at_ = at_;
    const auto op = static_cast<unsigned char>(take(1)[0]);
    if (op == '.') return pop();  // STOP
    if (!structure_op(op) && !value_op(op) && !container_op(op) && !object_op(op) && !memo_op(op))
      fail("opcode 0x{:02x} is not supported (not a numpy/PySPH pickle)", op);
  }
}

}  // namespace

Pickle::Pickle(const std::filesystem::path& path, std::string_view entry, std::string_view bytes)
    : path_(path), entry_(entry) {
  root_ = Machine(path, entry, bytes, values_, lists_, shapes_, names_).run();
}

std::span<const Ref> Pickle::items(Ref ref) const {
  return items_of(values_[ref], lists_);
}

std::span<const std::size_t> Pickle::shape(Ref ref) const {
  const Value& v = values_[ref];
  if (v.kind != Kind::ndarray || v.extra == kNoList) return {};
  return shapes_[v.extra];
}

std::string_view Pickle::name(Ref ref) const {
  const Value& v = values_[ref];
  if (v.kind != Kind::global || v.extra == kNoList) return {};
  return names_[v.extra];
}

std::optional<Ref> Pickle::find(Ref dict, std::string_view key) const {
  if (values_[dict].kind != Kind::dict) return std::nullopt;
  const std::span<const Ref> d = items(dict);
  for (std::size_t i = 0; i + 1 < d.size(); i += 2)
    if (is_string(values_[d[i]]) && values_[d[i]].text == key) return d[i + 1];
  return std::nullopt;
}

std::vector<std::string_view> Pickle::keys(Ref dict) const {
  std::vector<std::string_view> names;
  if (values_[dict].kind != Kind::dict) return names;
  const std::span<const Ref> d = items(dict);
  for (std::size_t i = 0; i + 1 < d.size(); i += 2)
    if (is_string(values_[d[i]])) names.push_back(values_[d[i]].text);
  return names;
}

std::vector<std::pair<std::string_view, Ref>> Pickle::entries(Ref dict) const {
  std::vector<std::pair<std::string_view, Ref>> out;
  if (values_[dict].kind != Kind::dict) return out;
  const std::span<const Ref> d = items(dict);
  std::unordered_set<std::string_view> seen;
  for (std::size_t i = 0; i + 1 < d.size(); i += 2) {
    const Value& key = values_[d[i]];
    if (is_string(key) && seen.insert(key.text).second) out.emplace_back(key.text, d[i + 1]);
  }
  return out;
}

std::optional<NumpyArray> Pickle::array(Ref ref) const {
  const Value& v = values_[ref];
  if (v.kind != Kind::ndarray || !v.built) return std::nullopt;
  const Value& dtype = values_[v.dtype];
  // The dtype's descr ("f8") and the byte order its state gave ('<').
  const std::string descr = std::string(1, dtype.order) + std::string(dtype.text);
  const std::optional<NumpyType> type = numpy_type(descr);
  if (!type || !items(ref).empty()) return std::nullopt;
  NumpyArray array;
  array.type = *type;
  const std::span<const std::size_t> extents = shape(ref);
  array.shape.assign(extents.begin(), extents.end());
  array.fortran_order = v.fortran_order;
  array.data = v.text;
  const std::optional<std::size_t> count = element_count(array.shape);
  if (!count || *count > v.text.size() / scalar_size(type->type) ||
      *count * scalar_size(type->type) != v.text.size())
    throw_input(path_, "{}: a pickled array of {} bytes does not hold its shape's values of {} bytes", entry_,
                v.text.size(), scalar_size(type->type));
  return array;
}

std::optional<double> Pickle::number(Ref ref) const {
  const Value& v = values_[ref];
  if (v.kind == Kind::integer || v.kind == Kind::boolean) return static_cast<double>(v.integer);
  if (v.kind == Kind::real) return v.real;
  const std::optional<NumpyArray> a = array(ref);
  if (!a || a->count() != 1) return std::nullopt;
  std::byte value[8];
  std::memcpy(value, a->data.data(), scalar_size(a->type.type));
  to_from_host(value, 1, scalar_size(a->type.type), a->type.order);
  return scalar_to_double(a->type.type, value);
}

}  // namespace brink::io::pickle

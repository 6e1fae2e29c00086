// The .npz reader's inner parsers without the zip around them (whose CRCs stop most mutations): the
// input as a .npy header and as a pickle, each value then walked as the reader walks PySPH's dicts.
// Any input must end in a result or a brink::InputError, never a signal, a hang or a sanitizer report.
#include <string_view>

#include "brink/error.hpp"
#include "io/formats/npz/npy_format.hpp"
#include "io/formats/npz/pickle_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path path = "fuzz.npz";
  try {
    (void)brink::io::parse_npy_header(path, "x.npy", bytes);
  } catch (const brink::InputError&) {
  }
  try {
    const brink::io::pickle::Pickle pickle(path, "particles.npy", bytes);
    // Every value reachable in two steps from the root, as dict, array and number.
    std::vector<brink::io::pickle::Ref> refs = {pickle.root()};
    for (const brink::io::pickle::Ref item : pickle.items(pickle.root())) refs.push_back(item);
    for (const brink::io::pickle::Ref ref : refs) {
      for (const std::string_view key : pickle.keys(ref)) (void)pickle.find(ref, key);
      try {
        (void)pickle.array(ref);
      } catch (const brink::InputError&) {
      }
      (void)pickle.number(ref);
    }
  } catch (const brink::InputError&) {
  }
  return 0;
}

// Every file a run reads: its inputs, the pieces of a .pvtu input, the frames of a .pvd input, the
// --times and --truth files. One list, so that no output a run writes (a .pvtu's pieces and a .pvd
// collection included) replaces one of them: the overwrite check once looked at the inputs as given
// and missed the files they name (issue 27).
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace brink::cli {

class ReadFiles {
 public:
  // `path`, described as `role` in messages ("the --times file in.txt").
  void add(const std::filesystem::path& path, std::string role);
  // An input as given (after pattern expansion): itself; a .pvtu's pieces (by its extension or
  // `format` "pvtu"); a .pvd's frames, and their pieces. A malformed index adds only itself: reading
  // it fails before anything is written.
  void add_input(const std::string& path, const std::string& format);

  // Throws InputError "OUTPUT: refusing to overwrite an input file (ROLE)" when `output` is one of
  // the files read: the same file (device and inode) when both exist, else the same normalised path.
  void refuse_overwrite(const std::filesystem::path& output) const;
  // The same for the files in `folder` whose names `removed` accepts: the stale pieces a .pvtu
  // output removes after writing its own (remove_stale_pieces).
  void refuse_removal(const std::filesystem::path& folder,
                      const std::function<bool(std::string_view)>& removed,
                      const std::filesystem::path& output) const;

 private:
  struct File {
    std::filesystem::path path;
    std::string role;
    std::filesystem::path key;  // normalised absolute path
    bool exists = false;
    dev_t device = 0;
    ino_t inode = 0;
  };
  std::vector<File> files_;
};

}  // namespace brink::cli

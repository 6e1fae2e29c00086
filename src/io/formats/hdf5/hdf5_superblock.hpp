// Checks made on an HDF5 file's metadata before libhdf5 reads it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

namespace brink::io {

// One per file read: it keeps the file open and parses its superblock once, for every check that follows.
class Hdf5MetadataCheck {
 public:
  explicit Hdf5MetadataCheck(const std::filesystem::path& path);
  ~Hdf5MetadataCheck();
  Hdf5MetadataCheck(const Hdf5MetadataCheck&) = delete;
  Hdf5MetadataCheck& operator=(const Hdf5MetadataCheck&) = delete;

  // libhdf5 reads a version 0/1 superblock's driver information block with the size the file declares,
  // before it compares any address with the file's length, and zero-fills what lies past the end: a
  // 4 KB damaged file declaring 2 GB costs 2 GB and half a minute. Throws InputError naming the file and
  // the block's offset when that block does not fit in the file, and checks the root group's header as
  // object_header() does; accepts everything else unchanged (libhdf5 judges the rest, and bounds later
  // reads by the stored end of file).
  void superblock();

  // libhdf5 1.10.8 refuses an object header whose declared size runs past the end of the file, but on
  // that error path it keeps the header it had started (424 bytes) for good: every such file leaks, and
  // a process that read one prints "HDF5: infinite loop closing library" at exit (a fuzz find). So brink
  // checks the header of every object before libhdf5 opens it: throws InputError naming the file,
  // `where` and the offset when the version 1 or 2 header at byte `at` does not end before both the
  // file's end and `end_of_address` (the superblock's end of file address, which libhdf5 checks
  // against); anything else is left to libhdf5. A group's header also has its local heap checked (its
  // data segment must lie in the file: libhdf5 copies it unchecked, another fuzz find), and so do the
  // continuation blocks it chains to.
  void object_header(std::uint64_t at, std::uint64_t end_of_address, const std::string& where);

 private:
  struct File;
  std::unique_ptr<File> file_;
};

}  // namespace brink::io

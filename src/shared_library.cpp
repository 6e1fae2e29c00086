// libbrink.so, the library that `cmake --install` and find_package(brink) give users, is made from the
// static library's position-independent objects, linked whole (see the top CMakeLists.txt); this file
// only gives the target a source of its own.
namespace brink::detail {
int shared_library_marker() {
  return 1;
}
}  // namespace brink::detail

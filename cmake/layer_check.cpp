// The one source of each brink_FOLDER_layer_check library (cmake/folder_library.cmake): the library is
// the folder's objects and those of the folders it uses, linked with --no-undefined.
namespace brink::detail {
int layer_check_marker() {
  return 0;
}
}  // namespace brink::detail

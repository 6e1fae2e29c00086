# BRINK_LIBRARY_FOLDERS: build the brink library from these folders of src/ only (separated by spaces
# or semicolons; empty = all). For CI's sanitizer stage (.ci/run), which runs only the readers' and HPR's tests under ASan:
# io_tests and hpr_tests link nothing from the other folders, so compiling them there is wasted time.
# Only the targets that need no more than these folders can be built in such a tree (the others fail
# to link, loudly, so a new dependency cannot silently shrink what the stage covers).
set(BRINK_LIBRARY_FOLDERS "" CACHE STRING "Folders of src/ that the brink library is built from (empty: all)")
if(BRINK_LIBRARY_FOLDERS)
  string(REGEX REPLACE "[ ;]+" "|" brink_folder_regex "${BRINK_LIBRARY_FOLDERS}")
  get_target_property(brink_all_sources brink SOURCES)
  set(brink_kept_sources ${brink_all_sources})
  # Files directly in src/ (features.cpp) serve every folder and are always kept.
  list(FILTER brink_kept_sources INCLUDE REGEX "^${PROJECT_SOURCE_DIR}/src/((${brink_folder_regex})/|[^/]+$)")
  if(NOT brink_kept_sources)
    message(FATAL_ERROR "BRINK_LIBRARY_FOLDERS=${BRINK_LIBRARY_FOLDERS} keeps none of brink's sources")
  endif()
  set_property(TARGET brink PROPERTY SOURCES ${brink_kept_sources})
  list(LENGTH brink_all_sources brink_all_count)
  list(LENGTH brink_kept_sources brink_kept_count)
  message(STATUS "brink library: ${brink_kept_count} of ${brink_all_count} sources (${BRINK_LIBRARY_FOLDERS})")
endif()

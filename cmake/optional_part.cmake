# brink_optional_part(OPTION FOUND PACKAGE LIBRARY SERVES): a part of brink that needs one library and
# serves one feature (brink/features.hpp). OPTION is ON by default when FOUND (the library was found:
# the caller looks it up unless OPTION is already OFF). Asked ON without the library, configuring stops
# with the Debian package to install; off, one line says what is left out.
function(brink_optional_part option found package library serves)
  if(DEFINED CACHE{${option}} AND NOT ${option})
    message(STATUS "brink: ${serves} is off (${option}=OFF)")
    return()
  endif()
  if(found)
    set(default ON)
  else()
    set(default OFF)
  endif()
  option(${option} "Build ${serves} (needs ${library}; Debian: ${package})" ${default})
  if(${option} AND NOT found)
    message(FATAL_ERROR
            "brink: ${option}=ON, but ${library} was not found: install ${package}, or set ${option}=OFF")
  elseif(NOT ${option})
    message(STATUS "brink: ${library} not found (${package}): ${serves} is off")
  endif()
endfunction()

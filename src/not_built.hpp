// What a part left out of the build says where it is used (the *_off.cpp files, brink/features.hpp).
#pragma once

#include <string>
#include <string_view>

namespace brink {

// "<where>: this brink was built without HDF5 (.h5 .hdf5 input (PySPH)): rebuild with libhdf5-dev
// installed (BRINK_WITH_HDF5=ON)" for the feature `name` (one of brink::features()' names).
std::string not_built_message(std::string_view name, std::string_view where);

// Throws InputError with not_built_message(): asking for a part that is not there is the caller's
// request failing, like an unknown format, not brink failing.
[[noreturn]] void throw_not_built(std::string_view name, std::string_view where);

}  // namespace brink

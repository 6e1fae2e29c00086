// Ctrl-C during a long library call. While an InterruptOnSignals lives, the library's long loops poll
// Python's signal handlers (taking the GIL back for the moment of PyErr_CheckSignals) about every 50
// ms from the calling thread; a KeyboardInterrupt there stops the call with brink::Interrupted, which
// errors.cpp hands back as that KeyboardInterrupt. A call once ran to its end first (8.5 s for a signal
// at 1 s).
#pragma once

#include <pybind11/pybind11.h>

#include "brink/interrupt.hpp"

namespace brink::python {

class InterruptOnSignals {
 public:
  InterruptOnSignals() : scope_(&pending_signal, nullptr) {}

 private:
  static bool pending_signal(void*) {
    pybind11::gil_scoped_acquire gil;
    return PyErr_CheckSignals() != 0;
  }
  InterruptScope scope_;
};

}  // namespace brink::python

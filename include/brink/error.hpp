// Implemented in this header alone.
// Exceptions thrown by brink. Every failure the library reports is a brink::Error; the subclass tells
// a caller (such as the CLI) whether the input was at fault or brink itself.
#pragma once

#include <stdexcept>
#include <string>

namespace brink {

// Base of every exception brink throws. what() names the problem and, where there is one, the place
// (file, line, element, particle index).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The caller's input is wrong: bad parameters, a malformed or truncated file, a NaN coordinate.
class InputError : public Error {
 public:
  using Error::Error;
};

// Something failed inside brink or a library it uses (a hull that could not be built, a write that
// failed). The message names the stage.
class InternalError : public Error {
 public:
  using Error::Error;
};

}  // namespace brink

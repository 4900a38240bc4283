/// @file
/// io_error: an output could not be written (a file, standard output). The CLI maps it, and
/// only it, to exit 3; every other std::exception is an internal error (exit 4).
#pragma once

#include <stdexcept>

namespace rotproof {

struct io_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace rotproof

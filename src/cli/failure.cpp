/// @file
/// The mapping from a subcommand's exception to its message and exit code.
#include "failure.hpp"

#include "exit_codes.hpp"
#include "rotproof/io_error.hpp"

#include <exception>
#include <iostream>
#include <stdexcept>

namespace rotproof::cli {

int report_current_exception() {
  try {
    throw;
  } catch (const usage_error& e) {
    std::cerr << "rotproof: " << e.what() << "\nRun with --help for more information.\n";
    return exit_usage;
  } catch (const io_error& e) {
    std::cerr << "rotproof: " << e.what() << "\n";
    return exit_io;
  } catch (const std::exception& e) {
    std::cerr << "rotproof: internal error: " << e.what() << "\n";
    return exit_internal;
  } catch (...) {
    std::cerr << "rotproof: internal error: an exception of unknown type\n";
    return exit_internal;
  }
}

}  // namespace rotproof::cli

/// @file
/// The one mapping from a subcommand's exception to its exit code: only io_error is exit 3.
#include "exit_codes.hpp"
#include "failure.hpp"
#include "rotproof/io_error.hpp"

#include <catch2/catch.hpp>

#include <stdexcept>
#include <system_error>

using namespace rotproof::cli;

namespace {
template <class E>
int code_of(const E& e) {
  try {
    throw e;
  } catch (...) {
    return report_current_exception();
  }
}
}  // namespace

TEST_CASE("exceptions map to exit codes: usage 2, output 3, everything else internal 4", "[cli][failure]") {
  CHECK(code_of(usage_error("bad option")) == exit_usage);
  CHECK(code_of(rotproof::io_error("write_file_atomically(): x: No space left on device")) == exit_io);
  // Not output failures: an overflow, a cairo failure (a runtime_error), a logic error, anything.
  CHECK(code_of(std::overflow_error("exact: too large")) == exit_internal);
  CHECK(code_of(std::runtime_error("handout_to_pdf(): cairo: out of memory")) == exit_internal);
  CHECK(code_of(std::system_error(std::make_error_code(std::errc::io_error))) == exit_internal);
  CHECK(code_of(std::logic_error("bug")) == exit_internal);
  CHECK(code_of(42) == exit_internal);
}

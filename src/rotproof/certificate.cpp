/// @file
/// Verdict names.
#include "rotproof/certificate.hpp"

namespace rotproof {

const char* to_string(verdict v) {
  switch (v) {
    case verdict::proven: return "proven";
    case verdict::refuted: return "refuted";
    case verdict::undecided: break;
  }
  return "undecided";
}

}  // namespace rotproof

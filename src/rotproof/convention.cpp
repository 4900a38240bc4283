/// @file
/// The 24 Euler conventions and the parser for the spellings other libraries use.
#include "rotproof/convention.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

namespace rotproof {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// "YZX" -> axes; nullopt-like empty result for anything else.
bool parse_axes(const std::string& letters, std::array<axis, 3>& out) {
  if (letters.size() != 3) return false;
  for (int i = 0; i < 3; ++i) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(letters[i])));
    if (c < 'X' || c > 'Z') return false;
    out[i] = static_cast<axis>(c - 'X');
  }
  // Two equal neighbours are not an Euler sequence (XXY rotates twice about one axis).
  return out[0] != out[1] && out[1] != out[2];
}

convention make_convention(const std::string& letters, frame kind) {
  convention c;
  parse_axes(letters, c.sequence);
  c.kind = kind;
  c.id = std::string(kind == frame::intrinsic ? "intrinsic-" : "extrinsic-") + letters;
  c.name = c.id;
  c.angle_names = {"alpha", "beta", "gamma"};
  c.angle_letters = {"1", "2", "3"};
  // Library spellings (checked against the libraries by tests/conventions/).
  if (kind == frame::intrinsic) {
    c.aliases = {letters, "r" + lower(letters)};  // scipy uppercase, transforms3d rotating
    std::string digits;
    for (const axis a : c.sequence) digits += std::string(digits.empty() ? "" : "-") + "123"[static_cast<int>(a)];
    c.aliases.push_back(digits);  // aerospace numbering, body axes
    // Intrinsic sequences are what these libraries build: three.js (Tait-Bryan orders only; it
    // takes the angles by axis, x, y, z), Eigen's eulerAngles(a0, a1, a2) (M = R_a0 R_a1 R_a2)
    // and glm's eulerAngleXYZ family (all twelve).
    if (c.sequence[0] != c.sequence[2]) c.library_labels.push_back("three.js Euler order '" + letters + "'");
    c.library_labels.push_back(std::string("Eigen eulerAngles(") + "012"[static_cast<int>(c.sequence[0])] + ", " +
                               "012"[static_cast<int>(c.sequence[1])] + ", " + "012"[static_cast<int>(c.sequence[2])] + ")");
    c.library_labels.push_back("glm eulerAngle" + letters);
  } else {
    c.aliases = {lower(letters), "s" + lower(letters)};  // scipy lowercase, transforms3d static
  }
  if (kind == frame::intrinsic && letters == "YZX") {
    c.name = "heading-attitude-bank";
    c.angle_names = {"heading", "attitude", "bank"};
    c.angle_letters = {"h", "a", "b"};
    c.aliases.insert(c.aliases.begin(), {"heading-attitude-bank", "baker"});
  } else if (kind == frame::intrinsic && letters == "ZYX") {
    c.name = "yaw-pitch-roll";
    c.angle_names = {"yaw", "pitch", "roll"};
    c.angle_letters = {"y", "p", "r"};
    c.aliases.insert(c.aliases.begin(), {"yaw-pitch-roll", "aerospace"});
  } else if (kind == frame::extrinsic && letters == "XYZ") {
    c.name = "roll-pitch-yaw";
    c.angle_names = {"roll", "pitch", "yaw"};
    c.angle_letters = {"r", "p", "y"};
    c.aliases.insert(c.aliases.begin(), {"roll-pitch-yaw", "rpy"});
  }
  return c;
}

}  // namespace

std::string convention::sequence_string() const {
  std::string letters;
  for (const axis a : sequence) letters += "XYZ"[static_cast<int>(a)];
  return letters;
}

std::string convention::product_string() const {
  // Intrinsic rotations multiply left to right in application order, extrinsic right to left.
  std::string out;
  for (int k = 0; k < 3; ++k) {
    const int i = kind == frame::intrinsic ? k : 2 - k;
    if (k > 0) out += " ";
    out += std::string("R") + "xyz"[static_cast<int>(sequence[i])] + "(" + angle_names[i] + ")";
  }
  return passive ? "(" + out + ")^T" : out;
}

const std::vector<convention>& all_conventions() {
  static const std::vector<convention> conventions = [] {
    std::vector<convention> out;
    for (const char* letters : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"}) {
      out.push_back(make_convention(letters, frame::intrinsic));
      out.push_back(make_convention(letters, frame::extrinsic));
    }
    return out;
  }();
  return conventions;
}

const convention& heading_attitude_bank() {
  static const convention& value = [] () -> const convention& {
    for (const convention& c : all_conventions())
      if (c.name == "heading-attitude-bank") return c;
    throw std::logic_error("heading_attitude_bank(): missing from the registry");
  }();
  return value;
}

bool is_heading_attitude_bank_sequence(const convention& conv) {
  return conv.kind == frame::intrinsic && conv.sequence_string() == "YZX";
}

convention find_convention(const std::string& spelling, bool passive) {
  const auto with_passive = [passive](convention c) {
    c.passive = passive;
    return c;
  };
  const std::string folded = lower(spelling);
  // Case matters for scipy's three letters only (uppercase intrinsic, lowercase extrinsic).
  for (const convention& c : all_conventions()) {
    if (c.id == spelling || lower(c.id) == folded) return with_passive(c);
    for (const std::string& alias : c.aliases) {
      const bool scipy_letters = alias.size() == 3 && std::isalpha(static_cast<unsigned char>(alias[0]));
      if (scipy_letters ? alias == spelling : lower(alias) == folded) return with_passive(c);
    }
  }
  std::array<axis, 3> axes{};
  if (spelling.size() == 3 && parse_axes(spelling, axes)) {
    throw std::invalid_argument("unknown convention '" + spelling +
                                "': three letters must be all uppercase (intrinsic) or all lowercase (extrinsic)");
  }
  throw std::invalid_argument("unknown convention '" + spelling + "' (rotproof conventions lists them all)");
}

}  // namespace rotproof

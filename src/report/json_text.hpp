/// @file
/// JSON text written straight into a string in nlohmann's dump(2) layout, for the one document
/// too large for a DOM: the step-15 orientation table (8.8 MB; nlohmann's build and dump cost
/// about 90 instructions per output byte, two thirds of `rotproof table`).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rotproof {

/// Writes values in the order given; the caller nests begin/end pairs and puts key() before
/// each member of an object. The text equals nlohmann::ordered_json's dump(2) of the same
/// document, started `depth` levels deep (so it can be spliced into a dump). Strings are
/// escaped by nlohmann whenever they hold a character JSON escapes.
class json_text {
 public:
  json_text(std::string& out, int depth) : out_(out), depth_(depth) {}

  void begin_object() { open('{'); }
  void end_object() { close('}'); }
  void begin_array() { open('['); }
  void end_array() { close(']'); }
  void key(std::string_view name);
  void value(std::string_view text);
  void value(const char* text) { value(std::string_view(text)); }
  void value(long number);
  void value(bool truth);
  void null();

 private:
  void element();  ///< what comes before a value: a separator and indent, unless after a key
  void open(char bracket);
  void close(char bracket);
  void quoted(std::string_view text);

  std::string& out_;
  int depth_;
  std::vector<bool> empty_;  ///< per open container: nothing written in it yet
  bool after_key_ = false;
};

}  // namespace rotproof

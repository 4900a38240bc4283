/// @file
/// write_every_convention: the parts in forked children, written in order to one destination.
#include "every_convention.hpp"

#include "exit_codes.hpp"
#include "ordered_children.hpp"
#include "output.hpp"

#include "report/json_array.hpp"
#include "rotproof/parallel.hpp"

#include <algorithm>
#include <csignal>
#include <iostream>
#include <optional>
#include <string_view>
#include <utility>

namespace rotproof::cli {

part_framing json_array_framing() {
  return {std::string(json_array_opening), std::string(json_array_separator),
          [](const std::vector<int>&) { return std::string(json_array_closing); }};
}

int write_every_convention(bool passive, const std::string& output, const part_framing& framing,
                           const std::function<convention_part(const convention&)>& make_part) {
  std::vector<convention> conventions;
  for (const convention& c : all_conventions()) conventions.push_back(find_convention(c.id, passive));

  std::optional<output_destination> out(std::in_place, output);
  out->write({framing.opening});
  const std::vector<int> codes = run_ordered_in_children(
      conventions.size(), thread_budget(),
      [&](std::size_t index) {
        // The workers already keep the cores busy: more threads in each would only take turns
        // with the others.
        set_thread_cap(1);
        return make_part(conventions[index]);
      },
      [&, written = std::size_t{0}](const std::vector<std::string>& pieces) mutable {
        // Parts come in index order: every one but the first follows a separator.
        std::vector<std::string_view> views;
        views.reserve(pieces.size() + 1);
        if (written++ > 0) views.emplace_back(framing.separator);
        views.insert(views.end(), pieces.begin(), pieces.end());
        out->write(views);
      });

  int code = exit_ok;
  for (std::size_t i = 0; i < codes.size(); ++i) {
    if (codes[i] == exit_ok || codes[i] == exit_refuted) {
      code = std::max(code, codes[i]);
      continue;
    }
    out.reset();  // a temporary file is removed: nothing is left half-written
    if (codes[i] == 128 + SIGPIPE) {
      // What a single run does when its reader goes away: end quietly, by the same signal.
      std::signal(SIGPIPE, SIG_DFL);
      std::raise(SIGPIPE);
    }
    if (codes[i] > 128) {
      // The worker may have finished this convention and died on a later one before writing it.
      std::cerr << "rotproof: a worker process ended by signal " << codes[i] - 128 << " before "
                << conventions[i].full_id() << " was written\n";
      return exit_internal;
    }
    return codes[i];  // the worker, or run_ordered_in_children, has said why
  }
  out->write({framing.closing(codes)});
  out->commit();
  return code;
}

}  // namespace rotproof::cli

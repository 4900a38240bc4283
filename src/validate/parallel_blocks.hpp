/// @file
/// Blocks processed on several threads, results delivered in input order, at most a few
/// blocks in flight (memory stays flat).
#pragma once

#include "rotproof/parallel.hpp"
#include "validate/block_reader.hpp"

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace rotproof::validate {

/// For each block of reader: work(block) on one of `threads` threads, then emit(result) on the
/// calling thread in block order, with at most 2 * threads blocks read and not yet emitted. An
/// exception from work reaches the caller when its block's turn comes, so errors are reported
/// in file order.
template <class Work, class Emit>
void process_blocks(block_reader& reader, unsigned threads, Work&& work, Emit&& emit) {
  using result_t = decltype(work(std::declval<text_block&>()));
  // Two blocks per thread: one being worked on, one read and waiting, so that no thread waits
  // for the reader or for the oldest block's turn.
  const std::size_t in_flight = 2 * std::size_t{threads == 0 ? 1 : threads};
  // A block stays in its slot until its result is emitted: the rows may point into its text.
  std::vector<text_block> blocks(in_flight);
  std::vector<std::optional<result_t>> results(blocks.size());
  ordered_pipeline(
      threads, in_flight, [&](std::size_t slot) { return reader.next_block(blocks[slot]); },
      [&](std::size_t slot) { results[slot].emplace(work(blocks[slot])); },
      [&](std::size_t slot) {
        result_t result = std::move(*results[slot]);
        results[slot].reset();
        emit(std::move(result));
      });
}

}  // namespace rotproof::validate

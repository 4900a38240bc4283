/// @file
/// Blocks processed on several threads, results delivered in input order, at most a few
/// blocks in flight (memory stays flat).
#pragma once

#include "validate/block_reader.hpp"

#include <deque>
#include <future>
#include <utility>

namespace rotproof::validate {

/// For each block of reader: work(block) on one of `threads` threads, then emit(result) on the
/// calling thread in block order. An exception from work reaches the caller when its block's
/// turn comes, so errors are reported in file order.
template <class Work, class Emit>
void process_blocks(block_reader& reader, unsigned threads, Work&& work, Emit&& emit) {
  using result_t = decltype(work(std::declval<text_block&>()));
  text_block block;
  if (threads <= 1) {
    while (reader.next_block(block)) emit(work(block));
    return;
  }
  std::deque<std::future<result_t>> pending;
  while (reader.next_block(block)) {
    pending.push_back(std::async(std::launch::async, [&work, b = std::move(block)]() mutable { return work(b); }));
    block = text_block{};
    if (pending.size() >= 2 * threads) {
      emit(pending.front().get());
      pending.pop_front();
    }
  }
  while (!pending.empty()) {
    emit(pending.front().get());
    pending.pop_front();
  }
}

}  // namespace rotproof::validate

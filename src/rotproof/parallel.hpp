/// @file
/// Spreads independent pieces of exact work over the machine's cores, on one pool of threads.
#pragma once

#include <cstddef>
#include <functional>

namespace rotproof {

/// The threads parallel_for may use: one per core, capped by ROTPROOF_THREADS (when set to a
/// positive number) and by set_thread_cap.
std::size_t thread_budget();

/// Caps thread_budget() in this process from now on (0 lifts the cap): for a process that
/// shares the cores with others doing the same kind of work.
void set_thread_cap(std::size_t cap);

/// Calls body(i) for every i in [0, n), in chunks of consecutive indices shared out among up
/// to as many threads as the machine has cores (ROTPROOF_THREADS, when set to a positive number, caps that), each
/// thread taking at least min_per_thread items so that small jobs stay on one thread.
/// body(i) may write only what belongs to index i and must not touch GiNaC objects: their
/// reference counts are not thread-safe. The same holds for exact values in the general form
/// (CLN numbers, also reference-counted), so values shared between indices must be in the
/// fast form (every cosine table and grid matrix is); general values made and used inside one
/// index are fine. Results never depend on the thread count. When calls throw, the exception
/// at the lowest index, the one a serial run meets first, is rethrown once all threads have
/// finished.
void parallel_for(std::size_t n, std::size_t min_per_thread, const std::function<void(std::size_t)>& body);

/// parallel_for(n, min_per_thread, body), except that the calling thread first runs first()
/// while the helper threads already take chunks of body, and then joins them; returns once
/// both are done. For work that only the calling thread may do (anything touching GiNaC),
/// which would otherwise leave the other cores idle beside it. first runs exactly once, also
/// when body runs on this thread alone; an exception from first is rethrown once body has
/// finished (and wins over one from body), and body's indices all still run.
void parallel_for_after(const std::function<void()>& first, std::size_t n, std::size_t min_per_thread,
                        const std::function<void(std::size_t)>& body);

/// A stream of items made, worked on and handed back in order, on up to `threads` threads (the
/// calling thread one of them) with at most `in_flight` items made and not yet handed back: for
/// input read in blocks, whose memory stays bounded however long the input is. The items live
/// in slots 0 .. in_flight - 1 that the caller keeps: produce(slot) makes the next item in that
/// slot, or returns false when there are no more; work(slot) turns it into its result, on any
/// of the threads; emit(slot) takes the result. produce and emit run on the calling thread only,
/// emit in the order the items were made; a slot is made again only after its emit returned.
/// An exception from work is rethrown when its item's turn to be emitted comes (every item
/// before it emitted, none after it), one from produce or emit at once, in both cases after
/// every work under way has finished. work must not touch GiNaC objects or shared general-form
/// exact values (see parallel_for). With threads <= 1, in_flight <= 1, or inside a parallel_for
/// body or another pipeline, every item is made, worked on and emitted in turn on this thread.
void ordered_pipeline(std::size_t threads, std::size_t in_flight, const std::function<bool(std::size_t slot)>& produce,
                      const std::function<void(std::size_t slot)>& work,
                      const std::function<void(std::size_t slot)>& emit);

}  // namespace rotproof

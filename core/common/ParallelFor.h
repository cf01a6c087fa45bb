#pragma once
//! \file ParallelFor.h
//! The one loop that spreads independent work items over threads (issue #17): the doctor's candidate
//! screening, the optimizer's Jacobian columns and batch --jobs.

#include <functional>
#include <vector>

namespace dm {

//! Runs body(i) for i = 0 .. count-1 on \p threads threads (at most count; < 1 means 1): thread w takes
//! the items w, w + threads, ... in order, the calling thread is thread 0. Before each item \p cancelled
//! (if given) is asked; once it says true no further item starts. Returns one flag per item: 1 where body(i)
//! returned, 0 where it never started. The flags are bytes, one per item, so the threads never write the
//! same memory (std::vector<bool> packs them into shared words: a data race). An exception from body is
//! rethrown here after every thread has stopped (the first one, by thread order).
std::vector<unsigned char> parallelFor(int count, int threads, const std::function<void(int)>& body,
                                       const std::function<bool()>& cancelled = {});

}  // namespace dm

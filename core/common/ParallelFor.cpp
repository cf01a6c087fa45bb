#include "common/ParallelFor.h"

#include <algorithm>
#include <exception>
#include <future>

namespace dm {

std::vector<unsigned char> parallelFor(int count, int threads, const std::function<void(int)>& body,
                                       const std::function<bool()>& cancelled) {
  std::vector<unsigned char> done(static_cast<std::size_t>(std::max(count, 0)), 0);
  if (count <= 0) return done;
  const int nt = std::clamp(threads, 1, count);
  auto work = [&](int first) {
    for (int i = first; i < count; i += nt) {
      if (cancelled && cancelled()) return;
      body(i);
      done[static_cast<std::size_t>(i)] = 1;
    }
  };
  std::vector<std::future<void>> workers;
  workers.reserve(static_cast<std::size_t>(nt - 1));
  for (int w = 1; w < nt; ++w) workers.push_back(std::async(std::launch::async, work, w));
  std::exception_ptr first;
  try {
    work(0);
  } catch (...) {
    first = std::current_exception();
  }
  for (auto& f : workers) {
    try {
      f.get();
    } catch (...) {
      if (!first) first = std::current_exception();
    }
  }
  if (first) std::rethrow_exception(first);
  return done;
}

}  // namespace dm

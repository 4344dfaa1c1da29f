#pragma once
// One way to spread independent work over the machine's cores: workers take
// indices from a shared counter, so they stay busy however uneven the items
// are, and the result cannot depend on which thread ran which item.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace fovea::core {

inline int hardwareThreads() {
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// body(i) for every i in [0, count), on up to `threads` threads (the caller's
// among them when threads is 1). body must not throw.
template <typename Body>
void parallelFor(std::size_t count, int threads, const Body& body) {
  const auto workers = static_cast<std::size_t>(std::max(1, threads));
  if (workers == 1 || count <= 1) {
    for (std::size_t i = 0; i < count; ++i) body(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::vector<std::jthread> pool;
  for (std::size_t w = 0; w < std::min(workers, count); ++w)
    pool.emplace_back([&] {
      for (std::size_t i = next++; i < count; i = next++) body(i);
    });
}

}  // namespace fovea::core

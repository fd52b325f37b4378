#pragma once
// Splitting a batch over worker threads (shared by batch.cpp and pose.cpp).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <system_error>
#include <thread>
#include <vector>

#include "kernel_params.hpp"

namespace gimbal::batch::detail {

// Below this many rotations per thread, a thread costs more than it saves (starting one is
// ~20 us; a rotation ~10 ns). Only the number of threads depends on it, never a result.
constexpr std::size_t kMinPerThread = 16384;

/// Runs f(begin, end) over [0, n) on up to `threads` threads and returns the sum of what the
/// calls return (their non-finite element counts). Every chunk but the last starts and ends on
/// a multiple of kBlock, so which elements take the SIMD path and which the scalar tail is the
/// same for every thread count: the results do not depend on it.
template <class F>
std::size_t run_chunks(std::size_t n, unsigned threads, const F& f) {
  std::size_t t = std::max<std::size_t>(1, threads);
  t = std::min(t, std::max<std::size_t>(1, n / kMinPerThread));
  if (t <= 1) return f(std::size_t{0}, n);
  std::size_t chunk = (n + t - 1) / t;
  chunk = (chunk + kBlock - 1) / kBlock * kBlock;
  const std::size_t chunks = (n + chunk - 1) / chunk;
  std::vector<std::size_t> counts(chunks, 0);  // one slot per chunk: no sharing between threads
  std::vector<std::thread> pool;
  std::vector<std::size_t> inline_chunks;
  for (std::size_t c = 1; c < chunks; ++c) {
    const std::size_t begin = c * chunk, end = std::min(n, begin + chunk);
    try {
      pool.emplace_back([&f, &counts, c, begin, end] { counts[c] = f(begin, end); });
    } catch (const std::system_error&) {
      inline_chunks.push_back(c);  // no thread to be had: do it here instead
    }
  }
  counts[0] = f(std::size_t{0}, std::min(n, chunk));
  for (const std::size_t c : inline_chunks)
    counts[c] = f(c * chunk, std::min(n, c * chunk + chunk));
  for (auto& th : pool) th.join();
  std::size_t total = 0;
  for (const std::size_t c : counts) total += c;
  return total;
}

/// True when the byte ranges [a, a + na) and [b, b + nb) overlap (in-place use): then the
/// work runs on one thread, in order, so that every block is read before it is overwritten.
inline bool overlaps(const void* a, std::size_t na, const void* b, std::size_t nb) {
  const auto pa = reinterpret_cast<std::uintptr_t>(a), pb = reinterpret_cast<std::uintptr_t>(b);
  return pa < pb + nb && pb < pa + na;
}

}  // namespace gimbal::batch::detail

#pragma once
// Weighted sums over a batch for the means (rotation_ops.cpp, pose.cpp): each block of
// kMeanBlock elements summed in double, the block sums in long double in block order.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <vector>

#include "run_chunks.hpp"

namespace gimbal::batch::detail {

/// Elements per accumulation block: each block is summed in double, in vector lanes, and the
/// block sums in long double in block order, so the result does not depend on the thread count
/// (threads take whole blocks) and the rounding of the sum grows with the block, not with n.
constexpr std::size_t kMeanBlock = 1024;

/// Sums over all blocks: `block(first, count, acc)` adds block [first, first + count) to the
/// K doubles at acc and returns the refused count. Returns the refused count; `total` gets the
/// long double sums.
template <std::size_t K, class Block>
std::size_t mean_sums(std::size_t n, unsigned threads, const Block& block, long double* total) {
  const std::size_t blocks = (n + kMeanBlock - 1) / kMeanBlock;
  std::vector<double> sums(blocks * K, 0.0);
  // run_chunks over blocks: a thread only for 16384 blocks (16 M elements) or more.
  const std::size_t refused = run_chunks(blocks, threads, [&](std::size_t b, std::size_t e) {
    std::size_t bad = 0;
    for (std::size_t k = b; k < e; ++k) {
      const std::size_t first = k * kMeanBlock;
      bad += block(first, std::min(kMeanBlock, n - first), sums.data() + K * k);
    }
    return bad;
  });
  for (std::size_t k = 0; k < K; ++k) total[k] = 0;
  for (std::size_t b = 0; b < blocks; ++b)
    for (std::size_t k = 0; k < K; ++k) total[k] += static_cast<long double>(sums[K * b + k]);
  return refused;
}

/// One block of elements as double: the input itself, or (float) converted into `scratch`.
template <class T>
const double* as_double(const T* p, std::size_t count, std::vector<double>& scratch) {
  if constexpr (std::is_same_v<T, double>) {
    (void)count;
    (void)scratch;
    return p;
  } else {
    scratch.assign(p, p + count);
    return scratch.data();
  }
}

template <class T>
bool weight_ok(const T* w, std::size_t i) {
  return !w || (std::isfinite(w[i]) && w[i] >= 0);
}

}  // namespace gimbal::batch::detail

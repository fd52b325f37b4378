#pragma once
// Continuity over a whole series: to_euler_nearest from sample to sample, and under a stated
// tolerance or noise level the samples at gimbal lock at the start of the series taking their split
// from the first sample that determines one (docs/guarantees.md, section 12, "Continuity mode").

#include <cmath>
#include <cstddef>

#include "gimbal/convert/euler_continuity.hpp"

namespace gimbal {

namespace detail {

/// How much of R's split the input leaves open under `options`: `lock` at gimbal lock (every
/// split), else r, the middle angle's distance to the pole (radians), and `level`, the larger
/// of the noise level to_euler_nearest uses for R (effective_noise) and the stated tolerance.
template <class T>
struct SplitFreedom {
  bool lock = false;
  T r = 0;
  T level = 0;
};

template <class T>
[[nodiscard]] inline SplitFreedom<T> split_freedom(const Mat3<T>& R, const Convention& conv,
                                                   const ContinuityOptions<T>& options) noexcept {
  const EulerSolution<T> s = to_euler(R, conv, options);
  if (s.gimbal_lock) return {true, T(0), T(0)};
  const T r = std::asin(std::fmin(s.lock_distance, T(1)));
  return {false, r, std::fmax(effective_noise(R, r, options.noise), options.tolerance)};
}

/// split_is_determined's test on a SplitFreedom.
template <class T>
[[nodiscard]] inline bool determines_split(const SplitFreedom<T>& f) noexcept {
  if (f.lock || !(f.r >= 0)) return false;
  return !(f.level > 0) || split_reach(f.r, f.level) <= tolerance_give_up(f.level);
}

}  // namespace detail

/// True when every split of R's determined combination reproduces R within the level
/// to_euler_nearest works with (options.noise or R's own defect; options.tolerance when
/// stated): R at gimbal lock, or its middle angle within that level of the pole. Such a
/// sample says nothing about the split: to_euler_nearest keeps the previous sample's in full.
/// False for a non-finite R.
template <class T>
[[nodiscard]] inline bool split_is_free(const Mat3<T>& R, const Convention& conv,
                                        const ContinuityOptions<T>& options = {}) noexcept {
  const detail::SplitFreedom<T> f = detail::split_freedom(R, conv, options);
  return f.lock || (f.level > 0 && f.level >= f.r);
}

/// True when R determines its split under `options`: not at lock, and the splits that
/// reproduce R within the level (as split_is_free) span at most tolerance_give_up(level) =
/// max(sqrt(level), 2^-26) in the undetermined combination, i.e. r >= ~2 sqrt(level): exact
/// input everywhere but at lock and within 4 eps of the pole, input known to 1e-6 farther than
/// 2e-3 rad from it. Under a stated tolerance alone this is where to_euler_nearest returns the
/// exact solution whatever the previous sample. False for a non-finite R.
template <class T>
[[nodiscard]] inline bool split_is_determined(const Mat3<T>& R, const Convention& conv,
                                              const ContinuityOptions<T>& options = {}) noexcept {
  return detail::determines_split(detail::split_freedom(R, conv, options));
}

namespace detail {

/// The anchor of a series without a previous sample (euler_series): the first valid element
/// that determines its split, else the valid element farthest from the pole, else n.
template <class T, class Load, class Valid>
[[nodiscard]] std::size_t series_anchor(std::size_t n, const Convention& conv,
                                        const ContinuityOptions<T>& options, const Load& load,
                                        const Valid& valid) {
  std::size_t best = n;
  T best_r = T(-1);
  for (std::size_t i = 0; i < n; ++i) {
    if (!valid(i)) continue;
    const SplitFreedom<T> f = split_freedom(load(i), conv, options);
    if (determines_split(f)) return i;
    if (!f.lock && f.r > best_r) {
      best_r = f.r;
      best = i;
    }
  }
  return best;
}

/// The continuity rule over elements [0, n) of a series. load(i) gives element i's matrix,
/// valid(i) whether it is one (an invalid element is skipped: emit(i, nullptr, false)).
/// emit(i, &angles, gimbal_lock) stores element i's output and returns whether it is finite,
/// i.e. may be the next one's previous sample.
///
/// With `previous`, or without a stated level (options.tolerance > 0 or options.noise >= 0):
/// causal, element i nearest to element i - 1's output (the first to *previous, or to_euler's
/// solution). With a stated level and no `previous`, the series is anchored at element k: the first
/// valid element that determines its split (split_is_determined), or where none does, the valid
/// element farthest from the pole (the first of equals; none if all are at lock). Element k is
/// to_euler's solution (primary, or alternate when `alternate`); the elements before it follow it
/// backward (element i nearest to element i + 1's output: those at lock or within the level
/// of the pole keep its split, so the series starts without a jump), the elements after it
/// forward. Without an anchor, element 0 is to_euler's solution and the rest follow it. A
/// stream, which cannot look ahead, has only the causal rule.
template <class T, class Load, class Valid, class Emit>
void euler_series(std::size_t n, const Convention& conv, const ContinuityOptions<T>& options,
                  bool alternate, const EulerAngles<T>* previous, const Load& load,
                  const Valid& valid, const Emit& emit) {
  EulerAngles<T> prev{conv};
  bool have_prev = previous != nullptr;
  if (have_prev) prev = *previous;
  const auto step = [&](std::size_t i, EulerAngles<T>& p, bool& have) {
    if (!valid(i)) {
      emit(i, nullptr, false);
      return;
    }
    const Mat3<T> R = load(i);
    const EulerSolution<T> s = to_euler(R, conv, options);
    const EulerAngles<T> e =
        have ? to_euler_nearest(R, p, options) : (alternate ? s.alternate : s.angles);
    if (emit(i, &e, s.gimbal_lock)) {
      p = e;
      have = true;
    }
  };
  std::size_t start = 0;
  if (!have_prev && (options.tolerance > 0 || options.noise >= 0)) {
    const std::size_t k = series_anchor(n, conv, options, load, valid);
    if (k > 0 && k < n) {
      step(k, prev, have_prev);
      EulerAngles<T> back = prev;
      bool have_back = have_prev;
      for (std::size_t i = k; i-- > 0;) step(i, back, have_back);
      start = k + 1;
    }
  }
  for (std::size_t i = start; i < n; ++i) step(i, prev, have_prev);
}

}  // namespace detail

/// The Euler angles of the series R[0], ..., R[n - 1] in `conv`, each nearest to its
/// neighbour's (to_euler_nearest with `options`): no jumps across +-pi, through gimbal lock,
/// or, within options.noise / options.tolerance, near it. Causal from `*previous` when given
/// or without a stated level; with options.tolerance or options.noise and no `previous`, the
/// samples at lock before the first one that determines a split take their split from that one
/// (detail::euler_series). Same preconditions and accuracy as
/// to_euler_nearest; R and out may not overlap.
template <class T>
void to_euler_series(const Mat3<T>* R, std::size_t n, const Convention& conv, EulerAngles<T>* out,
                     const ContinuityOptions<T>& options = {},
                     const EulerAngles<T>* previous = nullptr) noexcept {
  detail::euler_series<T>(
      n, conv, options, false, previous, [R](std::size_t i) { return R[i]; },
      [](std::size_t) { return true; },
      [out](std::size_t i, const EulerAngles<T>* e, bool) {
        out[i] = *e;
        return std::isfinite(e->first) && std::isfinite(e->second) && std::isfinite(e->third);
      });
}

}  // namespace gimbal

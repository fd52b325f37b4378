#pragma once
// GIMBAL_BATCH_DEFINE_FILL(name, fill): defines detail::name(target, table), which calls the
// function `fill` that the including kernel file defined in the Highway namespace of `target`.
// Included once per kernel file, in its HWY_ONCE part.

#include <cstdint>

#include "hwy/highway.h"
#include "kernel_params.hpp"

#if HWY_TARGETS & HWY_AVX3
#define GIMBAL_BATCH_FILL_AVX3(fn, t) \
  case HWY_AVX3:                      \
    ::gimbal::batch::N_AVX3::fn(t);   \
    break;
#else
#define GIMBAL_BATCH_FILL_AVX3(fn, t)
#endif
#if HWY_TARGETS & HWY_AVX2
#define GIMBAL_BATCH_FILL_AVX2(fn, t) \
  case HWY_AVX2:                      \
    ::gimbal::batch::N_AVX2::fn(t);   \
    break;
#else
#define GIMBAL_BATCH_FILL_AVX2(fn, t)
#endif
#if HWY_TARGETS & HWY_SSE4
#define GIMBAL_BATCH_FILL_SSE4(fn, t) \
  case HWY_SSE4:                      \
    ::gimbal::batch::N_SSE4::fn(t);   \
    break;
#else
#define GIMBAL_BATCH_FILL_SSE4(fn, t)
#endif

#define GIMBAL_BATCH_DEFINE_FILL(name, fill)           \
  namespace gimbal::batch::detail {                    \
  void name(std::int64_t target, KernelTable& table) { \
    switch (target) {                                  \
      GIMBAL_BATCH_FILL_AVX3(fill, table)              \
      GIMBAL_BATCH_FILL_AVX2(fill, table)              \
      GIMBAL_BATCH_FILL_SSE4(fill, table)              \
      default:                                         \
        break;                                         \
    }                                                  \
  }                                                    \
  }

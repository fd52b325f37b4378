#pragma once
// The two limits every batch conversion is measured against (bench_batch.cpp, run_batch.sh):
//
// - the streaming floor: a kernel that reads and writes exactly the bytes of the conversion
//   (e.g. 9 values in, 3 out per rotation for matrix -> Euler) with the widest vectors the CPU
//   has, and does nothing else but add them up: no conversion can be faster on that memory;
// - the compute floor: the conversion's transcendental calls alone (3 atan2 for matrix ->
//   Euler, 3 sincos for Euler -> matrix), as SLEEF's fastest vector variants (u35: 3.5 ulp)
//   on data that stays in L1: the arithmetic the conversion cannot avoid, at a lower accuracy
//   than the engine gives.
//
// Both use the same Highway runtime dispatch as the engine (the best target of the CPU).

#include <cstddef>

namespace gimbal_bench {

/// Reads n * in_per values from `in`, writes n * out_per values to `out` (each out value a sum
/// of in values), on `threads` threads (contiguous chunks). in_per, out_per in {3, 4, 9}.
void stream_floor(const double* in, std::size_t in_per, double* out, std::size_t out_per,
                  std::size_t n, unsigned threads);
void stream_floor(const float* in, std::size_t in_per, float* out, std::size_t out_per,
                  std::size_t n, unsigned threads);

/// `calls` SLEEF u35 atan2 (or sincos) calls' worth of elements, over an L1-resident array
/// of 2048 elements; returns a checksum so that nothing is optimised away.
double atan2_floor(std::size_t calls, double);
float atan2_floor(std::size_t calls, float);
double sincos_floor(std::size_t calls, double);
float sincos_floor(std::size_t calls, float);

/// The same loop as atan2_floor with which = 0 (SLEEF u35), 1 (SLEEF u10) or 2 (the engine's
/// own atan2, src/batch/atan2-inl.hpp): the three side by side.
double atan2_alone(std::size_t calls, int which, double);
float atan2_alone(std::size_t calls, int which, float);

/// The Highway target the floors run on.
const char* floor_target();

}  // namespace gimbal_bench

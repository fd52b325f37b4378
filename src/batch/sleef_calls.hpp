#pragma once
// SLEEF 3.5.1's 1-ulp sincos for the AVX2 and AVX-512 kernels, behind an interface of plain
// pointers: sleef_avx2.cpp and sleef_avx512.cpp make the calls, each compiled as a whole with
// its ISA (-mavx2 -mfma, -mavx512f), so that Debian's own sleef.h declares the functions.
//
// Why not call SLEEF from the kernels directly, as SSE4 does (sleef_x86.hpp): a 256- or 512-bit
// vector argument travels in a ymm / zmm register only where the compiler knows AVX is there,
// and clang (14, and later versions too) decides that for the whole translation unit, not per
// function: inside a kernel compiled for AVX2 through Highway's target attributes, clang still
// passes the __m256d argument in memory, where libsleef (built with -mavx2) reads ymm0. The
// result was garbage on every lane of a vector with one angle beyond 2^16 rad, silently (GCC
// takes the function's own target for the calling convention, so it worked there). Pointers
// are passed the same way by every compiler; the extra store and load cost nothing next to
// SLEEF's reduction of a huge argument, and this path is taken only for such lanes.

namespace gimbal::batch::detail {

/// sin and cos of a[0 .. 4) (double) / a[0 .. 8) (float), SLEEF Sleef_sincos{d4,f8}_u10avx2.
/// Callable only where the CPU has AVX2 and FMA (the AVX2 and AVX3 kernels).
void SleefSinCosAvx2(const double* a, double* s, double* c);
void SleefSinCosAvx2(const float* a, float* s, float* c);

/// sin and cos of a[0 .. 8) (double) / a[0 .. 16) (float), SLEEF Sleef_sincos{d8,f16}_u10avx512f.
/// Callable only where the CPU has AVX-512 F (the AVX3 kernels).
void SleefSinCosAvx512(const double* a, double* s, double* c);
void SleefSinCosAvx512(const float* a, float* s, float* c);

}  // namespace gimbal::batch::detail

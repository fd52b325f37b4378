#pragma once
// The SSE4 SLEEF 3.5.1 functions the kernels call directly (1.0-ulp sincos), declared here
// because Debian's sleef.h declares each ISA's functions only when the whole file is compiled
// with that ISA, while Highway compiles every target in one file with per-function target
// attributes. Signatures and struct layouts are those of sleef.h; libsleef.so exports the
// symbols (nm -D /usr/lib/x86_64-linux-gnu/libsleef.so.3). 128-bit vectors are passed the same
// way with or without AVX, so these calls need no more; the AVX2 and AVX-512 functions go
// through sleef_calls.hpp instead, which says why.

#include <immintrin.h>

// The declarations carry their ISA as a target attribute, as the kernels that call them do.
#define GIMBAL_SLEEF_ISA(isa) __attribute__((target(isa)))

extern "C" {

struct GimbalSleefM128d2 {
  __m128d x, y;
};
struct GimbalSleefM128f2 {
  __m128 x, y;
};

GIMBAL_SLEEF_ISA("sse4.2") GimbalSleefM128d2 Sleef_sincosd2_u10sse4(__m128d a);
GIMBAL_SLEEF_ISA("sse4.2") GimbalSleefM128f2 Sleef_sincosf4_u10sse4(__m128 a);

}  // extern "C"

#undef GIMBAL_SLEEF_ISA

#pragma once
// The few SLEEF 3.5.1 functions the kernels call (1.0-ulp variants), declared here because
// Debian's sleef.h declares each ISA's functions only when the whole file is compiled with
// that ISA (-mavx512f, ...), while Highway compiles every target in one file with per-function
// target attributes. Signatures and struct layouts are those of sleef.h; libsleef.so exports
// the symbols (nm -D /usr/lib/x86_64-linux-gnu/libsleef.so.3).

#include <immintrin.h>

// Each declaration carries its ISA as a target attribute: clang refuses a call that passes a
// 256- or 512-bit vector to a function declared without the matching feature (it would change
// the calling convention); GCC accepts either form.
#define GIMBAL_SLEEF_ISA(isa) __attribute__((target(isa)))

extern "C" {

struct GimbalSleefM128d2 {
  __m128d x, y;
};
struct GimbalSleefM128f2 {
  __m128 x, y;
};
struct GimbalSleefM256d2 {
  __m256d x, y;
};
struct GimbalSleefM256f2 {
  __m256 x, y;
};
struct GimbalSleefM512d2 {
  __m512d x, y;
};
struct GimbalSleefM512f2 {
  __m512 x, y;
};

GIMBAL_SLEEF_ISA("sse4.2") __m128d Sleef_atan2d2_u10sse4(__m128d y, __m128d x);
GIMBAL_SLEEF_ISA("sse4.2") __m128 Sleef_atan2f4_u10sse4(__m128 y, __m128 x);
GIMBAL_SLEEF_ISA("sse4.2") GimbalSleefM128d2 Sleef_sincosd2_u10sse4(__m128d a);
GIMBAL_SLEEF_ISA("sse4.2") GimbalSleefM128f2 Sleef_sincosf4_u10sse4(__m128 a);

GIMBAL_SLEEF_ISA("avx2,fma") __m256d Sleef_atan2d4_u10avx2(__m256d y, __m256d x);
GIMBAL_SLEEF_ISA("avx2,fma") __m256 Sleef_atan2f8_u10avx2(__m256 y, __m256 x);
GIMBAL_SLEEF_ISA("avx2,fma") GimbalSleefM256d2 Sleef_sincosd4_u10avx2(__m256d a);
GIMBAL_SLEEF_ISA("avx2,fma") GimbalSleefM256f2 Sleef_sincosf8_u10avx2(__m256 a);

GIMBAL_SLEEF_ISA("avx512f") __m512d Sleef_atan2d8_u10avx512f(__m512d y, __m512d x);
GIMBAL_SLEEF_ISA("avx512f") __m512 Sleef_atan2f16_u10avx512f(__m512 y, __m512 x);
GIMBAL_SLEEF_ISA("avx512f") GimbalSleefM512d2 Sleef_sincosd8_u10avx512f(__m512d a);
GIMBAL_SLEEF_ISA("avx512f") GimbalSleefM512f2 Sleef_sincosf16_u10avx512f(__m512 a);

}  // extern "C"

#undef GIMBAL_SLEEF_ISA

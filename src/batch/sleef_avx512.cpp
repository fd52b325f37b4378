// SLEEF's AVX-512 sincos behind pointers (sleef_calls.hpp says why). This file is compiled with
// -mavx512f (src/batch/CMakeLists.txt) and so includes nothing beyond C headers: an inline C++
// function instantiated here with AVX-512 code could be the copy the linker keeps for the
// whole program.

#include <sleef.h>

#include "sleef_calls.hpp"

namespace gimbal::batch::detail {

void SleefSinCosAvx512(const double* a, double* s, double* c) {
  const Sleef___m512d_2 r = Sleef_sincosd8_u10avx512f(_mm512_loadu_pd(a));
  _mm512_storeu_pd(s, r.x);
  _mm512_storeu_pd(c, r.y);
}

void SleefSinCosAvx512(const float* a, float* s, float* c) {
  const Sleef___m512_2 r = Sleef_sincosf16_u10avx512f(_mm512_loadu_ps(a));
  _mm512_storeu_ps(s, r.x);
  _mm512_storeu_ps(c, r.y);
}

}  // namespace gimbal::batch::detail

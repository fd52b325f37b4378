// SLEEF's AVX2 sincos behind pointers (sleef_calls.hpp says why). This file is compiled with
// -mavx2 -mfma (src/batch/CMakeLists.txt) and so includes nothing beyond C headers: an inline
// C++ function instantiated here with AVX2 code could be the copy the linker keeps for the
// whole program.

#include <sleef.h>

#include "sleef_calls.hpp"

namespace gimbal::batch::detail {

void SleefSinCosAvx2(const double* a, double* s, double* c) {
  const Sleef___m256d_2 r = Sleef_sincosd4_u10avx2(_mm256_loadu_pd(a));
  _mm256_storeu_pd(s, r.x);
  _mm256_storeu_pd(c, r.y);
}

void SleefSinCosAvx2(const float* a, float* s, float* c) {
  const Sleef___m256_2 r = Sleef_sincosf8_u10avx2(_mm256_loadu_ps(a));
  _mm256_storeu_ps(s, r.x);
  _mm256_storeu_ps(c, r.y);
}

}  // namespace gimbal::batch::detail

// Dispatch targets: the list matches what the CPU reports (checked independently with the
// compiler's __builtin_cpu_supports), forcing works and is reversible, bad names are refused.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "gimbal/batch/batch.hpp"

namespace {

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(BatchTargets, ListMatchesTheCpu) {
  const auto targets = gimbal::batch::available_targets();
  ASSERT_FALSE(targets.empty());
  EXPECT_EQ(targets.back(), "scalar");
  __builtin_cpu_init();
  const bool avx3 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                    __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                    __builtin_cpu_supports("bmi2");
  const bool sse4 = __builtin_cpu_supports("sse4.2") && __builtin_cpu_supports("pclmul") &&
                    __builtin_cpu_supports("aes");
  EXPECT_EQ(has(targets, "AVX3"), avx3);
  EXPECT_EQ(has(targets, "AVX2"), avx2);
  EXPECT_EQ(has(targets, "SSE4"), sse4);
}

TEST(BatchTargets, AutomaticChoiceIsTheBestAvailable) {
  ASSERT_TRUE(gimbal::batch::force_target(""));
  EXPECT_EQ(gimbal::batch::active_target(), gimbal::batch::available_targets().front());
}

TEST(BatchTargets, ForceEachThenRestore) {
  const std::string automatic = gimbal::batch::active_target();
  for (const std::string& t : gimbal::batch::available_targets()) {
    EXPECT_TRUE(gimbal::batch::force_target(t)) << t;
    EXPECT_EQ(gimbal::batch::active_target(), t);
  }
  EXPECT_TRUE(gimbal::batch::force_target(""));
  EXPECT_EQ(gimbal::batch::active_target(), automatic);
}

TEST(BatchTargets, UnknownNameIsRefusedAndChangesNothing) {
  ASSERT_TRUE(gimbal::batch::force_target("scalar"));
  EXPECT_FALSE(gimbal::batch::force_target("AVX9"));
  EXPECT_FALSE(gimbal::batch::force_target("avx2"));  // names are case-sensitive
  EXPECT_EQ(gimbal::batch::active_target(), "scalar");
  EXPECT_TRUE(gimbal::batch::force_target(""));
}

}  // namespace

// The bar of issue 25 through the CLI (own binary, label slow: 288 runs of the tool on
// 2000-row logs, about 9 s on 2 idle cores; the sanitizer pass skips it, the Release suite runs
// it). Orthonormal matrices and unit quaternions whose noise is in the rotation, near gimbal
// lock, held within a given --tol.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "estimator_log.hpp"

namespace gimbal::test {

// The bar of issue 25 through the CLI: orthonormal noise 1e-9 and 1e-7, matrix and quaternion
// input, all 24 conventions at both poles, --tol 1e-6, the log a file on standard input: every
// step of every angle within 10x the largest step of the noise-free log's output (same
// options), every output row within --tol of its input (rotation angle).
TEST(CliContinuity, EstimatorLogsNearThePoleStayWithinTolAndSmooth) {
  double worst_ratio = 0, worst_fit = -1, worst_noisy = 0;
  for (const bool quaternion : {false, true})
    for (const auto& c : all_conventions())
      for (const LD pole : poles(c)) {
        const std::vector<std::string> args{"convert",
                                            "--from",
                                            quaternion ? "quat" : "matrix",
                                            "--to",
                                            "euler:" + c.name(),
                                            "--continuous",
                                            "--tol",
                                            "1e-6"};
        const Log clean = estimator_log(c, pole, 0.0, quaternion, test_seed());
        const CliResult rc = run_cli(args, clean.text);
        ASSERT_EQ(rc.status, 0) << rc.err;
        const auto clean_rows = rows_of(rc.out);
        ASSERT_EQ(clean_rows.size(), 2000u);
        const double clean_step = worst_step(clean_rows);
        EXPECT_LE(worst_excess(c, clean_rows, clean.rotations), 1e-6) << c.name();
        for (const double sigma : {1e-9, 1e-7}) {
          const Log noisy = estimator_log(c, pole, sigma, quaternion,
                                          test_seed() + static_cast<std::uint64_t>(1e9 * sigma));
          const CliResult r = run_cli(args, noisy.text);
          ASSERT_EQ(r.status, 0) << r.err;
          const auto rows = rows_of(r.out);
          ASSERT_EQ(rows.size(), 2000u);
          const std::string where = c.name() + " pole " + std::to_string(double(pole)) + " sigma " +
                                    std::to_string(sigma) + (quaternion ? " quat" : " matrix");
          const double step = worst_step(rows), excess = worst_excess(c, rows, noisy.rotations);
          EXPECT_LE(step, 10 * clean_step) << where;
          EXPECT_LE(excess, 1e-6) << where;
          worst_ratio = std::max(worst_ratio, step / clean_step);
          worst_noisy = std::max(worst_noisy, step);
          worst_fit = std::max(worst_fit, excess);
        }
      }
  std::printf(
      "[gimbal] CLI estimator logs, --tol 1e-6: worst step %.2f x the noise-free log's (%.2f x the "
      "generator's), worst output-to-input angle less rounding %.3g\n",
      worst_ratio, worst_noisy / generator_step(), worst_fit);
}

}  // namespace gimbal::test

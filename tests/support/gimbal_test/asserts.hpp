#pragma once
// For tests that violate a documented precondition on purpose, to check what the function
// returns then (the Release behaviour docs/guarantees.md states): while an
// AllowPreconditionViolations is alive, a failed GIMBAL_ASSERT is counted instead of aborting.
// In builds without the checks (NDEBUG) the count stays 0.

#include "gimbal/core/assert.hpp"

namespace gimbal::test {

class AllowPreconditionViolations {
 public:
  AllowPreconditionViolations() : previous_(set_assert_handler(&count_one)) { violations() = 0; }
  ~AllowPreconditionViolations() { static_cast<void>(set_assert_handler(previous_)); }
  AllowPreconditionViolations(const AllowPreconditionViolations&) = delete;
  AllowPreconditionViolations& operator=(const AllowPreconditionViolations&) = delete;

  /// Failed checks since construction (0 where GIMBAL_ASSERT is off).
  [[nodiscard]] static int& violations() noexcept {
    static int n = 0;
    return n;
  }

 private:
  static void count_one(const char*, int, const char*, const char*) { ++violations(); }
  AssertHandler previous_;
};

}  // namespace gimbal::test

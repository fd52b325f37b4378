#pragma once
// GIMBAL_ASSERT: debug-only checks of documented preconditions, with a replaceable handler
// (in the manner of Sophus's SOPHUS_ENSURE). Off under NDEBUG, so Release stays total and
// noexcept; GIMBAL_ENABLE_ASSERTS forces them on, GIMBAL_DISABLE_ASSERTS off. docs/toolkit.md,
// "Preconditions".

#include <atomic>
#include <cstdio>
#include <cstdlib>

namespace gimbal {

/// Called when a GIMBAL_ASSERT fails, with the source position, the condition's text and what
/// the precondition is. It may return (the function then goes on as in Release) or abort; it
/// must not throw (the checked functions are noexcept).
using AssertHandler = void (*)(const char* file, int line, const char* condition,
                               const char* message);

namespace detail {

/// The installed handler; nullptr means the default (print to stderr, then std::abort).
[[nodiscard]] inline std::atomic<AssertHandler>& assert_handler() noexcept {
  static std::atomic<AssertHandler> handler{nullptr};
  return handler;
}

/// Reports a failed GIMBAL_ASSERT to the installed handler, or prints it and aborts.
inline void assert_failed(const char* file, int line, const char* condition,
                          const char* message) noexcept {
  if (const AssertHandler h = assert_handler().load(std::memory_order_acquire)) {
    h(file, line, condition, message);
    return;
  }
  std::fprintf(stderr, "gimbal: %s:%d: precondition violated: %s (%s)\n", file, line, message,
               condition);
  std::abort();
}

}  // namespace detail

/// Installs `handler` for failed GIMBAL_ASSERTs (nullptr restores print-and-abort) and returns
/// the one it replaces, to be restored later. Process-wide and thread-safe.
[[nodiscard]] inline AssertHandler set_assert_handler(AssertHandler handler) noexcept {
  return detail::assert_handler().exchange(handler, std::memory_order_acq_rel);
}

}  // namespace gimbal

/// GIMBAL_ASSERTS_ENABLED is 1 where GIMBAL_ASSERT checks (this translation unit), else 0.
#if defined(GIMBAL_ENABLE_ASSERTS) || (!defined(NDEBUG) && !defined(GIMBAL_DISABLE_ASSERTS))
#define GIMBAL_ASSERTS_ENABLED 1
#else
#define GIMBAL_ASSERTS_ENABLED 0
#endif

/// GIMBAL_ASSERT(condition, message): where asserts are enabled, calls the handler if
/// `condition` is false; otherwise evaluates nothing.
#if GIMBAL_ASSERTS_ENABLED
#define GIMBAL_ASSERT(condition, message) \
  ((condition) ? static_cast<void>(0)     \
               : ::gimbal::detail::assert_failed(__FILE__, __LINE__, #condition, message))
#else
#define GIMBAL_ASSERT(condition, message) static_cast<void>(0)
#endif

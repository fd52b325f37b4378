#pragma once
// Number formatting with std::to_chars (shortest round-trip form: a double written and read
// back is the same double) and the buffered writer of stream mode.

#include <charconv>
#include <cstddef>
#include <string>

namespace gimbal::cli {

/// Longest output of to_chars for a double in shortest or up-to-17-digit general form
/// ("-2.2250738585072014e-308" is 24 characters).
inline constexpr std::size_t kMaxDoubleChars = 32;

/// Writes `v` at `p` in the shortest form that reads back as the same double; returns the end.
inline char* append_double(char* p, double v) noexcept {
  return std::to_chars(p, p + kMaxDoubleChars, v).ptr;
}

/// Writes `v` at `p` as csv and json write numbers: -0 as 0 (a signed zero is noise of the
/// arithmetic, not information), NaN as "nan"; `digits` significant digits, or the shortest form
/// that reads back as the same double when digits <= 0. Returns the end.
inline char* append_number(char* p, double v, int digits) noexcept {
  if (v == 0) v = 0;  // -0 -> +0
  return digits > 0
             ? std::to_chars(p, p + kMaxDoubleChars, v, std::chars_format::general, digits).ptr
             : std::to_chars(p, p + kMaxDoubleChars, v).ptr;
}

/// `v` with `digits` significant digits (general format), or shortest round-trip when digits <= 0.
/// For text meant for people: -0 is written 0.
[[nodiscard]] inline std::string format_double(double v, int digits = 0) {
  if (v == 0) v = 0;  // -0 -> +0
  char buf[kMaxDoubleChars + 8];
  const auto r = digits > 0
                     ? std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits)
                     : std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// A large output buffer over a file descriptor, written with write(2) when full, when the
/// reader is about to wait for more input, and at the end.
class Output {
 public:
  explicit Output(int fd) noexcept : fd_(fd) {}
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;
  ~Output() { flush(); }

  /// Room for at least `n` bytes; the caller writes them at the returned pointer and then
  /// calls commit(end).
  [[nodiscard]] char* reserve(std::size_t n) {
    if (kSize - used_ < n) flush();
    return buf_ + used_;
  }
  void commit(char* end) noexcept { used_ = static_cast<std::size_t>(end - buf_); }
  void write(const char* s, std::size_t n);
  void write(const std::string& s) { write(s.data(), s.size()); }
  /// Writes everything buffered; on a write error prints a message and exits with status 1.
  void flush();

  static constexpr std::size_t kSize = std::size_t(1) << 20;

 private:
  int fd_;
  std::size_t used_ = 0;
  char buf_[kSize];
};

}  // namespace gimbal::cli

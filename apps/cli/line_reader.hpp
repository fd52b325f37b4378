#pragma once
// Rows from a file descriptor in constant memory: read(2) into one fixed buffer, rows split
// with memchr, the output flushed whenever the reader is about to wait for more input (so a
// slow producer, or a person typing, sees each answer at once, while a file is read and
// written in large blocks).

#include <cstddef>
#include <string_view>

#include "format.hpp"

namespace gimbal::cli {

class LineReader {
 public:
  enum class Next { row, too_long, end };

  /// Rows may be up to kSize - 1 bytes; a longer row is reported as too_long and skipped.
  static constexpr std::size_t kSize = std::size_t(1) << 20;

  /// When `fd` is a terminal, says once on stderr that rows are expected (Ctrl-D ends them).
  LineReader(int fd, Output& out) noexcept;
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  /// The next row, without its '\n'. A last row without '\n' counts. On a read error prints a
  /// message and exits with status 1.
  [[nodiscard]] Next next(std::string_view& row);

 private:
  bool fill();  // false at end of input

  int fd_;
  Output& out_;
  std::size_t begin_ = 0, end_ = 0;
  bool eof_ = false;
  bool discarding_ = false;  // inside a too-long row: drop bytes up to the next '\n'
  char buf_[kSize];
};

}  // namespace gimbal::cli

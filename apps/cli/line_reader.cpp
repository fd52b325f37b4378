#include "line_reader.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <unistd.h>

namespace gimbal::cli {

LineReader::LineReader(int fd, Output& out) noexcept : fd_(fd), out_(out) {
  if (::isatty(fd))
    std::fputs("gimbal: reading rows from the terminal, one rotation per line (Ctrl-D ends)\n",
               stderr);
}

bool LineReader::fill() {
  if (eof_) return false;
  if (begin_ > 0) {
    std::memmove(buf_, buf_ + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  out_.flush();
  for (;;) {
    const ssize_t n = ::read(fd_, buf_ + end_, kSize - end_);
    if (n < 0) {
      if (errno == EINTR) continue;
      out_.flush();
      std::fprintf(stderr, "gimbal: cannot read the input: %s\n", std::strerror(errno));
      std::exit(1);
    }
    if (n == 0) {
      eof_ = true;
      return false;
    }
    end_ += static_cast<std::size_t>(n);
    return true;
  }
}

LineReader::Next LineReader::next(std::string_view& row) {
  for (;;) {
    const char* nl = static_cast<const char*>(std::memchr(buf_ + begin_, '\n', end_ - begin_));
    if (nl) {
      const auto at = static_cast<std::size_t>(nl - buf_);
      row = std::string_view(buf_ + begin_, at - begin_);
      begin_ = at + 1;
      if (discarding_) {
        discarding_ = false;
        continue;
      }
      return Next::row;
    }
    if (discarding_) {
      begin_ = end_ = 0;
    } else if (begin_ == 0 && end_ == kSize) {
      begin_ = end_ = 0;
      discarding_ = true;
      return Next::too_long;
    }
    if (!fill()) {
      if (begin_ == end_ || discarding_) return Next::end;
      row = std::string_view(buf_ + begin_, end_ - begin_);
      begin_ = end_;
      return Next::row;
    }
  }
}

}  // namespace gimbal::cli

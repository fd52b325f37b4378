#include "format.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <unistd.h>

namespace gimbal::cli {

void Output::write(const char* s, std::size_t n) {
  while (n > 0) {
    char* p = reserve(1);
    const std::size_t room = kSize - used_;
    const std::size_t k = n < room ? n : room;
    std::memcpy(p, s, k);
    used_ += k;
    s += k;
    n -= k;
  }
}

void Output::flush() {
  std::size_t done = 0;
  while (done < used_) {
    const ssize_t w = ::write(fd_, buf_ + done, used_ - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      std::fprintf(stderr, "gimbal: cannot write the output: %s\n", std::strerror(errno));
      std::_Exit(1);
    }
    done += static_cast<std::size_t>(w);
  }
  used_ = 0;
}

}  // namespace gimbal::cli

// The buffer cache of output_cache.hpp: a list of free buffers, the oldest evicted first, behind
// one mutex (the capsules' destructors run wherever NumPy frees an array).

#include "output_cache.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <mutex>
#include <new>
#include <string>

#include <unistd.h>

namespace gimbal::python::output_cache {

namespace {

/// Buffers are sized in whole 2 MiB steps (the huge-page size of x86-64 Linux) and aligned to
/// them, so that arrays of nearly the same size share buffers and transparent huge pages can
/// back them.
constexpr std::size_t kStep = std::size_t{2} << 20;

/// Where in its first page a buffer's array starts: 16 bytes in, where glibc puts a block this
/// large (after its header), so that an array from the cache lies relative to one from NumPy's
/// allocator as two of NumPy's do. Kernels reading one and writing the other run up to twice as
/// slow when the output starts 1-512 bytes past the input modulo 4096 (4K aliasing,
/// docs/references.md [26]): a page-aligned buffer made inverting NumPy's poses into gimbal's
/// 1.5x slower, measured.
constexpr std::size_t kOffset = 16;

struct Buffer {
  void* data;
  std::size_t capacity;
};

/// The default cap: 1/16 of the physical memory, at most 1 GiB; GIMBAL_OUTPUT_CACHE (bytes)
/// overrides it when set.
std::size_t default_max_bytes() {
  if (const char* env = std::getenv("GIMBAL_OUTPUT_CACHE")) return std::strtoull(env, nullptr, 10);
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGESIZE);
  const std::size_t physical =
      pages > 0 && page > 0 ? static_cast<std::size_t>(pages) * static_cast<std::size_t>(page) : 0;
  return std::min<std::size_t>(physical / 16, std::size_t{1} << 30);
}

struct Cache {
  std::mutex mutex;
  std::deque<Buffer> free;  // oldest first
  std::size_t max_bytes = default_max_bytes(), cached_bytes = 0, reused = 0, allocated = 0;
  bool poison = false;  // tests: fill each buffer given back with NaN (all bits set)

  /// Frees the oldest buffers until `room` more bytes fit under the cap (mutex held).
  void make_room(std::size_t room) {
    while (!free.empty() && cached_bytes + room > max_bytes) {
      cached_bytes -= free.front().capacity;
      std::free(free.front().data);
      free.pop_front();
    }
  }
};

Cache& cache() {
  static Cache* c = new Cache;  // never destroyed: capsules may outlive static destruction
  return *c;
}

void give_back(Buffer b) {
  Cache& c = cache();
  const std::lock_guard<std::mutex> lock(c.mutex);
  if (b.capacity > c.max_bytes) {
    std::free(b.data);
    return;
  }
  if (c.poison) std::memset(b.data, 0xff, b.capacity);
  c.make_room(b.capacity);
  c.free.push_back(b);
  c.cached_bytes += b.capacity;
}

}  // namespace

Block acquire(std::size_t bytes) {
  Cache& c = cache();
  const std::size_t capacity = (bytes + kOffset + kStep - 1) / kStep * kStep;
  Buffer b{nullptr, 0};
  {
    const std::lock_guard<std::mutex> lock(c.mutex);
    if (c.max_bytes == 0) return {nullptr, py::capsule()};
    // The smallest free buffer that holds `bytes` without wasting more than half of itself.
    auto best = c.free.end();
    for (auto it = c.free.begin(); it != c.free.end(); ++it)
      if (it->capacity >= capacity && it->capacity <= 2 * capacity &&
          (best == c.free.end() || it->capacity < best->capacity))
        best = it;
    if (best != c.free.end()) {
      b = *best;
      c.free.erase(best);
      c.cached_bytes -= b.capacity;
      ++c.reused;
    } else {
      ++c.allocated;
    }
  }
  if (b.data == nullptr) {
    b = {std::aligned_alloc(kStep, capacity), capacity};
    if (b.data == nullptr) throw std::bad_alloc();
  }
  auto* held = new Buffer(b);
  py::capsule owner(held, [](void* p) {
    auto* h = static_cast<Buffer*>(p);
    give_back(*h);
    delete h;
  });
  return {static_cast<char*>(b.data) + kOffset, std::move(owner)};
}

Stats stats() {
  Cache& c = cache();
  const std::lock_guard<std::mutex> lock(c.mutex);
  return {c.max_bytes, c.cached_bytes, c.free.size(), c.reused, c.allocated};
}

void set_max_bytes(std::size_t max_bytes) {
  Cache& c = cache();
  const std::lock_guard<std::mutex> lock(c.mutex);
  c.max_bytes = max_bytes;
  c.make_room(0);
}

void bind(py::module_& m) {
  m.def(
      "output_cache",
      [](py::object max_bytes) {
        if (!max_bytes.is_none()) {
          const auto v = max_bytes.cast<long long>();
          if (v < 0)
            throw py::value_error("output_cache: max_bytes must be >= 0, got " + std::to_string(v));
          set_max_bytes(static_cast<std::size_t>(v));
        }
        const Stats s = stats();
        py::dict d;
        d["max_bytes"] = s.max_bytes;
        d["cached_bytes"] = s.cached_bytes;
        d["buffers"] = s.buffers;
        d["reused"] = s.reused;
        d["allocated"] = s.allocated;
        return d;
      },
      "output_cache(max_bytes=None) -> dict\n\n"
      "The cache of large output buffers (arrays of 4 MiB or more that gimbal returns): when\n"
      "such an array is freed, its memory is kept, up to max_bytes in all (the oldest buffer\n"
      "goes first), and the next output it fits is written there, without the page faults of\n"
      "fresh memory. With max_bytes, sets the cap (0 turns the cache off and frees what it\n"
      "holds); returns the state: max_bytes, cached_bytes, buffers, and the counts of outputs\n"
      "that reused a buffer and that allocated one. Default cap: 1/16 of the physical memory,\n"
      "at most 1 GiB, or the environment variable GIMBAL_OUTPUT_CACHE (bytes) at import.\n\n"
      "Example::\n\n"
      "    >>> import numpy as np, gimbal\n"
      "    >>> q = np.tile([0.0, 0.0, 0.0, 1.0], (100_000, 1))  # identity quaternions\n"
      "    >>> R = gimbal.quaternion_to_matrix(q)  # 7.2 MB: a cached buffer\n"
      "    >>> address = R.ctypes.data\n"
      "    >>> del R  # its buffer goes back to the cache\n"
      "    >>> gimbal.quaternion_to_matrix(q).ctypes.data == address\n"
      "    True\n",
      py::arg("max_bytes") = py::none());
  m.def(
      "_output_cache_poison",
      [](bool on) {
        Cache& c = cache();
        const std::lock_guard<std::mutex> lock(c.mutex);
        c.poison = on;
      },
      "_output_cache_poison(on) -> None\n\nPrivate (tests): fill every buffer given back to the "
      "cache with NaN, so that a function writing only part of a reused buffer shows it.",
      py::arg("on"));
}

}  // namespace gimbal::python::output_cache

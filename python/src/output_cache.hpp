#pragma once
// Reuse of large output buffers. An array the module returns is written in full by its kernel,
// so it can live in memory another returned array used before: when NumPy frees an array of at
// least kMinBytes, its buffer is kept (up to a cap on the total) and the next output of a size
// it fits is written there. A new buffer costs its first touch: the operating system maps and
// zeroes every page on the first write (4-6 ms per 72 MB measured, as long as the kernel that
// fills it), and glibc hands arrays this large back to the system on free, so without the cache
// every call pays it again. docs/python.md, "Output buffers", has the policy and the switch.

#include <pybind11/numpy.h>

#include <cstddef>
#include <vector>

namespace gimbal::python::output_cache {

namespace py = pybind11;

/// Outputs smaller than this come from NumPy's allocator as before (glibc reuses those itself).
inline constexpr std::size_t kMinBytes = std::size_t{4} << 20;

/// Storage for a new output of `bytes` bytes (16 bytes past a page boundary, as glibc's), and the
/// capsule that gives it back to the cache when the array that holds it is freed.
struct Block {
  void* data;
  py::capsule owner;
};
Block acquire(std::size_t bytes);

/// A new C-contiguous array of `shape`, its storage from the cache when it is large enough and
/// the cache is on, else NumPy's own (py::array_t<T>(shape)). Contents are undefined, as
/// np.empty's: every caller writes every element.
template <class T, int Flags = py::array::forcecast>
py::array_t<T, Flags> new_array(const std::vector<py::ssize_t>& shape) {
  std::size_t count = 1;
  for (py::ssize_t s : shape) count *= static_cast<std::size_t>(s);
  if (count * sizeof(T) < kMinBytes) return py::array_t<T, Flags>(shape);
  Block b = acquire(count * sizeof(T));
  if (b.data == nullptr) return py::array_t<T, Flags>(shape);  // the cache is off
  return py::array_t<T, Flags>(shape, static_cast<T*>(b.data), b.owner);
}

/// The cache's state: its cap, what it holds now, and how many requests it served.
struct Stats {
  std::size_t max_bytes, cached_bytes, buffers, reused, allocated;
};
Stats stats();
/// Sets the cap on the bytes kept (0: keep nothing, and free what is kept).
void set_max_bytes(std::size_t max_bytes);
/// Binds gimbal.output_cache.
void bind(py::module_& m);

}  // namespace gimbal::python::output_cache

#pragma once
// Shared by the fuzz targets: a property check that aborts (so libFuzzer records the input)
// with a message that names the property.

#include <cstdio>
#include <cstdlib>

#define GIMBAL_FUZZ_CHECK(cond, ...)                                                       \
  do {                                                                                     \
    if (!(cond)) {                                                                         \
      std::fprintf(stderr, "%s:%d: property violated: %s\n  ", __FILE__, __LINE__, #cond); \
      std::fprintf(stderr, __VA_ARGS__);                                                   \
      std::fprintf(stderr, "\n");                                                          \
      std::abort();                                                                        \
    }                                                                                      \
  } while (0)

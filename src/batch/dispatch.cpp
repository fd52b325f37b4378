// Runtime CPU dispatch: Highway picks the best compiled target for this CPU
// (HWY_DYNAMIC_DISPATCH); force_target() can pin any other one the CPU runs, or "scalar".
// Targets: SSE4, AVX2, AVX3 (AVX-512 F/VL/DQ/BW), each with SLEEF's code for that ISA (the
// fallback of the engine's own sin / cos) and the engine's atan2 / sin / cos compiled for it.

// foreach_target.h comes first (Highway's per-target re-inclusion of this file).
// clang-format off
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "dispatch.cpp"
#include "hwy/foreach_target.h"  // IWYU pragma: keep
// clang-format on

#include <cstdint>

#include "hwy/highway.h"

HWY_BEFORE_NAMESPACE();
namespace gimbal::batch::HWY_NAMESPACE {
/// The Highway target this copy of the function was compiled for.
std::int64_t CompiledTarget() { return HWY_TARGET; }
}  // namespace gimbal::batch::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <array>
#include <atomic>
#include <string>
#include <vector>

#include "gimbal/batch/batch.hpp"
#include "kernel_params.hpp"

namespace gimbal::batch {
HWY_EXPORT(CompiledTarget);

namespace detail {
namespace {

// The targets with kernels, best first.
constexpr std::array<std::int64_t, 3> kSimdTargets = {HWY_AVX3, HWY_AVX2, HWY_SSE4};

struct Registry {
  std::array<KernelTable, kSimdTargets.size()> tables{};
  std::array<bool, kSimdTargets.size()> runnable{};
  Registry() {
    const std::int64_t supported = hwy::SupportedTargets();
    for (std::size_t i = 0; i < kSimdTargets.size(); ++i) {
      const std::int64_t t = kSimdTargets[i];
      tables[i].target = t;
      runnable[i] = (HWY_TARGETS & t) != 0 && (supported & t) != 0;
      if (!runnable[i]) continue;
      fill_euler_kernels(t, tables[i]);
      fill_euler_to_matrix_kernels(t, tables[i]);
      fill_euler_to_quaternion_kernels(t, tables[i]);
      fill_quaternion_kernels(t, tables[i]);
      fill_pose_kernels(t, tables[i]);
      fill_rotvec_kernels(t, tables[i]);
      fill_rotation_ops_kernels(t, tables[i]);
    }
  }
  const KernelTable* find(std::int64_t target) const {
    for (std::size_t i = 0; i < kSimdTargets.size(); ++i)
      if (kSimdTargets[i] == target && runnable[i]) return &tables[i];
    return nullptr;
  }
};

const Registry& registry() {
  static const Registry r;
  return r;
}

// Forced choice: kAuto, kScalar, or a table of registry().
const KernelTable kScalarSentinel{};
const KernelTable* const kAuto = nullptr;
std::atomic<const KernelTable*> g_forced{kAuto};

const KernelTable* automatic() {
  static const KernelTable* const t = registry().find(HWY_DYNAMIC_DISPATCH(CompiledTarget)());
  return t;
}

}  // namespace

const KernelTable* current_kernels() {
  const KernelTable* f = g_forced.load(std::memory_order_acquire);
  if (f == &kScalarSentinel) return nullptr;
  return f ? f : automatic();
}

}  // namespace detail

std::string active_target() {
  const detail::KernelTable* t = detail::current_kernels();
  return t ? hwy::TargetName(t->target) : "scalar";
}

std::vector<std::string> available_targets() {
  std::vector<std::string> out;
  for (std::int64_t t : detail::kSimdTargets)
    if (detail::registry().find(t)) out.emplace_back(hwy::TargetName(t));
  out.emplace_back("scalar");
  return out;
}

bool force_target(const std::string& name) {
  if (name.empty()) {
    detail::g_forced.store(detail::kAuto, std::memory_order_release);
    return true;
  }
  if (name == "scalar") {
    detail::g_forced.store(&detail::kScalarSentinel, std::memory_order_release);
    return true;
  }
  for (std::int64_t t : detail::kSimdTargets) {
    const detail::KernelTable* table = detail::registry().find(t);
    if (table && name == hwy::TargetName(t)) {
      detail::g_forced.store(table, std::memory_order_release);
      return true;
    }
  }
  return false;
}

}  // namespace gimbal::batch
#endif  // HWY_ONCE

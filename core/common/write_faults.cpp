#include "core/common/write_faults.hpp"

#include <atomic>

#include "core/common/write_faults_internal.hpp"

namespace floorcue {

namespace {

std::atomic<bool> g_armed{false};
testing::WriteFaultPlan g_plan;

}  // namespace

namespace testing {

void set_write_fault(const WriteFaultPlan& plan) {
  g_plan = plan;
  g_armed.store(plan.fault != WriteFault::kNone, std::memory_order_release);
}

void clear_write_fault() {
  g_armed.store(false, std::memory_order_release);
  g_plan = {};
}

}  // namespace testing

const testing::WriteFaultPlan* armed_write_fault() {
  if (!g_armed.load(std::memory_order_acquire)) return nullptr;
  return &g_plan;
}

}  // namespace floorcue

#pragma once

#include "core/common/write_faults.hpp"

namespace floorcue {

// The plan the tests armed, or nullptr (the normal case). Consulted only by TempFile.
[[nodiscard]] const testing::WriteFaultPlan* armed_write_fault();

}  // namespace floorcue

#pragma once

#include <cstddef>

// TEST ONLY. A seam through which the fault-injection tests (tests/core/safety) make the two
// atomic write primitives, write_file_atomic() and AtomicStream, fail or die at a chosen point,
// to show that a failure at any byte leaves the old file intact (STYLE.md rule 10). Nothing in
// the tools sets it. Unset, it costs one relaxed atomic load per write, sync and rename.
namespace floorcue::testing {

enum class WriteFault {
  kNone,
  kFailAtByte,       // the write that would put byte `byte` on disk fails (ENOSPC) after the
                     // bytes before it went out; at the end of the file, the fsync fails
  kFailFsync,        // fsync of the temporary file fails (EIO)
  kFailRename,       // renaming the temporary over the target fails (EXDEV)
  kKillAtByte,       // the process is SIGKILLed once `byte` bytes of the temporary are on disk
  kKillAfterRename,  // the process is SIGKILLed right after the rename, before the folder fsync
};

struct WriteFaultPlan {
  WriteFault fault = WriteFault::kNone;
  std::size_t byte = 0;  // the byte offset of kFailAtByte / kKillAtByte
};

// Arms `plan` for every atomic write of this process until cleared. Not thread-safe against
// writes in flight: set it before the write under test starts.
void set_write_fault(const WriteFaultPlan& plan);
void clear_write_fault();

// Arms a plan for the lifetime of the object.
class ScopedWriteFault {
 public:
  explicit ScopedWriteFault(const WriteFaultPlan& plan) { set_write_fault(plan); }
  ~ScopedWriteFault() { clear_write_fault(); }
  ScopedWriteFault(const ScopedWriteFault&) = delete;
  ScopedWriteFault& operator=(const ScopedWriteFault&) = delete;
};

}  // namespace floorcue::testing

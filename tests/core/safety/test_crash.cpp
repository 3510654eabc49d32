// A process killed while writing (SIGKILL, as a crash or a power cut of the process would):
// before the rename the old file is intact; right after it the new file is complete.
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

#include "core/common/atomic_write.hpp"
#include "core/common/write_faults.hpp"
#include "core/log/atomic_stream.hpp"
#include "tests/core/safety/safety_test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;
using testing::WriteFault;
using testing::WriteFaultPlan;

const std::string kOldContents = "the old file, which must survive\n";

// Runs `write` in a child process with `plan` armed; true when the child died of SIGKILL.
bool killed_in_child(const WriteFaultPlan& plan, const std::function<void()>& write) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    testing::set_write_fault(plan);
    try {
      write();
    } catch (...) {
      _exit(3);
    }
    _exit(0);  // the fault did not strike
  }
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) != pid) return false;
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

// A crash may leave the temporary (hidden, beside the file); it never has the file's name.
void remove_leftovers(const fs::path& target) {
  for (const std::string& name : test::other_files(target.parent_path(), target.filename().string())) {
    EXPECT_EQ(name.rfind("." + target.filename().string() + ".tmp-", 0), 0U) << name;
    fs::remove(target.parent_path() / name);
  }
}

void stream_out(const fs::path& target, bool gzip, size_t buffer_bytes, const std::string& content) {
  AtomicStream out(target, gzip, buffer_bytes);
  for (size_t at = 0; at < content.size(); at += 17) out.write(std::string_view(content).substr(at, 17));
  out.commit();
}

TEST(WriteFileAtomicCrash, KillAtAnyByteBeforeRenameKeepsOldFile) {
  test::TempDir dir;
  const fs::path target = dir / "map.floorcue.json";
  test::write_text(target, kOldContents);
  const std::string content = test::sample_content(120, 11);
  for (size_t k = 0; k <= content.size(); ++k) {
    ASSERT_TRUE(killed_in_child({WriteFault::kKillAtByte, k}, [&] { write_file_atomic(target, content); }))
        << k;
    ASSERT_EQ(test::read_text(target), kOldContents) << "killed at byte " << k;
    remove_leftovers(target);
  }
}

TEST(WriteFileAtomicCrash, KillRightAfterRenameLeavesNewFileComplete) {
  test::TempDir dir;
  const fs::path target = dir / "map.floorcue.json";
  test::write_text(target, kOldContents);
  const std::string content = test::sample_content(5000, 12);
  ASSERT_TRUE(
      killed_in_child({WriteFault::kKillAfterRename, 0}, [&] { write_file_atomic(target, content); }));
  EXPECT_EQ(test::read_text(target), content);
  EXPECT_EQ(test::other_files(dir.path(), target.filename().string()), std::vector<std::string>{});
}

TEST(AtomicStreamCrash, KillAtAnyByteBeforeRenameKeepsOldFile) {
  test::TempDir scratch;
  const std::string content = test::sample_content(300, 13);
  for (const bool gzip : {false, true}) {
    test::TempDir dir;
    const fs::path reference = scratch / "reference";
    stream_out(reference, gzip, 32, content);
    const size_t size = fs::file_size(reference);
    const fs::path target = dir / (gzip ? "log.jsonl.gz" : "log.jsonl");
    test::write_text(target, kOldContents);
    for (size_t k = 0; k <= size; ++k) {
      ASSERT_TRUE(
          killed_in_child({WriteFault::kKillAtByte, k}, [&] { stream_out(target, gzip, 32, content); }))
          << "gzip " << gzip << " byte " << k;
      ASSERT_EQ(test::read_text(target), kOldContents)
          << "gzip " << gzip << " killed at byte " << k << " of " << size;
      remove_leftovers(target);
    }
  }
}

TEST(AtomicStreamCrash, KillRightAfterRenameLeavesNewFileComplete) {
  const std::string content = test::sample_content(20000, 14);
  for (const bool gzip : {false, true}) {
    test::TempDir dir;
    const fs::path target = dir / (gzip ? "log.jsonl.gz" : "log.jsonl");
    test::write_text(target, kOldContents);
    ASSERT_TRUE(
        killed_in_child({WriteFault::kKillAfterRename, 0}, [&] { stream_out(target, gzip, 1024, content); }));
    EXPECT_EQ(test::read_maybe_gzip(target), content) << "gzip " << gzip;
  }
}

}  // namespace
}  // namespace floorcue

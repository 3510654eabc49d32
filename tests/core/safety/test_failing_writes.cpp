// A write that fails at any byte, at the sync or at the rename leaves the old file byte-identical,
// leaves no temporary behind, and throws floorcue::Error naming the file (STYLE.md rule 10).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/common/write_faults.hpp"
#include "core/log/atomic_stream.hpp"
#include "tests/core/safety/safety_test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;
using testing::ScopedWriteFault;
using testing::WriteFault;
using testing::WriteFaultPlan;

const std::string kOld = "the old file, which must survive\n";

// Runs `write` under `plan` and checks the promise: Error naming `target`, old file intact,
// no temporary left. Returns false (after reporting) so that loops can stop at the first miss.
template <typename Write>
bool fails_cleanly(const fs::path& target, const WriteFaultPlan& plan, Write write, const std::string& what) {
  bool threw = false;
  {
    ScopedWriteFault fault(plan);
    try {
      write();
    } catch (const Error& e) {
      threw = true;
      EXPECT_EQ(e.where().file, target.string()) << what;
      EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << what << ": " << e.what();
    }
  }
  EXPECT_TRUE(threw) << what;
  EXPECT_EQ(test::read_text(target), kOld) << what;
  EXPECT_EQ(test::other_files(target.parent_path(), target.filename().string()), std::vector<std::string>{})
      << what;
  return threw && test::read_text(target) == kOld && !::testing::Test::HasFailure();
}

TEST(WriteFileAtomic, FailureAtAnyByteKeepsOldFile) {
  test::TempDir dir;
  const fs::path target = dir / "map.floorcue.json";
  test::write_text(target, kOld);
  const std::string content = test::sample_content(300, 1);
  for (size_t k = 0; k <= content.size(); ++k) {
    const bool ok = fails_cleanly(
        target, {WriteFault::kFailAtByte, k}, [&] { write_file_atomic(target, content); },
        "fail at byte " + std::to_string(k));
    if (!ok) break;
  }
}

TEST(WriteFileAtomic, FailedSyncOrRenameKeepsOldFile) {
  test::TempDir dir;
  const fs::path target = dir / "map.floorcue.json";
  test::write_text(target, kOld);
  const std::string content = test::sample_content(300, 2);
  fails_cleanly(
      target, {WriteFault::kFailFsync, 0}, [&] { write_file_atomic(target, content); }, "fsync");
  fails_cleanly(
      target, {WriteFault::kFailRename, 0}, [&] { write_file_atomic(target, content); }, "rename");
}

TEST(WriteFileAtomic, FailureWithoutOldFileLeavesNothing) {
  test::TempDir dir;
  const fs::path target = dir / "new.png";
  {
    ScopedWriteFault fault({WriteFault::kFailAtByte, 10});
    EXPECT_THROW(write_file_atomic(target, test::sample_content(100, 3)), Error);
  }
  EXPECT_TRUE(fs::is_empty(dir.path()));
}

TEST(WriteFileAtomic, UnarmedWriteReplacesFile) {
  test::TempDir dir;
  const fs::path target = dir / "map.floorcue.json";
  test::write_text(target, kOld);
  const std::string content = test::sample_content(300, 4);
  testing::clear_write_fault();
  write_file_atomic(target, content);
  EXPECT_EQ(test::read_text(target), content);
  EXPECT_EQ(test::other_files(dir.path(), target.filename().string()), std::vector<std::string>{});
}

struct StreamCase {
  bool gzip;
  size_t buffer_bytes;  // how much the stream gathers before a write reaches the file
  size_t piece_bytes;   // how much each write() call hands it
};

std::string name(const StreamCase& c) {
  return std::string(c.gzip ? "gzip" : "plain") + " buffer " + std::to_string(c.buffer_bytes) + " piece " +
         std::to_string(c.piece_bytes);
}

void stream_out(const fs::path& target, const StreamCase& c, const std::string& content) {
  AtomicStream out(target, c.gzip, c.buffer_bytes);
  for (size_t at = 0; at < content.size(); at += c.piece_bytes)
    out.write(std::string_view(content).substr(at, c.piece_bytes));
  out.commit();
}

const StreamCase kStreamCases[] = {
    {false, 1, 1}, {false, 7, 13}, {false, 64, 1000}, {false, 1 << 18, 50},
    {true, 1, 5},  {true, 16, 13}, {true, 64, 1000},  {true, 1 << 18, 50},
};

TEST(AtomicStream, ContentRoundTripsForEveryBufferAndPieceSize) {
  test::TempDir dir;
  const std::string content = test::sample_content(1500, 5);
  for (const StreamCase& c : kStreamCases) {
    const fs::path target = dir / (c.gzip ? "log.jsonl.gz" : "log.jsonl");
    stream_out(target, c, content);
    EXPECT_EQ(test::read_maybe_gzip(target), content) << name(c);
    // Plain files hold the bytes as they are; gzip ones start with the gzip magic.
    EXPECT_EQ(test::read_text(target).substr(0, 2), c.gzip ? std::string("\x1f\x8b") : content.substr(0, 2))
        << name(c);
  }
}

TEST(AtomicStream, FailureAtAnyByteKeepsOldFile) {
  test::TempDir scratch;
  const std::string content = test::sample_content(800, 6);
  for (const StreamCase& c : kStreamCases) {
    test::TempDir dir;
    // The file's size on disk, to try every byte of it (compressed bytes with gzip).
    const fs::path reference = scratch / "reference";
    stream_out(reference, c, content);
    const size_t size = fs::file_size(reference);
    const fs::path target = dir / (c.gzip ? "log.jsonl.gz" : "log.jsonl");
    test::write_text(target, kOld);
    for (size_t k = 0; k <= size; ++k) {
      const bool ok = fails_cleanly(
          target, {WriteFault::kFailAtByte, k}, [&] { stream_out(target, c, content); },
          name(c) + ", fail at byte " + std::to_string(k) + " of " + std::to_string(size));
      if (!ok) return;
    }
    fails_cleanly(
        target, {WriteFault::kFailFsync, 0}, [&] { stream_out(target, c, content); }, name(c) + ", fsync");
    fails_cleanly(
        target, {WriteFault::kFailRename, 0}, [&] { stream_out(target, c, content); }, name(c) + ", rename");
  }
}

TEST(AtomicStream, AbandonedStreamKeepsOldFile) {
  test::TempDir dir;
  const fs::path target = dir / "trajectory.tum";
  test::write_text(target, kOld);
  {
    AtomicStream out(target, false, 8);
    out.write(test::sample_content(100, 7));  // some of it reached the temporary
  }
  EXPECT_EQ(test::read_text(target), kOld);
  EXPECT_EQ(test::other_files(dir.path(), target.filename().string()), std::vector<std::string>{});
}

}  // namespace
}  // namespace floorcue

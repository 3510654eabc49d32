#pragma once

#include <filesystem>
#include <string>

#include <QByteArray>
#include <QDateTime>

namespace floorcue::editor {

// What a file looked like on disk when the editor last read or wrote it. A save compares
// the file's current fingerprint with this one, so a file that someone else changed in the
// meantime is never overwritten without asking. The content hash decides (it also catches
// changes that keep the modification time: coarse clocks, `cp -p`); the time is shown to the
// user, and a file that was only touched is not reported as changed.
struct DiskFingerprint {
  bool exists = false;
  QDateTime modified;
  qint64 size_bytes = 0;
  QByteArray sha256;

  // True when `now` holds different content than this (or one of them is absent).
  [[nodiscard]] bool content_differs(const DiskFingerprint& now) const {
    return exists != now.exists || size_bytes != now.size_bytes || sha256 != now.sha256;
  }
};

// Fingerprint of the file as it is now (exists = false when it is absent or unreadable).
[[nodiscard]] DiskFingerprint fingerprint_file(const std::filesystem::path& path);
// Fingerprint of bytes just written to or read from `path`.
[[nodiscard]] DiskFingerprint fingerprint_bytes(const std::filesystem::path& path, const std::string& bytes);

}  // namespace floorcue::editor

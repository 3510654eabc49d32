#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include <QDateTime>
#include <QObject>
#include <QTimer>

namespace floorcue::editor {

class MapDocument;

// A copy of unsaved work that survives a crash.
struct RecoveryCandidate {
  std::filesystem::path autosave;  // the kept copy
  std::filesystem::path original;  // the map it belongs to ("" = a map never saved)
  QDateTime written;
};

// Keeps unsaved work safe: while the document has changes that are not on disk, its canonical
// text is written (atomically) to a file in the per-user data folder
// (QStandardPaths::AppDataLocation/autosave) every interval. A normal save or a deliberate
// discard removes the copy; after a crash it is still there and find_recovery() offers it the
// next time the same map is opened (untitled maps: at the next start).
//
// The copy is named after a hash of the map's absolute path, so it is never written beside the
// user's files and never mistaken for another map's. Relative image paths in the copy are
// relative to the original map's folder.
class Autosave final : public QObject {
  Q_OBJECT

 public:
  static constexpr int kDefaultIntervalMs = 30'000;

  explicit Autosave(QObject* parent = nullptr);
  ~Autosave() override;

  void set_document(MapDocument* document);
  void set_interval_ms(int interval_ms) { timer_.setInterval(interval_ms); }

  // Writes the copy now when there are changes not written yet; removes it when the document
  // has no unsaved changes. Failures are reported through `failed`, never thrown.
  void save_now();
  // Removes the current document's copy (after a save, or when the user discarded changes).
  void discard();
  // The copy of the current document ("" when none is kept).
  [[nodiscard]] const std::filesystem::path& current_file() const { return file_; }

  [[nodiscard]] static std::filesystem::path folder();
  [[nodiscard]] static std::filesystem::path file_for(const std::filesystem::path& map_path);
  // The copy kept for the map at `map_path`, if any.
  [[nodiscard]] static std::optional<RecoveryCandidate> find_recovery(const std::filesystem::path& map_path);
  // Copies of maps that were never saved.
  [[nodiscard]] static std::vector<RecoveryCandidate> untitled_recoveries();
  static void remove(const RecoveryCandidate& candidate);

 Q_SIGNALS:
  void failed(const QString& message);

 private:
  [[nodiscard]] std::filesystem::path target() const;

  MapDocument* document_ = nullptr;
  QTimer timer_;
  bool pending_ = false;
  std::filesystem::path file_;           // copy written for the current document
  std::filesystem::path untitled_name_;  // stable name for an untitled document
};

}  // namespace floorcue::editor

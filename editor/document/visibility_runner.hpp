#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include <QObject>
#include <QString>

#include "core/visibility/visibility_map.hpp"
#include "editor/document/debounced_jobs.hpp"

namespace floorcue::editor {

class MapDocument;

// Keeps the visibility map (paper Sec. III-D) of the document's current level up to date, off
// the GUI thread, as LintRunner keeps the lint: the first map comes from the cache file beside
// the map when that matches (core's load_or_build_visibility, the localizer's own bins, so the
// localizer's cache is reused), else it is built; after an edit (debounced, DebouncedJobs) the
// worker updates a copy incrementally (VisibilityMap::update). A result for an older state than
// the newest is dropped; until the newest arrives the map is "stale".
class VisibilityRunner final : public QObject {
  Q_OBJECT

 public:
  static constexpr int kDefaultDelayMs = 300;
  // How the current map was obtained.
  enum class Source { kNone, kCache, kBuilt, kIncremental, kUnchanged };

  explicit VisibilityRunner(QObject* parent = nullptr);
  ~VisibilityRunner() override;  // waits for a running job

  // The document to follow (nullptr: none). Starts loading its visibility right away.
  void set_document(MapDocument* document);
  void set_delay_ms(int delay_ms) { jobs_.set_delay_ms(delay_ms); }
  [[nodiscard]] const VisibilityConfig& config() const { return config_; }

  // The newest map delivered for the current level (nullptr before the first one, or after an
  // error). It may be stale: see up_to_date().
  [[nodiscard]] std::shared_ptr<const VisibilityMap> map() const { return map_; }
  [[nodiscard]] bool up_to_date() const { return map_ != nullptr && delivered_ == jobs_.generation(); }
  // No job running and none scheduled.
  [[nodiscard]] bool idle() const { return jobs_.idle(); }
  [[nodiscard]] Source source() const { return source_; }
  // Why the cache file was not used ("" when it was, or when nothing was loaded yet).
  [[nodiscard]] const QString& rebuilt_because() const { return rebuilt_because_; }
  [[nodiscard]] const QString& error() const { return error_; }
  // One line for the panel: up to date / updating, and where the map came from.
  [[nodiscard]] QString status_text() const;

 Q_SIGNALS:
  void started();
  void mapReady();  // map(), source() and the status changed
  void failed(const QString& message);

 private:
  struct Result;
  void reload();
  void run_now();
  void deliver(uint64_t generation, Result result);

  MapDocument* document_ = nullptr;
  VisibilityConfig config_;
  std::shared_ptr<const VisibilityMap> map_;
  Source source_ = Source::kNone;
  QString rebuilt_because_;
  QString error_;
  uint64_t delivered_ = 0;  // generation of map_
  bool reload_ = true;      // the next job loads (cache or build) instead of updating map_
  DebouncedJobs jobs_;      // last: destroyed first, waiting for a running job
};

}  // namespace floorcue::editor

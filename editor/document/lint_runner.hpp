#pragma once

#include <cstdint>

#include <QObject>

#include "core/lint/lint.hpp"
#include "editor/document/debounced_jobs.hpp"

namespace floorcue::editor {

class MapDocument;

// Re-runs `floorcue lint`'s engine (core/lint/lint.hpp) after every edit: edits restart a short
// timer (debounce), then lint_map runs on a copy of the map in a worker thread and the report
// comes back to the GUI thread (DebouncedJobs). A report for an older state than the newest is
// dropped, so the panel never shows findings about a map that no longer exists.
class LintRunner final : public QObject {
  Q_OBJECT

 public:
  static constexpr int kDefaultDelayMs = 400;

  explicit LintRunner(QObject* parent = nullptr);
  ~LintRunner() override;  // waits for a running lint

  // The document to lint (nullptr: none). Lints it right away.
  void set_document(MapDocument* document);
  void set_delay_ms(int delay_ms) { jobs_.set_delay_ms(delay_ms); }
  // The configuration: lint.json beside the map when there is one, else the defaults.
  [[nodiscard]] const LintConfig& config() const { return config_; }
  [[nodiscard]] bool running() const { return jobs_.running(); }
  // No lint running and none scheduled: report() describes the map as it is.
  [[nodiscard]] bool idle() const { return jobs_.idle(); }
  [[nodiscard]] const LintReport& report() const { return report_; }
  // Lints now instead of after the delay.
  void run_now();

 Q_SIGNALS:
  void started();
  void reportReady(const floorcue::LintReport& report);
  void configProblem(const QString& message);

 private:
  void load_config();
  void deliver(uint64_t generation, LintReport report);

  MapDocument* document_ = nullptr;
  LintConfig config_;
  LintReport report_;
  DebouncedJobs jobs_;  // last: destroyed first, waiting for a running lint
};

}  // namespace floorcue::editor

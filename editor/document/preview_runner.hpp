#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include <QObject>
#include <QPointF>
#include <QString>
#include <QThreadPool>
#include <QVector>

#include "core/eval/metrics.hpp"
#include "core/localization/localizer_config.hpp"
#include "core/log/log_records.hpp"
#include "core/log/tum_trajectory.hpp"
#include "core/map/semantic_map.hpp"

class QTemporaryDir;

namespace floorcue::editor {

// What the localization preview runs: a log, or a simulated one (core/sim), through one method
// of the localizer, scored as `floorcue evaluate` scores it (core/eval, paper Sec. IV-B).
struct PreviewRequest {
  std::filesystem::path log;  // "" = simulate a random route on the map
  double simulate_s = 30.0;   // length of the simulated log
  uint64_t simulate_seed = 1;
  Method method = Method::kSmcl;
  size_t particles = 2000;
  uint64_t seed = 1;  // the localizer's
  // localizer.json (e.g. from `floorcue calibrate`); "" = the defaults. Method, particles and
  // seed above override it, as the CLI's flags do.
  std::filesystem::path config;
};

// One map to localize on: the editor's (perhaps unsaved) state or the saved file.
struct PreviewMap {
  QString label;
  std::shared_ptr<const SemanticMap> map;
  std::filesystem::path path;             // the map's file ("" = never saved)
  std::filesystem::path visibility_file;  // "" = the cache beside `path`, as the CLI uses it
  size_t level = 0;
};

struct PreviewResult {
  QString label;
  RunMetrics metrics;
  std::vector<StampedPose> estimate;
  std::vector<GroundTruthRecord> truth;
};

// Runs previews one at a time in a worker thread (core's run_evaluation with one method and
// one run; the log simulated first when asked for), reporting progress and sampled particle
// sets. cancel() ends the run at once for the GUI (cancelled() is emitted) and the worker stops
// at its next progress report; a result that arrives after a newer start() or a cancel() is
// dropped.
class PreviewRunner final : public QObject {
  Q_OBJECT

 public:
  static constexpr int kMaxShownParticles = 500;

  explicit PreviewRunner(QObject* parent = nullptr);
  ~PreviewRunner() override;  // cancels and waits

  // Every map in `maps` is localized on the same log, in order.
  void start(std::vector<PreviewMap> maps, const PreviewRequest& request);
  void cancel();
  [[nodiscard]] bool running() const { return running_; }

 Q_SIGNALS:
  void progress(int percent, const QString& stage);
  void particles(const QVector<QPointF>& world_points, double t_s);  // a sample of the set
  void finished(const std::vector<floorcue::editor::PreviewResult>& results);
  void failed(const QString& message);
  void cancelled();

 private:
  void deliver(uint64_t generation, std::vector<PreviewResult> results, QString error, bool was_cancelled);

  QThreadPool pool_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  std::shared_ptr<QTemporaryDir> scratch_;
  uint64_t generation_ = 0;
  bool running_ = false;
};

}  // namespace floorcue::editor

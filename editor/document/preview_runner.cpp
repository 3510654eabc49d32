#include "editor/document/preview_runner.hpp"

#include <algorithm>
#include <exception>
#include <utility>

#include <QTemporaryDir>

#include "core/eval/runner.hpp"
#include "core/sim/simulator.hpp"

namespace floorcue::editor {

namespace {

// Thrown from core's progress callbacks to stop a run.
struct Cancelled {};

// Overall progress: the simulation (when there is one) and then each map's run get equal parts.
struct Stages {
  int count = 1;
  [[nodiscard]] int percent(int stage, double fraction) const {
    return std::clamp(static_cast<int>(100.0 * (stage + std::clamp(fraction, 0.0, 1.0)) / count), 0, 100);
  }
};

EvaluationOptions options_for(const PreviewRequest& request, const PreviewMap& map,
                              const std::filesystem::path& dir) {
  EvaluationOptions o;
  o.methods = {request.method};
  o.runs = 1;
  if (!request.config.empty()) o.localizer = load_localizer_config(request.config);
  o.localizer.particles = request.particles;
  o.localizer.seed = request.seed;
  o.level = map.level;
  o.threads = 1;
  o.runs_dir = dir;
  o.visibility_file = map.visibility_file;
  o.particles_every_s = 0.5;
  return o;
}

}  // namespace

PreviewRunner::PreviewRunner(QObject* parent) : QObject(parent) { pool_.setMaxThreadCount(1); }

PreviewRunner::~PreviewRunner() {
  cancel();
  pool_.waitForDone();
}

void PreviewRunner::cancel() {
  if (cancel_) *cancel_ = true;
  if (!running_) return;
  // The worker stops at its next progress report (the simulator plans a long route before its
  // first one); the GUI need not wait for that: the run is over now and its result is dropped.
  running_ = false;
  ++generation_;
  emit cancelled();
}

void PreviewRunner::start(std::vector<PreviewMap> maps, const PreviewRequest& request) {
  cancel();  // an older run stops; its result is dropped
  const uint64_t generation = ++generation_;
  running_ = true;
  cancel_ = std::make_shared<std::atomic<bool>>(false);
  scratch_ = std::make_shared<QTemporaryDir>();
  auto stop = cancel_;
  auto scratch = scratch_;
  pool_.start([this, generation, maps = std::move(maps), request, stop, scratch] {
    std::vector<PreviewResult> results;
    QString error;
    bool was_cancelled = false;
    const auto check = [&stop] {
      if (*stop) throw Cancelled{};
    };
    try {
      const std::filesystem::path dir = scratch->path().toStdString();
      const Stages stages{static_cast<int>(maps.size()) + (request.log.empty() ? 1 : 0)};
      int stage = 0;
      std::filesystem::path log = request.log;
      if (log.empty()) {
        sim::SimulationConfig sc;
        sc.seed = request.simulate_seed;
        sc.duration_s = request.simulate_s;
        sc.level = maps.front().level;
        log = dir / "simulated.jsonl";
        emit progress(0, tr("Simulating %1 s of log\u2026").arg(request.simulate_s));
        sim::simulate_to_file(*maps.front().map, sc, log, [&](double f) {
          check();
          emit progress(stages.percent(0, f), tr("Simulating\u2026"));
        });
        ++stage;
      }
      for (const PreviewMap& m : maps) {
        check();
        EvaluationOptions o = options_for(request, m, dir / ("runs-" + std::to_string(stage)));
        emit progress(stages.percent(stage, 0), tr("Localizing on %1\u2026").arg(m.label));
        o.on_replay_progress = [&, stage](double f, double) {
          check();
          emit progress(stages.percent(stage, f), tr("Localizing on %1\u2026").arg(m.label));
        };
        o.on_particles = [&](double t_s, const ParticleSet& set) {
          check();
          const size_t step = std::max<size_t>(1, set.size() / kMaxShownParticles);
          QVector<QPointF> points;
          for (size_t i = 0; i < set.size(); i += step) points.append({set.x_m[i], set.y_m[i]});
          emit particles(points, t_s);
        };
        const std::filesystem::path map_path = m.path.empty() ? dir / "untitled.floorcue.json" : m.path;
        EvaluationResult r = run_evaluation(*m.map, map_path, {log}, o);
        PreviewResult out;
        out.label = m.label;
        out.metrics = r.results.front().metrics;
        out.estimate = std::move(r.results.front().estimate);
        out.truth = std::move(r.logs.front().truth.ground_truth);
        results.push_back(std::move(out));
        ++stage;
      }
    } catch (const Cancelled&) {
      was_cancelled = true;
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
    }
    QMetaObject::invokeMethod(
        this,
        [this, generation, r = std::move(results), error, was_cancelled]() mutable {
          deliver(generation, std::move(r), error, was_cancelled);
        },
        Qt::QueuedConnection);
  });
}

void PreviewRunner::deliver(uint64_t generation, std::vector<PreviewResult> results, QString error,
                            bool was_cancelled) {
  if (generation != generation_) return;  // cancelled, or a newer run was started
  running_ = false;
  if (was_cancelled) {
    emit cancelled();
  } else if (!error.isEmpty()) {
    emit failed(error);
  } else {
    emit finished(results);
  }
}

}  // namespace floorcue::editor

// How promptly the editor's Localization preview stops a run when it is cancelled (issue 29:
// a timed test of this failed under load; the behaviour is tested in tests/editor/test_preview).
// The GUI side is over at once (PreviewRunner::cancel() emits cancelled()); the worker thread
// stops at its next progress report. This program starts a long preview on maps/demo-office
// (400 s simulated, 20,000 particles, smcl), cancels it after a delay, and times until the
// worker has stopped (the runner's destructor waits for it), for several delays: while the
// route is simulated and while the localizer runs.
// Usage: preview_cancel_benchmark [--reps N]   Prints its figures; it is not a test.

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "core/map/native_format.hpp"
#include "editor/document/preview_runner.hpp"

namespace {

using floorcue::editor::PreviewMap;
using floorcue::editor::PreviewRequest;
using floorcue::editor::PreviewRunner;

struct Sample {
  double gui_ms;     // cancel() until cancelled() was emitted
  double worker_ms;  // cancel() until the worker thread stopped
};

Sample cancel_after(const PreviewMap& map, int delay_ms) {
  auto runner = std::make_unique<PreviewRunner>();
  PreviewRequest r;
  r.simulate_s = 400.0;
  r.particles = 20000;
  QElapsedTimer clock;
  double gui_ms = -1.0;
  QObject::connect(runner.get(), &PreviewRunner::cancelled,
                   [&] { gui_ms = static_cast<double>(clock.nsecsElapsed()) / 1e6; });
  runner->start({map}, r);
  QElapsedTimer wait;
  wait.start();
  while (wait.elapsed() < delay_ms) {
    QCoreApplication::processEvents();
    QThread::msleep(5);
  }
  clock.start();
  runner->cancel();
  runner.reset();  // cancels (already done) and waits for the worker
  return {gui_ms, static_cast<double>(clock.nsecsElapsed()) / 1e6};
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  int reps = 3;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--reps") == 0 && i + 1 < argc) {
      reps = std::max(1, std::atoi(argv[++i]));
    } else {
      std::fprintf(stderr, "usage: preview_cancel_benchmark [--reps N]\n");
      return 2;
    }
  }
  try {
    PreviewMap map;
    map.label = "demo-office";
    map.path = std::filesystem::path(FLOORCUE_SOURCE_DIR) / "maps/demo-office/demo-office.floorcue.json";
    map.map = std::make_shared<const floorcue::SemanticMap>(floorcue::load_semantic_map(map.path));
    // The cache beside the source map is not written: a run's visibility map goes to a scratch file.
    map.visibility_file = std::filesystem::temp_directory_path() / "preview_cancel_benchmark.visibility";
    std::printf("| cancelled after | GUI: cancelled() ms | worker stopped ms (median) | (min) | (max) |\n");
    std::printf("|---:|---:|---:|---:|---:|\n");
    for (const int delay_ms : {300, 1000, 3000}) {
      std::vector<double> worker;
      double gui = 0.0;
      for (int k = 0; k < reps; ++k) {
        const Sample s = cancel_after(map, delay_ms);
        worker.push_back(s.worker_ms);
        gui = std::max(gui, s.gui_ms);
      }
      std::sort(worker.begin(), worker.end());
      std::printf("| %d ms | %.2f | %.1f | %.1f | %.1f |\n", delay_ms, gui, worker[worker.size() / 2],
                  worker.front(), worker.back());
      std::fflush(stdout);
    }
    std::filesystem::remove(map.visibility_file);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "preview_cancel_benchmark: %s\n", e.what());
    return 2;
  }
}

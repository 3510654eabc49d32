#include "editor/document/debounced_jobs.hpp"

namespace floorcue::editor {

DebouncedJobs::DebouncedJobs(QObject* owner, int delay_ms, std::function<void()> run_now) : owner_(owner) {
  timer_.setSingleShot(true);
  timer_.setInterval(delay_ms);
  pool_.setMaxThreadCount(1);
  QObject::connect(&timer_, &QTimer::timeout, owner, std::move(run_now));
}

bool DebouncedJobs::begin() {
  if (running_) {
    rerun_ = true;
    return false;
  }
  running_ = true;
  rerun_ = false;
  return true;
}

}  // namespace floorcue::editor

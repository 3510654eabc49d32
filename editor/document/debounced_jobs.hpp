#pragma once

#include <cstdint>
#include <functional>
#include <utility>

#include <QMetaObject>
#include <QObject>
#include <QThreadPool>
#include <QTimer>

namespace floorcue::editor {

// The worker pattern LintRunner and VisibilityRunner share: edits restart a debounce timer; when
// it fires, the owner starts a job on a copy of the document in a one-thread pool, and the
// job's result comes back to the owner's (GUI) thread tagged with the generation (edit count)
// it was started at, so a result for an older state than the newest can be told and dropped.
// An edit that arrives while a job runs makes the owner run again as soon as that job is done.
class DebouncedJobs {
 public:
  // `owner` receives the results (queued to its thread); `run_now` is what the timer calls.
  DebouncedJobs(QObject* owner, int delay_ms, std::function<void()> run_now);
  ~DebouncedJobs() { wait(); }
  DebouncedJobs(const DebouncedJobs&) = delete;
  DebouncedJobs& operator=(const DebouncedJobs&) = delete;

  void set_delay_ms(int delay_ms) { timer_.setInterval(delay_ms); }
  // An edit: a newer generation, worked on after the delay.
  void schedule() {
    ++generation_;
    timer_.start();
  }
  // A newer generation without the delay (another document, level or file).
  void invalidate() { ++generation_; }
  void stop_timer() { timer_.stop(); }
  [[nodiscard]] uint64_t generation() const { return generation_; }
  [[nodiscard]] bool running() const { return running_; }
  // No job running and none scheduled.
  [[nodiscard]] bool idle() const { return !running_ && !timer_.isActive(); }

  // For the owner's run_now: false while a job runs (it runs again once that one is done),
  // true when a job may start now.
  [[nodiscard]] bool begin();
  // Runs `job()` in the pool, then `deliver(generation, result)` on the owner's thread.
  template <typename Job, typename Deliver>
  void start(Job job, Deliver deliver) {
    pool_.start([owner = owner_, generation = generation_, job, deliver]() mutable {
      auto result = job();
      QMetaObject::invokeMethod(
          owner,
          [generation, deliver, r = std::move(result)]() mutable { deliver(generation, std::move(r)); },
          Qt::QueuedConnection);
    });
  }
  // For the owner's deliver, first: the job is over.
  void finish() { running_ = false; }
  // For the owner's deliver, last: true when the state is newer than `generation` (the job's)
  // and needs a run now, because an edit came during the job and no timer is about to start one.
  [[nodiscard]] bool rerun_needed(uint64_t generation) const {
    return rerun_ || (generation != generation_ && !timer_.isActive());
  }
  // Waits for a running job (the owner's destructor).
  void wait() { pool_.waitForDone(); }

 private:
  QObject* owner_;
  QTimer timer_;
  QThreadPool pool_;  // one thread: jobs run one after the other
  uint64_t generation_ = 0;
  bool running_ = false;
  bool rerun_ = false;  // an edit arrived while a job was running
};

}  // namespace floorcue::editor

#include "core/localization/parallel_blocks.hpp"

namespace floorcue {

ParallelBlocks::ParallelBlocks(int threads) {
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { worker_loop(); });
}

ParallelBlocks::~ParallelBlocks() {
  {
    const std::lock_guard lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ParallelBlocks::work() {
  std::unique_lock lock(mutex_);
  while (next_ < blocks_) {
    const size_t b = next_++;
    lock.unlock();
    (*fn_)(b);
    lock.lock();
    if (++finished_ == blocks_) done_.notify_all();
  }
}

void ParallelBlocks::worker_loop() {
  size_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    work();
  }
}

void ParallelBlocks::run(size_t blocks, const std::function<void(size_t)>& fn) {
  if (blocks == 0) return;
  if (workers_.empty() || blocks == 1) {
    for (size_t b = 0; b < blocks; ++b) fn(b);
    return;
  }
  {
    const std::lock_guard lock(mutex_);
    fn_ = &fn;
    blocks_ = blocks;
    next_ = 0;
    finished_ = 0;
    ++generation_;
  }
  start_.notify_all();
  work();
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return finished_ == blocks_; });
  fn_ = nullptr;
}

}  // namespace floorcue

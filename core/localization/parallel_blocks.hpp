#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace floorcue {

// Particles are processed in fixed blocks of kParticleBlock: the block, not the thread, owns
// its random stream and its partial sums, so results are identical on any thread count.
inline constexpr size_t kParticleBlock = 1024;

[[nodiscard]] inline size_t block_count(size_t n) { return (n + kParticleBlock - 1) / kParticleBlock; }
[[nodiscard]] inline size_t block_begin(size_t block) { return block * kParticleBlock; }
[[nodiscard]] inline size_t block_end(size_t block, size_t n) { return std::min(n, (block + 1) * kParticleBlock); }

// A small fork-join pool: run(blocks, fn) calls fn(b) for every b in [0, blocks) on the
// calling thread and `threads - 1` workers, and returns when all calls are done. Blocks are
// handed out dynamically; fn must only touch data of its own block.
class ParallelBlocks {
 public:
  explicit ParallelBlocks(int threads = 1);
  ~ParallelBlocks();
  ParallelBlocks(const ParallelBlocks&) = delete;
  ParallelBlocks& operator=(const ParallelBlocks&) = delete;

  void run(size_t blocks, const std::function<void(size_t)>& fn);
  [[nodiscard]] int threads() const { return static_cast<int>(workers_.size()) + 1; }

 private:
  void work();
  void worker_loop();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable done_;
  const std::function<void(size_t)>* fn_ = nullptr;
  size_t blocks_ = 0;
  size_t next_ = 0;
  size_t finished_ = 0;
  size_t generation_ = 0;
  bool stop_ = false;
};

}  // namespace floorcue

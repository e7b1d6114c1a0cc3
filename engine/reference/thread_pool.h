#pragma once
// A fixed set of worker threads for the reference pipeline's phases (vertex shading, setup, tiles).
// run(fn) calls fn(worker) once on every worker, the calling thread being worker 0, and returns when all
// have finished: a phase barrier. Work inside fn is shared out by the caller (atomic counters), so which
// worker did a piece never changes a result.
//
// A barrier first spins briefly, then sleeps on a condition variable: a draw has three phases, and a frame
// of many small draws (a draw per object) would otherwise spend most of its time waking threads.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace rtr::ref {

class ThreadPool {
public:
  explicit ThreadPool(unsigned threads); // >= 1; threads - 1 are started
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  unsigned size() const { return static_cast<unsigned>(threads_.size()) + 1; }
  void run(const std::function<void(unsigned worker)>& fn);

private:
  void loop(unsigned worker);

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(unsigned)>* job_ = nullptr; // written before generation_ is bumped (release)
  std::atomic<uint64_t> generation_{0};
  std::atomic<unsigned> pending_{0};
  bool stop_ = false;
};

} // namespace rtr::ref

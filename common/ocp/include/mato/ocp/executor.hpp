#pragma once
// Where the solver evaluates independent work (the per-knot derivatives): the caller decides.
//
// mato libraries start no threads of their own. A solver takes an Executor by reference; the
// default SerialExecutor runs everything on the calling thread. A caller that wants both cores
// creates a ThreadPool (it owns the worker threads, for as long as it lives) and passes it in.
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace mato::ocp {

class Executor {
 public:
  virtual ~Executor() = default;
  // Number of tasks that may run at the same time (1 for serial).
  virtual int concurrency() const = 0;
  // Calls body(i) for every i in [0, n), possibly concurrently, and returns when all calls have
  // finished. If calls throw, the first exception is rethrown after every call has finished.
  // Not reentrant: body must not call parallel_for on the same executor.
  virtual void parallel_for(int n, const std::function<void(int)>& body) = 0;
};

class SerialExecutor final : public Executor {
 public:
  int concurrency() const override { return 1; }
  void parallel_for(int n, const std::function<void(int)>& body) override;
};

// A fixed set of threads: `threads - 1` workers plus the thread that calls parallel_for, each
// taking one contiguous block of the index range. threads = 1 is serial (no worker started).
class ThreadPool final : public Executor {
 public:
  explicit ThreadPool(int threads);
  ~ThreadPool() override;
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int concurrency() const override { return static_cast<int>(workers_.size()) + 1; }
  void parallel_for(int n, const std::function<void(int)>& body) override;

 private:
  void worker_loop(int worker);
  void run_block(int block, int blocks, int n, const std::function<void(int)>& body);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_;
  std::condition_variable done_;
  const std::function<void(int)>* body_ = nullptr;
  int n_ = 0;
  long generation_ = 0;
  int pending_ = 0;
  bool stopping_ = false;
  std::exception_ptr error_;
};

}  // namespace mato::ocp

#include "mato/ocp/executor.hpp"

#include "mato/core/error.hpp"

namespace mato::ocp {

void SerialExecutor::parallel_for(int n, const std::function<void(int)>& body) {
  for (int i = 0; i < n; ++i) body(i);
}

ThreadPool::ThreadPool(int threads) {
  ensure(threads >= 1, "ThreadPool: thread count must be >= 1, got {}", threads);
  workers_.reserve(static_cast<std::size_t>(threads - 1));
  for (int w = 0; w < threads - 1; ++w) workers_.emplace_back([this, w] { worker_loop(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::run_block(int block, int blocks, int n, const std::function<void(int)>& body) {
  const int begin = static_cast<int>(static_cast<long>(n) * block / blocks);
  const int end = static_cast<int>(static_cast<long>(n) * (block + 1) / blocks);
  try {
    for (int i = begin; i < end; ++i) body(i);
  } catch (...) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = std::current_exception();
  }
}

void ThreadPool::worker_loop(int worker) {
  long seen = 0;
  for (;;) {
    const std::function<void(int)>* body = nullptr;
    int n = 0;
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      body = body_;
      n = n_;
    }
    run_block(worker + 1, concurrency(), n, *body);
    {
      std::lock_guard lock(mutex_);
      if (--pending_ == 0) done_.notify_one();
    }
  }
}

void ThreadPool::parallel_for(int n, const std::function<void(int)>& body) {
  if (workers_.empty() || n <= 1) {
    for (int i = 0; i < n; ++i) body(i);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    body_ = &body;
    n_ = n;
    pending_ = static_cast<int>(workers_.size());
    error_ = nullptr;
    ++generation_;
  }
  start_.notify_all();
  run_block(0, concurrency(), n, body);
  std::exception_ptr error;
  {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return pending_ == 0; });
    body_ = nullptr;
    error = error_;
    error_ = nullptr;
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace mato::ocp

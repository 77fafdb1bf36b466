#include "dustflow/core/thread_pool.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace dustflow {

namespace {

std::atomic<std::size_t> g_threads_started{0};

/// The shared state of one runTasks call: the next task and the first failure.
struct TaskQueue {
  explicit TaskQueue(std::size_t n) : n_tasks(n) {}
  const std::size_t n_tasks;
  std::atomic<std::size_t> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;

  /// Keeps the first failure and stops every worker from taking another task.
  void fail(std::exception_ptr e) {
    std::lock_guard<std::mutex> lock(failure_mutex);
    if (!failure) failure = e;
    next = n_tasks;
  }

  void work(int k, const std::function<TaskFn(int)>& make_worker) {
    try {
      TaskFn task = make_worker(k);
      for (std::size_t i = next++; i < n_tasks; i = next++)
        if (!task(i)) return;
    } catch (...) {
      fail(std::current_exception());
    }
  }
};

}  // namespace

int workerCount(std::size_t n_tasks, int threads) {
  const std::size_t asked = static_cast<std::size_t>(std::max(threads, 1));
  return static_cast<int>(std::max<std::size_t>(1, std::min(asked, n_tasks)));
}

void runTasks(std::size_t n_tasks, int threads, const std::function<TaskFn(int)>& make_worker) {
  TaskQueue queue(n_tasks);
  const int n = workerCount(n_tasks, threads);
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(n - 1));
  bool refused = false;
  try {
    for (int k = 1; k < n; ++k) {
      pool.emplace_back([&queue, &make_worker, k] { queue.work(k, make_worker); });
      ++g_threads_started;
    }
  } catch (...) {  // a thread the system refused: the started ones stop, the caller hears why
    queue.fail(std::current_exception());
    refused = true;
  }
  if (!refused) queue.work(0, make_worker);
  for (auto& t : pool) t.join();
  if (queue.failure) std::rethrow_exception(queue.failure);
}

void parallelFor(std::size_t n, int threads, const std::function<void(std::size_t, int)>& body,
                 const LoopProgress& progress) {
  std::size_t done = 0;
  std::mutex mutex;
  runTasks(n, threads, [&](int worker) -> TaskFn {
    return [&, worker](std::size_t i) {
      body(i, worker);
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (progress) progress(done, n);
      return true;
    };
  });
}

std::size_t threadsStarted() { return g_threads_started.load(); }

}  // namespace dustflow

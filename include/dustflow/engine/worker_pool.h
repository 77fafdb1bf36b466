#pragma once
// Tasks 0..n-1 on `threads` workers, the calling thread being one of them (the ensemble's
// grains or KLU batches; docs/ensembles.md). Each worker builds its
// own state once (its CVODE solvers) and then takes the next task until none is left.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace dustflow {

/// `make_worker()` is called once per worker and returns a callable `bool(std::size_t task)`;
/// returning false ends that worker (cancellation). The first exception of any worker stops
/// the others from taking new tasks and is rethrown here after all have joined.
template <typename MakeWorker>
void runTasks(std::size_t n_tasks, int threads, MakeWorker make_worker) {
  std::atomic<std::size_t> next{0};
  std::mutex failure_mutex;
  std::exception_ptr failure;
  auto worker = [&] {
    try {
      auto task = make_worker();
      for (std::size_t i = next++; i < n_tasks; i = next++)
        if (!task(i)) return;
    } catch (...) {
      std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      next = n_tasks;  // stop the other workers
    }
  };
  const int n = static_cast<int>(std::max<std::size_t>(1, std::min<std::size_t>(std::max(threads, 1), n_tasks)));
  std::vector<std::thread> pool;
  for (int k = 1; k < n; ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace dustflow

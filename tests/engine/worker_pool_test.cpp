// runTasks: every task exactly once on any number of workers, per-worker state, cancellation
// and the first exception rethrown after the workers have joined.
#include "dustflow/engine/worker_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <stdexcept>
#include <vector>

namespace dustflow {
namespace {

TEST(WorkerPool, EveryTaskRunsOnceWithOneStatePerWorker) {
  for (int threads : {1, 2, 4}) {
    std::vector<std::atomic<int>> runs(1000);
    std::atomic<int> workers{0};
    runTasks(runs.size(), threads, [&] {
      ++workers;
      return [&, seen = std::make_shared<int>(0)](std::size_t i) {
        ++*seen;
        ++runs[i];
        return true;
      };
    });
    for (const auto& r : runs) EXPECT_EQ(r.load(), 1) << threads;
    EXPECT_EQ(workers.load(), threads);
  }
  int calls = 0;
  runTasks(0, 4, [&] { return [&](std::size_t) { ++calls; return true; }; });
  EXPECT_EQ(calls, 0);
}

TEST(WorkerPool, FalseStopsTheWorkerAndAnExceptionStopsAll) {
  std::atomic<int> done{0};
  runTasks(100, 1, [&] { return [&](std::size_t i) { ++done; return i < 9; }; });
  EXPECT_EQ(done.load(), 10);  // tasks 0..9, then cancelled
  // One worker: an exception in task 3 ends the run there and reaches the caller.
  std::atomic<int> ran{0};
  EXPECT_THROW(runTasks(100, 1,
                        [&] {
                          return [&](std::size_t i) {
                            if (i == 3) throw std::runtime_error("task 3");
                            ++ran;
                            return true;
                          };
                        }),
               std::runtime_error);
  EXPECT_EQ(ran.load(), 3);
  // Two workers: the exception still reaches the caller after both have joined.
  EXPECT_THROW(runTasks(1000, 2,
                        [&] {
                          return [&](std::size_t i) {
                            if (i == 500) throw std::runtime_error("task 500");
                            return true;
                          };
                        }),
               std::runtime_error);
}

}  // namespace
}  // namespace dustflow

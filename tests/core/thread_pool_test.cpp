// The thread pool (dustflow/core/thread_pool.h): every task exactly once on any number of
// workers, one state per worker, the calling thread as worker 0 (and the only one for one
// thread), cancellation, the first exception rethrown after the workers have joined, and the
// count of the threads it starts.
#include "dustflow/core/thread_pool.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace dustflow {
namespace {

TEST(ThreadPool, WorkerCountIsThreadsWithinOneAndTheTasks) {
  EXPECT_EQ(workerCount(100, 4), 4);
  EXPECT_EQ(workerCount(3, 8), 3);
  EXPECT_EQ(workerCount(0, 8), 1);
  EXPECT_EQ(workerCount(100, 0), 1);
  EXPECT_EQ(workerCount(100, -3), 1);
}

TEST(ThreadPool, EveryTaskRunsOnceWithOneStatePerWorker) {
  for (int threads : {1, 2, 3, 4, 7}) {
    for (std::size_t n : {std::size_t{1000}, std::size_t{5}}) {
      std::vector<std::atomic<int>> runs(n);
      std::mutex mutex;
      std::multiset<int> workers;
      const std::size_t before = threadsStarted();
      runTasks(n, threads, [&](int k) -> TaskFn {
        {
          std::lock_guard<std::mutex> lock(mutex);
          workers.insert(k);
        }
        return [&, seen = std::make_shared<int>(0)](std::size_t i) {
          ++*seen;
          ++runs[i];
          return true;
        };
      });
      for (const auto& r : runs) EXPECT_EQ(r.load(), 1) << threads << " threads, " << n;
      const int expected = workerCount(n, threads);
      EXPECT_EQ(static_cast<int>(workers.size()), expected) << threads << " threads, " << n;
      for (int k = 0; k < expected; ++k) EXPECT_EQ(workers.count(k), 1u) << "worker " << k;
      EXPECT_EQ(threadsStarted() - before, static_cast<std::size_t>(expected - 1));
    }
  }
  int calls = 0;
  runTasks(0, 4, [&](int) -> TaskFn { return [&](std::size_t) { ++calls; return true; }; });
  EXPECT_EQ(calls, 0);
}

TEST(ThreadPool, ParallelForRunsEveryIndexOnceAndReportsProgress) {
  for (int threads : {1, 2, 4}) {
    std::vector<std::atomic<int>> runs(777);
    std::vector<std::size_t> reported;
    parallelFor(runs.size(), threads, [&](std::size_t i, int) { ++runs[i]; },
                [&](std::size_t done, std::size_t total) {
                  EXPECT_EQ(total, runs.size());
                  reported.push_back(done);
                });
    for (const auto& r : runs) EXPECT_EQ(r.load(), 1) << threads;
    ASSERT_EQ(reported.size(), runs.size());
    for (std::size_t k = 0; k < reported.size(); ++k) EXPECT_EQ(reported[k], k + 1);
  }
}

TEST(ThreadPool, OneThreadRunsEveryTaskOnTheCallingThread) {
  const std::thread::id caller = std::this_thread::get_id();
  for (int threads : {1, 0}) {
    const std::size_t before = threadsStarted();
    std::atomic<int> elsewhere{0}, ran{0};
    parallelFor(200, threads, [&](std::size_t, int worker) {
      ++ran;
      if (std::this_thread::get_id() != caller || worker != 0) ++elsewhere;
    });
    EXPECT_EQ(ran.load(), 200);
    EXPECT_EQ(elsewhere.load(), 0);
    EXPECT_EQ(threadsStarted(), before);
  }
  // With more threads, worker 0 is still the calling thread.
  std::atomic<int> worker0_elsewhere{0};
  parallelFor(200, 3, [&](std::size_t, int worker) {
    if (worker == 0 && std::this_thread::get_id() != caller) ++worker0_elsewhere;
  });
  EXPECT_EQ(worker0_elsewhere.load(), 0);
}

TEST(ThreadPool, FalseStopsTheWorker) {
  std::atomic<int> done{0};
  runTasks(100, 1, [&](int) -> TaskFn { return [&](std::size_t i) { ++done; return i < 9; }; });
  EXPECT_EQ(done.load(), 10);  // tasks 0..9, then cancelled
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

TEST(ThreadPool, TheFirstExceptionStopsAllAndReachesTheCaller) {
  // One worker: task 3 throws first, so task 4's exception never happens.
  std::atomic<int> ran{0};
  EXPECT_EQ(messageOf([&] {
              runTasks(100, 1, [&](int) -> TaskFn {
                return [&](std::size_t i) {
                  if (i >= 3) throw std::runtime_error("task " + std::to_string(i));
                  ++ran;
                  return true;
                };
              });
            }),
            "task 3");
  EXPECT_EQ(ran.load(), 3);
  // Two workers: worker 0 throws at once; worker 1 throws only well after it, and the caller
  // gets worker 0's exception once both have joined.
  std::atomic<bool> first_thrown{false};
  std::atomic<int> after{0};
  EXPECT_EQ(messageOf([&] {
              parallelFor(1000, 2, [&](std::size_t, int worker) {
                if (worker == 0) {
                  first_thrown = true;
                  throw std::runtime_error("first");
                }
                const auto limit = std::chrono::steady_clock::now() + std::chrono::seconds(5);
                while (!first_thrown && std::chrono::steady_clock::now() < limit)
                  std::this_thread::yield();
                std::this_thread::sleep_for(std::chrono::milliseconds(200));
                ++after;
                throw std::runtime_error("later");
              });
            }),
            "first");
  EXPECT_LE(after.load(), 1);  // worker 1 takes no task after its own exception
  // An exception while a worker builds its state stops the run as well.
  EXPECT_EQ(messageOf([&] {
              runTasks(10, 2, [&](int k) -> TaskFn {
                if (k == 1) throw std::runtime_error("worker 1 state");
                return [](std::size_t) {
                  std::this_thread::sleep_for(std::chrono::milliseconds(1));
                  return true;
                };
              });
            }),
            "worker 1 state");
}

}  // namespace
}  // namespace dustflow

#pragma once
// The one way dustflow runs work on threads (docs/architecture.md "Threads"): the engine's
// grains and KLU batches, every parallel loop of the radiative transfer and the Herbig Ae τ
// grid. Tasks 0..n-1 go to `threads` workers, the calling thread being worker 0 and workers
// 1..threads-1 threads started here (never more workers than tasks). Tasks are handed out in
// increasing order from one shared counter (dynamic scheduling), so a task must compute the same
// numbers whichever worker runs it. With threads = 1 everything runs on the calling thread and no
// thread is started.
#include <cstddef>
#include <functional>

namespace dustflow {

/// A worker's task body: true to take the next task, false to stop this worker (cancellation).
using TaskFn = std::function<bool(std::size_t task)>;

/// Progress of a parallel loop: done out of total tasks.
using LoopProgress = std::function<void(std::size_t done, std::size_t total)>;

/// The workers of `threads` for n_tasks tasks: threads within [1, n_tasks], 1 when n_tasks is 0.
int workerCount(std::size_t n_tasks, int threads);

/// Runs tasks 0..n_tasks-1 on workerCount(n_tasks, threads) workers. `make_worker(k)` is called
/// once per worker k, on that worker's thread, and returns the worker's TaskFn (which may own the
/// worker's state, e.g. its solvers). The first exception of any worker (from make_worker or a
/// task) stops the others from taking new tasks and is rethrown here after all have joined.
void runTasks(std::size_t n_tasks, int threads, const std::function<TaskFn(int worker)>& make_worker);

/// body(i, worker) for every i in [0, n) on workerCount(n, threads) workers (runTasks), with
/// `progress(done, n)` after each task, one call at a time.
void parallelFor(std::size_t n, int threads, const std::function<void(std::size_t, int)>& body,
                 const LoopProgress& progress = {});

/// The threads runTasks has started in this process so far (the tests count a build's threads).
std::size_t threadsStarted();

}  // namespace dustflow

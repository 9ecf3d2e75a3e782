#pragma once
/// Where the simulations of a batch run. An Executor runs the tasks task(0), ..., task(n-1) of a
/// batch, each exactly once, in any order and on any threads, and returns when all have
/// returned. Callers place each task's result by its index, so what they compute does not depend
/// on the executor or its thread count. In process: MakeThreadExecutor (TBB) or
/// MakeSerialExecutor; a distributed executor (MPI ranks running the same batch) implements the
/// same interface.
#include <cstddef>
#include <functional>
#include <memory>

namespace touchdown::eval {

class Executor {
 public:
  virtual ~Executor() = default;
  /// Runs task(i) for every i in [0, n) once; returns when all have returned. Tasks must not
  /// throw (the batch functions catch what a simulation throws and make it a result).
  virtual void Run(std::size_t n, const std::function<void(std::size_t)>& task) = 0;
  /// How many tasks may run at the same time (>= 1).
  virtual int concurrency() const = 0;
};

/// `threads` worker threads on TBB (0 = all hardware threads; more than the cores is allowed),
/// one task per chunk. While the executor lives it holds a tbb::global_control that caps TBB's
/// parallelism at `threads` and a task arena of that size.
std::unique_ptr<Executor> MakeThreadExecutor(int threads);

/// Every task on the calling thread, in index order.
std::unique_ptr<Executor> MakeSerialExecutor();

}  // namespace touchdown::eval

#pragma once
/// Where the simulations of a batch run. An Executor computes the results task(0), ...,
/// task(n-1) of a batch, each exactly once, in any order, on any threads (or processes), and
/// hands each to deliver(i, result) in the calling process; it returns when all are delivered.
/// Callers place each result by its index, so what they compute does not depend on the executor
/// or its thread count. In process: MakeThreadExecutor (TBB) or MakeSerialExecutor. A
/// distributed executor implements the same interface: every MPI rank builds the same batch
/// (the same Evaluations and Items: plain data), computes the indices it is given and sends the
/// Results (plain data) back to be delivered.
#include <cstddef>
#include <functional>
#include <memory>

#include "touchdown/eval/result.h"

namespace touchdown::eval {

class Executor {
 public:
  virtual ~Executor() = default;
  /// Computes task(i) for every i in [0, n) once and calls deliver(i, result) for it; returns
  /// when every result is delivered. deliver may be called from several threads at once (the
  /// batch functions lock). Tasks must not throw (the batch functions catch what a simulation
  /// throws and make it a result).
  virtual void Run(std::size_t n, const std::function<Result(std::size_t)>& task,
                   const std::function<void(std::size_t, Result)>& deliver) = 0;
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

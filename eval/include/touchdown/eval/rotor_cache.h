#pragma once
/// Assembly on shared rotors: the rotor structures (FE matrices, free-free modes, reduced basis)
/// built so far, reused for every problem that fits one (sim::RotorFits). A model assembled on a
/// reused rotor is bitwise the one sim::AssembleModel(spec) builds.
#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include "touchdown/sim/model.h"

namespace touchdown::eval {

class RotorCache {
 public:
  /// Keeps at most `capacity` rotors (>= 1); the oldest is dropped for a new one.
  explicit RotorCache(std::size_t capacity = 8) : capacity_(capacity < 1 ? 1 : capacity) {}
  /// sim::AssembleModel(spec) on a kept rotor that fits `spec`, else on a new rotor, which is then
  /// kept. Thread-safe. Throws what AssembleModel throws (InputError).
  std::shared_ptr<const sim::Model> Assemble(const sim::ProblemSpec& spec);
  std::size_t size() const;  ///< rotors kept

 private:
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::vector<std::shared_ptr<const sim::Rotor>> rotors_;
};

}  // namespace touchdown::eval

// Shared rotors (rotor_cache.h).
#include "touchdown/eval/rotor_cache.h"

namespace touchdown::eval {

std::shared_ptr<const sim::Model> RotorCache::Assemble(const sim::ProblemSpec& spec) {
  std::shared_ptr<const sim::Rotor> rotor;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& r : rotors_)
      if (sim::RotorFits(*r, spec)) rotor = r;
  }
  if (rotor) return sim::AssembleModel(spec, rotor);
  // A new structure: the plain assembly (its messages for a rotor that cannot be built), whose
  // rotor is kept for the next problems.
  std::shared_ptr<const sim::Model> model = sim::AssembleModel(spec);
  std::lock_guard<std::mutex> lock(mutex_);
  if (rotors_.size() >= capacity_) rotors_.erase(rotors_.begin());
  rotors_.push_back(model->structure);
  return model;
}

std::size_t RotorCache::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rotors_.size();
}

}  // namespace touchdown::eval

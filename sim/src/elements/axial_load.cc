#include "axial_load.h"

#include <algorithm>

namespace touchdown::sim {

void AxialLoad::Build(const Model& model, ElementBuilder&, std::vector<AxialLoad>& out) {
  AxialLoad a;
  a.spec_ = &model.spec.loads;
  a.mass_ = model.rotor.mass;
  a.gravity_z_ = model.spec.loads.gravity[2];
  out.push_back(a);
}

double AxialLoad::Force(double t) const {
  const auto& table = spec_->axial_force_table;
  if (table.empty()) return spec_->axial_force;
  if (t <= table.front()[0]) return table.front()[1];
  if (t >= table.back()[0]) return table.back()[1];
  auto it = std::upper_bound(table.begin(), table.end(), t,
                             [](double v, const std::array<double, 2>& e) { return v < e[0]; });
  const auto& b = *it;
  const auto& a = *(it - 1);
  return a[1] + (b[1] - a[1]) * (t - a[0]) / (b[0] - a[0]);
}

}  // namespace touchdown::sim

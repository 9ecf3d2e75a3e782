#include "unbalance.h"

#include <numbers>

namespace touchdown::sim {

void Unbalance::Build(const Model& model, ElementBuilder&, std::vector<Unbalance>& out) {
  for (const UnbalanceSpec& u : model.spec.loads.unbalance) {
    Unbalance e;
    e.amount = u.amount;
    e.phase = u.phase_deg * std::numbers::pi / 180;
    e.port.node = model.Find(u.name)->node;
    e.port.dofs = 2;
    out.push_back(e);
  }
}

}  // namespace touchdown::sim

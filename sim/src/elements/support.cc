#include "support.h"

namespace touchdown::sim {

void Support::Build(const Model& model, ElementBuilder&, std::vector<Support>& out) {
  for (const SupportSpec& s : model.spec.supports) {
    Support e;
    e.spec = &s;
    e.port.node = model.Find(s.name)->node;
    e.port.dofs = 2;
    e.rows = model.reduced.NodeRows(e.port.node).topRows(2);
    out.push_back(e);
  }
}

void Support::AddStaticStiffness(Eigen::MatrixXd& kr) const {
  Eigen::Matrix2d ks;
  ks << spec->kxx, spec->kxy, spec->kyx, spec->kyy;
  kr += rows.transpose() * ks * rows;
}

}  // namespace touchdown::sim

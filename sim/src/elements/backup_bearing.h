#pragma once
// Private to touchdown_sim: a radial backup bearing (backup_bearings[]), sliding or rolling, on
// the x, y of its node, by the contact law of bb_contact.h. States (problem order): with a
// housing, its displacement and rate hx, hy, hx', hy' (m, m/s; 4); for a rolling BB, the inner
// race speed (rad/s; 1). One contact element, one friction account. Powers: friction and
// contact damping while in contact, housing damping and race drag to p_other. Stored energy:
// contact spring, housing spring and mass, race inertia. Channels <name>.x, .y (m, relative to
// the housing), .force (N), .inner_race_speed (rad/s, rolling only).
#include <vector>

#include "element.h"
#include "touchdown/sim/bb_contact.h"

namespace touchdown::sim {

class BackupBearing {
 public:
  static constexpr double kRaceDragSpeed = 1.0;  // rad/s: regularisation of the race drag torque

  static void Build(const Model& model, ElementBuilder& b, std::vector<BackupBearing>& out);
  void Evaluate(const RhsFrame& f, RhsSums& s, DropOutputs* out) const;
  void AddStoredEnergy(const EnergyFrame& f, double& e) const;
  void ContactGaps(const EnergyFrame& f, double* gap, double* gap_rate) const;
  void ChannelInfos(std::vector<ChannelInfo>& c) const;
  void ChannelValues(const ChannelFrame& f, double*& v) const;
  void ExcludeFromFeedback(bool dropped, std::vector<bool>& excluded) const;
  void AbsoluteTolerances(double atol, double* a) const;
  const std::string& name() const { return spec->name; }
  int contact_count() const { return 1; }

  const BackupBearingSpec* spec = nullptr;
  Eigen::Matrix<double, 2, Eigen::Dynamic> rows;  // basis rows x, y of its node (2 x n)
  int index = 0;                                  // among the BBs (DropOutputs::bb)
  int contact = 0;                                // its contact element
  int housing_state = -1;                         // hx, hy, hx', hy'; -1 without a housing
  int race_state = -1;                            // inner race speed; -1 for a sliding BB
  int friction_state = -1;
  Port port;
};

}  // namespace touchdown::sim

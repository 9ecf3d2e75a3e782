// problems/vertical_flywheel.yaml: the ABB (lower face of a combined axial-radial backup
// bearing, 3 pads) carries the weight of a vertical rotor after the drop.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "touchdown/core/csv_reader.h"
#include "touchdown/sim/problem_loader.h"
#include "touchdown/sim/simulator.h"
#include "touchdown/sim/timeseries_writer.h"
#include "util/test_util.h"

namespace touchdown::sim {
namespace {

// The flywheel at rest after the drop (no spin, no unbalance, F_ax = -1000 N toward the ABB,
// 0.9 s) with `extra` overrides: the model and the last sample of its time series.
struct RestState {
  std::shared_ptr<const Model> model;
  std::vector<double> last;  ///< last row of timeseries.csv
  CsvReader csv;
  double at(const char* channel) const { return last[csv.ColumnIndex(channel)]; }
};

RestState RunAtRest(const std::string& name, const std::vector<std::string>& extra = {}) {
  const std::string dir = ::testing::TempDir() + "/" + name;
  std::vector<Override> o = {ParseOverride("speed_rpm=0"), ParseOverride("loads.axial_force=-1000"),
                             ParseOverride("loads.unbalance={}"),
                             ParseOverride("simulation.duration=0.9")};
  for (const std::string& e : extra) o.push_back(ParseOverride(e));
  auto model =
      AssembleModel(LoadProblem(testing::SourcePath("problems/vertical_flywheel.yaml"), o));
  CsvSampleSink sink(dir);
  const SimulationSummary s = Simulate(*model, {}, &sink);
  EXPECT_TRUE(s.IsSuccess()) << s.message;
  CsvReader csv(dir + "/timeseries.csv");
  std::vector<double> last = csv.rows().back();
  return {std::move(model), std::move(last), std::move(csv)};
}

TEST(VerticalMachine, AbbCarriesWeightPlusProcessForceSharedByPads) {
  // No spin, every AMB failed: the rotor chatters on the pads until ~0.25 s, then the ABB
  // axial mode (zeta ~ 0.02, 180 Hz, decay 22 1/s, measured) settles; by 0.9 s the residual is
  // < 0.01 N. At rest F_N = m g - F_ax (F_ax along +z, here -1000 N toward the ABB) and each of
  // the 3 untilted pads carries a third. Tolerance 1e-4.
  const RestState r = RunAtRest("td_vertical");
  const double load = r.model->rotor.mass * 9.81 + 1000;
  EXPECT_TRUE(testing::IsNear(r.at("ABB.force"), load, 1e-4));
  for (const char* pad : {"ABB.pad1.force", "ABB.pad2.force", "ABB.pad3.force"})
    EXPECT_TRUE(testing::IsNear(r.at(pad), load / 3, 1e-4)) << pad;
  // Resting on the lower face: Z_r = -z = airgap + F_N / K.
  EXPECT_TRUE(testing::IsNear(r.at("ABB.z"), 0.25e-3 + load / 3e8, 1e-4));
}

TEST(VerticalMachine, DistributedRingAbbCarriesWeightPlusProcessForce) {
  // The same rest state with the ABB as a distributed ring: seated all round and untilted, its
  // force is K (Z_r - R_ag) = m g - F_ax, so Z_r = R_ag + F_N / K (tolerance 1e-4 as above).
  const RestState r = RunAtRest(
      "td_vertical_ring",
      {"axial_backup_bearings.ABB.pads=0", "axial_backup_bearings.ABB.ring_model=distributed"});
  const double load = r.model->rotor.mass * 9.81 + 1000;
  EXPECT_TRUE(testing::IsNear(r.at("ABB.force"), load, 1e-4));
  EXPECT_TRUE(testing::IsNear(r.at("ABB.z"), 0.25e-3 + load / 3e8, 1e-4));
  // Seated all round: R tilt < Z_r - R_ag.
  EXPECT_LT(0.06 * r.at("ABB.tilt"), load / 3e8);
}

TEST(VerticalMachine, SpinningDropStopsOnAbbFriction) {
  // From 15000 rpm the pads' braking torque mu F_N R dominates the spin-down.
  const auto model =
      AssembleModel(LoadProblem(testing::SourcePath("problems/vertical_flywheel.yaml")));
  const SimulationSummary s = Simulate(*model);
  ASSERT_TRUE(s.IsSuccess()) << s.message;
  EXPECT_TRUE(s.first_contact_time.at("ABB").has_value());
  EXPECT_LT(s.speed_final, 15000 * M_PI / 30);
  EXPECT_GT(s.energy_friction, 0.0);
}

}  // namespace
}  // namespace touchdown::sim

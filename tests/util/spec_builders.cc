#include "util/spec_builders.h"

#include <numbers>

namespace touchdown::testing {

sim::MaterialSpec Steel() { return {211e9, 81.2e9, 7810}; }

sim::ProblemSpec UniformShaft(double length, double od, int elements,
                              const sim::MaterialSpec& material, double id) {
  sim::ProblemSpec p;
  p.name = "uniform";
  p.rotor.material = material;
  sim::ShaftSectionSpec s;
  s.length = length;
  s.od = od;
  s.id = id;
  s.elements = elements;
  s.material = material;
  p.rotor.shaft.push_back(s);
  p.drop.fail_all = false;
  return p;
}

void AddSupport(sim::ProblemSpec* p, const std::string& name, double at, double k, double c) {
  sim::SupportSpec s;
  s.name = name;
  s.at = at;
  s.kxx = s.kyy = k;
  s.cxx = s.cyy = c;
  p->supports.push_back(s);
}

void AddDisk(sim::ProblemSpec* p, const std::string& name, double at, double mass, double Ip,
             double Id) {
  sim::DiskSpec d;
  d.name = name;
  d.at = at;
  d.mass = mass;
  d.Ip = Ip;
  d.Id = Id;
  p->rotor.disks.push_back(d);
}

namespace {
void AddSteelDisk(sim::ProblemSpec* p, const std::string& name, double at, double od) {
  const double id = 0.05, w = 0.07, rho = 7810;
  const double m = rho * std::numbers::pi / 4 * (od * od - id * id) * w;
  AddDisk(p, name, at, m, m / 8 * (od * od + id * id),
          m / 16 * (od * od + id * id) + m * w * w / 12);
}
}  // namespace

sim::ProblemSpec FriswellTwoDisk(int elements) {
  sim::ProblemSpec p = UniformShaft(1.5, 0.05, elements);
  AddSteelDisk(&p, "D1", 0.5, 0.28);
  AddSteelDisk(&p, "D2", 1.0, 0.35);
  AddSupport(&p, "S1", 0.0, 1e6);
  AddSupport(&p, "S2", 1.5, 1e6);
  return p;
}

}  // namespace touchdown::testing

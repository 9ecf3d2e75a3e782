#include "common.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace touchdown::cli {

sim::ProblemSpec LoadSpec(const CommonOptions& options) {
  std::vector<sim::Override> overrides;
  for (const std::string& s : options.sets) overrides.push_back(sim::ParseOverride(s));
  return sim::LoadProblem(options.problem, overrides);
}

std::shared_ptr<const sim::Model> LoadModel(const CommonOptions& options) {
  return sim::AssembleModel(LoadSpec(options));
}

namespace {

// Geometry and type details of one component, looked up in the spec by name.
void AddComponentDetails(const sim::ProblemSpec& spec, const sim::Attachment& a,
                         nlohmann::json* c) {
  if (a.kind == "disk") {
    for (const sim::DiskSpec& d : spec.rotor.disks)
      if (d.name == a.name) {
        (*c)["mass"] = d.mass;
        (*c)["Ip"] = d.Ip;
        (*c)["Id"] = d.Id;
      }
  } else if (a.kind == "bb") {
    for (const sim::BackupBearingSpec& b : spec.backup_bearings)
      if (b.name == a.name) {
        (*c)["bb_type"] = b.type == sim::BackupBearingSpec::Type::kRolling ? "rolling" : "sliding";
        (*c)["clearance"] = b.clearance;
        (*c)["journal_radius"] = b.journal_radius;
      }
  } else if (a.kind == "abb") {
    for (const sim::AxialBackupBearingSpec& b : spec.axial_backup_bearings)
      if (b.name == a.name) {
        (*c)["radius"] = b.radius;
        (*c)["airgap"] = b.airgap;
        (*c)["side"] = b.side == sim::AxialBackupBearingSpec::Side::kPlus    ? "+z"
                       : b.side == sim::AxialBackupBearingSpec::Side::kMinus ? "-z"
                                                                             : "both";
        (*c)["pads"] = b.pads;
        if (b.pads == 0)
          (*c)["ring_model"] = b.ring_model == sim::AxialBackupBearingSpec::RingModel::kDistributed
                                   ? "distributed"
                                   : "seed";
      }
  }
}

}  // namespace

nlohmann::json InfoJson(const sim::Model& m) {
  nlohmann::json j;
  j["name"] = m.spec.name;
  j["nodes"] = m.n_nodes;
  j["elements"] = m.n_elements;
  j["dofs"] = m.n_dof;
  j["length"] = m.rotor.length;
  j["mass"] = m.rotor.mass;
  j["Ip"] = m.rotor.Ip;
  j["Id_cg"] = m.rotor.Id_cg;
  j["cg"] = m.rotor.cg;
  j["reduced_modes"] = m.reduced_modes;
  j["reduced_dofs"] = m.reduced_dofs;
  j["bending_plane_split"] = m.reduced.plane_a > 0;  // docs/physics.md section 4
  j["speed_rpm"] = m.spec.speed_rpm;
  nlohmann::json comps = nlohmann::json::object();
  for (const sim::Attachment& a : m.attachments) {
    nlohmann::json c = {{"type", a.kind}, {"at", a.at}, {"node", a.node}};
    AddComponentDetails(m.spec, a, &c);
    comps[a.name] = c;
  }
  j["components"] = comps;
  return j;
}

nlohmann::json ModelJson(const sim::Model& m) {
  nlohmann::json j = InfoJson(m);
  j["node_z"] = m.node_z;
  nlohmann::json shaft = nlohmann::json::array();
  size_t node = 0;
  for (const sim::ShaftSectionSpec& s : m.spec.rotor.shaft)
    for (int e = 0; e < s.elements && node + 1 < m.node_z.size(); ++e, ++node)
      shaft.push_back(
          {{"z0", m.node_z[node]}, {"z1", m.node_z[node + 1]}, {"od", s.od}, {"id", s.id}});
  j["shaft"] = shaft;
  return j;
}

void WriteTextFile(const std::string& dir, const std::string& name, const std::string& text) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = (std::filesystem::path(dir) / name).string();
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path);
}

void WriteJsonFile(const std::string& dir, const std::string& name, const nlohmann::json& j) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = (std::filesystem::path(dir) / name).string();
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace touchdown::cli

// WriteProblemYaml: a ProblemSpec as problem-format YAML that reloads to an equal spec.
// The scalar keys come from the schema registry (problem_schema_registry.h); the few keys whose
// YAML form is not one scalar (reduction: full, damping forms, gravity, the axial force table,
// drop.fail, metrics.bearings) are written here.
#include <yaml-cpp/yaml.h>

#include <cstdio>

#include "format/problem_schema_registry.h"
#include "touchdown/sim/problem_schema.h"

namespace touchdown::sim {

namespace {

/// A YAML double-quoted scalar (the problem name may be any text).
std::string DoubleQuoted(const std::string& s) {
  std::string out = "\"";
  for (const unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\x%02x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

/// Splits a relative key "contact.stiffness" / "gravity[1]" into map keys (indices dropped:
/// sequences are written whole by the caller).
std::vector<std::string> KeyParts(const std::string& key) {
  std::vector<std::string> parts;
  std::size_t pos = 0;
  while (pos <= key.size()) {
    const std::size_t dot = key.find('.', pos);
    parts.push_back(key.substr(pos, dot == std::string::npos ? std::string::npos : dot - pos));
    if (dot == std::string::npos) break;
    pos = dot + 1;
  }
  return parts;
}

/// The child map `key` of `map`, created (in insertion order) when absent.
YAML::Node Child(YAML::Node map, const std::string& key) {
  if (!map[key]) map[key] = YAML::Node(YAML::NodeType::Map);
  return map[key];
}

YAML::Node Scalar(const std::string& text) { return YAML::Node(text); }

YAML::Node FlowSequence(const std::vector<std::string>& items) {
  YAML::Node seq(YAML::NodeType::Sequence);
  for (const auto& item : items) seq.push_back(Scalar(item));
  seq.SetStyle(YAML::EmitterStyle::Flow);
  return seq;
}

/// Writes the active scalar keys of item i of group g into `target` (a map).
void PutFields(const schema::Group& g, const ProblemSpec& spec, std::size_t i, YAML::Node target) {
  const void* object = g.item(const_cast<ProblemSpec&>(spec), i);
  for (const auto& f : g.fields) {
    if (!f.IsActive(object) || f.info.type == FieldType::kText) continue;
    if (f.key.find('[') != std::string::npos) continue;  // sequences: written by the caller
    const std::vector<std::string> parts = KeyParts(f.key);
    // yaml-cpp: `a = b` on a Node that refers to a tree node overwrites that node; reset()
    // rebinds the handle.
    YAML::Node node;
    node.reset(target);
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) node.reset(Child(node, parts[k]));
    node[parts.back()] = Scalar(f.get_text(object));
  }
}

const schema::Group& GroupOf(const std::string& prefix) {
  for (const auto& g : schema::Groups())
    if (g.prefix == prefix) return g;
  TD_CHECK(false, "no schema group " + prefix);
  return schema::Groups().front();
}

void PutComponents(const std::string& prefix, const ProblemSpec& spec, YAML::Node parent,
                   const std::string& key) {
  const schema::Group& g = GroupOf(prefix);
  const std::size_t n = g.count(spec);
  if (n == 0) return;
  YAML::Node map = Child(parent, key);
  for (std::size_t i = 0; i < n; ++i) {
    YAML::Node item(YAML::NodeType::Map);
    PutFields(g, spec, i, item);
    map[g.name(spec, i)] = item;
  }
}

YAML::Node Rotor(const ProblemSpec& spec) {
  const RotorSpec& rotor = spec.rotor;
  YAML::Node node(YAML::NodeType::Map);
  // material, damping, reduction and shear_factor in registry order, then shaft and disks.
  PutFields(GroupOf("rotor"), spec, 0, node);
  node["material"].SetStyle(YAML::EmitterStyle::Flow);
  if (rotor.reduction.kind == ReductionSpec::Kind::kFull) node["reduction"] = Scalar("full");

  const schema::Group& shaft = GroupOf("rotor.shaft");
  YAML::Node sections(YAML::NodeType::Sequence);
  for (std::size_t i = 0; i < rotor.shaft.size(); ++i) {
    YAML::Node s(YAML::NodeType::Map);
    PutFields(shaft, spec, i, s);
    if (rotor.shaft[i].material == rotor.material) s.remove("material");
    s.SetStyle(YAML::EmitterStyle::Flow);
    sections.push_back(s);
  }
  node["shaft"] = sections;
  PutComponents("rotor.disks", spec, node, "disks");
  for (auto it = node["disks"].begin(); node["disks"] && it != node["disks"].end(); ++it)
    it->second.SetStyle(YAML::EmitterStyle::Flow);

  return node;
}

YAML::Node Loads(const ProblemSpec& spec) {
  const LoadsSpec& loads = spec.loads;
  YAML::Node node(YAML::NodeType::Map);
  node["gravity"] = FlowSequence({FormatNumber(loads.gravity[0]), FormatNumber(loads.gravity[1]),
                                  FormatNumber(loads.gravity[2])});
  if (loads.axial_force_table.empty()) {
    node["axial_force"] = Scalar(FormatNumber(loads.axial_force));
  } else {
    YAML::Node rows(YAML::NodeType::Sequence);
    for (const auto& row : loads.axial_force_table)
      rows.push_back(FlowSequence({FormatNumber(row[0]), FormatNumber(row[1])}));
    rows.SetStyle(YAML::EmitterStyle::Flow);
    node["axial_force"]["table"] = rows;
  }
  PutComponents("loads.unbalance", spec, node, "unbalance");
  return node;
}

}  // namespace

std::string WriteProblemYaml(const ProblemSpec& spec) {
  YAML::Node root(YAML::NodeType::Map);
  root["rotor"] = Rotor(spec);
  PutComponents("supports", spec, root, "supports");
  PutComponents("magnetic_bearings", spec, root, "magnetic_bearings");
  PutComponents("backup_bearings", spec, root, "backup_bearings");
  PutComponents("axial_backup_bearings", spec, root, "axial_backup_bearings");
  root["loads"] = Loads(spec);
  root["speed_rpm"] = Scalar(FormatNumber(spec.speed_rpm));

  YAML::Node drop(YAML::NodeType::Map);
  PutFields(GroupOf("drop"), spec, 0, drop);
  if (spec.drop.fail_all) {
    drop["fail"] = Scalar("all");
  } else {
    drop["fail"] = FlowSequence(spec.drop.fail);
  }
  root["drop"] = drop;

  YAML::Node simulation(YAML::NodeType::Map);
  PutFields(GroupOf("simulation"), spec, 0, simulation);
  if (spec.simulation.until_stop) simulation["duration"] = Scalar("until_stop");
  root["simulation"] = simulation;

  YAML::Node metrics(YAML::NodeType::Map);
  PutFields(GroupOf("metrics"), spec, 0, metrics);
  if (!spec.metrics.bearings.empty()) metrics["bearings"] = FlowSequence(spec.metrics.bearings);
  root["metrics"] = metrics;

  YAML::Emitter out;
  out.SetIndent(2);
  out << root;
  return "name: " + DoubleQuoted(spec.name) + "\n" + out.c_str() + "\n";
}

}  // namespace touchdown::sim

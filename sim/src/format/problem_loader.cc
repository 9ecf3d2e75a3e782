// Strict YAML problem loader: problems/*.yaml (docs/problem-format.md) -> ProblemSpec.
// Every reader first declares the keys its map may hold and rejects the others (so a typo is
// reported as "unknown key, did you mean" before any "missing key"), then reads typed, checked
// values. Units are SI; see docs/problem-format.md for every key.
#include "touchdown/sim/problem_loader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>

#include "format/problem_schema_registry.h"
#include "format/problem_validator.h"
#include "touchdown/core/message_text.h"
#include "touchdown/core/yaml_reader.h"
#include "touchdown/sim/problem_schema.h"

namespace touchdown::sim {

namespace {

constexpr long kMaxElementsPerSection = kMaxRotorElements;  // the whole rotor's cap, too
constexpr long kMaxModes = 100000;
constexpr long kMaxPads = 1000;
constexpr long kMaxRingPoints = 1000;  // Gauss-Legendre points of a distributed ring

/// Input errors collected where reading can go on (another component, another section), so
/// one run reports them all.
class ErrorList {
 public:
  /// Runs `read`; an InputError is recorded and false returned.
  template <class F>
  bool Try(F&& read) {
    try {
      read();
      return true;
    } catch (const InputError& e) {
      // A message may already list several errors (all unknown keys of a map): one per line,
      // the count line dropped (it is recounted).
      const std::string text = e.what();
      std::size_t start = 0;
      while (start <= text.size()) {
        const std::size_t end = std::min(text.find('\n', start), text.size());
        const std::string line = text.substr(start, end - start);
        const bool count = !line.empty() && std::isdigit(static_cast<unsigned char>(line[0])) &&
                           line.find(" errors") != std::string::npos;
        if (!line.empty() && !count) messages_.push_back(line);
        start = end + 1;
      }
      return false;
    }
  }
  void Add(const std::string& message) { messages_.push_back(message); }
  bool empty() const { return messages_.empty(); }
  /// Throws the one error, or all of them in one InputError (one per line, first first).
  void ThrowIfAny() const {
    if (messages_.size() == 1) throw InputError(messages_.front());
    if (!messages_.empty()) throw InputError(JoinErrors(messages_));
  }

 private:
  std::vector<std::string> messages_;
};

/// A choice key read through the schema's enum name table.
template <class E>
E ReadChoice(const YamlValue& value) {
  E result{};
  const bool ok = FromName(value.AsChoice(NameList<E>()), &result);
  TD_CHECK(ok, "AsChoice accepted a name outside the table");
  return result;
}

template <class E>
E OptionalChoice(const YamlMap& m, const std::string& key, E fallback) {
  auto value = m.Find(key);
  return value ? ReadChoice<E>(*value) : fallback;
}

/// The node as a map whose keys must all be in `keys`.
YamlMap StrictMap(const YamlValue& value, const std::vector<std::string>& keys) {
  YamlMap map = value.AsMap();
  map.Allow(keys);
  map.CheckNoUnknownKeys();
  return map;
}

/// Optional child map with allowed keys; nullopt when absent.
std::optional<YamlMap> OptionalStrictMap(const YamlMap& parent, const std::string& key,
                                         const std::vector<std::string>& keys) {
  auto value = parent.Find(key);
  if (!value) return std::nullopt;
  return StrictMap(*value, keys);
}

// ---------------------------------------------------------------------------------------------
// Component names: unique across all kinds, usable in --set paths and channel names.

class NameRegistry {
 public:
  void Add(const YamlMap::Entry& entry) {
    CheckSpelling(entry);
    for (const auto& used : used_) {
      if (used.name == entry.key) {
        throw InputError(entry.key_where, entry.value.path(),
                         "a component name not used by another component", Quote(entry.key),
                         "already used by " + used.path + " at " + used.where.ToString());
      }
    }
    used_.push_back({entry.key, entry.value.path(), entry.key_where});
  }

 private:
  struct Used {
    std::string name;
    std::string path;
    SourceLocation where;
  };

  static void CheckSpelling(const YamlMap::Entry& entry) {
    const std::string& name = entry.key;
    const bool ok = !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
      return std::isalnum(c) != 0 || c == '_' || c == '-';
    });
    if (!ok) {
      throw InputError(entry.key_where, entry.value.path(),
                       "a component name of letters, digits, '_' and '-'", Quote(name),
                       "names appear in --set paths and channel names such as <name>.x");
    }
  }

  std::vector<Used> used_;
};

/// Entries of a map keyed by component name (`supports`, `loads.unbalance`, ...); an absent or
/// empty value means no components.
std::vector<YamlMap::Entry> ComponentEntries(const YamlMap& parent, const std::string& key,
                                             NameRegistry* names) {
  auto value = parent.Find(key);
  if (!value || value->IsNull()) return {};
  if (!value->IsMap()) value->Fail("a map of components keyed by name");
  std::vector<YamlMap::Entry> entries = value->AsMap().Entries();
  for (const auto& e : entries) names->Add(e);
  return entries;
}

/// `at`: axial position in [0, length] m (node placement is checked at assembly).
double ReadAt(const YamlMap& map, double rotor_length) {
  const YamlValue value = map.Get("at", "axial position along the rotor, m");
  const double at = value.AsNumber();
  const double tol = kPositionTolerance * rotor_length;
  if (at < -tol || at > rotor_length + tol) {
    value.Fail("a position in [0, " + FormatNumber(rotor_length) + "] m", FormatNumber(at),
               "the rotor is " + FormatNumber(rotor_length) +
                   " m long, z = 0 at the start of rotor.shaft[0]");
  }
  return at;
}

// ---------------------------------------------------------------------------------------------
// Rotor

/// `material` map; keys not given are taken from `base`. `require_all`: E, G, rho all required.
MaterialSpec ReadMaterial(const YamlValue& value, const MaterialSpec& base, bool require_all) {
  const YamlMap m = StrictMap(value, {"E", "G", "rho"});
  MaterialSpec mat;
  if (require_all) {
    mat.E = m.Number("E", Bounds::Positive());
    mat.G = m.Number("G", Bounds::Positive());
    mat.rho = m.Number("rho", Bounds::Positive());
  } else {
    mat.E = m.Number("E", base.E, Bounds::Positive());
    mat.G = m.Number("G", base.G, Bounds::Positive());
    mat.rho = m.Number("rho", base.rho, Bounds::Positive());
  }
  return mat;
}

MaterialSpec ReadOptionalMaterial(const YamlMap& parent, const MaterialSpec& base) {
  auto value = parent.Find("material");
  return value ? ReadMaterial(*value, base, false) : base;
}

/// Inner diameter `id` (default 0) of something with outer diameter `od`: 0 <= id < od.
double ReadInnerDiameter(const YamlMap& m, double od) {
  auto value = m.Find("id");
  if (!value) return 0.0;
  const double id = value->AsNumber(Bounds::NonNegative());
  if (id >= od)
    value->Fail("an inner diameter below od = " + FormatNumber(od) + " m", FormatNumber(id));
  return id;
}

ShaftSectionSpec ReadSection(const YamlValue& value, const MaterialSpec& rotor_material) {
  const YamlMap m = StrictMap(value, {"length", "od", "id", "elements", "material"});
  ShaftSectionSpec s;
  s.where = value.where();
  s.length = m.Number("length", Bounds::Positive());
  s.od = m.Number("od", Bounds::Positive());
  s.id = ReadInnerDiameter(m, s.od);
  s.elements = static_cast<int>(m.Integer("elements", 1, 1, kMaxElementsPerSection));
  s.material = ReadOptionalMaterial(m, rotor_material);
  return s;
}

/// Disk mass properties from geometry: solid of revolution, density rho.
/// A disk dimension `key` (m, > 0) within the physical limits [1e-6, 10] m: beyond them the
/// mass properties overflow or vanish (an od of 400 is a diameter typed in mm).
double ReadDiskDimension(const YamlMap& m, const std::string& key) {
  const YamlValue value = m.Get(key);
  const double v = value.AsNumber(Bounds::Positive());
  if (v < 1e-6 || v > 10)
    value.Fail("a number in [1e-06, 10] m", FormatNumber(v),
               "disk dimensions are in m (typed in mm?); no rotor disk is 10 m across");
  return v;
}

void DiskFromGeometry(const YamlMap& m, const MaterialSpec& rotor_material, DiskSpec* d) {
  const double od = ReadDiskDimension(m, "od");
  const double id = ReadInnerDiameter(m, od);
  const double width = ReadDiskDimension(m, "width");
  const double rho = ReadOptionalMaterial(m, rotor_material).rho;
  const double d2 = od * od + id * id;                                   // m^2
  d->mass = rho * std::numbers::pi / 4.0 * (od * od - id * id) * width;  // kg
  d->Ip = d->mass / 8.0 * d2;                                            // kg m^2
  d->Id = d->mass / 16.0 * d2 + d->mass * width * width / 12.0;          // kg m^2
}

/// First key of `keys` present in `m`, or "".
std::string FirstPresent(const YamlMap& m, const std::vector<std::string>& keys) {
  for (const auto& k : keys)
    if (m.Has(k)) return k;
  return "";
}

DiskSpec ReadDisk(const YamlMap::Entry& entry, const MaterialSpec& material, double length) {
  const std::vector<std::string> mass_keys{"mass", "Ip", "Id"};
  const std::vector<std::string> geometry_keys{"od", "id", "width", "material"};
  const YamlMap m =
      StrictMap(entry.value, {"at", "mass", "Ip", "Id", "od", "id", "width", "material"});
  DiskSpec d;
  d.name = entry.key;
  d.where = entry.key_where;
  d.at = ReadAt(m, length);
  const std::string mass_key = FirstPresent(m, mass_keys);
  const std::string geometry_key = FirstPresent(m, geometry_keys);
  const std::string forms = "mass properties {mass, Ip, Id} or geometry {od, id, width}";
  if (!mass_key.empty() && !geometry_key.empty()) {
    throw InputError(m.KeyWhere(geometry_key), m.KeyPath(geometry_key),
                     "either " + forms + ", not both",
                     "both " + Quote(mass_key) + " and " + Quote(geometry_key));
  }
  if (mass_key.empty() && geometry_key.empty()) {
    throw InputError(m.where(), m.path(), forms, "neither");
  }
  if (!geometry_key.empty()) {
    DiskFromGeometry(m, material, &d);
  } else {
    d.mass = m.Number("mass", Bounds::Positive());
    d.Ip = m.Number("Ip", Bounds::NonNegative());
    d.Id = m.Number("Id", Bounds::NonNegative());
  }
  return d;
}

DampingSpec ReadDamping(const YamlMap& rotor) {
  DampingSpec damping;
  auto m = OptionalStrictMap(rotor, "damping", {"modal_ratio", "rayleigh"});
  if (!m) return damping;
  const bool modal = m->Has("modal_ratio");
  const bool rayleigh = m->Has("rayleigh");
  if (modal && rayleigh) {
    throw InputError(m->KeyWhere("rayleigh"), m->KeyPath("rayleigh"),
                     "either modal_ratio or rayleigh, not both", "both");
  }
  if (!modal && !rayleigh) {
    throw InputError(m->where(), m->path(), "{modal_ratio: z} or {rayleigh: {alpha, beta}}",
                     "an empty map");
  }
  if (modal) {
    damping.kind = DampingSpec::Kind::kModal;
    damping.modal_ratio = m->Number("modal_ratio", Bounds::NonNegative());
    return damping;
  }
  const YamlMap r = StrictMap(m->Get("rayleigh"), {"alpha", "beta"});
  damping.kind = DampingSpec::Kind::kRayleigh;
  damping.alpha = r.Number("alpha", 0.0, Bounds::NonNegative());  // 1/s
  damping.beta = r.Number("beta", 0.0, Bounds::NonNegative());    // s
  return damping;
}

ReductionSpec ReadReduction(const YamlMap& rotor) {
  ReductionSpec reduction;
  auto value = rotor.Find("reduction");
  if (!value) return reduction;
  const std::string forms = "full, {modes: n} or {max_frequency: Hz}";
  if (value->IsScalar()) {
    value->AsChoice({"full"});
    reduction.kind = ReductionSpec::Kind::kFull;
    return reduction;
  }
  if (!value->IsMap()) value->Fail(forms);
  const YamlMap m =
      StrictMap(*value, {"modes", "max_frequency", "static_correction", "split_planes"});
  if (m.Has("modes") && m.Has("max_frequency")) {
    throw InputError(m.KeyWhere("max_frequency"), m.KeyPath("max_frequency"),
                     "either modes or max_frequency, not both", "both");
  }
  if (m.Has("max_frequency")) {
    reduction.kind = ReductionSpec::Kind::kMaxFrequency;
    reduction.max_frequency = m.Number("max_frequency", Bounds::Positive());  // Hz
  } else {
    reduction.kind = ReductionSpec::Kind::kModes;
    reduction.modes = static_cast<int>(m.Integer("modes", reduction.modes, 1, kMaxModes));
  }
  reduction.static_correction = m.Bool("static_correction", reduction.static_correction);
  reduction.split_planes = m.Bool("split_planes", reduction.split_planes);
  return reduction;
}

double RotorLength(const RotorSpec& rotor) {
  double length = 0;
  for (const auto& s : rotor.shaft) length += s.length;
  return length;
}

RotorSpec ReadRotor(const YamlMap& root, NameRegistry* names, ErrorList* errors) {
  const YamlMap m = StrictMap(
      root.Get("rotor"), {"material", "shaft", "disks", "damping", "reduction", "shear_factor"});
  RotorSpec rotor;
  if (auto mat = m.Find("material")) rotor.material = ReadMaterial(*mat, rotor.material, true);
  // Every section is read, errors collected; the disks need the length of a complete shaft.
  const YamlValue shaft = m.Get("shaft", "sequence of shaft sections from z = 0");
  const std::vector<YamlValue> items = shaft.AsSequence();
  if (items.empty()) shaft.Fail("at least one shaft section", "an empty sequence");
  bool shaft_ok = true;
  for (const auto& item : items) {
    shaft_ok &= errors->Try([&] { rotor.shaft.push_back(ReadSection(item, rotor.material)); });
  }
  if (shaft_ok) {
    const double length = RotorLength(rotor);
    std::vector<YamlMap::Entry> disks;
    errors->Try([&] { disks = ComponentEntries(m, "disks", names); });
    for (const auto& e : disks)
      errors->Try([&] { rotor.disks.push_back(ReadDisk(e, rotor.material, length)); });
  } else {
    m.Allow({"disks"});
  }
  errors->Try([&] { rotor.damping = ReadDamping(m); });
  errors->Try([&] { rotor.reduction = ReadReduction(m); });
  errors->Try([&] { rotor.shear_factor = m.Number("shear_factor", 0.0, Bounds::NonNegative()); });
  return rotor;
}

/// Reads the components of map `key` with `read`, collecting errors per component. Returns the
/// names of all entries, read or not, so that a reference to a component with an error (in
/// drop.fail, metrics.bearings) is not reported as a second error.
template <class Spec, class Read>
std::vector<std::string> ReadComponents(const YamlMap& root, const std::string& key,
                                        NameRegistry* names, ErrorList* errors,
                                        std::vector<Spec>* out, Read read) {
  std::vector<YamlMap::Entry> entries;
  if (!errors->Try([&] { entries = ComponentEntries(root, key, names); })) return {};
  std::vector<std::string> all;
  for (const auto& e : entries) {
    all.push_back(e.key);
    errors->Try([&] { out->push_back(read(e)); });
  }
  return all;
}

// ---------------------------------------------------------------------------------------------
// Supports and magnetic bearings

SupportSpec ReadSupport(const YamlMap::Entry& entry, double length) {
  const YamlMap m =
      StrictMap(entry.value, {"at", "kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy"});
  SupportSpec s;
  s.name = entry.key;
  s.where = entry.key_where;
  s.at = ReadAt(m, length);
  // Direct terms must not be negative; cross-coupled terms may have either sign.
  s.kxx = m.Number("kxx", 0.0, Bounds::NonNegative());  // N/m
  s.kxy = m.Number("kxy", 0.0, Bounds::Any());
  s.kyx = m.Number("kyx", 0.0, Bounds::Any());
  s.kyy = m.Number("kyy", 0.0, Bounds::NonNegative());
  s.cxx = m.Number("cxx", 0.0, Bounds::NonNegative());  // N s/m
  s.cxy = m.Number("cxy", 0.0, Bounds::Any());
  s.cyx = m.Number("cyx", 0.0, Bounds::Any());
  s.cyy = m.Number("cyy", 0.0, Bounds::NonNegative());
  return s;
}

PidSpec ReadPid(const YamlValue& value) {
  const YamlMap m = StrictMap(value, {"kp", "ki", "kd", "tf"});
  PidSpec pid;
  pid.kp = m.Number("kp", Bounds::Positive());             // A/m
  pid.ki = m.Number("ki", pid.ki, Bounds::NonNegative());  // A/(m s)
  pid.kd = m.Number("kd", pid.kd, Bounds::NonNegative());  // A s/m
  pid.tf = m.Number("tf", pid.tf, Bounds::Positive());     // s
  return pid;
}

void ReadCurrentStiffness(const YamlMap& m, MagneticBearingSpec* b) {
  b->model = MagneticBearingSpec::Model::kCurrentStiffness;
  b->ki = m.Number("ki", Bounds::Positive());            // N/A
  b->ks = m.Number("ks", Bounds::AtMost(0.0));           // N/m, negative
  b->gap = m.Number("gap", 0.0, Bounds::NonNegative());  // m
  b->pid = ReadPid(m.Get("pid", "PID controller {kp, ki, kd, tf}"));
  b->current_max = m.Number("current_max", 0.0, Bounds::NonNegative());  // A, 0 = unlimited
}

MagneticBearingSpec ReadMagneticBearing(const YamlMap::Entry& entry, double length) {
  const std::vector<std::string> equivalent_keys{"stiffness", "damping"};
  const std::vector<std::string> current_keys{"ki", "ks", "gap", "pid", "current_max"};
  const YamlMap m = StrictMap(
      entry.value, {"type", "at", "stiffness", "damping", "ki", "ks", "gap", "pid", "current_max"});
  MagneticBearingSpec b;
  b.name = entry.key;
  b.where = entry.key_where;
  b.type = ReadChoice<MagneticBearingSpec::Type>(m.Get("type"));
  b.at = ReadAt(m, length);
  const std::string equivalent_key = FirstPresent(m, equivalent_keys);
  const std::string current_key = FirstPresent(m, current_keys);
  if (!equivalent_key.empty() && !current_key.empty()) {
    throw InputError(m.KeyWhere(current_key), m.KeyPath(current_key),
                     "either the equivalent model {stiffness, damping} or the current-stiffness "
                     "model {ki, ks, gap, pid, current_max}, not both",
                     "both " + Quote(equivalent_key) + " and " + Quote(current_key));
  }
  if (!current_key.empty()) {
    ReadCurrentStiffness(m, &b);
    return b;
  }
  b.model = MagneticBearingSpec::Model::kEquivalent;
  b.stiffness =
      m.Get("stiffness", "equivalent stiffness, N/m; or ki, ks, pid").AsNumber(Bounds::Positive());
  b.damping = m.Number("damping", 0.0, Bounds::NonNegative());  // N s/m
  return b;
}

// ---------------------------------------------------------------------------------------------
// Backup bearings

ContactSpec ReadContact(const YamlValue& value) {
  const YamlMap m = StrictMap(value, {"law", "stiffness", "damping"});
  ContactSpec c;
  c.law = OptionalChoice(m, "law", c.law);
  c.stiffness = m.Number("stiffness", Bounds::Positive());      // N/m or N/m^1.5
  c.damping = m.Number("damping", 0.0, Bounds::NonNegative());  // N s/m
  return c;
}

HousingSpec ReadHousing(const YamlValue& value) {
  const YamlMap m = StrictMap(value, {"mass", "stiffness", "damping"});
  HousingSpec h;
  h.present = true;
  h.mass = m.Number("mass", Bounds::Positive());                // kg
  h.stiffness = m.Number("stiffness", Bounds::Positive());      // N/m
  h.damping = m.Number("damping", 0.0, Bounds::NonNegative());  // N s/m
  return h;
}

InnerRaceSpec ReadInnerRace(const YamlValue& value) {
  const YamlMap m = StrictMap(value, {"inertia", "drag_torque"});
  InnerRaceSpec r;
  r.inertia = m.Number("inertia", Bounds::Positive());                  // kg m^2
  r.drag_torque = m.Number("drag_torque", 0.0, Bounds::NonNegative());  // N m
  return r;
}

BackupBearingSpec ReadBackupBearing(const YamlMap::Entry& entry, double length) {
  const YamlMap m =
      StrictMap(entry.value, {"type", "at", "clearance", "journal_radius", "contact", "friction",
                              "friction_velocity", "housing", "inner_race"});
  BackupBearingSpec b;
  b.name = entry.key;
  b.where = entry.key_where;
  b.type = OptionalChoice(m, "type", b.type);
  const bool rolling = b.type == BackupBearingSpec::Type::kRolling;
  b.at = ReadAt(m, length);
  b.clearance = m.Number("clearance", Bounds::Positive());            // m
  b.journal_radius = m.Number("journal_radius", Bounds::Positive());  // m
  b.contact = ReadContact(m.Get("contact", "{law, stiffness, damping}"));
  b.friction = m.Number("friction", Bounds::NonNegative());
  b.friction_velocity = m.Number("friction_velocity", b.friction_velocity, Bounds::Positive());
  if (auto housing = m.Find("housing")) b.housing = ReadHousing(*housing);
  if (rolling) {
    b.inner_race = ReadInnerRace(m.Get("inner_race", "rolling bearing {inertia, drag_torque}"));
  } else if (m.Has("inner_race")) {
    throw InputError(m.KeyWhere("inner_race"), m.KeyPath("inner_race"),
                     "no inner_race on a sliding backup bearing", "inner_race",
                     "set type: rolling for a bearing with an inner race");
  }
  return b;
}

AxialBackupBearingSpec ReadAxialBackupBearing(const YamlMap::Entry& entry, double length) {
  const YamlMap m =
      StrictMap(entry.value, {"at", "side", "radius", "airgap", "stiffness", "damping", "friction",
                              "friction_velocity", "pads", "ring_model", "ring_points"});
  AxialBackupBearingSpec b;
  b.name = entry.key;
  b.where = entry.key_where;
  b.at = ReadAt(m, length);
  b.side = OptionalChoice(m, "side", b.side);
  b.radius = m.Number("radius", Bounds::Positive());            // m
  b.airgap = m.Number("airgap", Bounds::Positive());            // m
  b.stiffness = m.Number("stiffness", Bounds::Positive());      // N/m
  b.damping = m.Number("damping", 0.0, Bounds::NonNegative());  // N s/m
  b.friction = m.Number("friction", Bounds::NonNegative());
  b.friction_velocity = m.Number("friction_velocity", b.friction_velocity, Bounds::Positive());
  if (auto pads = m.Find("pads")) {
    b.pads = static_cast<int>(pads->AsInteger(0, kMaxPads));
    if (b.pads == 1 || b.pads == 2)
      pads->Fail("0 (a continuous ring) or a number of pads >= 3", FormatNumber(b.pads));
  }
  // Ring law (pads: 0 only): the seed's edge-point model or its distributed continuous limit.
  for (const char* key : {"ring_model", "ring_points"}) {
    if (auto v = m.Find(key); v && b.pads > 0)
      v->Fail(std::string("pads: 0 for '") + key + "' (it applies to the continuous ring only)",
              "pads: " + FormatNumber(b.pads));
  }
  b.ring_model = OptionalChoice(m, "ring_model", b.ring_model);
  if (auto v = m.Find("ring_points")) {
    if (b.ring_model != AxialBackupBearingSpec::RingModel::kDistributed)
      v->Fail("ring_model: distributed for 'ring_points' (the seed ring has no quadrature)",
              "ring_model: seed");
    b.ring_points = static_cast<int>(v->AsInteger(2, kMaxRingPoints));
  }
  return b;
}

// ---------------------------------------------------------------------------------------------
// Loads, drop, simulation, metrics

void ReadAxialForce(const YamlValue& value, LoadsSpec* loads) {
  const std::string forms = "a number (N) or {table: [[t, F], ...]}";
  if (value.IsScalar()) {
    loads->axial_force = value.AsNumber();
    return;
  }
  if (!value.IsMap()) value.Fail(forms);
  const YamlMap m = StrictMap(value, {"table"});
  const YamlValue table = m.Get("table", "rows [t (s), F (N)]");
  const std::vector<YamlValue> rows = table.AsSequence();
  if (rows.empty()) table.Fail("at least one row [t, F]", "an empty sequence");
  for (const auto& row : rows) {
    const std::vector<double> tf = row.AsNumbers(2);
    if (!loads->axial_force_table.empty() && tf[0] <= loads->axial_force_table.back()[0]) {
      row.AsSequence()[0].Fail("a time after the previous row's " +
                               FormatNumber(loads->axial_force_table.back()[0]) + " s");
    }
    loads->axial_force_table.push_back({tf[0], tf[1]});
  }
  loads->axial_force = 0.0;  // the table carries the whole force
}

UnbalanceSpec ReadUnbalance(const YamlMap::Entry& entry, double length) {
  const YamlMap m = StrictMap(entry.value, {"at", "amount", "phase_deg"});
  UnbalanceSpec u;
  u.name = entry.key;
  u.where = entry.key_where;
  u.at = ReadAt(m, length);
  u.amount = m.Number("amount", Bounds::NonNegative());     // kg m
  u.phase_deg = m.Number("phase_deg", 0.0, Bounds::Any());  // deg
  return u;
}

LoadsSpec ReadLoads(const YamlMap& root, double length, NameRegistry* names) {
  LoadsSpec loads;
  auto m = OptionalStrictMap(root, "loads", {"gravity", "axial_force", "unbalance"});
  if (!m) return loads;
  if (auto g = m->Find("gravity")) {
    const std::vector<double> v = g->AsNumbers(3);  // m/s^2
    loads.gravity = {v[0], v[1], v[2]};
  }
  if (auto f = m->Find("axial_force")) ReadAxialForce(*f, &loads);
  for (const auto& e : ComponentEntries(*m, "unbalance", names))
    loads.unbalance.push_back(ReadUnbalance(e, length));
  return loads;
}

/// A list of component names, each one of `allowed` and given once.
std::vector<std::string> ReadNameList(const YamlValue& value,
                                      const std::vector<std::string>& allowed,
                                      const std::string& what) {
  std::vector<std::string> names;
  for (const auto& item : value.AsSequence()) {
    const std::string name = item.AsString();
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      item.Fail("the name of " + what + " (" + JoinNames(allowed) + ")", Quote(name),
                DidYouMeanHint(name, allowed));
    }
    if (std::find(names.begin(), names.end(), name) != names.end())
      item.Fail("each name once", Quote(name) + " again");
    names.push_back(name);
  }
  return names;
}

bool IsAll(const YamlValue& value) { return value.IsScalar() && value.node().Scalar() == "all"; }

DropSpec::Drive ReadDrive(const YamlValue& value) {
  // YAML 1.1 reads `off` as a boolean; yaml-cpp keeps the text, a converted false means off too.
  if (value.IsScalar()) {
    const std::string& text = value.node().Scalar();
    DropSpec::Drive drive = DropSpec::Drive::kOff;
    if (FromName(text, &drive)) return drive;
    bool b = true;
    if (YAML::convert<bool>::decode(value.node(), b) && !b) return DropSpec::Drive::kOff;
  }
  value.AsChoice(NameList<DropSpec::Drive>());  // throws with the allowed values and a hint
  return DropSpec::Drive::kOff;
}

DropSpec ReadDrop(const YamlMap& root, const std::vector<std::string>& amb_names) {
  DropSpec drop;
  drop.fail = amb_names;  // absent `fail`: every magnetic bearing fails
  auto m = OptionalStrictMap(root, "drop", {"time", "fail", "decay", "drive"});
  if (!m) return drop;
  drop.time = m->Number("time", drop.time, Bounds::NonNegative());  // s
  if (auto fail = m->Find("fail"); fail && !IsAll(*fail)) {
    if (!fail->IsSequence()) fail->Fail("a list of magnetic bearing names, [] or all");
    drop.fail = ReadNameList(*fail, amb_names, "a magnetic bearing");
    drop.fail_all = false;
  }
  drop.decay = m->Number("decay", drop.decay, Bounds::NonNegative());  // s
  if (auto drive = m->Find("drive")) drop.drive = ReadDrive(*drive);
  return drop;
}

SimulationSpec ReadSimulation(const YamlMap& root) {
  SimulationSpec sim;
  auto m = OptionalStrictMap(
      root, "simulation",
      {"duration", "sample_rate", "rtol", "atol", "max_step", "min_step", "max_steps",
       "max_penetration", "max_abb_tilt", "rate_tolerance", "output_rate", "output_digits",
       "max_duration", "max_wall_time", "contact_events"});
  if (!m) return sim;
  sim.max_duration = m->Number("max_duration", sim.max_duration, Bounds::Positive());  // s
  if (auto d = m->Find("duration"); d && d->IsScalar() && d->node().Scalar() == "until_stop") {
    sim.until_stop = true;
    sim.duration = sim.max_duration;
  } else {
    sim.duration = m->Number("duration", sim.duration, Bounds::Positive());  // s
  }
  sim.sample_rate = m->Number("sample_rate", sim.sample_rate, Bounds::Positive());     // Hz
  sim.output_rate = m->Number("output_rate", sim.output_rate, Bounds::NonNegative());  // Hz
  sim.output_digits =
      static_cast<int>(m->Integer("output_digits", sim.output_digits, 0, kMaxOutputDigits));
  sim.max_wall_time = m->Number("max_wall_time", sim.max_wall_time, Bounds::NonNegative());
  sim.rtol = m->Number("rtol", sim.rtol, Bounds::Positive());
  sim.atol = m->Number("atol", sim.atol, Bounds::Positive());
  sim.max_step = m->Number("max_step", sim.max_step, Bounds::NonNegative());  // s, 0 = 1/fs
  sim.min_step = m->Number("min_step", sim.min_step, Bounds::Positive());     // s
  sim.max_steps = m->Integer("max_steps", sim.max_steps, 1, 1L << 53);        // exact in a double
  sim.max_penetration =
      m->Number("max_penetration", sim.max_penetration, Bounds::NonNegative());  // x clearance
  sim.max_abb_tilt =
      m->Number("max_abb_tilt", sim.max_abb_tilt, Bounds::NonNegative());  // R phi, x airgap
  sim.rate_tolerance = OptionalChoice(*m, "rate_tolerance", sim.rate_tolerance);
  sim.contact_events = m->Bool("contact_events", sim.contact_events);
  return sim;
}

MetricsSpec ReadMetrics(const YamlMap& root, const std::vector<std::string>& bb_names,
                        double sample_rate) {
  MetricsSpec metrics;
  auto m = OptionalStrictMap(root, "metrics", {"window", "bearings"});
  if (!m) return metrics;
  if (auto window = m->Find("window")) {
    if (IsAll(*window)) {
      metrics.window = 0.0;  // whole record
    } else {
      if (!window->IsScalar()) window->Fail("a window length in s (a number >= 0) or all");
      metrics.window = window->AsNumber(Bounds::NonNegative());
      if (metrics.window > 0 && metrics.window * sample_rate < 1.0) {
        window->Fail("0, all, or a window of at least one sample (>= " +
                         FormatNumber(1.0 / sample_rate) + " s)",
                     FormatNumber(metrics.window));
      }
    }
  }
  if (auto bearings = m->Find("bearings"); bearings && !IsAll(*bearings)) {
    if (!bearings->IsSequence()) bearings->Fail("a list of backup bearing names or all");
    metrics.bearings = ReadNameList(*bearings, bb_names, "a radial backup bearing");
  }
  return metrics;
}

/// drop.time must fall inside the simulated interval.
void CheckDropInsideRun(const YamlMap& root, const DropSpec& drop, const SimulationSpec& sim) {
  if (drop.time < sim.duration) return;
  const std::string expected = "drop.time (" + FormatNumber(drop.time) +
                               " s) before the end of the run (simulation.duration " +
                               FormatNumber(sim.duration) + " s)";
  if (auto d = root.Find("drop"); d && d->IsMap() && d->AsMap().Has("time"))
    d->AsMap().Get("time").Fail(expected, FormatNumber(drop.time));
  if (auto s = root.Find("simulation"); s && s->IsMap() && s->AsMap().Has("duration"))
    s->AsMap().Get("duration").Fail(expected, FormatNumber(sim.duration));
  throw InputError(root.where(), "drop.time", expected, FormatNumber(drop.time));
}

/// Where the value at key path `path` ("rotor.shaft[1].id") is in the document: the deepest
/// node of the path that is present (a default value is reported at its parent map), or
/// `fallback` when not even the first key is.
SourceLocation LocateInDocument(const YamlDocument& doc, const std::string& path,
                                const SourceLocation& fallback) {
  YAML::Node node = doc.tree();
  YAML::Mark mark = YAML::Mark::null_mark();
  std::string walked;
  std::size_t pos = 0;
  while (pos < path.size()) {
    std::string key;
    bool index = false;
    if (path[pos] == '[') {
      const std::size_t close = path.find(']', pos);
      if (close == std::string::npos) break;
      key = path.substr(pos + 1, close - pos - 1);
      index = true;
      pos = close + 1;
    } else {
      if (path[pos] == '.') ++pos;
      const std::size_t end = path.find_first_of(".[", pos);
      key = path.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
      pos = end == std::string::npos ? path.size() : end;
    }
    YAML::Node next;
    if (index && node.IsSequence()) {
      const std::size_t i = std::stoul(key);  // digits written by the validator
      if (i >= node.size()) break;
      const YAML::Node& seq = node;
      next.reset(seq[i]);
    } else if (!index && node.IsMap()) {
      bool found = false;
      for (auto it = node.begin(); it != node.end(); ++it) {
        if (it->first.IsScalar() && it->first.Scalar() == key) {
          next.reset(it->second);
          // An empty value has no useful mark: use its key's.
          mark = it->second.IsNull() ? it->first.Mark() : it->second.Mark();
          found = true;
          break;
        }
      }
      if (!found) break;
    } else {
      break;
    }
    if (index) mark = next.Mark();
    walked = index ? walked + "[" + key + "]" : JoinKeyPath(walked, key);
    node.reset(next);
  }
  if (walked.empty()) return fallback;
  return doc.Root().source()->Locate(walked, mark);
}

template <class Spec>
std::vector<std::string> Names(const std::vector<Spec>& specs) {
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);
  return names;
}

ProblemSpec ReadProblem(const YamlDocument& doc, const std::string& source_file,
                        std::vector<std::string>* warnings) {
  const YamlValue root_value = doc.Root();
  if (!root_value.IsMap()) root_value.Fail("a map of problem keys (rotor, supports, ...)");
  const YamlMap root = root_value.AsMap();
  // A study or identification file where a problem is expected (they name their problem under
  // `problem:`): say what the file is instead of listing its keys as unknown.
  if (!root.Has("rotor") && root.Has("problem")) {  // rotor first: Has() marks a key known
    for (const YamlMap::Entry& e : root.Entries()) {
      if (e.key != "problem") continue;
      throw InputError(e.key_where, "problem",
                       "a problem file (top-level keys rotor, supports, ...)",
                       "a study or identification file (it names its problem under 'problem:')",
                       "run it with touchdown sweep, sensitivity, optimize or identify; info, "
                       "modes and simulate take the problem file it names");
    }
  }
  root.Allow({"name", "rotor", "supports", "magnetic_bearings", "backup_bearings",
              "axial_backup_bearings", "loads", "speed_rpm", "drop", "simulation", "metrics"});
  // Every error where reading can go on: unknown keys, then each section and component.
  ErrorList errors;
  errors.Try([&] { root.CheckNoUnknownKeys(); });
  NameRegistry names;
  ProblemSpec p;
  p.source_file = source_file;
  errors.Try([&] {
    p.name = root.String(
        "name", source_file.empty() ? "" : std::filesystem::path(source_file).stem().string());
  });
  errors.Try([&] { p.rotor = ReadRotor(root, &names, &errors); });
  // Without a valid rotor there is no length to check positions against: every `at` passes
  // (they are checked on the next run, once the rotor reads).
  const double length =
      errors.empty() ? RotorLength(p.rotor) : std::numeric_limits<double>::infinity();
  ReadComponents(root, "supports", &names, &errors, &p.supports,
                 [&](const YamlMap::Entry& e) { return ReadSupport(e, length); });
  const std::vector<std::string> amb_names =
      ReadComponents(root, "magnetic_bearings", &names, &errors, &p.magnetic_bearings,
                     [&](const YamlMap::Entry& e) { return ReadMagneticBearing(e, length); });
  const std::vector<std::string> bb_names =
      ReadComponents(root, "backup_bearings", &names, &errors, &p.backup_bearings,
                     [&](const YamlMap::Entry& e) { return ReadBackupBearing(e, length); });
  ReadComponents(root, "axial_backup_bearings", &names, &errors, &p.axial_backup_bearings,
                 [&](const YamlMap::Entry& e) { return ReadAxialBackupBearing(e, length); });
  errors.Try([&] { p.loads = ReadLoads(root, length, &names); });
  errors.Try([&] { p.speed_rpm = root.Number("speed_rpm", 0.0, Bounds::NonNegative()); });
  errors.Try([&] { p.drop = ReadDrop(root, amb_names); });
  errors.Try([&] { p.simulation = ReadSimulation(root); });
  errors.Try([&] { p.metrics = ReadMetrics(root, bb_names, p.simulation.sample_rate); });
  errors.ThrowIfAny();
  CheckDropInsideRun(root, p.drop, p.simulation);
  // The spec-level checks (the same ones ValidateProblem runs), located in the file; warnings
  // go to `warnings`, each with its location.
  for (ProblemFinding f : CheckProblem(p)) {
    f.where = LocateInDocument(doc, f.path, f.where);
    if (f.warning) {
      warnings->push_back(f.where.ToString() + ": warning: " + f.hint);
    } else {
      errors.Add(f.ToError().what());
    }
  }
  errors.ThrowIfAny();
  return p;
}

ProblemSpec LoadDocument(YamlDocument doc, const std::vector<Override>& overrides,
                         const std::string& source_file,
                         std::vector<std::string>* warnings = nullptr) {
  // An override may create a section the schema knows (`simulation.duration` on a file
  // without `simulation:`), never a component.
  for (const auto& o : overrides) doc.ApplyOverride(o, ProblemSectionKeys);
  std::vector<std::string> ignored;
  return ReadProblem(doc, source_file, warnings ? warnings : &ignored);
}

}  // namespace

ProblemSpec LoadProblem(const std::string& path, const std::vector<Override>& overrides) {
  return LoadDocument(YamlDocument::FromFile(path), overrides, path);
}

ProblemSpec LoadProblemFromString(const std::string& yaml, const std::string& file_label,
                                  const std::vector<Override>& overrides) {
  return LoadDocument(YamlDocument::FromString(yaml, file_label), overrides, "");
}

LoadResult LoadProblemWithWarnings(const std::string& path,
                                   const std::vector<Override>& overrides) {
  LoadResult r;
  r.spec = LoadDocument(YamlDocument::FromFile(path), overrides, path, &r.warnings);
  return r;
}

LoadResult LoadProblemFromStringWithWarnings(const std::string& yaml, const std::string& file_label,
                                             const std::vector<Override>& overrides) {
  LoadResult r;
  r.spec = LoadDocument(YamlDocument::FromString(yaml, file_label), overrides, "", &r.warnings);
  return r;
}

}  // namespace touchdown::sim

// The problem schema: the registry of every key (problem_schema_registry.h) and the typed
// get/set, path listing and enum tables of problem_schema.h.
#include "touchdown/sim/problem_schema.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <tuple>
#include <type_traits>

#include "format/problem_schema_registry.h"
#include "format/problem_validator.h"
#include "touchdown/core/message_text.h"

namespace touchdown::sim {

// ---------------------------------------------------------------------------------------------
// Enum names (the one table; first entry = default where the key is optional)

#define TD_ENUM_TABLE(E, ...)                            \
  template <>                                            \
  std::span<const EnumName<E>> EnumNames<E>() {          \
    static constexpr EnumName<E> kNames[] = __VA_ARGS__; \
    return kNames;                                       \
  }

TD_ENUM_TABLE(MagneticBearingSpec::Type, {{MagneticBearingSpec::Type::kRadial, "radial"},
                                          {MagneticBearingSpec::Type::kAxial, "axial"}})
TD_ENUM_TABLE(ContactSpec::Law,
              {{ContactSpec::Law::kLinear, "linear"}, {ContactSpec::Law::kHertz, "hertz"}})
TD_ENUM_TABLE(BackupBearingSpec::Type, {{BackupBearingSpec::Type::kSliding, "sliding"},
                                        {BackupBearingSpec::Type::kRolling, "rolling"}})
TD_ENUM_TABLE(AxialBackupBearingSpec::Side, {{AxialBackupBearingSpec::Side::kPlus, "+z"},
                                             {AxialBackupBearingSpec::Side::kMinus, "-z"},
                                             {AxialBackupBearingSpec::Side::kBoth, "both"}})
TD_ENUM_TABLE(AxialBackupBearingSpec::RingModel,
              {{AxialBackupBearingSpec::RingModel::kSeed, "seed"},
               {AxialBackupBearingSpec::RingModel::kDistributed, "distributed"}})
TD_ENUM_TABLE(DropSpec::Drive, {{DropSpec::Drive::kOff, "off"}, {DropSpec::Drive::kHold, "hold"}})
TD_ENUM_TABLE(SimulationSpec::RateTolerance, {{SimulationSpec::RateTolerance::kModal, "modal"},
                                              {SimulationSpec::RateTolerance::kUniform, "uniform"}})
#undef TD_ENUM_TABLE

template <class E>
std::string_view ToName(E value) {
  for (const auto& e : EnumNames<E>())
    if (e.value == value) return e.name;
  TD_CHECK(false, "enum value outside its name table");
  return {};
}

template <class E>
bool FromName(std::string_view name, E* value) {
  for (const auto& e : EnumNames<E>()) {
    if (name == e.name) {
      *value = e.value;
      return true;
    }
  }
  return false;
}

template <class E>
std::vector<std::string> NameList() {
  std::vector<std::string> names;
  for (const auto& e : EnumNames<E>()) names.emplace_back(e.name);
  return names;
}

#define TD_ENUM_INSTANTIATE(E)                     \
  template std::string_view ToName<E>(E);          \
  template bool FromName<E>(std::string_view, E*); \
  template std::vector<std::string> NameList<E>();
TD_ENUM_INSTANTIATE(MagneticBearingSpec::Type)
TD_ENUM_INSTANTIATE(ContactSpec::Law)
TD_ENUM_INSTANTIATE(BackupBearingSpec::Type)
TD_ENUM_INSTANTIATE(AxialBackupBearingSpec::Side)
TD_ENUM_INSTANTIATE(AxialBackupBearingSpec::RingModel)
TD_ENUM_INSTANTIATE(DropSpec::Drive)
TD_ENUM_INSTANTIATE(SimulationSpec::RateTolerance)
#undef TD_ENUM_INSTANTIATE

// ---------------------------------------------------------------------------------------------
// Equality

bool ProblemSpec::operator==(const ProblemSpec& o) const {
  // Every member except source_file (provenance).
  return std::tie(name, rotor, supports, magnetic_bearings, backup_bearings, axial_backup_bearings,
                  loads, speed_rpm, drop, simulation, metrics) ==
         std::tie(o.name, o.rotor, o.supports, o.magnetic_bearings, o.backup_bearings,
                  o.axial_backup_bearings, o.loads, o.speed_rpm, o.drop, o.simulation, o.metrics);
}

// ---------------------------------------------------------------------------------------------
// FieldInfo

std::string FieldInfo::Expected() const {
  switch (type) {
    case FieldType::kNumber: {
      Bounds b;
      if (has_lower) b.lower = lower, b.lower_open = lower_open;
      if (has_upper) b.upper = upper, b.upper_open = upper_open;
      return b.Describe();
    }
    case FieldType::kInteger: {
      const auto text = [](double v) { return std::to_string(static_cast<long long>(v)); };
      if (has_lower && has_upper) return "an integer in [" + text(lower) + ", " + text(upper) + "]";
      if (has_lower) return "an integer >= " + text(lower);
      if (has_upper) return "an integer <= " + text(upper);
      return "an integer";
    }
    case FieldType::kBool:
      return "true or false";
    case FieldType::kChoice: {
      std::string s;
      for (const auto& c : choices) s += (s.empty() ? "" : ", ") + c;
      return "one of " + s;
    }
    case FieldType::kText:
      return "a string";
  }
  return "";
}

namespace schema {
namespace {

// ---------------------------------------------------------------------------------------------
// Field builders

constexpr long kMaxElementsPerSection = kMaxRotorElements;  // the whole rotor's cap, too
constexpr long kMaxModes = 100000;
constexpr long kMaxPads = 1000;
constexpr long kMaxRingPoints = 1000;
// A relative tolerance above this leaves the first-impact numbers unconverged (warning).
constexpr double kLooseRtol = 1e-5;
constexpr const char* kDampingWhy =
    "bearing and contact dampings lie below 1e6 N s/m; above 1e8 the damping rate c/m of a "
    "rotor of some 100 kg exceeds 1e6 1/s and forces integrator steps below a microsecond";
// Integers are read through a double: above 2^53 they are no longer exact.
constexpr long kMaxSteps = 1L << 53;

void SetBounds(Field* f, const Bounds& b) {
  f->bounds = b;
  f->info.has_lower = std::isfinite(b.lower);
  f->info.has_upper = std::isfinite(b.upper);
  f->info.lower = f->info.has_lower ? b.lower : 0.0;
  f->info.upper = f->info.has_upper ? b.upper : 0.0;
  f->info.lower_open = b.lower_open;
  f->info.upper_open = b.upper_open;
}

template <class T, class Ref>
Field Number(const char* key, Ref ref, const Bounds& bounds, const char* units, const char* doc) {
  Field f;
  f.key = key;
  f.info.type = FieldType::kNumber;
  f.info.units = units;
  f.info.doc = doc;
  SetBounds(&f, bounds);
  f.get_number = [ref](const void* o) {
    return static_cast<double>(ref(*static_cast<T*>(const_cast<void*>(o))));
  };
  f.set_number = [ref](void* o, double v) { ref(*static_cast<T*>(o)) = v; };
  f.get_text = [ref](const void* o) {
    return FormatNumber(ref(*static_cast<T*>(const_cast<void*>(o))));
  };
  return f;
}

template <class T, class Ref>
Field Integer(const char* key, Ref ref, long min, long max, const char* doc) {
  Field f;
  f.key = key;
  f.info.type = FieldType::kInteger;
  f.info.units = "-";
  f.info.doc = doc;
  SetBounds(&f, Bounds::Closed(static_cast<double>(min), static_cast<double>(max)));
  f.get_number = [ref](const void* o) {
    return static_cast<double>(ref(*static_cast<T*>(const_cast<void*>(o))));
  };
  f.set_number = [ref](void* o, double v) {
    auto& member = ref(*static_cast<T*>(o));
    member = static_cast<std::remove_reference_t<decltype(member)>>(v);
  };
  f.get_text = [ref](const void* o) {
    return std::to_string(ref(*static_cast<T*>(const_cast<void*>(o))));
  };
  return f;
}

template <class T, class Ref>
Field Flag(const char* key, Ref ref, const char* doc) {
  Field f;
  f.key = key;
  f.info.type = FieldType::kBool;
  f.info.doc = doc;
  f.get_text = [ref](const void* o) {
    return std::string(ref(*static_cast<T*>(const_cast<void*>(o))) ? "true" : "false");
  };
  f.set_text = [ref](void* o, std::string_view text) {
    bool& member = ref(*static_cast<T*>(o));
    if (text == "true")
      member = true;
    else if (text == "false")
      member = false;
    else
      return false;
    return true;
  };
  return f;
}

template <class T, class Ref>
Field Choice(const char* key, Ref ref, const char* doc) {
  using E = std::remove_reference_t<decltype(ref(std::declval<T&>()))>;
  Field f;
  f.key = key;
  f.info.type = FieldType::kChoice;
  f.info.doc = doc;
  f.info.choices = NameList<E>();
  f.get_text = [ref](const void* o) {
    return std::string(ToName(ref(*static_cast<T*>(const_cast<void*>(o)))));
  };
  f.set_text = [ref](void* o, std::string_view text) {
    return FromName(text, &ref(*static_cast<T*>(o)));
  };
  return f;
}

template <class T, class Pred>
Field When(Field f, Pred pred, const char* note) {
  f.active = [pred](const void* o) { return pred(*static_cast<const T*>(o)); };
  f.inactive_note = note;
  return f;
}

Field Limit(Field f, double lo, double hi, std::string why) {
  f.limit = {lo, hi, std::move(why)};
  return f;
}

Field Plausible(Field f, double lo, double hi, std::string why) {
  f.plausible = {lo, hi, std::move(why)};
  return f;
}

Field Structural(Field f) {
  f.info.structural = true;
  return f;
}

#define TD_REF(T, member) \
  [](T & o) -> auto& { return o.member; }

const Bounds kAny = Bounds::Any();
const Bounds kPositive = Bounds::Positive();
const Bounds kNonNegative = Bounds::NonNegative();

// ---------------------------------------------------------------------------------------------
// Groups

template <class T>
Group Single(std::string prefix, T& (*object)(ProblemSpec&), std::vector<Field> fields) {
  Group g;
  g.prefix = std::move(prefix);
  g.kind = Group::Kind::kSingle;
  g.fields = std::move(fields);
  g.count = [](const ProblemSpec&) -> std::size_t { return 1; };
  g.item = [object](ProblemSpec& p, std::size_t) -> void* { return &object(p); };
  g.where = [](const ProblemSpec& p, std::size_t) { return SourceLocation{p.source_file}; };
  return g;
}

template <class T>
Group List(std::string prefix, Group::Kind kind, std::vector<T>& (*list)(ProblemSpec&),
           std::vector<Field> fields) {
  Group g;
  g.prefix = std::move(prefix);
  g.kind = kind;
  g.fields = std::move(fields);
  g.count = [list](const ProblemSpec& p) { return list(const_cast<ProblemSpec&>(p)).size(); };
  g.item = [list](ProblemSpec& p, std::size_t i) -> void* { return &list(p)[i]; };
  if constexpr (requires(T t) { t.name; }) {
    g.name = [list](const ProblemSpec& p, std::size_t i) {
      return list(const_cast<ProblemSpec&>(p))[i].name;
    };
  }
  g.where = [list](const ProblemSpec& p, std::size_t i) -> SourceLocation {
    SourceLocation w = list(const_cast<ProblemSpec&>(p))[i].where;
    if (w.file.empty()) w.file = p.source_file;
    return w;
  };
  return g;
}

template <class T>
std::vector<Field> Material(const char* prefix) {
  const std::string p = prefix;
  const char* in_pa = "E and G are in Pa: did you give them in GPa? (steel: E 211e9, G 81.2e9)";
  auto e = Plausible(Limit(Number<T>("", TD_REF(T, material.E), kPositive, "Pa", "Young's modulus"),
                           1e6, 1e13, in_pa),
                     1e9, 1.2e12, "engineering solids lie in 1e9 .. 1.2e12 Pa (steel 211e9)");
  auto g = Plausible(Limit(Number<T>("", TD_REF(T, material.G), kPositive, "Pa", "shear modulus"),
                           1e5, 1e13, in_pa),
                     3e8, 5e11, "engineering solids lie in 3e8 .. 5e11 Pa (steel 81.2e9)");
  auto r = Plausible(
      Limit(Number<T>("", TD_REF(T, material.rho), kPositive, "kg/m^3", "density"), 1, 1e5,
            "rho is in kg/m^3 (steel 7810); nothing solid is lighter than 1 or denser than 1e5"),
      500, 25000, "engineering solids lie in 500 .. 25000 kg/m^3 (steel 7810)");
  e.key = p + "material.E";
  g.key = p + "material.G";
  r.key = p + "material.rho";
  return {Structural(e), Structural(g), Structural(r)};
}

std::vector<Group> BuildGroups() {
  using DK = DampingSpec::Kind;
  using RK = ReductionSpec::Kind;
  using AM = MagneticBearingSpec::Model;
  std::vector<Group> groups;

  // Root (name, speed_rpm).
  {
    Field name;
    name.key = "name";
    name.info.type = FieldType::kText;
    name.info.doc = "problem name used in reports";
    name.get_text = [](const void* o) { return static_cast<const ProblemSpec*>(o)->name; };
    name.set_text = [](void* o, std::string_view text) {
      static_cast<ProblemSpec*>(o)->name = std::string(text);
      return true;
    };
    groups.push_back(Single<ProblemSpec>(
        "", [](ProblemSpec& p) -> ProblemSpec& { return p; },
        {name,
         Plausible(Limit(Number<ProblemSpec>("speed_rpm", TD_REF(ProblemSpec, speed_rpm),
                                             kNonNegative, "rpm", "spin speed before the drop"),
                         0, 1e7, "no rotor spins at 1e7 rpm"),
                   0, 3e5, "faster than any magnetic-bearing machine")}));
  }

  // rotor: material, damping, reduction, shear factor.
  {
    using R = RotorSpec;
    std::vector<Field> f = Material<R>("");
    f.push_back(When<R>(
        Number<R>("damping.modal_ratio", TD_REF(R, damping.modal_ratio), kNonNegative, "-",
                  "damping ratio of every flexible mode"),
        [](const R& r) { return r.damping.kind == DK::kModal; },
        "only with damping: {modal_ratio}"));
    f.push_back(When<R>(
        Number<R>("damping.rayleigh.alpha", TD_REF(R, damping.alpha), kNonNegative, "1/s",
                  "Rayleigh mass coefficient"),
        [](const R& r) { return r.damping.kind == DK::kRayleigh; },
        "only with damping: {rayleigh}"));
    f.push_back(When<R>(
        Number<R>("damping.rayleigh.beta", TD_REF(R, damping.beta), kNonNegative, "s",
                  "Rayleigh stiffness coefficient"),
        [](const R& r) { return r.damping.kind == DK::kRayleigh; },
        "only with damping: {rayleigh}"));
    f.push_back(When<R>(
        Integer<R>("reduction.modes", TD_REF(R, reduction.modes), 1, kMaxModes,
                   "free-free flexible modes kept"),
        [](const R& r) { return r.reduction.kind == RK::kModes; }, "only with reduction: {modes}"));
    f.push_back(When<R>(
        Number<R>("reduction.max_frequency", TD_REF(R, reduction.max_frequency), kPositive, "Hz",
                  "keep free-free modes up to this frequency"),
        [](const R& r) { return r.reduction.kind == RK::kMaxFrequency; },
        "only with reduction: {max_frequency}"));
    f.push_back(When<R>(
        Flag<R>("reduction.static_correction", TD_REF(R, reduction.static_correction),
                "residual-flexibility shapes at the force ports"),
        [](const R& r) { return r.reduction.kind != RK::kFull; }, "not with reduction: full"));
    f.push_back(When<R>(
        Flag<R>("reduction.split_planes", TD_REF(R, reduction.split_planes),
                "split the reduced basis into the two bending planes"),
        [](const R& r) { return r.reduction.kind != RK::kFull; }, "not with reduction: full"));
    f.push_back(Number<R>("shear_factor", TD_REF(R, shear_factor), kNonNegative, "-",
                          "Timoshenko shear coefficient; 0 = Cowper's formula per section"));
    for (auto& field : f) field.info.structural = true;
    groups.push_back(Single<R>(
        "rotor", [](ProblemSpec& p) -> R& { return p.rotor; }, std::move(f)));
  }

  // rotor.shaft[i]
  {
    using S = ShaftSectionSpec;
    std::vector<Field> f{
        Plausible(Limit(Number<S>("length", TD_REF(S, length), kPositive, "m", "section length"),
                        1e-6, 100, "lengths are in m; no rotor section is longer than 100 m"),
                  1e-4, 20, "lengths are in m (typed in mm?)"),
        Plausible(Limit(Number<S>("od", TD_REF(S, od), kPositive, "m", "outer diameter"), 1e-5, 10,
                        "diameters are in m (typed in mm?); no rotor is 10 m across"),
                  1e-3, 3, "diameters are in m (typed in mm?)"),
        Limit(Number<S>("id", TD_REF(S, id), kNonNegative, "m", "inner diameter, below od"), 0, 10,
              "diameters are in m (typed in mm?); no rotor is 10 m across"),
        Integer<S>("elements", TD_REF(S, elements), 1, kMaxElementsPerSection,
                   "number of Timoshenko elements"),
    };
    for (auto& m : Material<S>("")) f.push_back(m);
    for (auto& field : f) field.info.structural = true;
    groups.push_back(List<S>(
        "rotor.shaft", Group::Kind::kIndexed,
        [](ProblemSpec& p) -> std::vector<S>& { return p.rotor.shaft; }, std::move(f)));
  }

  // rotor.disks.<name>
  {
    using D = DiskSpec;
    std::vector<Field> f{
        Number<D>("at", TD_REF(D, at), kAny, "m", "axial position (on a node)"),
        Plausible(Limit(Number<D>("mass", TD_REF(D, mass), kPositive, "kg", "mass"), 1e-9, 1e7,
                        "masses are in kg; no rotor disk weighs more than 1e7 kg"),
                  1e-4, 1e5, "masses are in kg"),
        Limit(Number<D>("Ip", TD_REF(D, Ip), kNonNegative, "kg m^2", "polar moment of inertia"), 0,
              1e8, "inertias are in kg m^2; no rotor disk comes near 1e8"),
        Limit(Number<D>("Id", TD_REF(D, Id), kNonNegative, "kg m^2",
                        "diametral moment of inertia about the disk's centre"),
              0, 1e8, "inertias are in kg m^2; no rotor disk comes near 1e8"),
    };
    for (auto& field : f) field.info.structural = true;
    groups.push_back(List<D>(
        "rotor.disks", Group::Kind::kNamed,
        [](ProblemSpec& p) -> std::vector<D>& { return p.rotor.disks; }, std::move(f)));
  }

  // supports.<name>
  {
    using S = SupportSpec;
    std::vector<Field> f{
        Structural(Number<S>("at", TD_REF(S, at), kAny, "m", "axial position")),
        Number<S>("kxx", TD_REF(S, kxx), kNonNegative, "N/m", "direct stiffness x"),
        Number<S>("kxy", TD_REF(S, kxy), kAny, "N/m", "cross-coupled stiffness"),
        Number<S>("kyx", TD_REF(S, kyx), kAny, "N/m", "cross-coupled stiffness"),
        Number<S>("kyy", TD_REF(S, kyy), kNonNegative, "N/m", "direct stiffness y"),
        Number<S>("cxx", TD_REF(S, cxx), kNonNegative, "N s/m", "direct damping x"),
        Number<S>("cxy", TD_REF(S, cxy), kAny, "N s/m", "cross-coupled damping"),
        Number<S>("cyx", TD_REF(S, cyx), kAny, "N s/m", "cross-coupled damping"),
        Number<S>("cyy", TD_REF(S, cyy), kNonNegative, "N s/m", "direct damping y"),
    };
    groups.push_back(List<S>(
        "supports", Group::Kind::kNamed,
        [](ProblemSpec& p) -> std::vector<S>& { return p.supports; }, std::move(f)));
  }

  // magnetic_bearings.<name>
  {
    using M = MagneticBearingSpec;
    const auto eq = [](const M& m) { return m.model == AM::kEquivalent; };
    const auto cs = [](const M& m) { return m.model == AM::kCurrentStiffness; };
    const char* eq_note = "only with the equivalent model {stiffness, damping}";
    const char* cs_note = "only with the current-stiffness model {ki, ks, gap, pid, current_max}";
    std::vector<Field> f{
        Choice<M>("type", TD_REF(M, type), "radial acts on x, y; axial on z"),
        Structural(Number<M>("at", TD_REF(M, at), kAny, "m", "axial position")),
        When<M>(
            Number<M>("stiffness", TD_REF(M, stiffness), kPositive, "N/m", "equivalent stiffness"),
            eq, eq_note),
        When<M>(Plausible(Number<M>("damping", TD_REF(M, damping), kNonNegative, "N s/m",
                                    "equivalent damping"),
                          0, 1e8, kDampingWhy),
                eq, eq_note),
        When<M>(Number<M>("ki", TD_REF(M, ki), kPositive, "N/A", "current stiffness"), cs, cs_note),
        When<M>(Number<M>("ks", TD_REF(M, ks), Bounds::AtMost(0.0), "N/m",
                          "displacement (negative) stiffness"),
                cs, cs_note),
        When<M>(Number<M>("gap", TD_REF(M, gap), kNonNegative, "m", "nominal air gap"), cs,
                cs_note),
        When<M>(Number<M>("pid.kp", TD_REF(M, pid.kp), kPositive, "A/m", "proportional gain"), cs,
                cs_note),
        When<M>(Number<M>("pid.ki", TD_REF(M, pid.ki), kNonNegative, "A/(m s)", "integral gain"),
                cs, cs_note),
        When<M>(Number<M>("pid.kd", TD_REF(M, pid.kd), kNonNegative, "A s/m", "derivative gain"),
                cs, cs_note),
        When<M>(Number<M>("pid.tf", TD_REF(M, pid.tf), kPositive, "s",
                          "derivative filter time constant"),
                cs, cs_note),
        When<M>(Number<M>("current_max", TD_REF(M, current_max), kNonNegative, "A",
                          "control current limit, 0 = unlimited"),
                cs, cs_note),
    };
    groups.push_back(List<M>(
        "magnetic_bearings", Group::Kind::kNamed,
        [](ProblemSpec& p) -> std::vector<M>& { return p.magnetic_bearings; }, std::move(f)));
  }

  // backup_bearings.<name>
  {
    using B = BackupBearingSpec;
    const auto housing = [](const B& b) { return b.housing.present; };
    const auto rolling = [](const B& b) { return b.type == B::Type::kRolling; };
    const char* housing_note = "only with a housing: {mass, stiffness, damping}";
    const char* race_note = "only on a rolling bearing (type: rolling)";
    std::vector<Field> f{
        Choice<B>("type", TD_REF(B, type), "sliding bush or rolling bearing"),
        Structural(Number<B>("at", TD_REF(B, at), kAny, "m", "axial position")),
        Plausible(
            Limit(Number<B>("clearance", TD_REF(B, clearance), kPositive, "m", "radial clearance"),
                  1e-9, 10, "the clearance is in m (typical 0.1e-3 .. 1e-3)"),
            1e-6, 5e-3, "the clearance is in m (typical 0.1e-3 .. 1e-3; typed in mm?)"),
        Plausible(Limit(Number<B>("journal_radius", TD_REF(B, journal_radius), kPositive, "m",
                                  "rotor journal radius"),
                        1e-5, 10, "the journal radius is in m (typed in mm?)"),
                  1e-3, 2, "the journal radius is in m (typed in mm?)"),
        Choice<B>("contact.law", TD_REF(B, contact.law), "linear or Hertzian contact"),
        Number<B>("contact.stiffness", TD_REF(B, contact.stiffness), kPositive, "N/m or N/m^1.5",
                  "contact stiffness"),
        Plausible(Number<B>("contact.damping", TD_REF(B, contact.damping), kNonNegative, "N s/m",
                            "contact damping"),
                  0, 1e8, kDampingWhy),
        Plausible(Limit(Number<B>("friction", TD_REF(B, friction), kNonNegative, "-",
                                  "Coulomb coefficient"),
                        0, 10, "a Coulomb coefficient above 10 is no friction law"),
                  0, 1, "dry friction coefficients lie in 0 .. 1"),
        Number<B>("friction_velocity", TD_REF(B, friction_velocity), kPositive, "m/s",
                  "regularisation slip velocity"),
        When<B>(Number<B>("housing.mass", TD_REF(B, housing.mass), kPositive, "kg", "housing mass"),
                housing, housing_note),
        When<B>(Number<B>("housing.stiffness", TD_REF(B, housing.stiffness), kPositive, "N/m",
                          "housing-to-ground stiffness"),
                housing, housing_note),
        When<B>(Plausible(Number<B>("housing.damping", TD_REF(B, housing.damping), kNonNegative,
                                    "N s/m", "housing-to-ground damping"),
                          0, 1e8, kDampingWhy),
                housing, housing_note),
        When<B>(Number<B>("inner_race.inertia", TD_REF(B, inner_race.inertia), kPositive, "kg m^2",
                          "polar inertia of the inner race"),
                rolling, race_note),
        When<B>(Number<B>("inner_race.drag_torque", TD_REF(B, inner_race.drag_torque), kNonNegative,
                          "N m", "drag torque opposing race spin"),
                rolling, race_note),
    };
    groups.push_back(List<B>(
        "backup_bearings", Group::Kind::kNamed,
        [](ProblemSpec& p) -> std::vector<B>& { return p.backup_bearings; }, std::move(f)));
  }

  // axial_backup_bearings.<name>
  {
    using A = AxialBackupBearingSpec;
    std::vector<Field> f{
        Structural(Number<A>("at", TD_REF(A, at), kAny, "m", "axial position")),
        Choice<A>("side", TD_REF(A, side), "which side the collar meets"),
        Plausible(
            Limit(Number<A>("radius", TD_REF(A, radius), kPositive, "m", "contact radius R_ABB"),
                  1e-5, 10, "the radius is in m (typed in mm?)"),
            1e-3, 2, "the radius is in m (typed in mm?)"),
        Plausible(Limit(Number<A>("airgap", TD_REF(A, airgap), kPositive, "m", "nominal airgap"),
                        1e-9, 10, "the airgap is in m (typical 0.1e-3 .. 1e-3)"),
                  1e-6, 5e-3, "the airgap is in m (typical 0.1e-3 .. 1e-3; typed in mm?)"),
        Number<A>("stiffness", TD_REF(A, stiffness), kPositive, "N/m", "K_ABB"),
        Plausible(Number<A>("damping", TD_REF(A, damping), kNonNegative, "N s/m", "C_ABB"), 0, 1e8,
                  kDampingWhy),
        Plausible(Limit(Number<A>("friction", TD_REF(A, friction), kNonNegative, "-", "mu_ABB"), 0,
                        10, "a Coulomb coefficient above 10 is no friction law"),
                  0, 1, "dry friction coefficients lie in 0 .. 1"),
        Number<A>("friction_velocity", TD_REF(A, friction_velocity), kPositive, "m/s",
                  "regularisation slip velocity"),
        Integer<A>("pads", TD_REF(A, pads), 0, kMaxPads, "0 = continuous ring, n >= 3 pads"),
        When<A>(
            Choice<A>("ring_model", TD_REF(A, ring_model), "ring law of the continuous ring"),
            [](const A& a) { return a.pads == 0; }, "only with pads: 0"),
        When<A>(
            Integer<A>("ring_points", TD_REF(A, ring_points), 2, kMaxRingPoints,
                       "Gauss-Legendre points over the seated arc"),
            [](const A& a) { return a.pads == 0 && a.ring_model == A::RingModel::kDistributed; },
            "only with pads: 0 and ring_model: distributed"),
    };
    groups.push_back(List<A>(
        "axial_backup_bearings", Group::Kind::kNamed,
        [](ProblemSpec& p) -> std::vector<A>& { return p.axial_backup_bearings; }, std::move(f)));
  }

  // loads
  {
    using L = LoadsSpec;
    std::vector<Field> f{
        Plausible(Number<L>("gravity[0]", TD_REF(L, gravity[0]), kAny, "m/s^2", "gravity, x"), -100,
                  100, "gravity is in m/s^2 (9.81 on earth)"),
        Plausible(Number<L>("gravity[1]", TD_REF(L, gravity[1]), kAny, "m/s^2", "gravity, y"), -100,
                  100, "gravity is in m/s^2 (9.81 on earth)"),
        Plausible(
            Number<L>("gravity[2]", TD_REF(L, gravity[2]), kAny, "m/s^2", "gravity, z (axial)"),
            -100, 100, "gravity is in m/s^2 (9.81 on earth)"),
        When<L>(
            Number<L>("axial_force", TD_REF(L, axial_force), kAny, "N",
                      "constant axial force along +z"),
            [](const L& l) { return l.axial_force_table.empty(); },
            "not with axial_force: {table}"),
    };
    groups.push_back(Single<L>(
        "loads", [](ProblemSpec& p) -> L& { return p.loads; }, std::move(f)));
  }
  {
    using U = UnbalanceSpec;
    std::vector<Field> f{
        Structural(Number<U>("at", TD_REF(U, at), kAny, "m", "axial position")),
        Number<U>("amount", TD_REF(U, amount), kNonNegative, "kg m", "unbalance"),
        Limit(Number<U>("phase_deg", TD_REF(U, phase_deg), kAny, "deg", "phase"), -1e6, 1e6,
              "a phase in degrees; beyond 1e6 the sine of it has lost its digits"),
    };
    groups.push_back(List<U>(
        "loads.unbalance", Group::Kind::kNamed,
        [](ProblemSpec& p) -> std::vector<U>& { return p.loads.unbalance; }, std::move(f)));
  }

  // drop
  {
    using D = DropSpec;
    std::vector<Field> f{
        Number<D>("time", TD_REF(D, time), kNonNegative, "s", "time of the drop"),
        Number<D>("decay", TD_REF(D, decay), kNonNegative, "s",
                  "force decay time constant, 0 = instant"),
        Choice<D>("drive", TD_REF(D, drive), "spin drive after the drop"),
    };
    groups.push_back(Single<D>(
        "drop", [](ProblemSpec& p) -> D& { return p.drop; }, std::move(f)));
  }

  // simulation
  {
    using S = SimulationSpec;
    std::vector<Field> f{
        Limit(Number<S>("duration", TD_REF(S, duration), kPositive, "s", "simulated time"), 0, 1e5,
              "a drop and run-down lasts minutes; 1e5 s is more than a day"),
        Limit(Number<S>("max_duration", TD_REF(S, max_duration), kPositive, "s",
                        "the cap of duration: until_stop"),
              0, 1e5, "a run-down lasts minutes; 1e5 s is more than a day"),
        Number<S>("sample_rate", TD_REF(S, sample_rate), kPositive, "Hz",
                  "f_s of the metrics (Vval)"),
        Number<S>("output_rate", TD_REF(S, output_rate), kNonNegative, "Hz",
                  "rate of the sample sink, 0 = sample_rate"),
        Integer<S>("output_digits", TD_REF(S, output_digits), 0, kMaxOutputDigits,
                   "significant digits of timeseries.csv, 0 = shortest round-trip"),
        Number<S>("max_wall_time", TD_REF(S, max_wall_time), kNonNegative, "s",
                  "wall-time budget of a run, 0 = no limit"),
        Plausible(
            Limit(Number<S>("rtol", TD_REF(S, rtol), kPositive, "-", "relative tolerance"), 0, 1,
                  "a relative tolerance above 1 accepts any step"),
            0, kLooseRtol,
            "the first-impact numbers (first contact, peak forces, the first Vval windows) are "
            "unconverged: their errors grow about 10x per decade of rtol, and already at 1e-6 the "
            "first-window Vval is 1 % off (docs/performance.md, tolerance study); the default is "
            "1e-7"),
        Number<S>("atol", TD_REF(S, atol), kPositive, "m", "absolute tolerance"),
        Number<S>("max_step", TD_REF(S, max_step), kNonNegative, "s",
                  "largest step, 0 = 1/sample_rate"),
        Number<S>("min_step", TD_REF(S, min_step), kPositive, "s",
                  "a step below this fails the run"),
        Integer<S>("max_steps", TD_REF(S, max_steps), 1, kMaxSteps,
                   "safety bound on accepted steps"),
        Number<S>("max_penetration", TD_REF(S, max_penetration), kNonNegative, "-",
                  "BB penetration bound, multiple of the clearance (0 = no check)"),
        Number<S>("max_abb_tilt", TD_REF(S, max_abb_tilt), kNonNegative, "-",
                  "ABB tilt bound R phi, multiple of the airgap (0 = no check)"),
        Choice<S>("rate_tolerance", TD_REF(S, rate_tolerance),
                  "absolute tolerance of the reduced rates"),
        Flag<S>("contact_events", TD_REF(S, contact_events),
                "contact starts located as integration events"),
    };
    groups.push_back(Single<S>(
        "simulation", [](ProblemSpec& p) -> S& { return p.simulation; }, std::move(f)));
  }

  // metrics
  {
    using M = MetricsSpec;
    std::vector<Field> f{
        Number<M>("window", TD_REF(M, window), kNonNegative, "s", "Vval window, 0 = whole record"),
    };
    groups.push_back(Single<M>(
        "metrics", [](ProblemSpec& p) -> M& { return p.metrics; }, std::move(f)));
  }

  // Patterns.
  for (auto& g : groups) {
    std::string base = g.prefix;
    if (g.kind == Group::Kind::kIndexed) base += "[i]";
    if (g.kind == Group::Kind::kNamed) base += ".<name>";
    for (auto& field : g.fields) {
      const bool bracket = field.key.front() == '[';
      field.info.pattern = base.empty() ? field.key : base + (bracket ? "" : ".") + field.key;
    }
  }
  return groups;
}

// ---------------------------------------------------------------------------------------------
// Paths

struct Step {
  std::string text;
  bool index = false;  ///< written [i] or all digits
};

bool AllDigits(std::string_view s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

SourceLocation Label(const ProblemSpec& spec) { return SourceLocation{spec.source_file}; }

std::vector<Step> SplitPath(const ProblemSpec& spec, std::string_view path) {
  std::vector<Step> steps;
  const auto bad = [&]() {
    throw InputError(Label(spec), std::string(path),
                     "a dotted key path such as loads.axial_force or rotor.shaft[0].od",
                     "'" + std::string(path) + "'");
  };
  if (path.empty() || path.back() == '.' || path.front() == '.') bad();
  std::size_t pos = 0;
  while (pos < path.size()) {
    std::size_t end = path.find_first_of(".[", pos);
    if (end == std::string_view::npos) end = path.size();
    if (end > pos) {
      const std::string_view key = path.substr(pos, end - pos);
      steps.push_back({std::string(key), AllDigits(key)});
    } else if (path[pos] == '.') {
      bad();
    }
    pos = end;
    while (pos < path.size() && path[pos] == '[') {
      const std::size_t close = path.find(']', pos);
      if (close == std::string_view::npos) bad();
      const std::string_view index = path.substr(pos + 1, close - pos - 1);
      if (!AllDigits(index)) bad();
      steps.push_back({std::string(index), true});
      pos = close + 1;
    }
    if (pos < path.size()) {
      if (path[pos] != '.') bad();
      ++pos;
      if (pos == path.size()) bad();
    }
  }
  return steps;
}

std::string JoinSteps(const std::vector<Step>& steps, std::size_t from, std::size_t to) {
  std::string s;
  for (std::size_t i = from; i < to; ++i) {
    if (steps[i].index)
      s += "[" + steps[i].text + "]";
    else
      s += (s.empty() ? "" : ".") + steps[i].text;
  }
  return s;
}

std::vector<std::string> PrefixSteps(const std::string& prefix) {
  std::vector<std::string> parts;
  std::size_t pos = 0;
  while (!prefix.empty() && pos <= prefix.size()) {
    const std::size_t dot = prefix.find('.', pos);
    parts.push_back(prefix.substr(pos, dot == std::string::npos ? std::string::npos : dot - pos));
    if (dot == std::string::npos) break;
    pos = dot + 1;
  }
  return parts;
}

bool Matches(const std::vector<Step>& steps, const std::vector<std::string>& prefix) {
  if (steps.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i)
    if (steps[i].index || steps[i].text != prefix[i]) return false;
  return true;
}

[[noreturn]] void FailUnknownPath(const ProblemSpec& spec, std::string_view path) {
  const std::vector<std::string> known = FieldPaths(spec);
  throw InputError(Label(spec), std::string(path), "a key of the problem", "no such key",
                   DidYouMeanHint(std::string(path), known));
}

}  // namespace

std::string Group::ItemPath(const ProblemSpec& spec, std::size_t i) const {
  switch (kind) {
    case Kind::kSingle:
      return prefix;
    case Kind::kIndexed:
      return prefix + "[" + std::to_string(i) + "]";
    case Kind::kNamed:
      return prefix + "." + name(spec, i);
  }
  return prefix;
}

std::string Group::KeyPath(const ProblemSpec& spec, std::size_t i, const Field& f) const {
  const std::string item = ItemPath(spec, i);
  if (item.empty()) return f.key;
  return item + (f.key.front() == '[' ? "" : ".") + f.key;
}

const std::vector<Group>& Groups() {
  static const std::vector<Group> groups = BuildGroups();
  return groups;
}

Slot Resolve(const ProblemSpec& spec, std::string_view path, bool require_active) {
  const std::vector<Step> steps = SplitPath(spec, path);
  // Longest prefix first: "rotor.shaft" before "rotor", every group before the root.
  std::vector<const Group*> order;
  for (const auto& g : Groups()) order.push_back(&g);
  std::stable_sort(order.begin(), order.end(), [](const Group* a, const Group* b) {
    return PrefixSteps(a->prefix).size() > PrefixSteps(b->prefix).size();
  });
  for (const Group* g : order) {
    const std::vector<std::string> prefix = PrefixSteps(g->prefix);
    if (!Matches(steps, prefix)) continue;
    std::size_t next = prefix.size();
    std::size_t index = 0;
    if (g->kind != Group::Kind::kSingle) {
      if (next >= steps.size()) FailUnknownPath(spec, path);
      const Step& item = steps[next];
      const std::size_t count = g->count(spec);
      if (g->kind == Group::Kind::kIndexed) {
        if (!item.index) FailUnknownPath(spec, path);
        std::size_t i = 0;
        const auto r = std::from_chars(item.text.data(), item.text.data() + item.text.size(), i);
        if (r.ec != std::errc() || i >= count) {
          throw InputError(Label(spec), g->prefix + "[" + item.text + "]",
                           "an index of " + g->prefix + " below " + std::to_string(count),
                           item.text);
        }
        index = i;
      } else {
        std::vector<std::string> names;
        for (std::size_t i = 0; i < count; ++i) names.push_back(g->name(spec, i));
        const auto it = std::find(names.begin(), names.end(), item.text);
        if (it == names.end()) {
          throw InputError(Label(spec), g->prefix + "." + item.text,
                           "the name of one of " + g->prefix + " (" + JoinNames(names) + ")",
                           "'" + item.text + "'", DidYouMeanHint(item.text, names));
        }
        index = static_cast<std::size_t>(it - names.begin());
      }
      ++next;
    }
    const std::string key = JoinSteps(steps, next, steps.size());
    for (const auto& f : g->fields) {
      if (f.key != key) continue;
      Slot slot{g, &f, index, g->KeyPath(spec, index, f)};
      const void* object = g->item(const_cast<ProblemSpec&>(spec), index);
      if (require_active && !f.IsActive(object)) {
        throw InputError(g->where(spec, index), slot.path, "a key in use in this problem",
                         "'" + f.key + "', which applies " + f.inactive_note);
      }
      return slot;
    }
    if (g->kind != Group::Kind::kSingle || !g->prefix.empty()) {
      // The prefix matched a group: suggest among its keys.
      std::vector<std::string> keys;
      for (const auto& f : g->fields) keys.push_back(f.key);
      const std::string item = g->ItemPath(spec, index);
      throw InputError(g->where(spec, index), std::string(path),
                       "a key of " + item + " (one of: " + JoinNames(keys) + ")", "'" + key + "'",
                       DidYouMeanHint(key, keys));
    }
  }
  FailUnknownPath(spec, path);
}

namespace {
/// "rotor.shaft[0].od" -> rotor, shaft, [0], od (indices keep their brackets).
std::vector<std::string> PathTokens(const std::string& path) {
  std::vector<std::string> tokens;
  std::string cur;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    if (c == '.' || c == '[') {
      if (!cur.empty()) tokens.push_back(cur);
      cur = c == '[' ? "[" : "";
    } else if (c == ']') {
      tokens.push_back(cur + "]");
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) tokens.push_back(cur);
  return tokens;
}
}  // namespace

namespace {
/// Fixed keys of maps directly under the map at `parent` (tokens), as the patterns know them.
std::vector<std::string> SectionKeysOf(const std::vector<std::string>& parent) {
  std::vector<std::string> keys;
  for (const auto& info : ProblemFields()) {
    const std::vector<std::string> pattern = PathTokens(info.pattern);
    // pattern = parent, section, next, ...: the section is a map when `next` is a key (a
    // fixed one or a component name), not an index.
    if (pattern.size() < parent.size() + 2) continue;
    bool match = true;
    for (std::size_t i = 0; i < parent.size() && match; ++i) {
      const std::string& p = pattern[i];
      if (p == "<name>")
        match = parent[i].front() != '[';
      else if (p == "[i]")
        match = parent[i].front() == '[';
      else
        match = p == parent[i];
    }
    const std::string& section = pattern[parent.size()];
    const std::string& next = pattern[parent.size() + 1];
    if (!match || section == "<name>" || section.front() == '[' || next.front() == '[') continue;
    if (std::find(keys.begin(), keys.end(), section) == keys.end()) keys.push_back(section);
  }
  return keys;
}
}  // namespace

std::vector<std::string> SectionKeys(const std::string& parent) {
  return SectionKeysOf(PathTokens(parent));
}

Refusal NumberExpectation(const Field& f, double value) {
  if (f.info.type == FieldType::kInteger) {
    const std::string at_least =
        "an integer >= " + std::to_string(static_cast<long long>(f.bounds.lower));
    if (!std::isfinite(value) || value != std::floor(value) || value < f.bounds.lower)
      return {at_least, ""};
    if (value > f.bounds.upper)
      return {f.info.Expected(), f.limit.why == Field::Range{}.why ? "" : f.limit.why};
    return {};
  }
  if (!std::isfinite(value)) return {"a finite number", ""};
  if (!f.bounds.Contains(value)) return {f.bounds.Describe(), ""};
  if (!f.limit.Contains(value)) {
    const std::string unit = f.info.units.empty() || f.info.units == "-" ? "" : " " + f.info.units;
    return {
        "a number in [" + FormatNumber(f.limit.lo) + ", " + FormatNumber(f.limit.hi) + "]" + unit,
        f.limit.why};
  }
  return {};
}

std::string PlausibilityWarning(const Field& f, double value, const std::string& path) {
  if (f.plausible.why.empty() || f.plausible.Contains(value)) return "";
  if (f.info.type == FieldType::kNumber && value == 0 && f.plausible.lo > 0) return "";
  const std::string unit = f.info.units.empty() || f.info.units == "-" ? "" : " " + f.info.units;
  return path + " = " + FormatNumber(value) + unit + " is outside the usual range [" +
         FormatNumber(f.plausible.lo) + ", " + FormatNumber(f.plausible.hi) + "]" + unit + ": " +
         f.plausible.why;
}

void CheckNumber(const Field& f, double value, const SourceLocation& where,
                 const std::string& path) {
  const Refusal r = NumberExpectation(f, value);
  if (!r.expected.empty()) throw InputError(where, path, r.expected, FormatNumber(value), r.hint);
}

}  // namespace schema

// ---------------------------------------------------------------------------------------------
// Public API

using schema::Groups;
using schema::Resolve;

const std::vector<FieldInfo>& ProblemFields() {
  static const std::vector<FieldInfo> fields = [] {
    std::vector<FieldInfo> out;
    for (const auto& g : Groups())
      for (const auto& f : g.fields) out.push_back(f.info);
    return out;
  }();
  return fields;
}

const FieldInfo& DescribeField(const ProblemSpec& spec, std::string_view path) {
  return Resolve(spec, path, false).field->info;
}

namespace {
std::vector<std::string> Paths(const ProblemSpec& spec, bool numeric_only) {
  std::vector<std::string> paths;
  for (const auto& g : Groups()) {
    const std::size_t n = g.count(spec);
    for (std::size_t i = 0; i < n; ++i) {
      const void* object = g.item(const_cast<ProblemSpec&>(spec), i);
      for (const auto& f : g.fields) {
        if (!f.IsActive(object)) continue;
        const bool numeric =
            f.info.type == FieldType::kNumber || f.info.type == FieldType::kInteger;
        if (numeric_only && !numeric) continue;
        paths.push_back(g.KeyPath(spec, i, f));
      }
    }
  }
  return paths;
}

void RequireNumeric(const schema::Slot& slot, const ProblemSpec& spec) {
  const FieldType t = slot.field->info.type;
  if (t == FieldType::kNumber || t == FieldType::kInteger) return;
  throw InputError(slot.group->where(spec, slot.index), slot.path, "a numeric key",
                   "a key holding " + slot.field->info.Expected(), "use GetText/SetText for it");
}
}  // namespace

std::vector<std::string> FieldPaths(const ProblemSpec& spec) { return Paths(spec, false); }
std::vector<std::string> NumericPaths(const ProblemSpec& spec) { return Paths(spec, true); }

double GetNumber(const ProblemSpec& spec, std::string_view path) {
  const schema::Slot slot = Resolve(spec, path);
  RequireNumeric(slot, spec);
  return slot.field->get_number(slot.group->item(const_cast<ProblemSpec&>(spec), slot.index));
}

void SetNumber(ProblemSpec* spec, std::string_view path, double value) {
  const schema::Slot slot = Resolve(*spec, path);
  RequireNumeric(slot, *spec);
  schema::CheckNumber(*slot.field, value, slot.group->where(*spec, slot.index), slot.path);
  slot.field->set_number(slot.group->item(*spec, slot.index), value);
}

std::vector<std::string> ProblemSectionKeys(const std::string& parent) {
  return schema::SectionKeys(parent);
}

std::string GetText(const ProblemSpec& spec, std::string_view path) {
  const schema::Slot slot = Resolve(spec, path);
  return slot.field->get_text(slot.group->item(const_cast<ProblemSpec&>(spec), slot.index));
}

void SetText(ProblemSpec* spec, std::string_view path, std::string_view value) {
  const schema::Slot slot = Resolve(*spec, path);
  const FieldInfo& info = slot.field->info;
  const SourceLocation where = slot.group->where(*spec, slot.index);
  void* object = slot.group->item(*spec, slot.index);
  if (info.type == FieldType::kNumber || info.type == FieldType::kInteger) {
    double v = 0;
    const std::string text(value);
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size())
      throw InputError(where, slot.path, info.Expected(), "'" + text + "'");
    schema::CheckNumber(*slot.field, v, where, slot.path);
    slot.field->set_number(object, v);
    return;
  }
  if (!slot.field->set_text(object, value)) {
    const std::string text(value);
    throw InputError(where, slot.path, info.Expected(), "'" + text + "'",
                     DidYouMeanHint(text, info.choices));
  }
}

}  // namespace touchdown::sim

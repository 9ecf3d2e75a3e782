#pragma once
/// Strict reading of YAML input files: problems, and the study (touchdown::optimize) and
/// identification (touchdown::identify) files, so that all of them report errors alike.
///
/// It exposes yaml-cpp types, so a target including it links `yaml-cpp` itself (as
/// touchdown::sim, touchdown::optimize and touchdown::identify do); the other public headers stay
/// free of it.
///
/// The reader knows, for every node, its dotted key path (`backup_bearings.BB1.contact.stiffness`,
/// sequence elements as `rotor.shaft[2]`) and where it came from (file:line:column, or the
/// `--set PATH=VALUE` override that put it there). Typed reads check the value and throw
/// InputError saying where, what was expected and what was found. A YamlMap remembers which keys
/// were asked for; CheckNoUnknownKeys() rejects the others with "did you mean ...".
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "touchdown/core/did_you_mean.h"
#include "touchdown/core/error.h"
#include "touchdown/core/number_text.h"
#include "touchdown/core/override.h"

namespace touchdown {

/// Closed or open numeric interval for checked number reads.
struct Bounds {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_open = false;  ///< true: value must be > lower (else >= lower)
  bool upper_open = false;  ///< true: value must be < upper (else <= upper)

  static Bounds Any() { return {}; }
  static Bounds Positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Bounds NonNegative() { return {0.0, std::numeric_limits<double>::infinity()}; }
  static Bounds AtLeast(double lo) { return {lo, std::numeric_limits<double>::infinity()}; }
  static Bounds AtMost(double hi) { return {-std::numeric_limits<double>::infinity(), hi}; }
  static Bounds Closed(double lo, double hi) { return {lo, hi}; }

  bool Contains(double v) const;
  /// "a number > 0", "a number in [0, 1.5]", "a number" ...
  std::string Describe(const std::string& noun = "a number") const;
};

/// Joins a parent key path and a map key ("" + "rotor" -> "rotor", "rotor" + "shaft" ->
/// "rotor.shaft").
std::string JoinKeyPath(const std::string& parent, const std::string& key);

/// Origin of one YAML tree: the file label and the overrides applied to it (for locations).
class YamlSource {
 public:
  explicit YamlSource(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }
  /// Records that the subtree at canonical key path `path` was set by `label` ("--set P=V").
  void AddOverride(const std::string& path, const std::string& label);
  /// Where the node at `path` with yaml-cpp mark `mark` came from: the last override whose path
  /// is `path` or a parent of it, else file:line:col (1-based; unknown parts omitted).
  SourceLocation Locate(const std::string& path, const YAML::Mark& mark) const;

 private:
  struct Applied {
    std::string path;
    std::string label;
  };
  std::string file_;
  std::vector<Applied> overrides_;
};

class YamlMap;

/// One node of the tree with its key path and origin. Cheap to copy (handles).
class YamlValue {
 public:
  YamlValue(YAML::Node node, std::string path, std::shared_ptr<const YamlSource> source,
            YAML::Mark fallback_mark = YAML::Mark::null_mark());

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const std::shared_ptr<const YamlSource>& source() const { return source_; }
  SourceLocation where() const;

  bool IsNull() const { return node_.IsNull(); }
  bool IsScalar() const { return node_.IsScalar(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsMap() const { return node_.IsMap(); }

  /// What the node is, for "found ...": "a map", "a sequence", "an empty value", "-3", "'abc'".
  std::string Describe() const;

  /// Throws InputError at this node. `found` empty: Describe().
  [[noreturn]] void Fail(const std::string& expected, const std::string& found = "",
                         const std::string& hint = "") const;

  /// A finite number inside `bounds`.
  double AsNumber(const Bounds& bounds = Bounds::Any()) const;
  /// An integral number in [min, max] (written 3, 3.0 or 2e8).
  long AsInteger(long min = std::numeric_limits<long>::min(),
                 long max = std::numeric_limits<long>::max()) const;
  /// YAML boolean (true/false, yes/no, on/off).
  bool AsBool() const;
  /// Any scalar, as written.
  std::string AsString() const;
  /// A scalar equal to one of `allowed` (case-sensitive); "did you mean" otherwise.
  std::string AsChoice(const std::vector<std::string>& allowed) const;
  /// Elements of a sequence, paths `path[i]`.
  std::vector<YamlValue> AsSequence() const;
  /// A sequence of numbers inside `bounds`; `count` > 0 requires exactly that many.
  std::vector<double> AsNumbers(std::size_t count = 0, const Bounds& bounds = Bounds::Any()) const;
  /// A sequence of scalars (e.g. component names).
  std::vector<std::string> AsStrings() const;
  /// The node as a strict map (duplicate and non-scalar keys are errors).
  YamlMap AsMap() const;

 private:
  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const YamlSource> source_;
  YAML::Mark fallback_mark_;  ///< used when the node itself has no useful mark (null values)
};

/// A YAML map that records which keys the reader asked for.
/// Copies share that record, so a YamlMap can be passed by value to helper functions.
class YamlMap {
 public:
  struct Entry {
    std::string key;
    SourceLocation key_where;  ///< location of the key text itself
    YamlValue value;
  };

  explicit YamlMap(const YamlValue& map);  ///< throws InputError unless map.IsMap()

  const YamlValue& value() const { return map_; }
  const std::string& path() const { return map_.path(); }
  SourceLocation where() const { return map_.where(); }
  std::string KeyPath(const std::string& key) const { return JoinKeyPath(path(), key); }

  /// Declares keys as known without reading them (e.g. keys of a branch not taken).
  void Allow(const std::vector<std::string>& keys) const;
  /// True if present. Declares the key known.
  bool Has(const std::string& key) const;
  /// The value if present. Declares the key known.
  std::optional<YamlValue> Find(const std::string& key) const;
  /// The value of a required key; missing: InputError (or, if a present unknown key is a typo of
  /// it, the unknown-key error for that one). `what` describes the key in the message.
  YamlValue Get(const std::string& key, const std::string& what = "") const;
  /// Location of the key text of a present key (the map's location if absent).
  SourceLocation KeyWhere(const std::string& key) const;

  // Typed reads: the first form requires the key, the second returns `fallback` when absent.
  double Number(const std::string& key, const Bounds& bounds = Bounds::Any()) const;
  double Number(const std::string& key, double fallback, const Bounds& bounds) const;
  long Integer(const std::string& key, long min, long max) const;
  long Integer(const std::string& key, long fallback, long min, long max) const;
  bool Bool(const std::string& key) const;
  bool Bool(const std::string& key, bool fallback) const;
  std::string String(const std::string& key) const;
  std::string String(const std::string& key, const std::string& fallback) const;
  std::string Choice(const std::string& key, const std::vector<std::string>& allowed) const;
  std::string Choice(const std::string& key, const std::vector<std::string>& allowed,
                     const std::string& fallback) const;
  std::vector<YamlValue> Sequence(const std::string& key) const;
  YamlMap Map(const std::string& key) const;
  std::optional<YamlMap> OptionalMap(const std::string& key) const;

  /// All entries in file order; declares every key known (for maps keyed by component name).
  std::vector<Entry> Entries() const;

  /// Throws InputError for the first present key (file order) that was never asked for, with
  /// the known keys and a "did you mean" hint.
  /// Every unknown key is listed (one line each, at most kMaxListedErrors), the first line
  /// being the first one's message.
  void CheckNoUnknownKeys() const;

 private:
  struct State {
    std::vector<Entry> entries;
    std::unordered_map<std::string, std::size_t> index;  ///< key -> position in entries
    std::vector<std::string> known;                      ///< in the order first asked for
    std::unordered_set<std::string> known_set;           ///< the same, for lookup
  };
  const Entry* FindEntry(const std::string& key) const;
  void Declare(const std::string& key) const;
  [[noreturn]] void FailUnknown(const Entry& entry) const;
  InputError UnknownKeyError(const Entry& entry) const;

  YamlValue map_;
  std::shared_ptr<State> state_;
};

/// A parsed YAML tree plus its origin; overrides are applied to the tree before reading.
class YamlDocument {
 public:
  /// Reads and parses a file; a missing/unreadable file or a syntax error throws InputError.
  static YamlDocument FromFile(const std::string& path);
  /// Parses text; `file_label` names it in messages.
  static YamlDocument FromString(const std::string& text, const std::string& file_label);

  /// Sets the node at dotted `path` to `value`. Map keys walk maps (components by name), `[i]`
  /// or a plain number indexes sequences. Intermediate keys must exist (InputError with "did you
  /// mean" otherwise); the final map key may be new (the strict reader then judges it). Nodes
  /// under `path` are reported as coming from `label`.
  /// `sections(p)`: the keys of the maps the caller's schema knows directly under the map at
  /// canonical path p ("" = top level). A missing (or empty) intermediate key among them is
  /// created as an empty map instead of being an error; the error for another missing key
  /// lists them and may suggest one.
  using SectionKeysFn = std::function<std::vector<std::string>(const std::string& parent)>;
  void ApplyOverride(const std::string& path, const YAML::Node& value, const std::string& label,
                     const SectionKeysFn& sections = nullptr);
  /// `--set PATH=VALUE`: VALUE parsed as YAML, label "--set PATH=VALUE".
  void ApplyOverride(const Override& override, const SectionKeysFn& sections = nullptr);

  YamlValue Root() const;
  const YAML::Node& tree() const { return root_; }
  const std::string& file() const { return source_->file(); }

 private:
  YamlDocument(YAML::Node root, std::shared_ptr<YamlSource> source)
      : root_(std::move(root)), source_(std::move(source)) {}
  YAML::Node root_;
  std::shared_ptr<YamlSource> source_;
};

/// Most errors listed in one message (the rest are counted).
constexpr std::size_t kMaxListedErrors = 50;

/// Largest input file read (a problem is a few kB; parsing is linear, about 35 ms per 1000
/// lines in yaml-cpp).
constexpr std::uintmax_t kMaxInputFileBytes = 16u << 20;

/// Joins error messages one per line, the first line first, at most kMaxListedErrors listed.
std::string JoinErrors(const std::vector<std::string>& messages);

/// Parses YAML text; syntax errors become InputError at file_label:line:col.
YAML::Node ParseYaml(const std::string& text, const std::string& file_label);

}  // namespace touchdown

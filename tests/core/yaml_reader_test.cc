#include "touchdown/core/yaml_reader.h"

#include <fstream>

#include "util/test_util.h"

namespace touchdown::sim {
namespace {

using ::touchdown::testing::IsNear;

YamlMap RootMap(const std::string& text) {
  return YamlDocument::FromString(text, "t.yaml").Root().AsMap();
}

TEST(YamlReaderText, EditDistanceCountsTranspositionAsOne) {
  EXPECT_EQ(EditDistance("", ""), 0);
  EXPECT_EQ(EditDistance("abc", ""), 3);
  EXPECT_EQ(EditDistance("stifness", "stiffness"), 1);
  EXPECT_EQ(EditDistance("frcition", "friction"), 1);
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
}

TEST(YamlReaderText, ClosestMatchFindsPlausibleTyposOnly) {
  const std::vector<std::string> keys{"stiffness", "damping", "friction", "at"};
  EXPECT_EQ(ClosestMatch("stifness", keys), "stiffness");
  EXPECT_EQ(ClosestMatch("Damping", keys), "damping");
  EXPECT_EQ(ClosestMatch("position", keys), "");
  EXPECT_EQ(ClosestMatch("xy", keys), "");
  EXPECT_EQ(DidYouMeanHint("fricton", keys), "did you mean 'friction'?");
  EXPECT_EQ(DidYouMeanHint("zzzzzz", keys), "");
}

TEST(YamlReaderText, BoundsDescribeThemselves) {
  EXPECT_EQ(Bounds::Any().Describe(), "a number");
  EXPECT_EQ(Bounds::Positive().Describe(), "a number > 0");
  EXPECT_EQ(Bounds::NonNegative().Describe(), "a number >= 0");
  EXPECT_EQ(Bounds::AtMost(0).Describe(), "a number <= 0");
  EXPECT_EQ(Bounds::Closed(0, 1.5).Describe(), "a number in [0, 1.5]");
  EXPECT_TRUE(Bounds::Positive().Contains(1e-30));
  EXPECT_FALSE(Bounds::Positive().Contains(0.0));
  EXPECT_TRUE(Bounds::NonNegative().Contains(0.0));
  EXPECT_EQ(FormatNumber(0.25), "0.25");
  EXPECT_EQ(JoinKeyPath("", "rotor"), "rotor");
  EXPECT_EQ(JoinKeyPath("rotor", "shaft"), "rotor.shaft");
}

TEST(YamlReaderValues, TypedReadsReturnCheckedValues) {
  const YamlMap m = RootMap(
      "x: 2.5e3\nn: 4\nbig: 2e8\nflag: yes\nname: BB1\nkind: axial\nv: [1, 2, 3]\n"
      "names: [a, b]\n");
  EXPECT_EQ(m.Number("x", Bounds::Positive()), 2500.0);
  EXPECT_EQ(m.Number("missing", 7.0, Bounds::Any()), 7.0);
  EXPECT_EQ(m.Integer("n", 1, 10), 4);
  EXPECT_EQ(m.Integer("big", 1, std::numeric_limits<long>::max()), 200000000L);
  EXPECT_TRUE(m.Bool("flag"));
  EXPECT_FALSE(m.Bool("absent", false));
  EXPECT_EQ(m.String("name"), "BB1");
  EXPECT_EQ(m.Choice("kind", {"radial", "axial"}), "axial");
  EXPECT_EQ(m.Get("v").AsNumbers(3), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(m.Get("names").AsStrings(), (std::vector<std::string>{"a", "b"}));
  m.CheckNoUnknownKeys();
}

TEST(YamlReaderValues, WrongTypeNamesLocationPathExpectedAndFound) {
  const YamlMap root = RootMap("a:\n  b: {c: hello, d: {e: 1}, f: [1, 2]}\n");
  const YamlMap b = root.Map("a").Map("b");
  TD_EXPECT_THROW_WITH(b.Number("c"), InputError, "t.yaml:2:10", "a.b.c", "expected a number",
                       "found 'hello'");
  TD_EXPECT_THROW_WITH(b.Sequence("d"), InputError, "t.yaml:2:20", "a.b.d", "expected a sequence",
                       "found a map");
  TD_EXPECT_THROW_WITH(b.Map("f"), InputError, "a.b.f", "expected a map", "found a sequence");
  TD_EXPECT_THROW_WITH(b.Get("f").AsNumbers(3), InputError, "a sequence of 3 numbers",
                       "found a sequence of 2 elements");
  EXPECT_EQ(b.Get("f").AsSequence()[1].AsString(), "2");
  TD_EXPECT_THROW_WITH(b.Number("f"), InputError, "expected a number, found a sequence");
}

TEST(YamlReaderValues, RangeIntegerBoolAndChoiceChecks) {
  const YamlMap m = RootMap("neg: -3\nhalf: 2.5\nbig: 20\nword: maybe\nlaw: hertzz\nnan: .nan\n");
  TD_EXPECT_THROW_WITH(m.Number("neg", Bounds::Positive()), InputError, "t.yaml:1:6", "neg",
                       "expected a number > 0", "found -3");
  TD_EXPECT_THROW_WITH(m.Integer("half", 1, 10), InputError, "expected an integer >= 1",
                       "found 2.5");
  TD_EXPECT_THROW_WITH(m.Integer("big", 1, 10), InputError, "expected an integer in [1, 10]",
                       "found 20");
  TD_EXPECT_THROW_WITH(m.Integer("neg", 1, std::numeric_limits<long>::max()), InputError,
                       "expected an integer >= 1", "found -3");
  TD_EXPECT_THROW_WITH(m.Bool("word"), InputError, "expected true or false", "found 'maybe'");
  TD_EXPECT_THROW_WITH(m.Choice("law", {"linear", "hertz"}), InputError, "t.yaml:5:6",
                       "expected one of linear, hertz", "found 'hertzz'", "did you mean 'hertz'?");
  TD_EXPECT_THROW_WITH(m.Number("nan"), InputError, "expected a finite number");
}

TEST(YamlReaderMaps, UnknownKeyGetsDidYouMeanAndKnownKeys) {
  const YamlMap root = RootMap("bb:\n  stiffness: 1\n  dampign: 2\n");
  const YamlMap bb = root.Map("bb");
  bb.Number("stiffness");
  bb.Number("damping", 0.0, Bounds::Any());
  TD_EXPECT_THROW_WITH(bb.CheckNoUnknownKeys(), InputError, "t.yaml:3:3", "bb.dampign",
                       "expected a key of bb (one of: stiffness, damping)",
                       "found unknown key 'dampign'", "did you mean 'damping'?");
}

TEST(YamlReaderMaps, MissingKeyPrefersTypoOfItOverMissing) {
  const YamlMap root = RootMap("c: {stifness: 1}\nd: {x: 1}\n");
  TD_EXPECT_THROW_WITH(root.Map("c").Number("stiffness"), InputError, "c.stifness",
                       "unknown key 'stifness'", "did you mean 'stiffness'?");
  TD_EXPECT_THROW_WITH(root.Map("d").Get("length", "m"), InputError, "t.yaml:2:4", "d.length",
                       "expected required key 'length' (m)", "found no such key");
}

TEST(YamlReaderMaps, DuplicateAndNonScalarKeysAreErrors) {
  TD_EXPECT_THROW_WITH(RootMap("a: 1\nb: 2\na: 3\n"), InputError, "t.yaml:3:1", "a",
                       "expected each key once", "first given at t.yaml:1:1");
  TD_EXPECT_THROW_WITH(RootMap("? [1, 2]\n: 3\n"), InputError, "expected a plain key");
}

TEST(YamlReaderMaps, EntriesKeepFileOrderAndKeyLocations) {
  const YamlMap root = RootMap("comps:\n  Z: {at: 1}\n  A: {at: 2}\n  M: {at: 3}\n");
  const auto& entries = root.Map("comps").Entries();
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(entries[0].key, "Z");
  EXPECT_EQ(entries[1].key, "A");
  EXPECT_EQ(entries[2].key, "M");
  EXPECT_EQ(entries[1].key_where.ToString(), "t.yaml:3:3");
  EXPECT_EQ(entries[1].value.path(), "comps.A");
  EXPECT_EQ(entries[2].value.AsMap().Number("at"), 3.0);
}

TEST(YamlReaderMaps, SequenceElementsHaveIndexedPaths) {
  const YamlMap root = RootMap("s:\n  - {l: 1}\n  - {l: -2}\n");
  const auto items = root.Sequence("s");
  ASSERT_EQ(items.size(), 2u);
  EXPECT_EQ(items[1].path(), "s[1]");
  TD_EXPECT_THROW_WITH(items[1].AsMap().Number("l", Bounds::Positive()), InputError, "t.yaml:3:9",
                       "s[1].l", "found -2");
}

TEST(YamlReaderMaps, EmptyValueIsReportedAtItsKey) {
  const YamlMap root = RootMap("a: 1\nb:\nc: 2\n");
  TD_EXPECT_THROW_WITH(root.Number("b"), InputError, "t.yaml:2:1", "b", "found an empty value");
}

TEST(YamlReaderDocument, SyntaxErrorBecomesInputErrorWithLineAndColumn) {
  TD_EXPECT_THROW_WITH(YamlDocument::FromString("a: [1, 2\nb: 3\n", "bad.yaml"), InputError,
                       "bad.yaml:2:2", "expected valid YAML", "syntax error");
}

TEST(YamlReaderDocument, MissingFileIsInputError) {
  TD_EXPECT_THROW_WITH(YamlDocument::FromFile("/nonexistent/dir/p.yaml"), InputError,
                       "/nonexistent/dir/p.yaml", "no such file");
}

// A name longer than the OS allows (ENAMETOOLONG): the OS's reason, not "no such file".
TEST(YamlReaderDocument, UnstatablePathSaysWhy) {
  TD_EXPECT_THROW_WITH(YamlDocument::FromFile(std::string(5000, 'p') + ".yaml"), InputError,
                       "an existing YAML file", "cannot be read", "too long");
}

TEST(YamlReaderDocument, ReadsAFile) {
  const std::string path = ::testing::TempDir() + "yaml_reader_test.yaml";
  {
    std::ofstream out(path);
    out << "a: 1\nb:\n  c: x\n";
  }
  const YamlDocument doc = YamlDocument::FromFile(path);
  EXPECT_EQ(doc.file(), path);
  const std::string where = path + ":3:6";
  TD_EXPECT_THROW_WITH(doc.Root().AsMap().Map("b").Number("c"), InputError, where.c_str(), "b.c");
}

TEST(YamlReaderOverride, SetsExistingNewAndIndexedValues) {
  YamlDocument doc = YamlDocument::FromString(
      "bb:\n  BB1: {friction: 0.1}\nshaft:\n  - {od: 1}\n  - {od: 2}\n", "t.yaml");
  doc.ApplyOverride({"bb.BB1.friction", "0.3"});
  doc.ApplyOverride({"bb.BB1.extra", "[1, 2]"});
  doc.ApplyOverride({"shaft[1].od", "5"});
  doc.ApplyOverride({"shaft.0.od", "{a: 1}"});
  const YamlMap root = doc.Root().AsMap();
  const YamlMap bb1 = root.Map("bb").Map("BB1");
  EXPECT_EQ(bb1.Number("friction"), 0.3);
  EXPECT_EQ(bb1.Get("extra").AsNumbers(2), (std::vector<double>{1, 2}));
  const auto shaft = root.Sequence("shaft");
  EXPECT_EQ(shaft[1].AsMap().Number("od"), 5.0);
  EXPECT_TRUE(shaft[0].AsMap().Get("od").IsMap());
  // Values that came from an override are reported as such, not at a file line.
  TD_EXPECT_THROW_WITH(shaft[0].AsMap().Number("od"), InputError, "--set shaft.0.od={a: 1}",
                       "shaft[0].od", "expected a number", "found a map");
  const YamlMap fresh = doc.Root().AsMap().Map("bb").Map("BB1");
  fresh.Number("friction");
  TD_EXPECT_THROW_WITH(fresh.CheckNoUnknownKeys(), InputError, "--set bb.BB1.extra=[1, 2]",
                       "bb.BB1.extra", "unknown key 'extra'");
}

TEST(YamlReaderOverride, LaterOverrideOfParentWins) {
  YamlDocument doc = YamlDocument::FromString("loads: {axial_force: 1}\n", "t.yaml");
  doc.ApplyOverride({"loads.axial_force", "2"});
  doc.ApplyOverride({"loads", "{axial_force: x}"});
  TD_EXPECT_THROW_WITH(doc.Root().AsMap().Map("loads").Number("axial_force"), InputError,
                       "--set loads={axial_force: x}", "loads.axial_force", "found 'x'");
}

TEST(YamlReaderOverride, MissingIntermediateKeyIsErrorWithDidYouMean) {
  YamlDocument doc =
      YamlDocument::FromString("backup_bearings:\n  BB1: {friction: 0.1}\n", "t.yaml");
  TD_EXPECT_THROW_WITH(doc.ApplyOverride({"backup_bearings.BB2.friction", "0.2"}), InputError,
                       "--set backup_bearings.BB2.friction=0.2", "backup_bearings.BB2",
                       "an existing key of backup_bearings (one of: BB1)", "no key 'BB2'",
                       "did you mean 'BB1'?");
  TD_EXPECT_THROW_WITH(doc.ApplyOverride({"backup_bearings.BB1.friction.x", "1"}), InputError,
                       "backup_bearings.BB1.friction.x",
                       "expected a map at "
                       "backup_bearings.BB1.friction",
                       "found 0.1");
  TD_EXPECT_THROW_WITH(doc.ApplyOverride({"a..b", "1"}), InputError, "a dotted key path");
  TD_EXPECT_THROW_WITH(doc.ApplyOverride({"x", "[1, 2"}), InputError, "--set x=[1, 2",
                       "syntax error");
}

TEST(YamlReaderOverride, IndexOutOfRangeIsError) {
  YamlDocument doc = YamlDocument::FromString("s: [1, 2]\n", "t.yaml");
  TD_EXPECT_THROW_WITH(doc.ApplyOverride({"s[2]", "3"}), InputError, "s[2]",
                       "an index of s below 2");
}

TEST(YamlReaderOverride, HugeIndexIsAnInputError) {
  YamlDocument doc = YamlDocument::FromString("s: [1, 2]\n", "t.yaml");
  TD_EXPECT_THROW_WITH(doc.ApplyOverride({"s[99999999999999999999999]", "3"}), InputError,
                       "an index of s below 2");
  TD_EXPECT_THROW_WITH(doc.ApplyOverride({"s.18446744073709551616", "3"}), InputError,
                       "an index of s below 2");
}

TEST(YamlReaderNumbers, IntegersBeyondLongAreInputErrors) {
  const YamlMap root = RootMap("a: 9.3e18\nb: -9.3e18\nc: 9223372036854775807\nd: 1e300\n");
  for (const char* key : {"a", "b", "c", "d"}) {
    TD_EXPECT_THROW_WITH(root.Get(key).AsInteger(), InputError, key, "expected an integer");
  }
  EXPECT_EQ(RootMap("a: 4611686018427387904\n").Get("a").AsInteger(), 4611686018427387904L);
}

TEST(YamlReaderDocument, InvalidUtf8IsReportedWithLineAndByte) {
  TD_EXPECT_THROW_WITH(YamlDocument::FromString("a: 1\nname: caf\xE9\n", "u.yaml"), InputError,
                       "u.yaml:2:10", "expected UTF-8 text", "the byte 0xE9");
  // Overlong form, surrogate, truncated sequence.
  for (const char* bad : {"a: \xC0\xAF\n", "a: \xED\xA0\x80\n", "a: \xE2\x82\n"}) {
    TD_EXPECT_THROW_WITH(YamlDocument::FromString(bad, "u.yaml"), InputError, "u.yaml:1:4",
                         "not valid UTF-8");
  }
  EXPECT_NO_THROW(
      YamlDocument::FromString("name: caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80\n", "u.yaml"));
  YamlDocument doc = YamlDocument::FromString("a: 1\n", "t.yaml");
  TD_EXPECT_THROW_WITH(doc.ApplyOverride({"a", "\xFF"}), InputError, "--set a=", "0xFF");
}

TEST(YamlReaderDocument, AliasesTagsAndSecondDocumentsAreErrors) {
  TD_EXPECT_THROW_WITH(YamlDocument::FromString("m: &steel {E: 1}\nn: *steel\n", "a.yaml"),
                       InputError, "a.yaml:2:4", "expected no YAML aliases", "a --set on one");
  TD_EXPECT_THROW_WITH(YamlDocument::FromString("a: !custom 5\n", "a.yaml"), InputError,
                       "a.yaml:1:4", "expected no YAML tags", "'!custom'");
  TD_EXPECT_THROW_WITH(YamlDocument::FromString("a: !!str 5\n", "a.yaml"), InputError,
                       "no YAML tags");
  TD_EXPECT_THROW_WITH(YamlDocument::FromString("a: 1\n---\nb: 2\n", "a.yaml"), InputError,
                       "a.yaml:2:", "expected one YAML document", "a second document");
  TD_EXPECT_THROW_WITH(YamlDocument::FromString("a: 1\n---\nb: [\n", "a.yaml"), InputError,
                       "expected one YAML document");
  // An anchor nobody refers to, quoted scalars and an explicit document start are fine.
  EXPECT_NO_THROW(YamlDocument::FromString("---\na: &x 1\nb: 'q'\nc: \"d\"\n...\n", "a.yaml"));
}

TEST(YamlReaderMaps, ManyKeysLoadInLinearTime) {
  // 30 000 distinct keys and one repeated: the duplicate check is a hash lookup (a linear
  // search per key made 100 000 keys take 32 s; now about 1 s here, most of it yaml-cpp).
  std::string text;
  for (int i = 0; i < 30000; ++i) text += "k" + std::to_string(i) + ": 1\n";
  text += "k17: 2\n";
  TD_EXPECT_THROW_WITH(RootMap(text), InputError, "t.yaml:30001:1", "each key once",
                       "first given at t.yaml:18:1");
}

}  // namespace
}  // namespace touchdown::sim

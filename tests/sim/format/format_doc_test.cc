// The key tables of docs/problem-format.md are the ones the description (format/describe.h)
// gives: a table there that differs from the generated one fails here. After changing the
// description, regenerate them with
//   TOUCHDOWN_UPDATE_DOCS=1 ./build/bin/sim_tests --gtest_filter='FormatDoc*'
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "format/doc_tables.h"
#include "util/test_util.h"

namespace touchdown::sim::format {
namespace {

const std::string kDocPath = std::string(TOUCHDOWN_SOURCE_DIR) + "/docs/problem-format.md";

std::string ReadDoc() {
  std::ifstream in(kDocPath);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(FormatDoc, KeyTablesAreTheDescriptions) {
  const std::string doc = ReadDoc();
  ASSERT_FALSE(doc.empty()) << kDocPath;
  std::vector<std::string> missing;
  const std::string generated = WithDocTables(doc, &missing);
  if (std::getenv("TOUCHDOWN_UPDATE_DOCS") != nullptr && generated != doc) {
    std::ofstream(kDocPath) << generated;
    GTEST_SKIP() << "rewrote the tables of " << kDocPath;
  }
  for (const auto& id : missing)
    ADD_FAILURE() << "no <!-- format-table: " << id << " --> ... <!-- /format-table --> in "
                  << kDocPath;
  // Table by table, so that a failure names the table and shows it.
  for (const DocTable& t : DocTables()) {
    const std::string open = "<!-- format-table: " + t.id + " -->\n";
    const std::size_t begin = doc.find(open);
    if (begin == std::string::npos) continue;  // reported above
    const std::size_t from = begin + open.size();
    const std::string in_doc = doc.substr(from, doc.find("<!-- /format-table -->", from) - from);
    EXPECT_EQ(in_doc, t.text) << "the table " << t.id << " of docs/problem-format.md differs "
                              << "from the description; regenerate with TOUCHDOWN_UPDATE_DOCS=1";
  }
}

TEST(FormatDoc, EveryStructHasATable) {
  std::vector<std::string> ids;
  for (const DocTable& t : DocTables()) ids.push_back(t.id);
  for (const char* id : {"top",
                         "rotor",
                         "rotor.material",
                         "rotor.shaft",
                         "rotor.disks",
                         "rotor.damping",
                         "rotor.reduction",
                         "supports",
                         "magnetic_bearings",
                         "magnetic_bearings.pid",
                         "backup_bearings",
                         "backup_bearings.contact",
                         "backup_bearings.housing",
                         "backup_bearings.inner_race",
                         "axial_backup_bearings",
                         "loads",
                         "loads.unbalance",
                         "drop",
                         "simulation",
                         "metrics"}) {
    EXPECT_NE(std::find(ids.begin(), ids.end(), id), ids.end()) << id;
  }
}

}  // namespace
}  // namespace touchdown::sim::format

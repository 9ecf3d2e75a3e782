#pragma once
// The key tables of docs/problem-format.md, generated from the description (format/describe.h).
// The document holds each table between `<!-- format-table: ID -->` and
// `<!-- /format-table -->`; tests/sim/format_doc_test.cc fails when a table there differs from
// the one generated here (and rewrites them with TOUCHDOWN_UPDATE_DOCS=1).
#include <string>
#include <vector>

namespace touchdown::sim::format {

struct DocTable {
  std::string id;    ///< "top", "rotor", "rotor.shaft", "backup_bearings.contact", ...
  std::string text;  ///< the Markdown table, one line per row, ending in '\n'
};

/// Every table, in file order.
std::vector<DocTable> DocTables();

/// `doc` with the text between each table marker replaced by the generated table; `missing`
/// gets the ids of generated tables without a marker in `doc`.
std::string WithDocTables(const std::string& doc, std::vector<std::string>* missing);

}  // namespace touchdown::sim::format

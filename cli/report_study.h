#pragma once
/// `touchdown report`: the data of the study pages (sweep, sensitivity, optimize) and of the
/// identification page, read from the files those commands write (docs/optimize.md,
/// docs/identify.md) by their real column names and JSON keys. Private to the report library.
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "report_data.h"

namespace touchdown::cli::report {

/// Which study command wrote history.csv, from its header: "optimize" (columns `kind` and
/// `best_objective`), "sweep" (a `failed` column), "sensitivity" (`<metric>.mean` columns and
/// `status`), or "" when it is none of these.
std::string HistoryCommand(const Table& history);

/// Adds to `data` what the study and identification pages need, from the files of `dir` in
/// `present`: sweep, history (+ history_command), sensitivity, optimize_result, best_yaml,
/// evaluations {rows, truncated, status {name: count}, failures [{point, scenario, member,
/// reason}] (first 20), metrics, table (only when no other study table exists)},
/// identification {result, fit {drops [{drop, channels {name: {t, measured, simulated,
/// residual}}}]}}; appends the kinds found (sweep, sensitivity, optimization, study,
/// identification) to `kinds` and what a user must know (a failed, interrupted or killed study,
/// failed simulations, a truncated file, an unidentifiable fit) to `warnings`. A study table
/// that ends inside a line (a study killed while writing it) is read up to its last complete
/// line, with a warning. Throws touchdown::InputError for a file that does not parse.
void CollectStudyData(const std::string& dir, const std::set<std::string>& present,
                      const CollectOptions& options, nlohmann::ordered_json* data,
                      nlohmann::ordered_json* kinds, nlohmann::ordered_json* warnings);

}  // namespace touchdown::cli::report

#pragma once
/// Checked output for every command (the one place the CLI writes files or standard output).
///
/// - Every write is checked: a full disk, a file-size limit, a directory where a file should be,
///   an unwritable directory or a full standard output ends the command with exit status 1 and
///   a message naming the path and the system's reason; `-o ""` is bad input (exit 2).
/// - Files are written whole to a temporary name in the same directory (".NAME.tmp.PID") and
///   renamed into place, so a reader sees either the previous complete file or the new one.
/// - A command that writes a directory first removes the outputs of a previous run of the same
///   command there (OutputDir::RemoveStale), so a directory never holds a summary from another
///   run beside a new time series.
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "touchdown/core/error.h"  // IoError: an output that could not be written, exit 1

namespace touchdown::cli {

/// An output directory of one command.
class OutputDir {
 public:
  /// Checks `dir` (InputError for "" or a path that exists and is not a directory) and creates
  /// it with its parents (IoError if that fails).
  explicit OutputDir(std::string dir);

  const std::string& dir() const { return dir_; }
  /// dir/name.
  std::string Path(const std::string& name) const;

  /// Removes dir/name for each name (files or symbolic links; absent ones are fine). Throws
  /// IoError when one cannot be removed or is a directory (naming it).
  void RemoveStale(const std::vector<std::string>& names) const;

  /// Writes `content` to dir/name through a temporary file and a rename (checked: write, flush,
  /// close and rename). Throws IoError naming dir/name and the system error.
  void WriteFile(const std::string& name, const std::string& content) const;
  /// WriteFile of j.dump(2) + "\n" (invalid UTF-8 in strings replaced, never a throw).
  void WriteJson(const std::string& name, const nlohmann::json& j) const;
  void WriteJson(const std::string& name, const nlohmann::ordered_json& j) const;

 private:
  std::string dir_;
};

/// Writes `content` to the file at `path` (any directory) through a temporary file and rename.
void WriteFileAtomically(const std::string& path, const std::string& content);

/// Flushes standard output and standard error's buffered text; throws IoError when stdout
/// could not be written (e.g. `> /dev/full`, a closed pipe). Called once at the end of main.
void CheckStdout();

}  // namespace touchdown::cli

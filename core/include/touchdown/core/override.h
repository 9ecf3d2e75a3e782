#pragma once
/// `--set PATH=VALUE`: one override of a value in a YAML input file (problems, studies,
/// identification files), applied by YamlDocument::ApplyOverride before the file is read.
#include <string>

namespace touchdown {

/// One `--set PATH=VALUE` override. PATH is the dotted key path in the problem file (components
/// addressed by name, e.g. `axial_backup_bearings.ABB.stiffness`); VALUE is parsed as YAML.
struct Override {
  std::string path;
  std::string value;
};

/// Parses "PATH=VALUE". Throws InputError when there is no '=' or PATH is empty.
Override ParseOverride(const std::string& text);

}  // namespace touchdown

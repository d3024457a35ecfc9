// Reads a case file (design §3) into a validated Model.
//
// Steps: parse YAML (syntax errors reported with their position), apply the
// `--set key.path=value` overrides, load plugins (plugin_path, then the default
// search path), then validate every section, collecting *all* problems before
// reporting (InputError). Only a fully valid input produces a Model.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rhizo/common/Communicator.h"
#include "rhizo/input/Diagnostics.h"
#include "rhizo/model/Model.h"

namespace rhizo {

class PluginManager;

struct CaseOptions {
  std::vector<std::string> overrides;  ///< "key.path=value" (value is parsed as YAML)
  std::string output_directory;       ///< --out; overrides output.directory
  /// Plugins already loaded (rhizo study: one registry for every variant);
  /// the case's plugin folders are added to it, and a library already loaded
  /// is not loaded again. Null: a fresh registry.
  std::shared_ptr<PluginManager> plugins;
};

/// Throws InputError with every problem found.
Model read_case(const std::string& path, const CaseOptions& options);

}  // namespace rhizo

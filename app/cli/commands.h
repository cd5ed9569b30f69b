#pragma once
// Each subcommand of plasticfit-cli lives in its own file and registers itself on the app.
#include <CLI/CLI.hpp>

namespace pf::cli {

// `info VOLUME [--voxel I J K] [--series UID]`: geometry of a scan as JSON.
void add_info_command(CLI::App& app);

}  // namespace pf::cli

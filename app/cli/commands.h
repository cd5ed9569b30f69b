#pragma once
// Each subcommand of plasticfit-cli lives in its own file and registers itself on the app.
#include <CLI/CLI.hpp>

namespace pf::cli {

// `info VOLUME [--voxel I J K] [--series UID]`: geometry of a scan as JSON.
void add_info_command(CLI::App& app);

// `surface MASK... -o OUT`: a closed template surface from masks or probability maps.
void add_surface_command(CLI::App& app);

// `mesh SURFACE -o OUT [--max-volume V] [--min-ratio Q]`: tetrahedralize a closed surface.
void add_mesh_command(CLI::App& app);

// `simulate TEMPLATE (--fp S | --fp-field F) (--attachments CSV | --pin-rigid) -o DIR`: the
// equilibrium shape under a given plastic strain.
void add_simulate_command(CLI::App& app);

// `fit CASE -o OUTDIR`: fit an attached template to a case's markers; result meshes, report.json
// and fit.log in OUTDIR. Exit code 2 when cancelled (Ctrl-C) or diverged, result written.
void add_fit_command(CLI::App& app);

// `separate MESH_A MESH_B [MESH_C ...] [--fixed BONE]... [--rings K] -o OUTDIR`: removes the
// overlaps between fitted muscles and against bones; exit code 2 when overlaps remain.
void add_separate_command(CLI::App& app);

}  // namespace pf::cli

#pragma once
// Each subcommand of plasticfit-cli lives in its own file and registers itself on the app.
#include <CLI/CLI.hpp>

namespace pf::cli {

// `info VOLUME [--voxel I J K] [--series UID]`: geometry of a scan as JSON.
void add_info_command(CLI::App& app);

// `surface MASK... -o OUT`: a closed template surface from masks or probability maps.
void add_surface_command(CLI::App& app);

// `mesh SURFACE -o OUT [--keep-surface] [--max-volume V] [--min-ratio Q]`: tetrahedralize a
// closed surface, remeshed first when TetGen's tets of it are slivers.
void add_mesh_command(CLI::App& app);

// `simulate TEMPLATE (--fp S | --fp-field F) (--attachments CSV | --pin-rigid) -o DIR`: the
// equilibrium shape under a given plastic strain.
void add_simulate_command(CLI::App& app);

// `fit CASE -o OUTDIR` (or `fit PROJECT --organ NAME`): fit a template (attached or not) to a
// case's markers; result meshes, report.json and fit.log in OUTDIR. Exit code 2 when cancelled
// (Ctrl-C) or diverged, result written. `fit --estimate CASE [--json]`: the fit's expected peak
// memory and time range instead; `--threads N` limits the fit's threads.
void add_fit_command(CLI::App& app);

// `separate MESH_A MESH_B [MESH_C ...] [--fixed BONE]... [--rings K] -o OUTDIR`: removes the
// overlaps between fitted muscles and against bones; exit code 2 when overlaps remain.
void add_separate_command(CLI::App& app);

// `batch PROJECT [-j N] [-o OUTDIR]`: every organ of a project fitted on its own, N at a time,
// with a summary report. Exit code 1 when an organ failed, 2 when cancelled or diverged.
void add_batch_command(CLI::App& app);

// `organs PROJECT [--json]`: a project's organs (with --json their results folders, input files
// and the project's fixed bones), for workflows that expand a project into per-organ tasks.
void add_organs_command(CLI::App& app);

// `labelmap SURFACE --like SCAN -o OUT.nii.gz`: a closed surface as a label map on a scan's grid.
void add_labelmap_command(CLI::App& app);

// `evaluate SURFACE --mask MASK [--json OUT]`: Dice and surface distances to a reference mask.
void add_evaluate_command(CLI::App& app);

// `sample-boundary MASK [-n 300] -o icp.csv`: clinician-like ICP markers on a mask's outline.
void add_sample_boundary_command(CLI::App& app);

}  // namespace pf::cli

#pragma once
// A fit case as a user hands it to `plasticfit-cli fit` (and later to the app): a folder with
// the template and marker files, or a JSON file naming them and the settings. Everything in
// LPS mm. Reading a case reads and checks the markers and settings; the meshes (the template,
// which the caller loads and makes into tets, the high-resolution surface and the result to
// resume from) are only checked to exist, as they need the tet mesh.
//
// Folder form: template.obj (or .stl, .ply, .vtu; exactly one), and any of landmarks.csv
// (template_x,template_y,template_z,target_x,target_y,target_z[,label]), icp.csv
// (x,y,z[,label]), attachments.csv (same columns as landmarks), markers.mrk.json (Slicer
// markups, every kind), plasticfit.json (settings: an object whose keys are pf::FitSettings
// fields in snake_case).
//
// JSON form (paths relative to the JSON file):
//   { "template": "muscle.vtu",
//     "landmarks": "landmarks.csv", "icp": ["icp.csv", "more.fcsv"],
//     "attachments": "attachments.csv",
//     "markers": ["marks.mrk.json"],            // .mrk.json: every kind in the file
//     "settings": { "max_iterations_per_stage": 30 },
//     "high_resolution_surface": "skin.obj",     // carried along, UVs kept
//     "resume_from": "previous/result.vtu" }     // its cell array "s" starts the fit
// "landmarks", "icp" and "attachments" take one file or a list: .csv, or .mrk.json (only that
// kind is taken from it); "icp" also .fcsv. Unknown keys are errors.
#include "core/fit/plastic_fit.h"
#include "core/meshing/simulation_mesh.h"
#include "core/types/markers.h"
#include "core/types/mesh.h"

#include <Eigen/Core>

#include <string>

namespace pf {

struct FitCase {
  std::string path;           // the folder or the JSON file, as given
  std::string template_path;  // an existing file
  MarkerSet markers;          // not empty
  FitSettings settings;
  std::string high_resolution_surface;  // empty: none
  std::string resume_from;              // empty: none
};

// Throws pf::FileError naming the case (no template, no markers, an unknown key) or the broken
// file (a CSV, a markups file, the JSON itself, a setting of the wrong type).
FitCase read_fit_case(const std::string& path);

// The engine's input for the case's markers on `mesh` (the loaded template: its tets, its
// surface carried by them, how they were made), starting from `initial_s` (empty: the template
// at rest).
FitInput fit_input(const FitCase& fit_case, SimulationMesh mesh, Eigen::VectorXd initial_s = {});

}  // namespace pf

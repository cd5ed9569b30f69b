#pragma once
// The fit of a template to a scan's markers (paper §3.3–3.7, Eq. 3–20): find plastic strains s
// and the equilibrium shape x that meet landmarks and ICP markers, by Gauss–Newton with the
// Woodbury solve and a Brent line search, in stages. An attached template is held by its
// attachment springs; one without attachments (a liver, a bone, a brain) starts from a
// similarity alignment to the markers, its equilibria are fixed in the gauge of Eq. 19–20 and
// its rigid motion follows the markers by block-coordinate descent (core/fit/rigid_gauge.h). One
// API for the CLI and the app: progress callback, cancel flag, resume from a previous s.
#include "core/fit/fit_settings.h"
#include "core/geometry/embedded_surface.h"
#include "core/geometry/similarity_transform.h"
#include "core/meshing/meshing_report.h"
#include "core/types/markers.h"
#include "core/types/mesh.h"

#include <Eigen/Core>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace pf {

// Landmarks and attachments are correspondences whose template side is given in template
// coordinates (mm, LPS); the fit embeds it as a material point of the tet mesh.
struct FitInput {
  Mesh tet_mesh;                             // tets + boundary triangles (template surface order)
  std::vector<MarkerPair> landmarks;         // material point -> scan position
  std::vector<MarkerPair> attachments;       // material point -> position on the bone
  std::vector<Eigen::Vector3d> icp_targets;  // must lie on the result's surface
  std::vector<std::string> icp_labels;       // same length as icp_targets, may be empty
  Eigen::VectorXd initial_s;  // resume from a previous result's s (6 per tet); empty: none
  // The template's surface carried by tet_mesh (result.obj: its vertex order and triangles)
  // and how tet_mesh was made from it; empty when the input was built without them.
  EmbeddedSurface surface;
  MeshingReport meshing;
};

struct MarkerErrors {
  std::vector<double> landmarks, icp, attachments;  // mm, one per marker
  double mean(const std::vector<double>& e) const;
  double max(const std::vector<double>& e) const;
};

struct FitIteration {
  std::string stage;
  int iteration = 0;
  double objective = 0;  // the stage's, after the step, ICP closest points re-found
  double eta = 0;
  int line_search_evaluations = 0;
  int clamped_tets = 0;
  double seconds = 0;
  MarkerErrors errors;
};

struct FitProgress {
  const FitIteration& iteration;
  const Eigen::VectorXd& x;  // current shape (3n, vertex-major)
};

struct FitResult {
  Eigen::VectorXd x, s;
  // before: the template as given (attached) or after the similarity alignment (un-attached).
  MarkerErrors before, after;
  SimilarityTransform alignment;  // the un-attached fit's start; identity when attached
  std::vector<FitIteration> log;
  std::vector<std::pair<std::string, double>> stage_seconds;
  // Where the time went: "factorization" (K), "Z solves", "Woodbury", "line-search equilibria",
  // "closest points", "gauge" (un-attached: constraints, projection, rigid steps), "other".
  std::vector<std::pair<std::string, double>> phase_seconds;
  // Of each line-search equilibrium (chord steps count as none).
  std::vector<int> line_search_factorizations;
  FitSettings settings;  // those the fit ran with, the derived weights and ICP stop resolved
  double objective = 0;  // of the returned iterate, in its stage's terms
  int clamp_events = 0;
  std::string stop_reason;  // "max ICP error reached", "step below eta_stop", "stalls", ...
  bool cancelled = false;
  bool diverged = false;  // best shape kept and returned anyway
};

// Attached stages: a uniform s fitted to the attachments and landmarks, then attachments only,
// + landmarks, then attachments + ICP markers (+ landmarks at landmark_weight_in_icp_stage when
// kept). Un-attached stages: a uniform s fitted to the landmarks and ICP markers, then the
// landmarks, then the ICP markers (+ landmarks as above). With input.initial_s (a
// resume) the fit starts there and runs only the last two stages (landmarks, then ICP). Throws
// std::invalid_argument for unusable input (no tets, markers outside the template, one or two
// attachments or attachments on one line; without attachments: fewer than 4 markers or markers on
// one plane, landmarks whose best fit is a mirror image). Every accepted step lowers its stage's
// objective, ICP markers counted by their distance to the surface (closest points re-found), so a
// stage that converges, stalls or reaches its iteration cap ends on its best iterate, and on cancel
// or divergence the fit returns its last accepted one, never a failed one.
FitResult fit_template(const FitInput& input, const FitSettings& settings,
                       const std::function<void(const FitProgress&)>& progress = {},
                       const std::atomic<bool>* cancel = nullptr);

}  // namespace pf

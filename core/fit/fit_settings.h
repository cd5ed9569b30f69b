#pragma once
// The settings of a fit (core/fit/plastic_fit.h): weights, material, stages and stopping rules.
namespace pf {

struct FitSettings {
  // Weights relative to |L s|^2, per marker (docs/design.md "Units": in mm with E = 1). Zero or
  // negative means "derive from the template's size" (so organs of 2–30 cm need no tuning).
  double alpha = 0;                 // landmarks and ICP markers
  double beta = 0;                  // attachment energy in the objective
  double attachment_stiffness = 0;  // spring constant c_att in the equilibrium
  double youngs_modulus = 1.0;
  double poisson_ratio = 0.45;
  // Stages: attachments only (constant s first), + landmarks, then attachments + ICP markers.
  // The landmark stage before the ICP stage (when there are both) meets the landmarks exactly;
  // landmarks placed only approximately (extreme points, poles: a few mm to 2 cm apart between
  // template and scan) are better left to the ICP stage: meeting them exactly moved a real
  // kidney's surface 7 mm (mean) off its ICP markers, which the ICP stage did not recover
  // (docs/design.md "Stages").
  bool landmark_stage = true;
  bool keep_landmarks_in_icp_stage = true;    // the paper drops them; keeping costs nothing
  double landmark_weight_in_icp_stage = 0.1;  // relative to alpha when kept
  int max_iterations_per_stage = 20;
  double icp_max_error_stop = 0;  // mm; <= 0: derived from the template's size
  double eta_stop = 0.01;         // stop when the accepted line-search step is below this
  // A stage has converged when one iteration lowers its objective by less than this fraction
  // of the stage's first objective (100x looser for the guiding stages before the last).
  double stage_relative_decrease_stop = 1e-5;
  // A stage has also converged when each of stall_iterations iterations in a row lowered its
  // objective by less than stall_relative_decrease of it (markers on a voxel staircase: the fit
  // creeps at the data's accuracy).
  int stall_iterations = 4;
  double stall_relative_decrease = 1e-3;
  double fp_eigenvalue_floor = 0.01;
};

}  // namespace pf

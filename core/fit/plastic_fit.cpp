#include "core/fit/plastic_fit.h"

#include "core/fem/elastic_model.h"
#include "core/fem/equilibrium_solver.h"
#include "core/fem/fp_clamp.h"
#include "core/fem/plastic_strain.h"
#include "core/fem/rigid_pin.h"
#include "core/fit/fit_defaults.h"
#include "core/fit/fit_markers.h"
#include "core/fit/gauss_newton_step.h"
#include "core/fit/marker_frame.h"
#include "core/fit/plastic_laplacian.h"
#include "core/fit/rigid_gauge.h"
#include "core/fit/similarity_alignment.h"
#include "core/fit/woodbury_solver.h"
#include "core/geometry/surface_closest_point.h"
#include "core/numerics/brent_minimizer.h"
#include "core/numerics/stopwatch.h"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <stdexcept>

namespace pf {

double MarkerErrors::mean(const std::vector<double>& e) const {
  return e.empty() ? 0.0 : std::accumulate(e.begin(), e.end(), 0.0) / e.size();
}

double MarkerErrors::max(const std::vector<double>& e) const {
  return e.empty() ? 0.0 : *std::max_element(e.begin(), e.end());
}

namespace {

// Which marker terms a stage optimizes.
struct Stage {
  std::string name;
  bool uniform = false;          // s restricted to one Fp for the whole mesh
  double landmark_weight = 0.0;  // 0: no landmark terms
  bool icp = false;
  bool last = false;  // the stage whose result the fit returns
};

// What one Gauss–Newton iteration of a stage led to.
enum class Outcome { step_taken, stage_done, fit_finished, cancelled, diverged };

// The fit's line search: each evaluation is an equilibrium solve, and the step only needs to be
// good, not optimal (a finer eta rarely lowers the objective by more than the next iteration).
const BrentOptions kFitLineSearch{0.02, 0.05, 8};

// Markers closer than this fraction of the template size outside its tets are still embedded
// (clicks on a surface land on either side of it).
constexpr double kMaxEmbeddingDistance = 0.05;

// Largest change of one entry of Fp in one Gauss–Newton step.
constexpr double kMaxStrainStep = 0.5;

// How much looser the convergence test of the guiding stages is than that of the last stage.
constexpr double kGuideStageLooseness = 100.0;

void check_attachments_hold(const std::vector<MarkerPair>& attachments, double size) {
  if (attachments.empty()) return;  // an un-attached fit
  Eigen::MatrixXd p(attachments.size(), 3);
  for (std::size_t i = 0; i < attachments.size(); ++i) p.row(i) = attachments[i].template_point;
  p.rowwise() -= p.colwise().mean();
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(p).singularValues();
  if (sigma.size() < 2 || sigma(1) < 1e-3 * size * std::sqrt(double(attachments.size())))
    throw std::invalid_argument(
        "the attachments do not hold the template: give at least three attachment points that "
        "are not on one line, or none (an un-attached fit)");
}

// The scan-side markers must span a volume, or the shape along the missing direction is free.
std::vector<Eigen::Vector3d> all_targets(const FitInput& input) {
  std::vector<Eigen::Vector3d> targets = input.icp_targets;
  for (const MarkerPair& l : input.landmarks) targets.push_back(l.target);
  return targets;
}

class TemplateFit {
 public:
  // `alignment`: the un-attached start (ignored when attached).
  TemplateFit(const FitInput& input, const FitSettings& settings,
              const std::function<void(const FitProgress&)>& progress,
              const std::atomic<bool>* cancel, const SimilarityTransform& alignment = {})
      : input_(input),
        settings_(settings),
        progress_(progress),
        cancel_(cancel),
        attached_(!input.attachments.empty()),
        model_(
            input.tet_mesh.vertices, input.tet_mesh.tets,
            StableNeoHookean::from_youngs_modulus(settings.youngs_modulus, settings.poisson_ratio)),
        embedder_(input.tet_mesh),
        closest_(input.tet_mesh),
        laplacian_(plastic_strain_laplacian(input.tet_mesh.tets)),
        woodbury_(tet_adjacency_laplacian(input.tet_mesh.tets)) {
    const double max_distance = kMaxEmbeddingDistance * model_.size();
    landmark_points_ = embed_fit_pairs(embedder_, input.landmarks, "landmark", max_distance);
    attachment_points_ = embed_fit_pairs(embedder_, input.attachments, "attachment", max_distance);
    start_x_ = model_.rest_positions();
    if (attached_) {
      weights_ = resolve_fit_weights(settings, model_.size(), model_.tet_count());
      std::vector<AttachmentSpring> springs;
      for (std::size_t i = 0; i < attachment_points_.size(); ++i)
        springs.push_back(
            {attachment_points_[i], input.attachments[i].target, weights_.attachment_stiffness});
      solver_ = std::make_unique<EquilibriumSolver>(model_, std::move(springs));
    } else {
      set_up_unattached(alignment);
    }
    linearization_ = std::make_unique<EquilibriumLinearization>(*solver_);
  }

  FitResult run() {
    const Stopwatch start;
    result_.settings = with_resolved_weights(settings_, weights_);
    result_.before = errors_at(start_x_);
    result_.alignment = alignment_;
    const bool resume = input_.initial_s.size() > 0;
    // The similarity's scale is a uniform plastic strain: the aligned template is at rest.
    s_ = resume ? input_.initial_s
                : uniform_plastic_strains(model_.tet_count(),
                                          alignment_.scale * Eigen::Matrix3d::Identity());
    if (s_.size() != 6 * model_.tet_count())
      throw std::invalid_argument("fit: the initial plastic strain has " +
                                  std::to_string(s_.size()) + " values, the template needs " +
                                  std::to_string(6 * model_.tet_count()));
    if (!model_.non_positive_plastic_strains(s_).empty())
      throw std::invalid_argument("fit: the initial plastic strain has tets with det Fp <= 0");
    {
      const Stopwatch t;
      const EquilibriumResult eq = equilibrium(s_, start_x_);
      line_search_seconds_ += t.seconds();
      x_ = eq.x;
      if (!eq.converged) {
        result_.diverged = true;
        result_.stop_reason = std::string("the template does not reach equilibrium") +
                              (attached_ ? " under its attachments: " : ": ") + eq.reason;
      }
    }
    for (const Stage& stage : result_.diverged ? std::vector<Stage>{} : stages(resume)) {
      const Stopwatch stage_start;
      const bool go_on = run_stage(stage);
      result_.stage_seconds.emplace_back(stage.name, stage_start.seconds());
      if (!go_on) break;
    }
    if (result_.stop_reason.empty()) result_.stop_reason = "all stages converged";
    result_.x = x_;
    result_.s = s_;
    result_.objective = objective_;
    result_.after = errors_at(x_);
    const LinearizationTimings& lt = linearization_->timings();
    const double total = start.seconds();
    const double known = lt.factorization + lt.z_solves + lt.shape_changes + woodbury_seconds_ +
                         line_search_seconds_ + closest_seconds_ + gauge_seconds_;
    result_.phase_seconds = {
        {"factorization", lt.factorization},    {"Z solves", lt.z_solves + lt.shape_changes},
        {"Woodbury", woodbury_seconds_},        {"line-search equilibria", line_search_seconds_},
        {"closest points", closest_seconds_},   {"gauge", gauge_seconds_},
        {"other", std::max(0.0, total - known)}};
    return std::move(result_);
  }

 private:
  std::vector<Stage> stages(bool resume) const {
    return attached_ ? attached_stages(resume) : unattached_stages(resume);
  }

  std::vector<Stage> attached_stages(bool resume) const {
    const bool has_landmarks = !input_.landmarks.empty();
    const bool has_icp = !input_.icp_targets.empty();
    const double icp_landmarks = settings_.keep_landmarks_in_icp_stage && has_landmarks
                                     ? weights_.alpha * settings_.landmark_weight_in_icp_stage
                                     : 0.0;
    const Stage last =
        has_icp         ? Stage{"attachments + ICP markers", false, icp_landmarks, true, true}
        : has_landmarks ? Stage{"attachments + landmarks", false, weights_.alpha, false, true}
                        : Stage{"attachments", false, 0.0, false, true};
    // A resume keeps the landmarks' guidance before the ICP markers take over (an early
    // iterate may still be far from the markers), but skips the stages that would undo it.
    const bool landmark_stage = has_landmarks && has_icp && settings_.landmark_stage;
    if (resume) {
      if (landmark_stage) return {{"attachments + landmarks", false, weights_.alpha, false}, last};
      return {last};
    }
    std::vector<Stage> all{
        {"uniform plastic strain", true, has_landmarks ? weights_.alpha : 0.0, false}};
    if (has_landmarks || has_icp) all.push_back({"attachments", false, 0.0, false});
    if (landmark_stage) all.push_back({"attachments + landmarks", false, weights_.alpha, false});
    all.push_back(last);
    return all;
  }

  // Without attachments there is nothing to hold the shape but the markers: the uniform stage
  // fits the markers' overall stretch (the similarity alignment gave only a uniform scale),
  // then landmarks guide, then the ICP markers (with the landmarks kept at a low weight).
  std::vector<Stage> unattached_stages(bool resume) const {
    const bool has_landmarks = !input_.landmarks.empty();
    const bool has_icp = !input_.icp_targets.empty();
    const double icp_landmarks = settings_.keep_landmarks_in_icp_stage && has_landmarks
                                     ? weights_.alpha * settings_.landmark_weight_in_icp_stage
                                     : 0.0;
    const Stage last = has_icp ? Stage{"ICP markers", false, icp_landmarks, true, true}
                               : Stage{"landmarks", false, weights_.alpha, false, true};
    std::vector<Stage> all;
    if (!resume)
      all.push_back(
          {"uniform plastic strain", true, has_landmarks ? weights_.alpha : 0.0, has_icp});
    if (has_landmarks && has_icp && settings_.landmark_stage)
      all.push_back({"landmarks", false, weights_.alpha, false});
    all.push_back(last);
    return all;
  }

  // The un-attached set-up (paper §3.6): the similarity alignment is the start, 3-2-1 pins make
  // K invertible for the solves, and the gauge on D = the landmarks and the ICP markers'
  // closest points on the aligned template (fixed for the whole fit, so the gauge is one
  // function of x) fixes the rigid motion of every equilibrium.
  void set_up_unattached(const SimilarityTransform& alignment) {
    alignment_ = alignment;
    const Vertices aligned = alignment_.apply(model_.rest_vertices());
    start_x_ = as_position_vector(aligned);
    weights_ = resolve_fit_weights(settings_, alignment_.scale * model_.size(), model_.tet_count());
    solver_ = std::make_unique<EquilibriumSolver>(model_, std::vector<AttachmentSpring>{},
                                                  three_two_one_pinned_coordinates(aligned));
    std::vector<MaterialPoint> d = landmark_points_;
    update_closest_points(start_x_);
    for (const Eigen::Vector3d& z : input_.icp_targets) d.push_back(closest_.closest(z).point);
    gauge_.emplace(std::move(d), model_.tets(), model_.rest_positions());
    frame_ = gauge_->frame_of(start_x_);
  }

  // The equilibrium for s from x0; un-attached, moved into the gauge of the current frame.
  EquilibriumResult equilibrium(const Eigen::VectorXd& s, const Eigen::VectorXd& x0) {
    EquilibriumResult eq = solver_->solve(s, x0);
    if (gauge_ && eq.converged) eq.x = gauge_->motion_into(eq.x, frame_).apply(eq.x);
    return eq;
  }

  // The closed-form (R, t) step of the block-coordinate descent: the rigid motion that best
  // fits the stage's markers to their closest points (landmarks: their material points). It
  // never raises the markers' energy: each moved point lies on the moved surface.
  void rigid_step(const Stage& stage) {
    if (stage.icp) update_closest_points(x_);
    const Stopwatch t;
    std::vector<Eigen::Vector3d> from, to;
    std::vector<double> weights;
    if (stage.landmark_weight > 0)
      for (std::size_t i = 0; i < landmark_points_.size(); ++i) {
        from.push_back(material_point_position(landmark_points_[i], model_.tets(), x_));
        to.push_back(input_.landmarks[i].target);
        weights.push_back(stage.landmark_weight);
      }
    if (stage.icp) {
      for (const Eigen::Vector3d& z : input_.icp_targets) {
        from.push_back(closest_.closest(z).closest);
        to.push_back(z);
        weights.push_back(weights_.alpha);
      }
    }
    if (from.size() >= 3) {
      const RigidMotion motion = best_rigid_motion(from, to, weights);
      x_ = motion.apply(x_);
      frame_ = gauge_->frame_of(x_);
    }
    gauge_seconds_ += t.seconds();
  }

  bool cancelled() const { return cancel_ && cancel_->load(); }

  void update_closest_points(const Eigen::VectorXd& x) {
    const Stopwatch t;
    closest_.update(x);
    closest_seconds_ += t.seconds();
  }

  // The attachment and landmark terms of a stage: their material points never change.
  std::vector<MarkerTerm> fixed_terms(const Stage& stage) const {
    std::vector<MarkerTerm> terms =
        marker_terms(attachment_points_, input_.attachments, weights_.beta);
    if (stage.landmark_weight > 0) {
      const std::vector<MarkerTerm> l =
          marker_terms(landmark_points_, input_.landmarks, stage.landmark_weight);
      terms.insert(terms.end(), l.begin(), l.end());
    }
    return terms;
  }

  // The stage's objective at (x, s) (paper Eq. 3): the ICP markers count with their distance to
  // the surface of x itself, closest points re-found. The line search judges this, not the
  // linearization's frozen closest points: judged by those, an accepted step could raise the
  // real objective, and on markers clustered on slices the ICP stage oscillated (issue 14).
  double stage_objective(const Stage& stage, const Eigen::VectorXd& x, const Eigen::VectorXd& s) {
    double e = 0.5 * (laplacian_ * s).squaredNorm() + marker_energy(fixed_terms_, model_.tets(), x);
    if (stage.icp) {
      update_closest_points(x);
      for (const Eigen::Vector3d& z : input_.icp_targets)
        e += 0.5 * weights_.alpha * std::pow(closest_.closest(z).distance, 2);
    }
    return e;
  }

  MarkerErrors errors_at(const Eigen::VectorXd& x) {
    MarkerErrors e;
    const Tetrahedra& tets = model_.tets();
    e.landmarks = marker_distances(landmark_points_, input_.landmarks, tets, x);
    e.attachments = marker_distances(attachment_points_, input_.attachments, tets, x);
    if (!input_.icp_targets.empty()) {
      update_closest_points(x);
      for (const Eigen::Vector3d& z : input_.icp_targets)
        e.icp.push_back(closest_.closest(z).distance);
    }
    return e;
  }

  // The Gauss–Newton model at the current iterate (§3.4): the marker terms with the ICP
  // markers' closest points frozen, the stage's objective, and K factorized at x_.
  struct Model {
    std::vector<MarkerTerm> terms;
    double objective = 0.0;
  };

  std::optional<Model> linearize(const Stage& stage) {
    Model model{fixed_terms_, stage_objective(stage, x_, s_)};
    if (stage.icp) {
      const std::vector<MarkerTerm> z =
          icp_terms(closest_, input_.tet_mesh, x_, input_.icp_targets, weights_.alpha);
      model.terms.insert(model.terms.end(), z.begin(), z.end());
    }
    if (!linearization_->linearize(x_, s_)) return std::nullopt;
    return model;
  }

  // A step in s, capped and clamped, and the shape change the linearization predicts for it.
  struct Step {
    Eigen::VectorXd ds, dx;
    int clamped_tets = 0;
  };

  Step gauss_newton_step(const Stage& stage, const Model& model) {
    const Tetrahedra& tets = model_.tets();
    const SparseMatrixd rows = scaled_marker_rows(model.terms, tets, model_.vertex_count());
    const Eigen::VectorXd residuals = scaled_marker_residuals(model.terms, tets, x_);
    // Un-attached, J = P J_pinned (see core/fit/rigid_gauge.h):
    // Z = R J_pinned − (R N)(G N)⁻¹ G J_pinned.
    std::optional<GaugeProjection> gauge;
    if (gauge_) {
      const Stopwatch t;
      gauge.emplace(gauge_->constraint_jacobian(x_, frame_), gauge_->nullspace(x_));
      gauge_seconds_ += t.seconds();
    }
    Step step;
    if (stage.uniform) {
      Eigen::MatrixXd zu = linearization_->uniform_marker_jacobian(rows);
      if (gauge)
        gauge->correct_rows(
            rows, linearization_->uniform_marker_jacobian(gauge->constraint_jacobian()), zu);
      step.ds = uniform_gauss_newton_direction(zu, residuals, model_.tet_count());
    } else {
      Eigen::MatrixXd z = linearization_->marker_jacobian(rows);
      if (gauge)
        gauge->correct_rows(rows, linearization_->marker_jacobian(gauge->constraint_jacobian()), z);
      const Stopwatch t;
      step.ds = gauss_newton_direction(woodbury_, std::move(z), s_, residuals).ds;
      woodbury_seconds_ += t.seconds();
    }
    // A safeguard like a trust region: far from the markers (a poor start, a resume from an
    // early iterate) the linear model asks for changes of Fp by several units in a few tets,
    // which the clamp then distorts and the line search cuts to a few percent. The capped step
    // is still a descent direction.
    const double largest = step.ds.size() ? step.ds.cwiseAbs().maxCoeff() : 0.0;
    if (largest > kMaxStrainStep) step.ds *= kMaxStrainStep / largest;
    Eigen::VectorXd s_full = s_ + step.ds;
    step.clamped_tets = clamp_plastic_strain_eigenvalues(s_full, settings_.fp_eigenvalue_floor);
    result_.clamp_events += step.clamped_tets;
    step.ds = s_full - s_;
    step.dx = linearization_->shape_change(step.ds);
    if (gauge) step.dx = gauge->apply(step.dx);
    return step;
  }

  // Where the line search ended: the equilibrium at the accepted eta when it lowered the
  // stage's objective.
  struct Search {
    LineSearchResult line;
    Eigen::VectorXd x;
  };

  Search search_along(const Stage& stage, const Step& step, double current) {
    std::map<double, Eigen::VectorXd> equilibria;
    const LineFunction along = [&](double eta) -> std::optional<double> {
      if (cancelled()) return std::nullopt;
      const Stopwatch t;
      const Eigen::VectorXd s = s_ + eta * step.ds;
      Eigen::VectorXd x0 = x_ + eta * step.dx;
      if (model_.has_inverted_tet(x0)) x0 = x_;
      EquilibriumResult eq = equilibrium(s, x0);
      line_search_seconds_ += t.seconds();
      result_.line_search_factorizations.push_back(eq.iterations - eq.chord_iterations);
      if (!eq.converged) return std::nullopt;
      const double value = stage_objective(stage, eq.x, s);
      equilibria[eta] = std::move(eq.x);
      return value;
    };
    Search search{line_search_step(along, current, first_step_, kFitLineSearch), {}};
    if (search.line.decreased) search.x = std::move(equilibria.at(search.line.minimum.eta));
    return search;
  }

  Outcome finish(std::string reason, Outcome outcome) {
    result_.stop_reason = std::move(reason);
    if (outcome == Outcome::cancelled) result_.cancelled = true;
    if (outcome == Outcome::diverged) result_.diverged = true;
    return outcome;
  }

  // Whether the stage (or the whole fit) is over after an accepted step from `before`.
  Outcome judge(const Stage& stage, const FitIteration& log, double before) {
    if (stage.icp && log.errors.max(log.errors.icp) <= weights_.icp_max_error_stop)
      return finish("max ICP error reached", Outcome::fit_finished);
    if (log.eta < settings_.eta_stop) return finish("step below eta_stop", Outcome::stage_done);
    // Markers on a voxel staircase: the fit circles at the data's accuracy.
    const bool small = before - objective_ < settings_.stall_relative_decrease * before;
    stalled_ = small ? stalled_ + 1 : 0;
    if (stalled_ >= settings_.stall_iterations)
      return finish("the objective stalls", Outcome::stage_done);
    // The stages before the last only guide the fit: they end at a looser tolerance.
    const double tolerance = settings_.stage_relative_decrease_stop * stage_start_objective_ *
                             (stage.last ? 1.0 : kGuideStageLooseness);
    if (before - objective_ < tolerance || objective_ < tolerance)
      return finish("objective no longer decreases", Outcome::stage_done);
    return Outcome::step_taken;
  }

  // One Gauss–Newton iteration: linearize, step, search along it, accept, judge.
  Outcome iterate(const Stage& stage, int iteration) {
    const Stopwatch start;
    const std::optional<Model> model = linearize(stage);
    if (!model)
      return finish("the stiffness matrix at the equilibrium is not positive definite",
                    Outcome::diverged);
    objective_ = model->objective;
    if (iteration == 1) stage_start_objective_ = model->objective;
    const Step step = gauss_newton_step(stage, *model);
    Search search = search_along(stage, step, model->objective);
    if (cancelled()) return finish("cancelled", Outcome::cancelled);
    const LineMinimum& minimum = search.line.minimum;
    if (!search.line.decreased) {
      if (!std::isfinite(minimum.value))
        return finish("no equilibrium along the Gauss-Newton step", Outcome::diverged);
      return finish("no decrease along the step", Outcome::stage_done);
    }
    s_ += minimum.eta * step.ds;
    x_ = std::move(search.x);
    objective_ = minimum.value;
    // A step the search had to shorten says how far the model holds: start the next search
    // there (twice as far) rather than at the full step, whose equilibrium costs the most.
    first_step_ = std::min(1.0, 2.0 * minimum.eta);
    if (gauge_) rigid_step(stage);

    FitIteration log;
    log.stage = stage.name;
    log.iteration = iteration;
    log.eta = minimum.eta;
    log.line_search_evaluations = minimum.evaluations;
    log.clamped_tets = step.clamped_tets;
    log.objective = objective_;
    log.errors = errors_at(x_);
    log.seconds = start.seconds();
    result_.log.push_back(log);
    if (progress_) progress_(FitProgress{result_.log.back(), x_});
    if (cancelled()) return finish("cancelled", Outcome::cancelled);
    return judge(stage, log, model->objective);
  }

  // Runs a stage to its end; false when the whole fit must stop (cancel, divergence, ICP target
  // met). Every accepted step lowers the stage's objective, so a stage ends on its best iterate.
  bool run_stage(const Stage& stage) {
    result_.stop_reason.clear();
    fixed_terms_ = fixed_terms(stage);
    first_step_ = 1.0;
    stalled_ = 0;
    for (int i = 1; i <= settings_.max_iterations_per_stage; ++i) {
      if (cancelled()) {
        finish("cancelled", Outcome::cancelled);
        return false;
      }
      switch (iterate(stage, i)) {
        case Outcome::step_taken:
          continue;
        case Outcome::stage_done:
          return true;
        case Outcome::fit_finished:
        case Outcome::cancelled:
        case Outcome::diverged:
          return false;
      }
    }
    result_.stop_reason = "iteration cap reached";
    return true;
  }

  const FitInput& input_;
  const FitSettings& settings_;
  const std::function<void(const FitProgress&)>& progress_;
  const std::atomic<bool>* cancel_;
  const bool attached_;
  ElasticModel model_;
  ResolvedFitWeights weights_;
  MaterialPointEmbedder embedder_;
  SurfaceClosestPoints closest_;
  SparseMatrixd laplacian_;
  WoodburySolver woodbury_;
  std::vector<MaterialPoint> landmark_points_, attachment_points_;
  std::unique_ptr<EquilibriumSolver> solver_;
  std::unique_ptr<EquilibriumLinearization> linearization_;
  SimilarityTransform alignment_;    // identity for an attached fit
  std::optional<RigidGauge> gauge_;  // un-attached only
  RigidFrame frame_;
  Eigen::VectorXd start_x_;
  Eigen::VectorXd x_, s_;
  std::vector<MarkerTerm> fixed_terms_;  // of the running stage
  double objective_ = 0.0;               // the running stage's, at x_
  double stage_start_objective_ = 0.0;
  double first_step_ = 1.0;  // where the next line search starts
  int stalled_ = 0;          // accepted steps in a row that lowered the objective too little
  double woodbury_seconds_ = 0.0, line_search_seconds_ = 0.0, closest_seconds_ = 0.0,
         gauge_seconds_ = 0.0;
  FitResult result_;
};

// The un-attached fit runs in the template's frame, reached through the markers' own frame: the
// targets are taken into the frame of their principal axes and snapped to a fine grid there
// (core/fit/marker_frame.h), so a rigidly moved scan gives the same numbers bit for bit; the
// similarity alignment is computed from those, its rigid part takes them on into the template's
// frame, and the shapes are brought back by both. Every step after the snap, including every
// stopping decision, is then the same computation for any rigid motion of the scan, and the
// result moves with it to round-off. (Without the snap, the fit's ill-conditioned steps amplify
// the round-off of moving the targets until a stopping test ends one fit an iteration earlier.)
FitResult fit_unattached(const FitInput& input, const FitSettings& settings,
                         const std::function<void(const FitProgress&)>& progress,
                         const std::atomic<bool>* cancel) {
  const std::vector<Eigen::Vector3d> targets = all_targets(input);
  check_points_fix_rotation(targets, "the scan's landmarks and ICP markers");
  const RigidMotion from_markers = principal_frame(targets);
  const RigidMotion to_markers = from_markers.inverse();
  FitInput in_markers = input;
  for (MarkerPair& l : in_markers.landmarks)
    l.target = snapped_to_marker_grid(to_markers.apply(l.target));
  for (Eigen::Vector3d& z : in_markers.icp_targets) z = snapped_to_marker_grid(to_markers.apply(z));
  const SimilarityTransform alignment =
      align_template_to_markers(in_markers.tet_mesh, in_markers.landmarks, in_markers.icp_targets);
  const RigidMotion aligned{alignment.rotation, alignment.translation};
  const RigidMotion to_template = aligned.inverse();
  FitInput in_template = std::move(in_markers);
  for (MarkerPair& l : in_template.landmarks) l.target = to_template.apply(l.target);
  for (Eigen::Vector3d& z : in_template.icp_targets) z = to_template.apply(z);
  const RigidMotion to_scan = from_markers.after(aligned);
  SimilarityTransform scale_only;
  scale_only.scale = alignment.scale;
  const std::function<void(const FitProgress&)> forward =
      progress ? std::function<void(const FitProgress&)>([&](const FitProgress& p) {
        const Eigen::VectorXd x = to_scan.apply(p.x);
        progress(FitProgress{p.iteration, x});
      })
               : std::function<void(const FitProgress&)>{};
  FitResult result = TemplateFit(in_template, settings, forward, cancel, scale_only).run();
  result.x = to_scan.apply(result.x);
  result.alignment.scale = alignment.scale;
  result.alignment.rotation = to_scan.rotation;
  result.alignment.translation = to_scan.translation;
  return result;
}

}  // namespace

FitResult fit_template(const FitInput& input, const FitSettings& settings,
                       const std::function<void(const FitProgress&)>& progress,
                       const std::atomic<bool>* cancel) {
  if (!input.tet_mesh.has_tets()) throw std::invalid_argument("fit: the template has no tets");
  validate_mesh(input.tet_mesh, "fit template");
  check_attachments_hold(input.attachments, bounding_box_diagonal(input.tet_mesh.vertices));
  if (!input.icp_labels.empty() && input.icp_labels.size() != input.icp_targets.size())
    throw std::invalid_argument("fit: " + std::to_string(input.icp_labels.size()) +
                                " ICP labels for " + std::to_string(input.icp_targets.size()) +
                                " ICP markers");
  for (const Eigen::Vector3d& z : input.icp_targets)
    if (!z.allFinite()) throw std::invalid_argument("fit: an ICP marker is not finite");
  if (settings.max_iterations_per_stage < 1)
    throw std::invalid_argument("fit: max_iterations_per_stage must be >= 1");
  if (settings.stall_iterations < 1)
    throw std::invalid_argument("fit: stall_iterations must be >= 1");
  if (tet_connected_components(input.tet_mesh.tets) != 1)
    throw std::invalid_argument("fit: the template's tet mesh is not one connected piece");
  if (!input.attachments.empty()) return TemplateFit(input, settings, progress, cancel).run();
  return fit_unattached(input, settings, progress, cancel);
}

}  // namespace pf

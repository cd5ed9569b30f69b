#include "core/contact/contact_separation.h"

#include "core/contact/contact_region.h"
#include "core/contact/penetration_detection.h"
#include "core/fem/attachment_springs.h"
#include "core/fem/elastic_model.h"
#include "core/fem/equilibrium_solver.h"
#include "core/fem/plastic_strain.h"
#include "core/fem/tet_mesh_check.h"
#include "core/geometry/surface_closest_point.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

namespace pf {

namespace {

// A muscle while it is being separated: its current shape and the search structures over it.
struct Body {
  const Mesh* input = nullptr;
  Vertices x;
  std::unique_ptr<TetNeighbourhoods> neighbourhoods;
  std::unique_ptr<ClosedSurface> surface;
  std::unique_ptr<SurfaceClosestPoints> closest;
  std::vector<char> on_surface;
  std::vector<char> ever_moved;  // per tet
  Vertices normals;              // unit, area-weighted, per surface vertex (zero elsewhere)

  void refresh() {
    surface = std::make_unique<ClosedSurface>(x, input->triangles);
    normals = Vertices::Zero(x.rows(), 3);
    const Triangles& f = input->triangles;
    for (Eigen::Index t = 0; t < f.rows(); ++t) {
      const Eigen::RowVector3d n =
          (x.row(f(t, 1)) - x.row(f(t, 0))).cross(x.row(f(t, 2)) - x.row(f(t, 0)));
      for (int k = 0; k < 3; ++k) normals.row(f(t, k)) += n;
    }
    for (Eigen::Index v = 0; v < x.rows(); ++v)
      if (normals.row(v).norm() > 0.0) normals.row(v).normalize();
    closest->update(Eigen::VectorXd(as_position_vector(x)));
  }
};

// The tets of one muscle that a contact solve moves, and their numbering in the solve's model.
struct Part {
  int body = -1;
  std::vector<int> tets;
  std::vector<int> local_tet;     // per tet of the muscle, -1 outside the part
  std::vector<int> local_vertex;  // per vertex of the muscle, -1 outside the part
  std::vector<char> free;         // per vertex: every tet around it is in the part
};

// One overlap found in a step: muscle `k` against muscle or bone `other`.
struct PairStep {
  int pair = -1;
  int other = -1;
  bool bone = false;
  Penetration k_in_other, other_in_k;
  std::vector<int> k_region, other_region;
};

double mean_edge_length(const std::vector<Mesh>& muscles) {
  double total = 0.0;
  long count = 0;
  for (const Mesh& m : muscles)
    for (Eigen::Index t = 0; t < m.triangles.rows(); ++t)
      for (int k = 0; k < 3; ++k) {
        total += (m.vertices.row(m.triangles(t, k)) - m.vertices.row(m.triangles(t, (k + 1) % 3)))
                     .norm();
        ++count;
      }
  return count ? total / count : 0.0;
}

std::vector<int> merged(std::vector<int> a, const std::vector<int>& b) {
  a.insert(a.end(), b.begin(), b.end());
  std::sort(a.begin(), a.end());
  a.erase(std::unique(a.begin(), a.end()), a.end());
  return a;
}

Overlap overlap_of(const Penetration& first_in_second, const Penetration& second_in_first) {
  Overlap o;
  o.first_triangles = static_cast<int>(first_in_second.triangles.size());
  o.second_triangles = static_cast<int>(second_in_first.triangles.size());
  o.max_depth = std::max(first_in_second.max_depth, second_in_first.max_depth);
  return o;
}

double max_displacement_over(const Vertices& before, const Vertices& after, const Tetrahedra& tets,
                             const std::vector<int>& region) {
  double d = 0.0;
  for (const int t : region)
    for (int a = 0; a < 4; ++a)
      d = std::max(d, (after.row(tets(t, a)) - before.row(tets(t, a))).norm());
  return d;
}

double min_dihedral_over(const Vertices& vertices, const Tetrahedra& tets,
                         const std::vector<int>& region) {
  double angle = 180.0;
  for (const int t : region) {
    angle = std::min(
        angle, min_dihedral_angle_degrees(vertices.row(tets(t, 0)), vertices.row(tets(t, 1)),
                                          vertices.row(tets(t, 2)), vertices.row(tets(t, 3))));
  }
  return angle;
}

class ContactStep {
 public:
  ContactStep(std::vector<Body>& bodies, int last_muscle, const std::vector<ClosedSurface>& bones,
              const SeparationSettings& settings, double gap, double stiffness)
      : bodies_(bodies),
        last_(last_muscle),
        bones_(bones),
        settings_(settings),
        gap_(gap),
        stiffness_(stiffness) {}

  // Moves the given tets of each muscle until their surfaces are one gap apart from every other
  // organ; returns the outer iterations and a note when it stopped early.
  std::pair<int, std::string> run(const std::map<int, std::vector<int>>& regions);

 private:
  struct Contact {
    std::vector<AttachmentSpring> springs;
    bool newly_active = false;
    bool short_of_gap = false;
  };
  void build_parts(const std::map<int, std::vector<int>>& regions);
  // Updates the contact set and returns its springs for the current shapes.
  Contact contacts();
  AttachmentSpring spring_at_vertex(int body, int vertex, const Eigen::Vector3d& target) const;

  std::vector<Body>& bodies_;
  int last_;
  const std::vector<ClosedSurface>& bones_;
  const SeparationSettings& settings_;
  double gap_, stiffness_;
  std::vector<Part> parts_;
  std::map<int, int> part_of_body_;
  Vertices rest_;
  Tetrahedra tets_;
  std::set<std::tuple<int, int, int>> active_;  // (organ, vertex, other organ)
};

void ContactStep::build_parts(const std::map<int, std::vector<int>>& regions) {
  std::vector<Eigen::Vector3d> rest;
  std::vector<Eigen::Vector4i> tets;
  for (const auto& [body, region] : regions) {
    const Body& b = bodies_[body];
    Part part;
    part.body = body;
    part.tets = region;
    part.local_tet.assign(b.input->tets.rows(), -1);
    part.local_vertex.assign(b.x.rows(), -1);
    part.free.assign(b.x.rows(), 0);
    for (const int v : b.neighbourhoods->free_vertices(region)) part.free[v] = 1;
    for (const int t : region) {
      Eigen::Vector4i local;
      for (int a = 0; a < 4; ++a) {
        const int v = b.input->tets(t, a);
        if (part.local_vertex[v] < 0) {
          part.local_vertex[v] = static_cast<int>(rest.size());
          rest.push_back(b.input->vertices.row(v).transpose());
        }
        local[a] = part.local_vertex[v];
      }
      part.local_tet[t] = static_cast<int>(tets.size());
      tets.push_back(local);
    }
    part_of_body_[body] = static_cast<int>(parts_.size());
    parts_.push_back(std::move(part));
  }
  rest_.resize(static_cast<Eigen::Index>(rest.size()), 3);
  for (std::size_t v = 0; v < rest.size(); ++v) rest_.row(v) = rest[v].transpose();
  tets_.resize(static_cast<Eigen::Index>(tets.size()), 4);
  for (std::size_t t = 0; t < tets.size(); ++t) tets_.row(t) = tets[t].transpose();
}

AttachmentSpring ContactStep::spring_at_vertex(int body, int vertex,
                                               const Eigen::Vector3d& target) const {
  const Part& part = parts_[part_of_body_.at(body)];
  const Body& b = bodies_[body];
  const int t = *b.neighbourhoods->tets_begin(vertex);
  AttachmentSpring spring;
  spring.point.tet = part.local_tet[t];
  for (int a = 0; a < 4; ++a) spring.point.weights[a] = b.input->tets(t, a) == vertex ? 1.0 : 0.0;
  spring.target = target;
  spring.stiffness = stiffness_;
  return spring;
}

ContactStep::Contact ContactStep::contacts() {
  Contact out;
  const int muscles = last_ + 1;
  const int organs = muscles + static_cast<int>(bones_.size());
  // Only vertices near the moving tets can take part.
  Eigen::AlignedBox3d near;
  for (const Part& part : parts_)
    for (Eigen::Index v = 0; v < bodies_[part.body].x.rows(); ++v)
      if (part.local_vertex[v] >= 0) near.extend(bodies_[part.body].x.row(v).transpose());
  near.min().array() -= 2.0 * gap_;
  near.max().array() += 2.0 * gap_;
  const auto is_bone = [&](int organ) { return organ >= muscles; };
  const auto surface_of = [&](int organ) -> const ClosedSurface& {
    return is_bone(organ) ? bones_[organ - muscles] : *bodies_[organ].surface;
  };
  const auto vertex_free = [&](int organ, int v) {
    if (!part_of_body_.count(organ)) return false;
    return parts_[part_of_body_.at(organ)].free[v] != 0;
  };

  // Muscle vertices against bones, not bone vertices against muscles: pulling a coarse muscle
  // face onto several vertices of a finer, curved bone over-constrains it, while pushing the
  // muscle's vertices off the bone by the gap clears it wherever the bone's sagitta over a muscle
  // edge is below the gap (what remains is reported afterwards).
  for (int organ = 0; organ < muscles; ++organ) {
    const Body& body = bodies_[organ];
    for (Eigen::Index vi = 0; vi < body.x.rows(); ++vi) {
      const int v = static_cast<int>(vi);
      if (!body.on_surface[v]) continue;
      const Eigen::Vector3d p = body.x.row(v).transpose();
      if (!near.contains(p)) continue;
      const bool p_free = vertex_free(organ, v);
      for (int other = 0; other < organs; ++other) {
        if (other == organ) continue;
        const ClosedSurface& surface = surface_of(other);
        Eigen::AlignedBox3d reach = surface.bounds();
        reach.min().array() -= gap_;
        reach.max().array() += gap_;
        if (!reach.contains(p)) continue;
        Eigen::Vector3d q, normal;
        std::optional<AttachmentSpring> q_spring;
        if (is_bone(other)) {
          const SurfaceProjection proj = surface.closest(p);
          q = proj.point;
          normal = surface.face_normal(proj.face);
        } else {
          const SurfacePoint sp = bodies_[other].closest->closest(p);
          q = sp.closest;
          normal = surface.face_normal(sp.face);
          if (part_of_body_.count(other)) {
            const Part& part = parts_[part_of_body_.at(other)];
            const int local = part.local_tet[sp.point.tet];
            bool moves = false;
            for (int a = 0; a < 4; ++a)
              moves = moves || (sp.point.weights[a] > 0.0 &&
                                part.free[bodies_[other].input->tets(sp.point.tet, a)]);
            if (local >= 0 && moves) {
              AttachmentSpring spring;
              spring.point.tet = local;
              spring.point.weights = sp.point.weights;
              spring.stiffness = stiffness_;
              q_spring = spring;
            }
          }
        }
        if (!p_free && !q_spring) continue;
        const double distance = (q - p).norm();
        const bool inside = surface.contains(p);
        const double gap = inside ? -distance : distance;
        // The direction of the push. Off a bone, the closest-point direction: at the bone's edges
        // and corners that is where the gap is measured, where a facet's normal would make the
        // contact chatter. Between muscles the bisector of the two surfaces' normals, the same
        // for the vertices of either side, so that where the surfaces cross at an angle the two
        // sides are not sheared against each other.
        Eigen::Vector3d direction = normal;
        if (is_bone(other)) {
          if (distance > 1e-9 * gap_) direction = (inside ? q - p : p - q) / distance;
        } else {
          const Eigen::Vector3d bisector = normal - body.normals.row(v).transpose();
          if (bisector.norm() > 1e-6) direction = bisector.normalized();
        }
        const auto key = std::make_tuple(organ, v, other);
        // A little beyond the gap, so that surfaces held at the gap by an earlier step (the
        // springs leave them a hair short of it) stay in contact.
        if (gap < 1.25 * gap_ && active_.insert(key).second) out.newly_active = true;
        if (!active_.count(key)) continue;
        if (gap < 0.9 * gap_) out.short_of_gap = true;
        // Share of the push taken by p: half each when both sides move (same material).
        const double share = p_free && q_spring ? 0.5 : (p_free ? 1.0 : 0.0);
        // Apart by the gap along the push direction; tangentially each point stays where it is
        // (the next contact iteration lets it slide).
        const double shortfall = gap_ - (p - q).dot(direction);
        if (p_free) {
          out.springs.push_back(spring_at_vertex(organ, v, p + share * shortfall * direction));
        }
        if (q_spring) {
          q_spring->target = q - (1.0 - share) * shortfall * direction;
          out.springs.push_back(*q_spring);
        }
      }
    }
  }
  return out;
}

std::pair<int, std::string> ContactStep::run(const std::map<int, std::vector<int>>& regions) {
  build_parts(regions);
  const ElasticModel model(rest_, tets_,
                           StableNeoHookean::from_youngs_modulus(1.0, settings_.poisson_ratio),
                           "contact region");
  std::vector<int> pinned;
  for (const Part& part : parts_)
    for (std::size_t v = 0; v < part.local_vertex.size(); ++v)
      if (part.local_vertex[v] >= 0 && !part.free[v])
        for (int i = 0; i < 3; ++i) pinned.push_back(3 * part.local_vertex[v] + i);
  const Eigen::VectorXd s = identity_plastic_strains(model.tet_count());
  for (int iteration = 0;; ++iteration) {
    const Contact contact = contacts();
    if (iteration > 0 && !contact.newly_active && !contact.short_of_gap) return {iteration, ""};
    if (iteration == settings_.max_contact_iterations) {
      return {iteration, "the contact set did not settle within " + std::to_string(iteration) +
                             " contact iterations"};
    }
    Eigen::VectorXd x(3 * model.vertex_count());
    for (const Part& part : parts_)
      for (std::size_t v = 0; v < part.local_vertex.size(); ++v)
        if (part.local_vertex[v] >= 0)
          x.segment<3>(3 * part.local_vertex[v]) = bodies_[part.body].x.row(v).transpose();
    EquilibriumSolver solver(model, contact.springs, pinned);
    const EquilibriumResult result = solver.solve(s, x);
    for (const Part& part : parts_) {
      Body& body = bodies_[part.body];
      for (std::size_t v = 0; v < part.local_vertex.size(); ++v)
        if (part.local_vertex[v] >= 0)
          body.x.row(v) = result.x.segment<3>(3 * part.local_vertex[v]).transpose();
      body.refresh();
    }
    if (!result.converged) {
      // The solver never accepts a shape with an inverted tet: what it stopped at is admissible.
      return {iteration + 1, "the contact solve stopped (" + result.reason +
                                 "); kept its last shape, which has no inverted tet"};
    }
  }
}

}  // namespace

bool SeparationResult::separated() const {
  return std::none_of(pairs.begin(), pairs.end(),
                      [](const PairSeparation& p) { return p.after.any(); });
}

SeparationResult separate_muscles(const std::vector<Mesh>& muscles, const std::vector<Mesh>& bones,
                                  const SeparationSettings& settings) {
  if (settings.rings < 0) throw std::invalid_argument("separation: rings must be >= 0");
  if (settings.gap < 0.0) throw std::invalid_argument("separation: the gap must be >= 0");
  const int m = static_cast<int>(muscles.size());
  std::vector<Body> bodies(m);
  for (int i = 0; i < m; ++i) {
    const Mesh& mesh = muscles[i];
    const std::string what = "muscle " + std::to_string(i);
    if (!mesh.has_tets() || mesh.triangles.rows() == 0) {
      throw std::invalid_argument(what + ": needs tets and their boundary triangles");
    }
    require_valid_tets(mesh.vertices, mesh.tets, what + "'s tet mesh");
    Body& b = bodies[i];
    b.input = &mesh;
    b.x = mesh.vertices;
    b.neighbourhoods =
        std::make_unique<TetNeighbourhoods>(mesh.tets, static_cast<int>(mesh.vertices.rows()));
    b.on_surface.assign(mesh.vertices.rows(), 0);
    for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
      for (int k = 0; k < 3; ++k) b.on_surface[mesh.triangles(t, k)] = 1;
    b.ever_moved.assign(mesh.tets.rows(), 0);
    try {
      b.closest = std::make_unique<SurfaceClosestPoints>(mesh);
      b.refresh();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(what + ": " + e.what());
    }
  }
  std::vector<ClosedSurface> bone_surfaces;
  for (std::size_t b = 0; b < bones.size(); ++b) {
    try {
      bone_surfaces.emplace_back(bones[b].vertices, bones[b].triangles);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("bone " + std::to_string(b) + ": " + e.what());
    }
  }

  SeparationResult result;
  const double edge = mean_edge_length(muscles);
  result.gap = settings.gap > 0.0 ? settings.gap : 0.1 * edge;
  const double stiffness = settings.contact_stiffness * edge;

  // Every pair, with its overlap at the input shapes.
  std::map<std::pair<int, int>, int> pair_index;  // (muscle, muscle) or (muscle, m + bone)
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j) {
      PairSeparation p;
      p.first = i, p.second = j;
      p.before =
          overlap_of(penetration_into(bodies[i].x, muscles[i].triangles, *bodies[j].surface),
                     penetration_into(bodies[j].x, muscles[j].triangles, *bodies[i].surface));
      pair_index[{i, j}] = static_cast<int>(result.pairs.size());
      result.pairs.push_back(p);
    }
  for (int i = 0; i < m; ++i)
    for (int b = 0; b < static_cast<int>(bones.size()); ++b) {
      PairSeparation p;
      p.first = i, p.second = b, p.against_bone = true;
      p.before =
          overlap_of(penetration_into(bodies[i].x, muscles[i].triangles, bone_surfaces[b]),
                     penetration_into(bones[b].vertices, bones[b].triangles, *bodies[i].surface));
      pair_index[{i, m + b}] = static_cast<int>(result.pairs.size());
      result.pairs.push_back(p);
    }

  // Muscle k against the bones and against every muscle before it (already separated).
  std::vector<std::vector<int>> pair_regions_first(result.pairs.size()),
      pair_regions_second(result.pairs.size());
  for (int k = 0; k < m; ++k) {
    std::vector<PairStep> steps;
    const Body& bk = bodies[k];
    const auto add_step = [&](int other, bool bone, const Penetration& k_in,
                              const Penetration& in_k, const Triangles& other_triangles) {
      if (k_in.triangles.empty() && in_k.triangles.empty()) return;
      PairStep step;
      step.pair = pair_index.at({bone ? k : other, bone ? m + other : k});
      step.other = other;
      step.bone = bone;
      step.k_in_other = k_in;
      step.other_in_k = in_k;
      step.k_region = bk.neighbourhoods->grown_region(
          triangle_vertices(muscles[k].triangles, k_in.triangles), settings.rings);
      if (!bone) {
        step.other_region = bodies[other].neighbourhoods->grown_region(
            triangle_vertices(other_triangles, in_k.triangles), settings.rings);
      }
      steps.push_back(std::move(step));
    };
    for (int j = 0; j < k; ++j) {
      add_step(j, false, penetration_into(bk.x, muscles[k].triangles, *bodies[j].surface),
               penetration_into(bodies[j].x, muscles[j].triangles, *bk.surface),
               muscles[j].triangles);
    }
    for (int b = 0; b < static_cast<int>(bones.size()); ++b) {
      add_step(b, true, penetration_into(bk.x, muscles[k].triangles, bone_surfaces[b]),
               penetration_into(bones[b].vertices, bones[b].triangles, *bk.surface),
               bones[b].triangles);
    }
    if (steps.empty()) continue;
    std::map<int, std::vector<int>> regions;
    for (const PairStep& step : steps) {
      regions[k] = merged(regions[k], step.k_region);
      if (!step.bone) regions[step.other] = merged(regions[step.other], step.other_region);
    }
    ContactStep contact(bodies, k, bone_surfaces, settings, result.gap, stiffness);
    const auto [iterations, note] = contact.run(regions);
    for (const auto& [body, region] : regions)
      for (const int t : region) bodies[body].ever_moved[t] = 1;
    for (const PairStep& step : steps) {
      PairSeparation& p = result.pairs[step.pair];
      p.contact_iterations = iterations;
      p.note = note;
      // A muscle pair's first organ is the earlier muscle; a bone pair's is the muscle.
      const bool k_first = step.bone;
      pair_regions_first[step.pair] = k_first ? step.k_region : step.other_region;
      pair_regions_second[step.pair] = k_first ? step.other_region : step.k_region;
    }
  }

  for (std::size_t i = 0; i < result.pairs.size(); ++i) {
    PairSeparation& p = result.pairs[i];
    const Body& a = bodies[p.first];
    if (p.against_bone) {
      const Mesh& bone = bones[p.second];
      p.after =
          overlap_of(penetration_into(a.x, muscles[p.first].triangles, bone_surfaces[p.second]),
                     penetration_into(bone.vertices, bone.triangles, *a.surface));
    } else {
      const Body& b = bodies[p.second];
      p.after = overlap_of(penetration_into(a.x, muscles[p.first].triangles, *b.surface),
                           penetration_into(b.x, muscles[p.second].triangles, *a.surface));
    }
    const std::vector<int>& first_region = pair_regions_first[i];
    const std::vector<int>& second_region = pair_regions_second[i];
    p.tets_moved = static_cast<long>(first_region.size() + second_region.size());
    if (p.tets_moved == 0) continue;
    const Mesh& first = muscles[p.first];
    p.first_max_displacement = max_displacement_over(first.vertices, a.x, first.tets, first_region);
    p.min_dihedral_before = min_dihedral_over(first.vertices, first.tets, first_region);
    p.min_dihedral_after = min_dihedral_over(a.x, first.tets, first_region);
    if (!p.against_bone) {
      const Mesh& second = muscles[p.second];
      const Vertices& x = bodies[p.second].x;
      p.second_max_displacement =
          max_displacement_over(second.vertices, x, second.tets, second_region);
      p.min_dihedral_before = std::min(
          p.min_dihedral_before, min_dihedral_over(second.vertices, second.tets, second_region));
      p.min_dihedral_after =
          std::min(p.min_dihedral_after, min_dihedral_over(x, second.tets, second_region));
    }
  }
  for (int i = 0; i < m; ++i) {
    MuscleSeparation out;
    out.vertices = bodies[i].x;
    out.tets_moved = std::count(bodies[i].ever_moved.begin(), bodies[i].ever_moved.end(), 1);
    out.max_displacement =
        m > 0 ? (bodies[i].x - muscles[i].vertices).rowwise().norm().maxCoeff() : 0.0;
    out.before = tet_quality(muscles[i].vertices, muscles[i].tets);
    out.after = tet_quality(bodies[i].x, muscles[i].tets);
    result.muscles.push_back(std::move(out));
  }
  return result;
}

}  // namespace pf

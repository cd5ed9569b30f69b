#pragma once
// Closed surfaces nobody tuned the meshing for (issue 15), made in code with fixed parameters
// and seeds: lat-long surfaces with pole fans (the slivers of trimesh's capsule), a swept tube,
// a star-shaped surface, and solids given by an inside test (capsule, a 2 mm rounded slab, a
// rounded box, an ellipsoid) whose surface is a sphere mesh projected radially onto them. All
// centred near the origin, in mm, with outward triangles.
#include "core/types/mesh.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace pf::test {

// Two hemispheres and a cylinder as trimesh.creation.capsule makes them: `around` vertices per
// ring, `rings_per_cap` rings per hemisphere (its equator included), one vertex at each pole.
// 64 and 18 give trimesh's default 2 306 vertices. `length` is the cylinder's, along z.
Mesh lat_long_capsule(double radius, double length, int around, int rings_per_cap);

// A spindle (a muscle belly) along z: ring radius radius * sin(pi t) for t in (0, 1), pointed
// ends at z = +-length / 2 with one vertex each.
Mesh lat_long_spindle(double radius, double length, int around, int rings);

// A tube of `tube_radius` swept along a circular arc of `bend_radius` over `angle` radians,
// its radius varying by 20 % along the arc, closed by shallow cones at both ends.
Mesh swept_tube(double tube_radius, double bend_radius, double angle, int around, int along);

// A sphere mesh whose radius varies with direction by a few random waves (seeded): star-shaped
// around the origin, with bumps and thin triangles on their flanks.
Mesh star_surface(double radius, int subdivisions, unsigned seed);

// The icosphere of `subdivisions` with each vertex moved along its ray from the origin to where
// `inside` turns false (by bisection): the surface of a solid that is star-shaped around the
// origin and contains it, lying within `reach` of it.
Mesh radially_projected_surface(const std::function<bool(const Eigen::Vector3d&)>& inside,
                                double reach, int subdivisions);

Mesh sdf_capsule(double radius, double length, int subdivisions);
// A box of the given half extents with edges and corners rounded by `rounding`.
Mesh sdf_rounded_box(const Eigen::Vector3d& half_extents, double rounding, int subdivisions);
Mesh sdf_ellipsoid(const Eigen::Vector3d& semi_axes, int subdivisions);

struct BatteryShape {
  std::string name;
  Mesh surface;
};

// Every kind above: small (a few hundred to ~2 000 vertices, for tests) or large (trimesh-like
// counts and finer, for benchmarks).
std::vector<BatteryShape> meshing_battery(bool large);

}  // namespace pf::test

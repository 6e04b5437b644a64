// A hull given as a closed triangle mesh (e.g. an STL from a laser scan).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "crewsim/physics/hull_surface.h"
#include "crewsim/physics/paraboloid_hull.h"

namespace crewsim::physics {

/// One triangle, vertices in the hull frame (m), counter-clockwise seen from
/// outside (outward normal).
using Triangle = std::array<Vector3, 3>;

/// Exact HGV variables of a closed triangulated hull (SPRINT section IV-A:
/// "data captured from laser scanning of the hull"). Coordinates are the hull
/// frame: origin at the hull CoG H, x toward the bow, y up, z to starboard.
///
/// Compute clips every triangle against the water plane. With the reference
/// point O' on the water plane, the divergence theorem over the closed
/// immersed polyhedron (clipped triangles + the planar waterplane cap) gives
///   V = sum (1/6) (a - O') . ((b - O') x (c - O')),
///   V p_HB = sum V_tet (O' + a + b + c) / 4,
/// and the cap adds nothing because its tetrahedra with apex O' are flat.
/// Gamma_s is the clipped area; the waterline beam and length are the z and x
/// extents of the clipped edges lying on the water plane.
class MeshHull final : public HullSurface {
 public:
  /// Builds from triangles. Throws crewsim::Error unless the mesh is closed and
  /// consistently oriented: every edge (after welding identical vertices)
  /// shared by exactly two triangles traversing it in opposite directions.
  /// A mesh oriented inward is flipped. `name` appears in error messages.
  explicit MeshHull(std::vector<Triangle> triangles, const std::string& name = "mesh");

  /// Loads an ASCII or binary STL (told apart by the binary size rule
  /// 84 + 50 n). Errors name the file and, for ASCII, the line.
  static MeshHull LoadStl(const std::string& path);

  HullGeometry Compute(double y_H, double psi) const override;
  double LengthOverall() const override { return loa_; }
  const std::vector<Triangle>& triangles() const { return triangles_; }
  /// Enclosed volume of the whole mesh, m^3.
  double TotalVolume() const { return total_volume_; }

 private:
  std::vector<Triangle> triangles_;
  double loa_ = 0.0;
  double total_volume_ = 0.0;
};

/// Triangulates the paraboloid bottom up to the gunwale (Y = D above the keel)
/// and closes it with a flat deck: n_rings rings of n_around vertices (ring k
/// at radius fraction k / n_rings of the gunwale ellipse). Outward normals.
std::vector<Triangle> TriangulateParaboloid(const ParaboloidHullParams& params, int n_rings,
                                            int n_around);

/// Writes triangles as an ASCII STL. Throws crewsim::Error if the file cannot
/// be written.
void WriteAsciiStl(const std::string& path, const std::vector<Triangle>& triangles,
                   const std::string& solid_name = "crewsim_hull");

}  // namespace crewsim::physics

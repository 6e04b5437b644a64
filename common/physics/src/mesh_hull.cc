#include "crewsim/physics/mesh_hull.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "crewsim/util/check.h"

namespace crewsim::physics {
namespace {

using Key = std::array<double, 3>;

Key KeyOf(const Vector3& p) { return {p.x(), p.y(), p.z()}; }

std::string Str(const Vector3& p) { return util::StrCat("(", p.x(), ", ", p.y(), ", ", p.z(), ")"); }

double SignedVolume(const std::vector<Triangle>& tris) {
  double v = 0.0;
  for (const Triangle& t : tris) v += t[0].dot(t[1].cross(t[2])) / 6.0;
  return v;
}

// Every directed edge must occur once and its reverse once (closed, manifold,
// consistently oriented). Vertices are welded by exact coordinates.
void ValidateClosed(const std::vector<Triangle>& tris, const std::string& name) {
  CREWSIM_THROW_UNLESS(tris.size() >= 4, "mesh '", name, "' has ", tris.size(),
                       " triangles: a closed hull needs at least 4");
  std::map<Key, int> index;
  std::vector<Vector3> points;
  std::map<std::pair<int, int>, int> edges;  // directed edge -> first triangle
  for (std::size_t i = 0; i < tris.size(); ++i) {
    std::array<int, 3> id{};
    for (std::size_t k = 0; k < 3; ++k) {
      const Vector3& p = tris[i][k];
      CREWSIM_THROW_UNLESS(p.allFinite(), "mesh '", name, "': triangle #", i,
                           " has a non-finite vertex ", Str(p));
      const auto [it, inserted] = index.emplace(KeyOf(p), static_cast<int>(points.size()));
      if (inserted) points.push_back(p);
      id[k] = it->second;
    }
    CREWSIM_THROW_UNLESS(id[0] != id[1] && id[1] != id[2] && id[2] != id[0], "mesh '", name,
                         "': triangle #", i, " is degenerate (repeated vertex)");
    for (std::size_t k = 0; k < 3; ++k) {
      const std::pair<int, int> e{id[k], id[(k + 1) % 3]};
      const auto [it, inserted] = edges.emplace(e, static_cast<int>(i));
      CREWSIM_THROW_UNLESS(inserted, "mesh '", name, "' is not a consistently oriented closed "
                           "surface: edge ", Str(points[static_cast<std::size_t>(e.first)]), " -> ",
                           Str(points[static_cast<std::size_t>(e.second)]),
                           " is traversed the same way by triangles #", it->second, " and #", i);
    }
  }
  for (const auto& [e, tri] : edges) {
    CREWSIM_THROW_UNLESS(edges.count({e.second, e.first}) == 1, "mesh '", name,
                         "' is not closed: edge ", Str(points[static_cast<std::size_t>(e.first)]),
                         " -> ", Str(points[static_cast<std::size_t>(e.second)]),
                         " of triangle #", tri, " has no neighbouring triangle");
  }
}

}  // namespace

MeshHull::MeshHull(std::vector<Triangle> triangles, const std::string& name)
    : triangles_(std::move(triangles)) {
  ValidateClosed(triangles_, name);
  total_volume_ = SignedVolume(triangles_);
  CREWSIM_THROW_UNLESS(std::abs(total_volume_) > 0.0, "mesh '", name, "' encloses no volume");
  if (total_volume_ < 0.0) {  // inward normals: flip every triangle
    for (Triangle& t : triangles_) std::swap(t[1], t[2]);
    total_volume_ = -total_volume_;
  }
  double x_min = std::numeric_limits<double>::infinity(), x_max = -x_min;
  for (const Triangle& t : triangles_) {
    for (const Vector3& p : t) {
      x_min = std::min(x_min, p.x());
      x_max = std::max(x_max, p.x());
    }
  }
  loa_ = x_max - x_min;
}

HullGeometry MeshHull::Compute(double y_H, double psi) const {
  const double c = std::cos(psi), s = std::sin(psi);
  // O' on the water plane, below H: world (0, 0) in the hull frame.
  const Vector3 o(-s * y_H, -c * y_H, 0.0);
  double volume = 0.0, area = 0.0;
  Vector3 moment = Vector3::Zero();
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
  double z_lo = x_lo, z_hi = -x_lo;
  for (const Triangle& t : triangles_) {
    std::array<double, 3> h{};
    for (std::size_t k = 0; k < 3; ++k) h[k] = y_H + t[k].x() * s + t[k].y() * c;
    if (h[0] >= 0.0 && h[1] >= 0.0 && h[2] >= 0.0) continue;  // dry
    // Clip against h < 0 (Sutherland-Hodgman; a triangle gives at most 4 points).
    std::array<Vector3, 4> poly;
    std::size_t n = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t j = (k + 1) % 3;
      const bool in_k = h[k] < 0.0, in_j = h[j] < 0.0;
      if (in_k) poly[n++] = t[k];
      if (in_k != in_j) {
        const Vector3 p = t[k] + (h[k] / (h[k] - h[j])) * (t[j] - t[k]);  // on the water plane
        poly[n++] = p;
        x_lo = std::min(x_lo, p.x());
        x_hi = std::max(x_hi, p.x());
        z_lo = std::min(z_lo, p.z());
        z_hi = std::max(z_hi, p.z());
      }
    }
    // Fan of the convex clipped polygon: area, and tetrahedra with apex O'.
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const Vector3 a = poly[0] - o, b = poly[k] - o, d = poly[k + 1] - o;
      area += 0.5 * (b - a).cross(d - a).norm();
      const double v_tet = a.dot(b.cross(d)) / 6.0;
      volume += v_tet;
      moment += v_tet * (a + b + d) / 4.0;  // centroid relative to O'
    }
  }
  HullGeometry g;
  if (!(volume > 0.0)) return g;
  g.V_imm = volume;
  const Vector3 p_HB = o + moment / volume;
  g.p_HB_H = Vector2(p_HB.x(), p_HB.y());
  g.Gamma_s = area;
  if (x_hi > x_lo) {
    g.l_wl = x_hi - x_lo;
    g.Gamma_w = (z_hi - z_lo) * (z_hi - z_lo);
  }
  return g;
}

std::vector<Triangle> TriangulateParaboloid(const ParaboloidHullParams& params, int n_rings,
                                            int n_around) {
  params.validate();
  CREWSIM_THROW_UNLESS(n_rings >= 1 && n_around >= 3, "TriangulateParaboloid needs n_rings >= 1 "
                       "and n_around >= 3, got ", n_rings, ", ", n_around);
  const double a = params.L / (2.0 * std::sqrt(params.T));  // X = a sqrt(Y) cos, z = b sqrt(Y) sin
  const double b = params.B / (2.0 * std::sqrt(params.T));
  const double sD = std::sqrt(params.D);
  const Vector3 keel(params.p_HK_H.x(), params.p_HK_H.y(), 0.0);
  // ring[k][j]: radius fraction rho = k / n_rings, angle 2 pi j / n_around.
  const auto nr = static_cast<std::size_t>(n_rings), na = static_cast<std::size_t>(n_around);
  std::vector<std::vector<Vector3>> ring(nr + 1, std::vector<Vector3>(na));
  for (std::size_t k = 1; k <= nr; ++k) {
    const double rho = static_cast<double>(k) / n_rings;
    for (std::size_t j = 0; j < na; ++j) {
      const double th = 2.0 * kPi * static_cast<double>(j) / n_around;
      ring[k][j] = keel + Vector3(sD * rho * a * std::cos(th), params.D * rho * rho,
                                  sD * rho * b * std::sin(th));
    }
  }
  const Vector3 deck = keel + Vector3(0.0, params.D, 0.0);
  std::vector<Triangle> tris;
  tris.reserve(2 * nr * na);
  for (std::size_t j = 0; j < na; ++j) {
    const std::size_t jn = (j + 1) % na;
    tris.push_back({keel, ring[1][j], ring[1][jn]});  // x cross z = -y: outward below
    for (std::size_t k = 1; k < nr; ++k) {
      tris.push_back({ring[k][j], ring[k + 1][j], ring[k + 1][jn]});
      tris.push_back({ring[k][j], ring[k + 1][jn], ring[k][jn]});
    }
    tris.push_back({deck, ring[nr][jn], ring[nr][j]});  // deck, normal up
  }
  return tris;
}

}  // namespace crewsim::physics

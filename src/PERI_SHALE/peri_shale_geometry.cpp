/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "peri_shale_geometry.h"

#include <algorithm>

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace PeriShale {

static double cross2(const Eigen::Vector2d &u, const Eigen::Vector2d &v)
{
  return u.x() * v.y() - u.y() * v.x();
}

bool segment_cuts_bond(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &p,
                       const Eigen::Vector2d &q)
{
  const Eigen::Vector2d ab = b - a, pq = q - p;
  const double sp = cross2(ab, p - a), sq = cross2(ab, q - a);
  if (!((sp > 0.0 && sq < 0.0) || (sp < 0.0 && sq > 0.0))) return false;
  const double sa = cross2(pq, a - p), sb = cross2(pq, b - p);
  return !((sa > 0.0 && sb > 0.0) || (sa < 0.0 && sb < 0.0));
}

bool segment_boxes_apart(const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                         const Eigen::Vector2d &p, const Eigen::Vector2d &q, double margin)
{
  for (int c = 0; c < 2; c++) {
    const double lo1 = std::min(a[c], b[c]), hi1 = std::max(a[c], b[c]);
    const double lo2 = std::min(p[c], q[c]), hi2 = std::max(p[c], q[c]);
    if (lo2 > hi1 + margin || lo1 > hi2 + margin) return true;
  }
  return false;
}

bool segment_touches_point(const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                           const Eigen::Vector2d &p, double tol)
{
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (!(len2 > 0.0)) return (p - a).norm() <= tol;
  const double t = (p - a).dot(ab) / len2;
  const double lo = -tol / std::sqrt(len2), hi = 1.0 - lo;
  return t >= lo && t <= hi && std::fabs(cross2(ab, p - a)) <= tol * std::sqrt(len2);
}

bool point_in_polygon(const std::vector<Eigen::Vector2d> &poly, const Eigen::Vector2d &pt,
                      double tol)
{
  const std::size_t n = poly.size();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d &u = poly[j], &v = poly[i];
    // on the edge u-v (within tol)?
    const Eigen::Vector2d e = v - u;
    const double len = e.norm();
    if (len > 0.0) {
      const double t = (pt - u).dot(e) / (len * len);
      if (t >= 0.0 && t <= 1.0 && std::fabs(cross2(e, pt - u)) / len <= tol) return true;
    }
    if ((u.y() > pt.y()) != (v.y() > pt.y())) {
      const double xcross = u.x() + (pt.y() - u.y()) * e.x() / e.y();
      if (pt.x() < xcross) inside = !inside;
    }
  }
  return inside;
}

CrackPolygon::CrackPolygon(const std::vector<Eigen::Vector3d> &vertices)
{
  if (vertices.size() < 3)
    throw std::invalid_argument("a crack polygon needs at least 3 vertices, got " +
                                std::to_string(vertices.size()));
  origin = vertices[0];
  // Newell's normal: robust for any simple polygon
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  double scale = 0.0;
  for (std::size_t i = 0; i < vertices.size(); i++) {
    const Eigen::Vector3d &u = vertices[i], &v = vertices[(i + 1) % vertices.size()];
    normal += u.cross(v);
    scale = std::max(scale, (u - origin).norm());
  }
  if (!(normal.norm() > 1e-12 * scale * scale))
    throw std::invalid_argument("the crack polygon is degenerate (zero area)");
  n = normal.normalized();
  for (const auto &v : vertices)
    if (std::fabs((v - origin).dot(n)) > 1e-9 * scale)
      throw std::invalid_argument("the vertices of the crack polygon are not coplanar");
  e1 = (vertices[1] - origin).normalized();
  e2 = n.cross(e1);
  for (const auto &v : vertices) poly2d.emplace_back((v - origin).dot(e1), (v - origin).dot(e2));
}

bool CrackPolygon::cuts_bond(const Eigen::Vector3d &p, const Eigen::Vector3d &q) const
{
  const double dp = (p - origin).dot(n), dq = (q - origin).dot(n);
  if (!((dp > 0.0 && dq < 0.0) || (dp < 0.0 && dq > 0.0))) return false;
  const Eigen::Vector3d x = p + (q - p) * (dp / (dp - dq));
  const Eigen::Vector2d x2((x - origin).dot(e1), (x - origin).dot(e2));
  return point_in_polygon(poly2d, x2, 1e-12 * (q - p).norm());
}

bool CrackPolygon::touches_point(const Eigen::Vector3d &p, double tol) const
{
  if (std::fabs((p - origin).dot(n)) > tol) return false;
  const Eigen::Vector2d p2((p - origin).dot(e1), (p - origin).dot(e2));
  return point_in_polygon(poly2d, p2, tol);
}

double CrackPolygon::size() const
{
  double r = 0.0;
  for (const auto &v : poly2d) r = std::fmax(r, (v - poly2d[0]).norm());
  return r;
}

}    // namespace PeriShale

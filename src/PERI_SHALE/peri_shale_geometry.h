/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   Pre-crack geometry as pure functions (Eigen, no LAMMPS): does a bond
   cross a crack segment (2D) or a planar crack polygon (3D)?
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_GEOMETRY_H
#define LMP_PERI_SHALE_GEOMETRY_H

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace PeriShale {

// The nearest periodic image of a difference vector d in an orthogonal box
// with edge lengths prd: along each periodic direction with a positive
// length, d loses the whole number of lengths nearest to it (any distance,
// unlike a single shift by one length). One definition for the pair style,
// the bond fix and its reference box.
inline void periodic_minimum_image(double *d, const double *prd, const int *periodic)
{
  for (int k = 0; k < 3; k++)
    if (periodic[k] && prd[k] > 0.0) d[k] -= prd[k] * std::round(d[k] / prd[k]);
}

// A bond from p to q is cut by the crack segment a-b when p and q lie
// strictly on opposite sides of the line through a and b, and a and b do
// not lie strictly on the same side of the line through p and q. So a bond
// whose end lies exactly on the crack line is not cut, a crack tip lying
// exactly on a bond cuts it, and a bond collinear with the crack is not cut.
bool segment_cuts_bond(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &p,
                       const Eigen::Vector2d &q);

// Does the point p lie on the crack segment a-b, within a distance tol of
// it? Such a point's bonds are cut by none of the segment's sides (see
// segment_cuts_bond): a crack along a row of particles cuts only the bonds
// that cross it between the rows beside it.
bool segment_touches_point(const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                           const Eigen::Vector2d &p, double tol);

// Are the axis-aligned boxes of the segments a-b and p-q more than margin
// apart along some axis? Then neither segment_cuts_bond(a, b, p, q) nor
// segment_touches_point of one's end on the other (tol <= margin) can be
// true: a test to skip those for the bonds far from a crack.
bool segment_boxes_apart(const Eigen::Vector2d &a, const Eigen::Vector2d &b,
                         const Eigen::Vector2d &p, const Eigen::Vector2d &q, double margin);

// A planar crack polygon in 3D (vertices in order, at least 3, coplanar).
class CrackPolygon {
 public:
  // throws std::invalid_argument for fewer than 3 vertices, a degenerate
  // (zero-area) polygon or vertices that are not coplanar (relative 1e-9)
  explicit CrackPolygon(const std::vector<Eigen::Vector3d> &vertices);
  // p and q strictly on opposite sides of the plane and the crossing point
  // inside the polygon or on its boundary
  bool cuts_bond(const Eigen::Vector3d &p, const Eigen::Vector3d &q) const;
  const Eigen::Vector3d &normal() const { return n; }
  // p within tol of the polygon's plane and inside it (or on its boundary):
  // a particle that lies on the crack, whose bonds it does not cut
  bool touches_point(const Eigen::Vector3d &p, double tol) const;
  // the largest distance of a vertex from the first one (m)
  double size() const;

 private:
  std::vector<Eigen::Vector2d> poly2d;    // vertices in the plane's basis
  Eigen::Vector3d origin, n, e1, e2;
};

// Point in polygon (crossing-number rule, boundary counts as inside within tol).
bool point_in_polygon(const std::vector<Eigen::Vector2d> &poly, const Eigen::Vector2d &pt,
                      double tol);

}    // namespace PeriShale

#endif

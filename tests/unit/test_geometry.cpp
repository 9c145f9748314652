// Unit tests of the pre-crack geometry (no LAMMPS).
#include "peri_shale_geometry.h"

#include "gtest/gtest.h"

#include <cmath>
#include <stdexcept>

using Eigen::Vector2d;
using Eigen::Vector3d;
using PeriShale::CrackPolygon;
using PeriShale::segment_cuts_bond;
using PeriShale::segment_touches_point;

TEST(Geometry, SegmentCrossing)
{
  const Vector2d a(0, 0), b(1, 0);
  EXPECT_TRUE(segment_cuts_bond(a, b, {0.5, -0.1}, {0.5, 0.1}));
  EXPECT_TRUE(segment_cuts_bond(a, b, {0.5, 0.1}, {0.4, -0.1}));     // oblique bond
  EXPECT_FALSE(segment_cuts_bond(a, b, {1.5, -0.1}, {1.5, 0.1}));    // beyond the tip
  EXPECT_FALSE(segment_cuts_bond(a, b, {0.5, 0.1}, {0.6, 0.2}));     // same side
  EXPECT_FALSE(segment_cuts_bond(a, b, {0.5, 0.0}, {0.5, 0.1}));     // end on the crack line
  EXPECT_FALSE(segment_cuts_bond(a, b, {-1, 0}, {2, 0}));            // collinear
  EXPECT_TRUE(segment_cuts_bond(a, b, {1.0, -0.1}, {1.0, 0.1}));     // tip exactly on the bond
  // symmetric in the bond direction
  EXPECT_EQ(segment_cuts_bond(a, b, {0.3, 0.2}, {0.7, -0.3}),
            segment_cuts_bond(a, b, {0.7, -0.3}, {0.3, 0.2}));
  // oblique crack (45 degrees)
  const Vector2d c(0, 0), d(1, 1);
  EXPECT_TRUE(segment_cuts_bond(c, d, {0.6, 0.4}, {0.4, 0.6}));
  EXPECT_FALSE(segment_cuts_bond(c, d, {1.6, 1.4}, {1.4, 1.6}));
}

// The boxes' test skips only bonds the exact tests call uncut and clear of
// the crack's ends: every bond of a grid around a segment, the two agree
TEST(Geometry, FarBondsSkipOnlyWhatTheExactTestsReject)
{
  using PeriShale::segment_boxes_apart;
  const Vector2d a(0.1, 0.2), b(0.7, 0.45);
  long apart = 0, near = 0;
  for (int i = -10; i <= 90; i++)
    for (int j = -10; j <= 70; j++)
      for (int k = 0; k < 4; k++) {
        const Vector2d p(0.01 * i, 0.01 * j);
        const Vector2d q = p + 0.02 * Vector2d(std::cos(0.7 * k), std::sin(0.7 * k));
        const double margin = 1.0e-6 * (0.6 + 0.02);
        const double tol = 1.0e-9 * (q - p).norm();
        if (!segment_boxes_apart(a, b, p, q, margin)) {
          near++;
          continue;
        }
        apart++;
        EXPECT_FALSE(segment_cuts_bond(a, b, p, q)) << p.transpose() << " " << q.transpose();
        EXPECT_FALSE(segment_touches_point(p, q, a, tol));
        EXPECT_FALSE(segment_touches_point(p, q, b, tol));
      }
  EXPECT_GT(apart, 20000);    // (both kinds, many of each)
  EXPECT_GT(near, 5000);
  // boxes that touch, or lie within the margin, are not apart
  EXPECT_FALSE(segment_boxes_apart({0, 0}, {1, 0}, {1.0 + 1e-9, -1}, {2, 1}, 1e-8));
  EXPECT_TRUE(segment_boxes_apart({0, 0}, {1, 0}, {1.0 + 1e-7, -1}, {2, 1}, 1e-8));
  EXPECT_FALSE(segment_boxes_apart({0, 0}, {1, 0}, {0.5, -1}, {0.5, 1}, 0.0));
}

// A point on a crack: within tol of the segment (ends included), not
// beside it or beyond its tips; and on a polygon: within tol of its plane
// and inside it.
TEST(Geometry, PointsOnACrack)
{
  const Vector2d a(0, 0), b(2, 0);
  const double tol = 1e-9;
  EXPECT_TRUE(segment_touches_point(a, b, {1.0, 0.0}, tol));
  EXPECT_TRUE(segment_touches_point(a, b, {1.0, 0.5e-9}, tol));
  EXPECT_TRUE(segment_touches_point(a, b, {0.0, 0.0}, tol));    // a tip
  EXPECT_FALSE(segment_touches_point(a, b, {1.0, 2e-9}, tol));
  EXPECT_FALSE(segment_touches_point(a, b, {2.1, 0.0}, tol));    // beyond the tip
  EXPECT_FALSE(segment_touches_point(a, b, {-0.1, 0.0}, tol));
  // oblique: the midpoint of (0,0)-(1,1), and a point half a unit off it
  EXPECT_TRUE(segment_touches_point({0, 0}, {1, 1}, {0.5, 0.5}, tol));
  EXPECT_FALSE(segment_touches_point({0, 0}, {1, 1}, {0.5, 0.0}, tol));
  const CrackPolygon sq({{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}});
  EXPECT_DOUBLE_EQ(sq.size(), std::sqrt(2.0));
  EXPECT_TRUE(sq.touches_point({0.5, 0.5, 1.0}, tol));
  EXPECT_TRUE(sq.touches_point({1.0, 0.5, 1.0}, tol));    // on an edge
  EXPECT_FALSE(sq.touches_point({0.5, 0.5, 1.0 + 1e-6}, tol));
  EXPECT_FALSE(sq.touches_point({1.5, 0.5, 1.0}, tol));
}

TEST(Geometry, PolygonCrossing)
{
  // unit square in the plane z = 0
  const CrackPolygon sq({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  EXPECT_TRUE(sq.cuts_bond({0.5, 0.5, -0.1}, {0.5, 0.5, 0.1}));
  EXPECT_TRUE(sq.cuts_bond({0.2, 0.5, 0.1}, {0.8, 0.5, -0.1}));
  EXPECT_FALSE(sq.cuts_bond({1.5, 0.5, -0.1}, {1.5, 0.5, 0.1}));
  EXPECT_FALSE(sq.cuts_bond({0.5, 0.5, 0.0}, {0.5, 0.5, 0.1}));    // end in the plane
  EXPECT_FALSE(sq.cuts_bond({0.5, 0.5, 0.1}, {0.5, 0.5, 0.2}));
  EXPECT_TRUE(sq.cuts_bond({1.0, 0.5, -0.1}, {1.0, 0.5, 0.1}));    // on the edge
  // inclined triangle
  const CrackPolygon tri({{0, 0, 0}, {1, 0, 1}, {0, 1, 0}});
  EXPECT_TRUE(tri.cuts_bond({0.2, 0.2, 1.0}, {0.2, 0.2, -1.0}));
  EXPECT_FALSE(tri.cuts_bond({0.9, 0.9, 1.0}, {0.9, 0.9, -1.0}));
}

TEST(Geometry, BadPolygons)
{
  EXPECT_THROW(CrackPolygon({{0, 0, 0}, {1, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(CrackPolygon({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(CrackPolygon({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0.5}}), std::invalid_argument);
}

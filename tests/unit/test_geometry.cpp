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

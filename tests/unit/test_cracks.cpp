// Unit test of crack identification on hand-built damage fields (no LAMMPS).
#include "peri_shale_cracks.h"

#include "gtest/gtest.h"

using Eigen::Vector3d;
using PeriShale::find_cracks;

TEST(Cracks, TwoStraightCracksAndANoisePoint)
{
  const double dx = 0.5e-3;
  std::vector<Vector3d> pts;
  // crack A: a horizontal line of 21 points from x = 10 to 20 mm at y = 30 mm,
  // two points thick
  for (int k = 0; k <= 20; k++) {
    pts.emplace_back(10e-3 + k * dx, 30e-3, 0.0);
    pts.emplace_back(10e-3 + k * dx, 30e-3 + dx, 0.0);
  }
  // crack B: an oblique line of 11 points from (40, 10) to (45, 15) mm
  for (int k = 0; k <= 10; k++) pts.emplace_back(40e-3 + k * dx, 10e-3 + k * dx, 0.0);
  // an isolated damaged particle
  pts.emplace_back(70e-3, 70e-3, 0.0);

  const auto cracks = find_cracks(pts, 2 * dx);
  ASSERT_EQ(cracks.size(), 3u);
  EXPECT_EQ(cracks[0].npoints, 42);
  EXPECT_EQ(cracks[1].npoints, 11);
  EXPECT_EQ(cracks[2].npoints, 1);
  // crack A: tips at its two ends (tip1 has the larger y, then larger x)
  EXPECT_NEAR(cracks[0].span, std::hypot(10e-3, dx), 1e-12);
  EXPECT_NEAR(std::min(cracks[0].tip1.x(), cracks[0].tip2.x()), 10e-3, 1e-12);
  EXPECT_NEAR(std::max(cracks[0].tip1.x(), cracks[0].tip2.x()), 20e-3, 1e-12);
  // crack B: tip1 is the upper end
  EXPECT_NEAR(cracks[1].tip1.x(), 45e-3, 1e-12);
  EXPECT_NEAR(cracks[1].tip1.y(), 15e-3, 1e-12);
  EXPECT_NEAR(cracks[1].tip2.x(), 40e-3, 1e-12);
  EXPECT_NEAR(cracks[1].span, std::sqrt(2.0) * 5e-3, 1e-12);
  EXPECT_EQ(cracks[2].span, 0.0);
}

TEST(Cracks, LinkDistanceSplitsOrJoins)
{
  std::vector<Vector3d> pts = {{0, 0, 0}, {1, 0, 0}, {3, 0, 0}, {4, 0, 0}};
  EXPECT_EQ(find_cracks(pts, 1.5).size(), 2u);
  EXPECT_EQ(find_cracks(pts, 2.5).size(), 1u);
  EXPECT_TRUE(find_cracks({}, 1.0).empty());
}

TEST(Cracks, WidthTellsABranchedCrack)
{
  std::vector<Vector3d> pts;
  // a straight stem from x = 0 to 10 along y = 0, then two branches at +-30 deg
  for (int k = 0; k <= 20; k++) pts.emplace_back(0.5 * k, 0.0, 0.0);
  for (int k = 1; k <= 20; k++) {
    pts.emplace_back(10.0 + 0.5 * k * std::cos(0.5236), 0.5 * k * std::sin(0.5236), 0.0);
    pts.emplace_back(10.0 + 0.5 * k * std::cos(0.5236), -0.5 * k * std::sin(0.5236), 0.0);
  }
  const auto cracks = find_cracks(pts, 1.0);
  ASSERT_EQ(cracks.size(), 1u);
  // the branch tips are 10 sin(30) = 5 off the axis: the crack is 5 wide
  // about the chord between its longest-span ends (a stem end and a branch tip)
  EXPECT_GT(cracks[0].width, 2.0);
  // a straight crack has no width
  std::vector<Vector3d> line;
  for (int k = 0; k <= 20; k++) line.emplace_back(0.5 * k, 0.25 * k, 0.0);
  EXPECT_NEAR(find_cracks(line, 1.0)[0].width, 0.0, 1e-12);
}

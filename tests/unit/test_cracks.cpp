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

// Branch tips along the crack: a straight band 3 points wide has its two
// ends as tips and no branch (its half-width, 1, is below the spur length);
// a Y (a stem and two arms at +-30 deg, bands 3 points wide) has three tips,
// each within one spacing of an arm's end, the arms' lengths measured along
// the crack to within two spacings.
TEST(Cracks, BranchTips)
{
  std::vector<Eigen::Vector3d> band;
  for (int i = 0; i <= 100; i++)
    for (int j = -1; j <= 1; j++) band.emplace_back(i, j, 0.0);
  const auto straight = PeriShale::crack_branch_tips(band, 1.5, 3.0, 10);
  ASSERT_EQ(straight.size(), 2u);
  EXPECT_NEAR(straight[0].x.x() + straight[1].x.x(), 100.0, 1e-12);    // one at each end
  EXPECT_NEAR(std::fabs(straight[0].x.x() - straight[1].x.x()), 100.0, 1e-12);
  EXPECT_NEAR(straight[0].length, 100.0, 3.0);

  std::vector<Eigen::Vector3d> y;
  const double L = 40.0, a = 30.0 * 3.14159265358979323846 / 180.0;
  for (int i = 0; i <= 50; i++)
    for (int j = -1; j <= 1; j++) y.emplace_back(i, j, 0.0);
  for (int s : {-1, 1})
    for (int i = 1; i <= L; i++)
      for (int j = -1; j <= 1; j++) {
        const double t = i, n = j;
        y.emplace_back(50.0 + t * std::cos(a) - s * n * std::sin(a),
                       s * t * std::sin(a) + n * std::cos(a), 0.0);
      }
  const auto tips = PeriShale::crack_branch_tips(y, 1.5, 3.0, 10);
  ASSERT_EQ(tips.size(), 3u);
  const Eigen::Vector3d ends[3] = {{0.0, 0.0, 0.0},
                                   {50.0 + L * std::cos(a), L * std::sin(a), 0.0},
                                   {50.0 + L * std::cos(a), -L * std::sin(a), 0.0}};
  for (const auto &e : ends) {
    double best = HUGE_VAL;
    for (const auto &t : tips) best = std::min(best, (t.x - e).norm());
    EXPECT_LT(best, 1.5) << e.transpose();
  }
  // the main path runs from the stem's end into one arm (90 long); the
  // other arm is the branch, 40 long from the junction
  EXPECT_NEAR(tips[0].length, 50.0 + L, 3.0);
  EXPECT_NEAR(tips[2].length, L, 3.0);
  // max_tips caps the list
  EXPECT_EQ(PeriShale::crack_branch_tips(y, 1.5, 3.0, 2).size(), 2u);
  EXPECT_TRUE(PeriShale::crack_branch_tips({}, 1.5, 3.0, 10).empty());
}

// Tip tracking: each tip paired with the nearest earlier one (closest pairs
// first), whatever the order; a tip with no earlier tip within reach is new,
// and an earlier tip continues in one tip at most.
TEST(Cracks, MatchTips)
{
  const std::vector<Eigen::Vector3d> before = {{0, 0, 0}, {10, 0, 0}};
  const std::vector<Eigen::Vector3d> now = {{12, 0, 0}, {0, 1, 0}, {50, 0, 0}, {0, -1.5, 0}};
  const auto m = PeriShale::match_tips(before, now, 5.0);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_EQ(m[0], 1);
  EXPECT_EQ(m[1], 0);
  EXPECT_EQ(m[2], -1);    // too far: new
  EXPECT_EQ(m[3], -1);    // its nearest earlier tip is taken by a closer one
  EXPECT_TRUE(PeriShale::match_tips({}, now, 5.0) == std::vector<int>(4, -1));
}

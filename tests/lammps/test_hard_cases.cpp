// Hard cases: what must happen (bounded energy, a warning, a clean error or
// a documented failure), never a crash, NaN or hang.

#include "lammps_test_env.h"

#include "atom.h"
#include "compute.h"
#include "exceptions.h"
#include "fix_peri_shale_bonds.h"
#include "modify.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <set>

using namespace PeriShaleTest;

namespace {
constexpr double DX = 5.0e-4;

bool all_finite(Lammps &l)
{
  auto *atom = l.lmp->atom;
  for (int i = 0; i < atom->nlocal; i++)
    for (int d = 0; d < 3; d++)
      if (!std::isfinite(atom->x[i][d]) || !std::isfinite(atom->v[i][d])) return false;
  return true;
}

// a two-ply plate, ply 2 (lower) with E2, ply 1 with E1, tension on top/bottom
std::vector<std::string> two_ply(double e1, double e2, int nx, int ny, const std::string &extra)
{
  auto c = plate_2d(nx, ny, DX, 4 * DX, "s s p", 2, extra);
  char buf[256];
  c.emplace_back("region lower block INF INF INF " + std::to_string(ny / 2) + " INF INF");
  c.emplace_back("set region lower type 2");
  snprintf(buf, sizeof(buf), "pair_coeff 1 1 E %.17g KIC 0.99e6", e1);
  c.emplace_back(buf);
  snprintf(buf, sizeof(buf), "pair_coeff 2 2 E %.17g KIC 0.99e6", e2);
  c.emplace_back(buf);
  return c;
}
}    // namespace

// A stiffness contrast of 100 between two plies: the time step from the
// stiffer ply keeps the run stable; the energy balance holds.
TEST(HardCases, StiffnessContrast100)
{
  Lammps l;
  l.cmds(two_ply(40.0e9, 0.4e9, 40, 40, ""));
  l.cmds({"region top block INF INF 39.5 INF INF INF", "group top region top",
          "region bot block INF INF INF 0.5 INF INF", "group bot region bot",
          "fix ptop top peri/shale/load traction 0 2.0e6 0",
          "fix pbot bot peri/shale/load traction 0 -2.0e6 0",
          "compute en all peri/shale/energy work ptop pbot", "fix dt all peri/shale/timestep 0.8",
          "fix 1 all nve", "thermo_style custom step c_en[5] c_en[4]", "run 3000"});
  ASSERT_TRUE(all_finite(l));
  const double residual = std::fabs(l.eval("c_en[5]")) / l.eval("c_en[4]");
  EXPECT_LT(residual, 0.05);    // as in the example decks' self-check
}

// Time steps at 0.9, 1.0 and 1.2 of the stable estimate stay bounded (the
// estimate is conservative by 1.70 on this lattice, see test_load_crack).
TEST(HardCases, TimestepNearTheEstimate)
{
  for (double f : {0.9, 1.0, 1.2}) {
    Lammps l;
    // unbreakable (G0 far above any rock: check_units no accepts it), so an
    // instability shows in the energy
    auto c = plate_2d(16, 16, DX, 4 * DX, "p p p", 1, "check_units no");
    c.emplace_back("pair_coeff 1 1 E 8.58e9 G0 1.0e12");
    l.cmds(c);
    l.cmds({"velocity all create 2.0e24 4928 dist gaussian", "fix 1 all nve",
            "fix dt all peri/shale/timestep 1.0", "thermo_style custom step etotal", "run 0",
            "unfix dt"});
    char buf[64];
    snprintf(buf, sizeof(buf), "timestep %.17g", f * l.eval("dt"));
    l.cmd(buf);
    l.cmd("run 0");
    const double e0 = l.eval("etotal");
    double worst = 0.0;
    for (int k = 0; k < 20; k++) {
      l.cmd("run 100");
      worst = worst_of(worst, std::fabs(l.eval("etotal") / e0 - 1.0));
    }
    EXPECT_LT(worst, 0.5) << "dt = " << f << " x estimate";
  }
}

// A load 5 times the paper's S1 load fragments the plate; particles leave
// the shrink-wrapped box, bonds are lost: the run completes, no NaN, and the
// lost bonds are counted.
TEST(HardCases, FragmentationUnderFiveTimesTheLoad)
{
  Lammps l;
  // (runaway 0: the loaded rows tear off and the traction keeps pushing
  // them, farther than the blow-up check allows; see Runaway below)
  auto c = plate_2d(50, 20, 2 * DX, 8 * DX, "s s p", 1, "runaway 0");
  c.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
  l.cmds(c);
  l.cmds({"fix notch all peri/shale/crack segment -0.001 0.0105 0.025 0.0105",
          "region top block INF INF 19.5 INF INF INF", "group top region top",
          "region bot block INF INF INF 0.5 INF INF", "group bot region bot",
          "fix ptop top peri/shale/load traction 0 42.5e6 0",
          "fix pbot bot peri/shale/load traction 0 -42.5e6 0", "compute nb all peri/shale/bonds",
          "fix dt all peri/shale/timestep 0.8", "fix 1 all nve",
          "thermo_style custom step c_nb[4] c_nb[5] ly", "thermo 100", "run 0"});
  const double ly0 = l.eval("ly");
  const double all0 = l.eval("c_nb[3]");
  l.cmd("run 1500");
  ASSERT_TRUE(all_finite(l));
  EXPECT_GT(l.eval("c_nb[4]"), 0.05);    // broken fraction
  EXPECT_GT(l.eval("ly"), 1.5 * ly0);    // pieces flew apart, the box followed
  // every bond is accounted for: intact + broken (lost ones included) is the
  // number created, and lost bonds are among the broken ones
  EXPECT_EQ(l.eval("c_nb[3]"), all0);
  EXPECT_LE(l.eval("c_nb[5]"), l.eval("c_nb[2]"));
}

// Very small (m = 2) and large (m = 6) horizons: families, time step and a
// cracking run work; the energy balance holds.
TEST(HardCases, SmallAndLargeHorizon)
{
  for (double m : {2.0, 6.0}) {
    Lammps l;
    auto c = plate_2d(60, 24, DX, m * DX, "s s p");
    c.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
    l.cmds(c);
    l.cmds({"fix notch all peri/shale/crack segment -0.001 0.00625 0.015 0.00625",
            "region top block INF INF 23.5 INF INF INF", "group top region top",
            "region bot block INF INF INF 0.5 INF INF", "group bot region bot",
            "fix ptop top peri/shale/load traction 0 12e6 0 nofail yes",
            "fix pbot bot peri/shale/load traction 0 -12e6 0 nofail yes",
            "compute en all peri/shale/energy work ptop pbot", "compute nb all peri/shale/bonds",
            "fix dt all peri/shale/timestep 0.8", "fix 1 all nve",
            "thermo_style custom step c_nb[2] c_en[5] c_en[4]", "run 400"});
    ASSERT_TRUE(all_finite(l)) << "m = " << m;
    EXPECT_GT(l.eval("c_nb[2]"), 0.0) << "m = " << m;
    EXPECT_LT(std::fabs(l.eval("c_en[5]")) / l.eval("c_en[4]"), 0.05) << "m = " << m;
  }
}

// A long run (10^5 steps) of an intact body: velocity Verlet keeps the
// energy error bounded (no drift).
TEST(HardCases, LongRunOfAnIntactBody)
{
  Lammps l;
  l.cmds(plate_2d(10, 10, DX, 3 * DX, "p p p"));
  l.cmds({"pair_coeff * * " + potential_file() + " longmaxi",
          "velocity all create 2.0e24 991 dist gaussian", "fix dt all peri/shale/timestep 0.5",
          "fix 1 all nve", "compute nb all peri/shale/bonds",
          "thermo_style custom step etotal c_nb[2]", "thermo 10000", "run 0"});
  const double e0 = l.eval("etotal");
  std::vector<double> e;
  for (int k = 0; k < 10; k++) {
    l.cmd("run 10000");
    e.push_back(l.eval("etotal"));
  }
  EXPECT_EQ(l.eval("c_nb[2]"), 0.0);
  // a random (white) start puts energy into the highest lattice modes, where
  // velocity Verlet's O(dt^2) error is largest: an offset of a few percent
  // from step 0 within the first samples, then no drift
  const double emin = *std::min_element(e.begin(), e.end());
  const double emax = *std::max_element(e.begin(), e.end());
  EXPECT_LT(std::fabs(e.front() / e0 - 1.0), 0.05);
  EXPECT_LT((emax - emin) / e0, 0.01);
  // no trend: the last half's mean is the first half's within 0.5%
  double a = 0.0, b = 0.0;
  for (int k = 0; k < 5; k++) {
    a += e[k];
    b += e[k + 5];
  }
  EXPECT_NEAR(b / a, 1.0, 0.005);
}

// A crack running through the inter-layer interface: it crosses from ply 2
// into ply 1, and both ends of every inter-layer bond agree on its state.
TEST(HardCases, CrackThroughTheInterface)
{
  Lammps l;
  auto c = two_ply(40.84e9, 17.12e9, 40, 40, "");
  l.cmds(c);
  // a vertical notch in ply 2 (lower) pointing at the interface y = 10 mm
  l.cmds({"fix notch all peri/shale/crack segment 0.01025 -0.001 0.01025 0.007",
          "region left block INF 0.5 INF INF INF INF", "group left region left",
          "region right block 39.5 INF INF INF INF INF", "group right region right",
          "fix pl left peri/shale/load traction -30e6 0 0 nofail yes",
          "fix pr right peri/shale/load traction 30e6 0 0 nofail yes",
          "compute d all peri/shale/damage/atom", "fix dt all peri/shale/timestep 0.8",
          "fix 1 all nve", "thermo_style custom step", "run 1500"});
  ASSERT_TRUE(all_finite(l));
  auto *atom = l.lmp->atom;
  auto *fix = dynamic_cast<LAMMPS_NS::FixPeriShaleBonds *>(
      l.lmp->modify->get_fix_by_id(LAMMPS_NS::FixPeriShaleBonds::ID));
  // grown damage on both sides of the interface, near the crack line
  auto *cd = l.lmp->modify->get_compute_by_id("d");
  cd->compute_peratom();
  bool below = false, above = false;
  std::set<std::pair<LAMMPS_NS::tagint, LAMMPS_NS::tagint>> broken;
  for (int i = 0; i < atom->nlocal; i++) {
    const double phi = cd->array_atom[i][2];
    if (phi > 0.35 && std::fabs(atom->x0[i][0] - 0.01025) < 0.003) {
      if (atom->x0[i][1] < 0.0095) below = true;
      if (atom->x0[i][1] > 0.0105) above = true;
    }
    for (int k = 0; k < fix->npartner_of()[i]; k++)
      if (fix->partner_tag(i, k) < 0) broken.insert({atom->tag[i], -fix->partner_tag(i, k)});
  }
  EXPECT_TRUE(below);
  EXPECT_TRUE(above);
  for (const auto &b : broken) EXPECT_TRUE(broken.count({b.second, b.first}));
}

// fix peri/shale/fluid: fluid pressure in the cracks connected to an
// injection point. Sneddon's crack volume and Clapeyron's energy at the
// static equilibrium (minimize), the energy balance under a step pressure,
// the injected volume held under rate control while the crack grows and
// the fluid follows it, split runs and restarts bitwise, and bad input.

#include "lammps_test_env.h"

#include "atom.h"
#include "exceptions.h"
#include "fix.h"
#include "modify.h"
#include "peri_shale_fluid.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace PeriShaleTest;

namespace {
constexpr double DX = 5.0e-4;
constexpr double E_LONGMAXI = 8.58e9;

// the fluid strip of the test environment (a row of collinear cracks of
// half-length a = na dx, period 4a), then `before` (fixes whose forces the
// fluid fix must see come before it), then the fluid fix with `fluid`
std::vector<std::string> cracked_strip(int na, const std::string &fluid,
                                       const std::vector<std::string> &before = {},
                                       const std::string &model = "")
{
  auto c = fluid_strip(na, model);
  c.insert(c.end(), before.begin(), before.end());
  if (!fluid.empty()) c.emplace_back(fluid_fix(na, fluid));
  return c;
}
}    // namespace

// The static pressurised crack: its volume against the closed form of a row
// of collinear cracks (V = -16 p b^2 ln cos(pi a / 2b) / (pi E'), plane
// stress, E' = E), and the elastic energy against Clapeyron's theorem (half
// the pressure's work, p V / 2), at the minimum of the energy with the
// fluid's potential -p V. The PD volume is larger by the lattice's
// softness at m = 4 (1.2 % in the energy of a homogeneous strain) and by
// the nonlocal tips (about 2.6 % x delta / a, from a = 3 to 8 delta, see
// docs/verification.md): 3.0 % at a = 3 delta, so the bound is 4.5 %.
TEST(Fluid, SneddonVolumeAndClapeyronEnergy)
{
  const int na = 12;
  const double p = 1.0e6, a = na * DX, b = 2 * a;
  // plane stress (E' = E) and plane strain (E' = E / (1 - nu^2), nu = 1/4)
  for (const std::string model : {"", "model plane_strain"}) {
    const double eprime = model.empty() ? E_LONGMAXI : E_LONGMAXI / (1.0 - 1.0 / 16.0);
    Lammps l;
    l.cmds(cracked_strip(na, "pressure 1.0e6", {}, model));
    l.cmds({"fix_modify fl energy yes", "min_style cg", "min_modify dmax 1.0e-7 line quadratic",
            "minimize 1e-13 0 5000 10000"});
    const double v = l.eval("f_fl[2]");
    const double vexact = PeriShale::periodic_crack_volume(p, a, b, eprime);
    EXPECT_GT(v / vexact, 1.0) << model;
    EXPECT_LT(v / vexact, 1.045) << model << ": V " << v << " closed form " << vexact;
    // pe (energy-density convention: per particle area a_p) = elastic - p V
    const double ap = DX * DX;
    const double elastic = l.eval("pe") * ap + p * v;
    EXPECT_NEAR(elastic / (0.5 * p * v), 1.0, 3.0e-3) << model;
    // the wetted length: 2a to the continuum factor's error on the lattice
    EXPECT_NEAR(l.eval("f_fl[3]") / (2 * a), 1.0, 0.04) << model;
    EXPECT_EQ(l.eval("f_fl[1]"), p);
  }
}

// A step pressure on an intact notch (no damping, no bond breaks): the
// pressure's work equals the kinetic plus elastic energy to the time
// integration's error (0.4 of the stable step: below 1 %).
TEST(Fluid, WorkBalancesTheEnergyUnderAStepPressure)
{
  Lammps l;
  l.cmds(cracked_strip(8, "pressure 1.0e6"));
  l.cmds({"fix 1 all nve", "fix dt all peri/shale/timestep 0.4",
          "compute en all peri/shale/energy work fl", "compute nb all peri/shale/bonds",
          "thermo_style custom step c_en[1] c_en[2] c_en[4] c_nb[2]", "run 0"});
  const double broken0 = l.eval("c_nb[2]");
  l.cmd("run 400");
  const double work = l.eval("c_en[4]");
  EXPECT_GT(work, 0.0);
  EXPECT_NEAR((l.eval("c_en[1]") + l.eval("c_en[2]")) / work, 1.0, 0.01);
  EXPECT_EQ(l.eval("c_nb[2]"), broken0);    // (no bond broke)
}

// Rate control: the crack volume after every step is the injected volume
// (the pressure is the constraint's multiplier; the linearised constraint
// leaves a residual of the order of the step's displacement squared over
// the bond length, corrected at the next step), through the crack's growth,
// while the wet region follows the new broken bonds and the pressure falls
// as the crack grows (toughness-dominated).
TEST(Fluid, RateControlHoldsTheInjectedVolumeAsTheCrackGrows)
{
  Lammps l;
  l.cmds(cracked_strip(8, "rate 4.0e-4", {"fix 1 all nve", "fix dmp all viscous 4e8"}));
  l.cmds({"fix dt all peri/shale/timestep 0.4", "compute nb all peri/shale/bonds",
          "thermo_style custom step f_fl[1] f_fl[2] c_nb[2]", "run 100"});
  const double nwet0 = l.eval("f_fl[6]"), broken0 = l.eval("c_nb[2]");
  // (the notch's volume was 0 when the injection started)
  EXPECT_NEAR(l.eval("f_fl[2]") / l.eval("f_fl[4]"), 1.0, 1.0e-6);
  double pmax = 0.0;
  for (int k = 0; k < 45; k++) {
    l.cmd("run 100");
    EXPECT_NEAR(l.eval("f_fl[2]") / l.eval("f_fl[4]"), 1.0, 1.0e-4) << "after run " << k;
    pmax = std::max(pmax, l.eval("f_fl[1]"));
  }
  EXPECT_GT(l.eval("c_nb[2]"), broken0 + 50);    // the crack grew
  EXPECT_GT(l.eval("f_fl[6]"), nwet0 + 10);      // and the fluid followed it
  EXPECT_LT(l.eval("f_fl[1]"), 0.9 * pmax);      // at a falling pressure
}

// A run cut in two, and a run continued from a restart file, give the
// straight run's positions and pressure bit for bit (undamped: fix viscous
// damps with the whole step's velocity at a set-up and the half step's
// after, so no run with it continues bitwise)
TEST(Fluid, SplitRunsAndRestartsAreBitwiseTheStraightRun)
{
  const auto setup = cracked_strip(8, "rate 4.0e-4");
  const std::vector<std::string> dyn = {"fix 1 all nve", "fix dt all peri/shale/timestep 0.4"};
  Lammps s;
  s.cmds(setup);
  s.cmds(dyn);
  s.cmd("run 2400");
  const TaggedState straight = tagged_snapshot(s);
  const double pstraight = s.eval("f_fl[1]");
  ASSERT_GT(s.eval("f_fl[6]"), 150.0);    // (the crack has grown by then)

  Lammps c;
  c.cmds(setup);
  c.cmds(dyn);
  c.cmds({"run 1300", "run 1100"});
  EXPECT_EQ(c.eval("f_fl[1]"), pstraight);
  const TaggedState cut = tagged_snapshot(c);
  EXPECT_TRUE(cut.atoms == straight.atoms);
  EXPECT_TRUE(cut.broken == straight.broken);

  const std::string file = scratch_dir() + "/fluid.restart";
  {
    Lammps w;
    w.cmds(setup);
    w.cmds(dyn);
    w.cmds({"run 1300", "write_restart " + file});
  }
  Lammps r;
  r.cmd("read_restart " + file);
  for (std::size_t k = 0; k < setup.size(); k++)
    if (setup[k].rfind("fix fl ", 0) == 0) r.cmd(setup[k]);
  r.cmds(dyn);
  r.cmd("run 1100");
  EXPECT_EQ(r.eval("f_fl[1]"), pstraight);
  const TaggedState restarted = tagged_snapshot(r);
  EXPECT_TRUE(restarted.atoms == straight.atoms);
  EXPECT_TRUE(restarted.broken == straight.broken);
  std::remove(file.c_str());
}

// Bad input: clear errors naming the command and the value.
TEST(Fluid, BadInput)
{
  const auto plate = cracked_strip(4, "");
  expect_error(plate, "fix fl all peri/shale/fluid 1.0 0.004 0 pressure 1e6",
               {"peri/shale/fluid", "outside the box"});
  expect_error(plate, "fix fl all peri/shale/fluid 0.004 0.008 0 rate -1e-4",
               {"peri/shale/fluid", "rate must be >= 0", "-1e-4"});
  expect_error(plate, "fix fl all peri/shale/fluid 0.004 0.008 0 flow 1e-4",
               {"peri/shale/fluid", "expected pressure or rate", "flow"});
  expect_error(plate, "fix fl all peri/shale/fluid 0.004 0.008 0 pressure 1e6 reach 1",
               {"Unknown fix peri/shale/fluid keyword reach"});
  // no crack where the fluid enters
  auto far = plate;
  far.emplace_back("fix fl all peri/shale/fluid 0.004 0.001 0 pressure 1e6");
  expect_error(far, "run 0", {"peri/shale/fluid", "no broken bond within", "injection point"});
  // volume control in a minimization
  auto rate = cracked_strip(4, "rate 1e-4");
  expect_error(rate, "minimize 0 1e-8 10 10", {"peri/shale/fluid rate", "minimize"});
  // more fluid than the body holds (128 mm^2 of plate; 1000 mm^2 after a step)
  auto flood = cracked_strip(4, "rate 1e5");
  flood.insert(flood.end(), {"fix 1 all nve", "timestep 1e-8"});
  expect_error(flood, "run 1", {"peri/shale/fluid", "more than the body's volume"});
  // a pressure variable that does not exist, or goes negative
  auto novar = cracked_strip(4, "pressure v_p");
  expect_error(novar, "run 0", {"peri/shale/fluid", "variable p does not exist"});
  auto negvar = cracked_strip(4, "pressure v_p");
  negvar.insert(negvar.begin() + 1, "variable p equal -2.0e6");
  expect_error(negvar, "run 0", {"peri/shale/fluid", "variable p", "must be >= 0"});
  // the crack fix's keyword
  auto crack = plate;
  crack.pop_back();
  expect_error(crack, "fix notch all peri/shale/crack segment 0 0.004 0.004 0.004 bonds open",
               {"peri/shale/crack bonds must be cut or broken", "open"});
  expect_error(crack,
               "fix notch all peri/shale/crack segment 0 0.004 0.004 0.004 bonds broken damage no",
               {"peri/shale/crack", "damage no needs bonds cut"});
}

// A notch made of broken bonds (bonds broken) moves as the same notch with
// its bonds not created (bonds cut), to round-off (broken entries add
// nothing to a force, but they shift the intact ones between the lanes of
// the vectorised rows, which sum in another order): the same bonds break,
// and the broken-bond count differs by the notch's bonds.
TEST(Fluid, BrokenNotchMovesAsACutOne)
{
  auto run = [](const std::string &bonds, double *nbroken) {
    Lammps l;
    auto c = plate_2d(24, 16, DX, 4 * DX, "s s p");
    c.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
    c.insert(c.end(),
             {"fix notch all peri/shale/crack segment -1e-3 3.75e-3 5e-3 3.75e-3 " + bonds,
              "region top block INF INF 7.25e-3 INF INF INF units box",
              "region bot block INF INF INF 0.25e-3 INF INF units box", "group top region top",
              "group bot region bot", "fix ptop top peri/shale/load traction 0 6e6 0 nofail yes",
              "fix pbot bot peri/shale/load traction 0 -6e6 0 nofail yes",
              "fix dt all peri/shale/timestep 0.8", "fix 1 all nve",
              "compute nb all peri/shale/bonds", "thermo_style custom step c_nb[2]", "run 0"});
    l.cmds(c);
    const double n0 = l.eval("c_nb[2]");
    l.cmd("run 300");
    nbroken[0] = n0;
    nbroken[1] = l.eval("c_nb[2]");
    return tagged_snapshot(l);
  };
  double ncut[2], nkept[2];
  const TaggedState cut = run("bonds cut", ncut);
  const TaggedState kept = run("bonds broken", nkept);
  EXPECT_EQ(ncut[0], 0.0);
  EXPECT_GT(nkept[0], 100.0);                           // the notch's bonds
  EXPECT_GT(ncut[1], 20.0);                             // (the notch grew)
  EXPECT_EQ(nkept[1] - nkept[0], ncut[1] - ncut[0]);    // by the same bonds
  for (const auto &b : cut.broken) EXPECT_EQ(kept.broken.count(b), 1u);
  double worst = 0.0;
  for (const auto &kv : cut.atoms)
    for (int d = 0; d < 2; d++)
      worst = worst_of(worst, std::fabs(kv.second[d] - kept.atoms.at(kv.first)[d]));
  EXPECT_LT(worst, 1.0e-12) << "positions differ by " << worst << " m";
}

// A load under minimize: without its energy in the minimizer's (fix_modify
// energy) the loaded layer would be pushed on without end; that is an
// error naming the fix, for the traction load and the fluid pressure alike.
// With it, a plate periodic across the load under uniaxial traction T
// settles at the uniaxial strain T (1 - nu^2) / E of the bond-based plane
// stress material (nu = 1/3), to the lattice's stiffness error (1.5 % at
// m = 4, docs/verification.md section 1).
TEST(Fluid, LoadsUnderMinimize)
{
  auto plate = plate_2d(20, 40, DX, 4 * DX, "p s p");
  plate.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
  plate.insert(plate.end(),
               {"region top block INF INF 39.5 INF INF INF",
                "region bot block INF INF INF 0.5 INF INF", "group top region top",
                "group bot region bot", "fix ptop top peri/shale/load traction 0 1e6 0 nofail yes",
                "fix pbot bot peri/shale/load traction 0 -1e6 0 nofail yes",
                "min_modify dmax 1.0e-7 line quadratic"});
  expect_error(plate, "minimize 1e-14 0 3000 6000",
               {"peri/shale/load ptop under minimize", "fix_modify ptop energy yes"});
  Lammps l;
  l.cmds(plate);
  l.cmds({"fix_modify ptop energy yes", "fix_modify pbot energy yes", "compute u all displace/atom",
          "variable in30 atom (y>(29.5*5e-4))*(y<(30.5*5e-4))",
          "variable in10 atom (y>(9.5*5e-4))*(y<(10.5*5e-4))", "variable up atom c_u[2]*v_in30",
          "variable lo atom c_u[2]*v_in10", "compute su all reduce sum v_up v_lo v_in30 v_in10",
          "thermo_style custom step pe c_su[1] c_su[2]", "minimize 1e-14 0 3000 6000"});
  // mean strain between rows 10 and 30
  const double strain =
      (l.eval("c_su[1]") / l.eval("c_su[3]") - l.eval("c_su[2]") / l.eval("c_su[4]")) / (20 * DX);
  const double expected = 1e6 * (1.0 - 1.0 / 9.0) / E_LONGMAXI;
  EXPECT_NEAR(strain / expected, 1.0, 0.03) << "strain " << strain;

  auto fluid = cracked_strip(4, "pressure 1e6");
  fluid.emplace_back("min_modify dmax 1.0e-7 line quadratic");
  expect_error(fluid, "minimize 1e-13 0 100 200",
               {"peri/shale/fluid fl under minimize", "fix_modify fl energy yes"});
}

// fix peri/shale/adr (adaptive dynamic relaxation) and quasi-static runs:
// the relaxed state is the minimizer's equilibrium, reached while undamped
// dynamics still rings; a split run and a restart are bitwise the straight
// run; minimize with a line-search step too long for the bonds stops with
// an error instead of tearing the body apart; bad input.

#include "lammps_test_env.h"

#include "atom.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace PeriShaleTest;

namespace {
constexpr double DX = 0.5e-3;

// a 40 x 20 plate pulled by 2 MPa tractions on its top and bottom rows
std::vector<std::string> pulled_plate()
{
  auto c = plate_2d(40, 20, DX, 4 * DX, "s s p");
  c.insert(c.end(),
           {"pair_coeff 1 1 E 8.58e9 KIC 0.99e6 density 2550",
            "region top block INF INF 19.5 INF INF INF", "region bot block INF INF INF 0.5 INF INF",
            "group top region top", "group bot region bot",
            "fix pt top peri/shale/load traction 0 2e6 0 nofail yes",
            "fix pb bot peri/shale/load traction 0 -2e6 0 nofail yes",
            "variable uy equal xcm(top,y)-xcm(bot,y)", "thermo 0"});
  return c;
}
}    // namespace

// the opening of the plate: ADR against conjugate gradients (both to the
// minimizer's tolerance, 1e-8 relative), and velocity Verlet from rest
// still oscillating about it by 1e-5 of the opening after the same steps
TEST(Adr, ReachesTheMinimizersEquilibrium)
{
  double umin = 0.0, uadr = 0.0, unve = 0.0, rms0 = 0.0, rms = 0.0;
  {
    Lammps l;
    l.cmds(pulled_plate());
    l.cmds({"fix_modify pt energy yes", "fix_modify pb energy yes", "min_style cg",
            "min_modify dmax 5.0e-5 line quadratic", "minimize 1e-14 0 20000 40000"});
    umin = l.eval("v_uy");
  }
  {
    Lammps l;
    l.cmds(pulled_plate());
    l.cmds({"fix dt all peri/shale/timestep 0.8", "fix 1 all peri/shale/adr", "run 0"});
    rms0 = l.eval("f_1[2]");
    l.cmd("run 1500");
    uadr = l.eval("v_uy");
    rms = l.eval("f_1[2]");
  }
  {
    Lammps l;
    l.cmds(pulled_plate());
    l.cmds({"fix dt all peri/shale/timestep 0.8", "fix 1 all nve", "run 1500"});
    unve = l.eval("v_uy");
  }
  const double u0 = 19 * DX;    // (the rows' reference distance)
  EXPECT_NEAR((uadr - u0) / (umin - u0), 1.0, 1e-6);
  EXPECT_LT(rms, 1e-6 * rms0);
  EXPECT_GT(std::fabs(unve - umin), 100 * std::fabs(uadr - umin));
}

// ADR's state (the damping's last accelerations) survives split runs and
// restart files: the relaxation continues bitwise
TEST(Adr, SplitRunAndRestartAreTheStraightRun)
{
  const std::string file = scratch_dir() + "/adr.restart";
  TaggedState straight, split, restarted;
  auto setup = [] {
    auto c = pulled_plate();
    c.insert(c.end(), {"fix dt all peri/shale/timestep 0.8", "fix 1 all peri/shale/adr"});
    return c;
  };
  {
    Lammps l;
    l.cmds(setup());
    l.cmd("run 400");
    straight = tagged_snapshot(l);
  }
  {
    Lammps l;
    l.cmds(setup());
    l.cmds({"run 200", "write_restart " + file, "run 200"});
    split = tagged_snapshot(l);
  }
  {
    Lammps l;
    l.cmd("read_restart " + file);
    l.cmds({"region top block INF INF 19.5 INF INF INF", "region bot block INF INF INF 0.5 INF INF",
            "fix pt top peri/shale/load traction 0 2e6 0 nofail yes",
            "fix pb bot peri/shale/load traction 0 -2e6 0 nofail yes",
            "fix dt all peri/shale/timestep 0.8", "fix 1 all peri/shale/adr", "thermo 0",
            "run 200"});
    restarted = tagged_snapshot(l);
  }
  EXPECT_TRUE(split.atoms == straight.atoms);
  EXPECT_TRUE(restarted.atoms == straight.atoms);
  std::remove(file.c_str());
}

// minimize with LAMMPS's default line-search step (0.1 m in si) used to
// move the plate's rows by centimetres in its first trial, lose 3080
// bond ends and stop "converged" with the body torn; now an error names
// the step and what to set
TEST(Adr, MinimizeWithTooLongASearchStepStops)
{
  auto c = pulled_plate();
  c.insert(c.end(), {"fix_modify pt energy yes", "fix_modify pb energy yes", "min_style cg"});
  expect_error(c, "minimize 1e-14 0 20000 40000", {"line search of minimize", "min_modify dmax"});
}

TEST(Adr, BadInput)
{
  auto c = pulled_plate();
  c.emplace_back("fix 1 all nve");
  c.emplace_back("fix 2 all peri/shale/adr");
  expect_error(c, "run 10", {"both integrate", "fix peri/shale/adr replaces"});
  auto d = pulled_plate();
  expect_error(d, "fix 2 all peri/shale/adr safety 0.5", {"safety must be >= 1", "0.5"});
  expect_error(d, "fix 2 all peri/shale/adr damping 3", {"unknown keyword damping"});
}

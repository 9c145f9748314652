// The softening bond law in LAMMPS: the peak stress of a lattice under
// uniaxial stress is the strength, the energy of a cut is G0 (the same as
// the brittle law's: s0 s1 = sc^2), the energy balance of a cracking run
// holds with the dissipation of softening, damage is irreversible and
// survives restarts bitwise, the brittle law is untouched, and bad input.

#include "lammps_test_env.h"

#include "atom.h"
#include "fix_peri_shale_bonds.h"
#include "modify.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace PeriShaleTest;

namespace {
constexpr double DX = 0.5e-3;
const char *LONGMAXI = "E 8.58e9 KIC 0.99e6 density 2550";

// a doubly periodic 24 x 24 lattice, every particle the same: an affine
// strain stays affine (no particle feels a net force), so the lattice is
// a homogeneous body. x is stretched at 20/s (4e-7 per step), y held at
// zero lateral stress by press/berendsen.
std::vector<std::string> periodic_lattice(double m, const std::string &material)
{
  auto c = plate_2d(24, 24, DX, m * DX, "p p p");
  c.insert(c.end(),
           {"pair_coeff 1 1 " + material, "compute p all pressure NULL virial",
            "compute nb all peri/shale/bonds", "compute en all peri/shale/energy",
            "fix nve all nve", "fix d all deform 1 x erate 20.0 remap x",
            "fix b all press/berendsen y 0.0 0.0 2.0e-7 modulus 8.0e9 dilate all",
            "timestep 2.0e-8", "thermo 0"});
  return c;
}

// the largest quasi-static axial stress of that load path: of the states
// before the first bond breaks, those whose kinetic energy is below 1e-4 of
// the elastic energy (the homogeneous state gives way to a crack suddenly,
// its particles move before a bond breaks)
double quasi_static_peak(Lammps &l, int max_steps)
{
  double peak = 0.0;
  // (whole runs: fix deform takes its strain rate from the box at each
  // run's set-up, which 'pre no' skips)
  for (int n = 0; n < max_steps; n += 20) {
    l.cmd("run 20 post no");
    if (l.eval("c_nb[2]") > 0) break;
    if (l.eval("c_en[1]") < 1e-4 * l.eval("c_en[2]")) peak = std::max(peak, -l.eval("c_p[1]"));
  }
  return peak;
}
}    // namespace

// The strength is calibrated on the continuum's homogeneous response; on
// the lattice the discrete bond directions soften one after the other, a
// quadrature error that measured (docs/verification.md) 1.8 % / 1.2 % / 5.6 %
// at m = 3 (5, 10, 20 MPa), 0.3 / 1.1 / 2.2 % at m = 4 and 0.7 / 1.6 / 1.9 %
// at m = 5; the bound is 3 % at m = 4. Before the onset the slope is E to
// the lattice's stiffness error (1.2 % at m = 4).
TEST(Softening, PeakStressIsTheStrength)
{
  for (double st : {5e6, 10e6, 20e6}) {
    Lammps l;
    l.cmds(periodic_lattice(4, std::string(LONGMAXI) + " strength " + std::to_string(st)));
    l.cmd("run 500");
    const double slope = -l.eval("c_p[1]") / (500 * 4.0e-7);
    EXPECT_NEAR(slope / 8.58e9, 1.0, 0.015) << st;
    const double peak = quasi_static_peak(l, 8000);
    EXPECT_NEAR(peak / st, 1.0, 0.03) << "strength " << st << " peak " << peak;
  }
}

// The brittle law on the same path: its peak is E sc (about 29 MPa at
// m = 4) to the lattice's stiffness error, far above the shale's strength
// a softening material is given.
TEST(Softening, BrittleLawPeaksAtItsCriticalStretch)
{
  Lammps l;
  l.cmds(periodic_lattice(4, LONGMAXI));
  const double peak = quasi_static_peak(l, 12000);
  // sc = sqrt(20 G0 / (c0 delta^4)) with G0 = K^2/E, c0 = 36 E / (pi delta^3)
  const double e = 8.58e9, g0 = 0.99e6 * 0.99e6 / e, delta = 4 * DX;
  const double c0 = 36.0 * e / (M_PI * delta * delta * delta);
  const double scrit = std::sqrt(20.0 * g0 / (c0 * std::pow(delta, 4)));
  EXPECT_NEAR(peak / (e * scrit), 1.0, 0.03);
}

// Cutting the body along a line by pulling its halves apart rigidly
// (as docs/verification/in.cut, 160 um apart): every bond across the line softens to s1 and
// breaks; the energy dissipated is the brittle law's to round-off (each
// bond dissipates c xi s0 s1 / 2 = c xi sc^2 / 2, in many increments), and
// G0 per unit length to the lattice's quadrature error (-2.7 % at m = 4).
TEST(Softening, CutEnergyIsG0)
{
  auto cut = [](const std::string &material) {
    Lammps l;
    auto c = plate_2d(40, 40, DX, 4 * DX, "p s p");
    c.insert(c.end(),
             {"pair_coeff 1 1 " + material, "region upper block INF INF 20 INF INF INF",
              "group upper region upper", "group lower subtract all upper",
              "compute en all peri/shale/energy", "compute nb all peri/shale/bonds",
              "fix up upper move linear 0 1.0 0 units box",
              "fix dn lower move linear 0 -1.0 0 units box", "timestep 1.0e-8", "thermo 0",
              "run 8000"});
    l.cmds(c);
    return std::make_pair(l.eval("c_en[3]"), l.eval("c_nb[2]"));
  };
  const auto brittle = cut(LONGMAXI);
  const auto soft = cut(std::string(LONGMAXI) + " strength 5e6");
  EXPECT_EQ(soft.second, brittle.second);    // the same bonds, all across the line
  // (a brittle bond breaks at the step its stretch passes sc and dissipates
  // what it holds then: up to one step's stretch more, 2e-8 m against the
  // 6.8e-6 m a 2 mm bond stretches to sc, 0.3 %; a softening bond's
  // dissipation ends exactly at s1)
  EXPECT_LT(soft.first, brittle.first);
  EXPECT_NEAR(soft.first / brittle.first, 1.0, 0.005);
  const double g0 = 0.99e6 * 0.99e6 / 8.58e9;
  EXPECT_NEAR(soft.first / (40 * DX) / g0, 1.0, 0.04);
}

// A plate whose halves fly apart (opening_plate: no load, no damping):
// kinetic + elastic + dissipated stays the initial kinetic energy while
// bonds soften, unload and break, to the time integration's error. The
// softening bonds dissipate before they break (more than half of it here).
TEST(Softening, EnergyBalancesInACrackingRun)
{
  Lammps l;
  l.cmds(opening_plate(30, 16, 6.0));
  l.cmds({std::string("pair_coeff 1 1 ") + LONGMAXI + " strength 4e6",
          "compute en all peri/shale/energy", "compute nb all peri/shale/bonds", "thermo 0",
          "run 0"});
  const double e0 = l.eval("c_en[1]") + l.eval("c_en[2]");
  double worst = 0.0;
  for (int k = 0; k < 6; k++) {
    l.cmd("run 100");
    const double total = l.eval("c_en[1]") + l.eval("c_en[2]") + l.eval("c_en[3]");
    worst = worst_of(worst, std::fabs(total / e0 - 1.0));
  }
  EXPECT_GT(l.eval("c_nb[2]"), 100);
  EXPECT_GT(l.eval("c_en[3]"), 0.05 * e0);
  EXPECT_LT(worst, 0.01);
}

// Damage is irreversible: a bond that softened keeps its damage and its
// smaller stiffness after the body unloads, and the run continued from a
// restart file equals the straight run bitwise (the damage is in the file).
TEST(Softening, DamageIsKeptAndRestartsBitwise)
{
  const std::string file = scratch_dir() + "/softening.restart";
  auto setup = [] {
    auto c = opening_plate(30, 16, 6.0);
    c.emplace_back(std::string("pair_coeff 1 1 ") + LONGMAXI + " strength 4e6");
    return c;
  };
  TaggedState straight, restarted;
  long damaged = 0;
  {
    Lammps l;
    l.cmds(setup());
    l.cmds({"thermo 0", "run 150"});
    auto *bonds = bonds_of(l);
    double *const *kap = bonds->peak_stretch();
    ASSERT_NE(kap, nullptr);
    for (int i = 0; i < l.lmp->atom->nlocal; i++)
      for (int k = 0; k < bonds->npartner_of()[i]; k++)
        if (bonds->partner_index()[i][k] >= 0 && kap[i][k] > 0.0) damaged++;
    l.cmd("write_restart " + file);
    l.cmd("run 150");
    straight = tagged_snapshot(l);
  }
  EXPECT_GT(damaged, 50);    // softened, not broken, at the file's step
  {
    Lammps l;
    l.cmd("read_restart " + file);
    l.cmds({"fix 1 all nve", "thermo 0", "run 150"});
    restarted = tagged_snapshot(l);
  }
  EXPECT_EQ(straight.broken, restarted.broken);
  double worst = 0.0;
  for (const auto &kv : straight.atoms)
    for (int d = 0; d < 6; d++)
      worst = worst_of(worst, std::fabs(kv.second[d] - restarted.atoms.at(kv.first)[d]));
  EXPECT_EQ(worst, 0.0);
  std::remove(file.c_str());
}

// A brittle body allocates no damage (the field is optional) and a body
// that softened cannot silently drop its damage.
TEST(Softening, NoDamageFieldWithoutSofteningAndNoSilentDrop)
{
  {
    Lammps l;
    l.cmds(opening_plate(30, 16, 6.0));
    l.cmds({"thermo 0", "run 10"});
    EXPECT_EQ(bonds_of(l)->peak_stretch(), nullptr);
  }
  auto setup = opening_plate(30, 16, 6.0);
  setup.insert(setup.end(),
               {std::string("pair_coeff 1 1 ") + LONGMAXI + " strength 4e6", "thermo 0", "run 150",
                std::string("pair_coeff 1 1 ") + LONGMAXI});
  expect_error(setup, "run 10",
               {"carry softening damage", "no material or interface has a strength"});
}

TEST(Softening, BadInputNamesTheValue)
{
  auto plate = plate_2d(20, 20, DX, 4 * DX, "s s p", 2);
  // above what a bond of this G0 can carry at this horizon (E sc = 29 MPa)
  {
    auto s = plate;
    s.emplace_back(std::string("pair_coeff 1 1 ") + LONGMAXI + " strength 40e6");
    s.emplace_back(std::string("pair_coeff 2 2 ") + LONGMAXI);
    expect_error(s, "run 0", {"strength of type 1", "4e+07 Pa", "above what a bond"});
  }
  expect_error(plate, std::string("pair_coeff 1 1 ") + LONGMAXI + " strength -5e6",
               {"strength must be > 0", "-5e6"});
  expect_error(plate, std::string("pair_coeff 1 1 ") + LONGMAXI + " strength 0",
               {"strength must be > 0", "0"});
  // an interface too strong for its G0
  {
    auto s = plate;
    s.insert(s.end(),
             {std::string("pair_coeff 1 1 ") + LONGMAXI, std::string("pair_coeff 2 2 ") + LONGMAXI,
              "pair_coeff 1 2 interface G0 10 strength 30e6"});
    expect_error(s, "run 0", {"interface 1 2 strength", "above what a bond"});
  }
  expect_error(plate, "pair_coeff 1 2 interface G0 10 strength -1", {"strength must be > 0"});
  // a ply cannot soften
  {
    auto s = plate;
    s.insert(s.end(),
             {std::string("pair_coeff 1 1 ") + LONGMAXI + " strength 5e6",
              std::string("pair_coeff 2 2 ") + LONGMAXI, "pair_coeff 1 1 bedding 30"});
    expect_error(s, "run 0", {"type 1", "isotropic"});
  }
}

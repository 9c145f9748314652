// Weibull heterogeneity in LAMMPS: the particles' drawn factors follow the
// distribution, are kept through renumbering and restarts (bitwise), change
// the cracks, reach the bonds as documented (the mean of the ends' modulus
// factors, the smaller strength factor), and bad input.

#include "lammps_test_env.h"

#include "atom.h"
#include "fix_peri_shale_bonds.h"
#include "pair_peri_shale.h"
#include "peri_shale_weibull.h"

#include "gtest/gtest.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

using namespace PeriShaleTest;

namespace {
constexpr double DX = 0.5e-3;
const char *ROCK = "pair_coeff 1 1 E 8.58e9 KIC 0.99e6 density 2550";

// the factors of this rank's particles by reference position
std::map<std::array<double, 2>, std::array<double, 2>> factors(Lammps &l)
{
  std::map<std::array<double, 2>, std::array<double, 2>> f;
  auto *bonds = bonds_of(l);
  double *const *w = bonds->weibull_factors();
  if (!w) return f;
  for (int i = 0; i < l.lmp->atom->nlocal; i++)
    f[{l.lmp->atom->x0[i][0], l.lmp->atom->x0[i][1]}] = {w[i][0], w[i][1]};
  return f;
}
}    // namespace

// 2501 particles: each property's factors against the Weibull distribution
// of mean 1 (KS statistic below its 1 % critical value 1.63/sqrt(n)); the
// bonds' factors are the mean / the smaller of their ends'
TEST(Heterogeneity, FactorsFollowTheDistributionAndReachTheBonds)
{
  Lammps l;
  l.cmds(plate_2d(60, 40, DX, 4 * DX, "s s p", 1, "seed 2026"));
  l.cmds({std::string(ROCK) + " weibull_E 6 weibull_strength 3", "run 0"});
  auto *bonds = bonds_of(l);
  double *const *w = bonds->weibull_factors();
  ASSERT_NE(w, nullptr);
  const int n = l.lmp->atom->nlocal;
  ASSERT_GT(n, 2400);
  std::vector<double> we(n), ws(n);
  for (int i = 0; i < n; i++) {
    we[i] = w[i][0];
    ws[i] = w[i][1];
  }
  EXPECT_LT(PeriShale::weibull_ks_statistic(6.0, we.data(), n), 1.63 / std::sqrt(n));
  EXPECT_LT(PeriShale::weibull_ks_statistic(3.0, ws.data(), n), 1.63 / std::sqrt(n));
  // (the other shape is rejected)
  EXPECT_GT(PeriShale::weibull_ks_statistic(3.0, we.data(), n), 1.63 / std::sqrt(n));
  // the bonds: g = mean of the ends' modulus factors, breaking stretch =
  // the type pair's times the smaller strength factor
  const double sc = pair_of(l)->critical_stretch(1, 1);
  double *const *g = bonds->bond_factor();
  double *const *s = bonds->bond_breaking_stretch();
  ASSERT_NE(g, nullptr);
  long checked = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < bonds->npartner_of()[i]; k++) {
      const int j = bonds->partner_index()[i][k];
      if (j < 0 || j >= n) continue;
      EXPECT_EQ(g[i][k], PeriShale::bond_modulus_factor(w[i][0], w[j][0]));
      EXPECT_EQ(s[i][k], sc * PeriShale::bond_strength_factor(w[i][1], w[j][1]));
      checked++;
    }
  EXPECT_GT(checked, 50000);
}

// Renumbering (reset_atoms id) keeps every particle's factors: they were
// drawn from the reference positions when the bonds were built and travel
// with the particles; a restart continues the cracking run bitwise
TEST(Heterogeneity, KeptThroughRenumberingAndRestart)
{
  const std::string file = scratch_dir() + "/weibull.restart";
  auto setup = [] {
    auto c = opening_plate(30, 16, 6.0, "seed 11");
    c.emplace_back(std::string(ROCK) + " weibull_strength 4");
    return c;
  };
  TaggedState straight, restarted;
  {
    Lammps l;
    l.cmds(setup());
    l.cmds({"thermo 0", "run 100"});
    const auto before = factors(l);
    l.cmds({"reset_atoms id sort yes", "run 0"});
    EXPECT_TRUE(factors(l) == before);
    l.cmds({"run 50", "write_restart " + file, "run 150"});
    straight = tagged_snapshot(l);
  }
  {
    Lammps l;
    l.cmd("read_restart " + file);
    l.cmds({"fix 1 all nve", "thermo 0", "run 150"});
    restarted = tagged_snapshot(l);
  }
  EXPECT_EQ(straight.broken, restarted.broken);
  EXPECT_TRUE(straight.atoms == restarted.atoms);
  std::remove(file.c_str());
}

// heterogeneous strength changes where the bonds break; another seed
// changes it again
TEST(Heterogeneity, SeedsChangeTheCracks)
{
  auto broken = [](const std::string &seed, const std::string &words) {
    Lammps l;
    l.cmds(opening_plate(30, 16, 6.0, seed));
    l.cmds({std::string(ROCK) + words, "thermo 0", "run 300"});
    return tagged_snapshot(l).broken;
  };
  const auto homogeneous = broken("", "");
  const auto a = broken("seed 1", " weibull_strength 4");
  const auto b = broken("seed 2", " weibull_strength 4");
  EXPECT_FALSE(a.empty());
  EXPECT_NE(a, homogeneous);
  EXPECT_NE(a, b);
  EXPECT_EQ(a, broken("seed 1", " weibull_strength 4"));
}

TEST(Heterogeneity, BadInputNamesTheValue)
{
  const auto plate = plate_2d(20, 20, DX, 4 * DX, "s s p");
  const auto seeded = plate_2d(20, 20, DX, 4 * DX, "s s p", 1, "seed 5");
  expect_error({"units si", "dimension 2", "boundary s s p", "atom_style peri",
                "atom_modify map array", "lattice sq 0.5e-3", "region box block 0 20 0 20 -0.5 0.5",
                "create_box 1 box"},
               "pair_style peri/shale 2e-3 seed 0", {"seed must be an integer from 1", "0"});
  expect_error(plate, std::string(ROCK) + " weibull_E 0", {"weibull_E", "must be > 0", "0"});
  expect_error(plate, std::string(ROCK) + " weibull_strength -3",
               {"weibull_strength", "must be > 0", "-3"});
  {
    auto s = plate;
    s.emplace_back(std::string(ROCK) + " weibull_E 6");
    expect_error(s, "run 0", {"Weibull shape", "no seed", "seed N"});
  }
  {
    auto s = seeded;
    s.emplace_back(ROCK);
    expect_error(s, "run 0", {"seed 5", "no material has a Weibull shape"});
  }
  {
    auto s = plate;
    s.insert(
        s.end(),
        {ROCK, "run 0", "pair_style peri/shale 2e-3 seed 5", std::string(ROCK) + " weibull_E 6"});
    expect_error(s, "run 0", {"built without heterogeneity"});
  }
}

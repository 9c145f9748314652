// Restart continuity: N steps, write_restart, read_restart, N steps equals a
// straight run of 2N steps (bond states identical, positions to round-off).

#include "lammps_test_env.h"

#include "atom.h"
#include "fix_peri_shale_bonds.h"
#include "modify.h"

#include "gtest/gtest.h"

#include <cmath>
#include <map>
#include <set>

using namespace PeriShaleTest;

namespace {
constexpr double DX = 5.0e-4;

struct State {
  std::map<LAMMPS_NS::tagint, std::array<double, 3>> x;
  std::set<std::pair<LAMMPS_NS::tagint, LAMMPS_NS::tagint>> broken, intact;
  double dissipated = 0.0;
};

State snapshot(Lammps &l)
{
  State s;
  auto *atom = l.lmp->atom;
  auto *fix = dynamic_cast<LAMMPS_NS::FixPeriShaleBonds *>(
      l.lmp->modify->get_fix_by_id(LAMMPS_NS::FixPeriShaleBonds::ID));
  for (int i = 0; i < atom->nlocal; i++) {
    s.x[atom->tag[i]] = {atom->x[i][0], atom->x[i][1], atom->x[i][2]};
    for (int k = 0; k < fix->npartner_of()[i]; k++) {
      const auto t = fix->partner_tags()[i][k];
      if (t > 0)
        s.intact.insert({atom->tag[i], t});
      else
        s.broken.insert({atom->tag[i], -t});
    }
  }
  s.dissipated = fix->dissipated_energy();
  return s;
}

std::vector<std::string> cracking_plate()
{
  return opening_plate(30, 16, 6.0);
}
}    // namespace

TEST(Restart, ContinuesAStraightRun)
{
  const std::string file = scratch_dir() + "/restart.peri_shale";
  State straight, restarted, half;
  {
    Lammps l;
    l.cmds(cracking_plate());
    l.cmd("run 150");
    half = snapshot(l);
    l.cmd("write_restart " + file);
    l.cmd("run 150");
    straight = snapshot(l);
  }
  {
    Lammps l;
    l.cmd("read_restart " + file);
    l.cmds({"fix 1 all nve", "run 150"});
    restarted = snapshot(l);
  }
  ASSERT_FALSE(half.broken.empty());                        // cracks had started before the restart
  EXPECT_GT(straight.broken.size(), half.broken.size());    // ... and grew after it
  EXPECT_EQ(straight.broken, restarted.broken);
  EXPECT_EQ(straight.intact, restarted.intact);
  double maxdiff = 0.0;
  for (const auto &kv : straight.x)
    for (int d = 0; d < 3; d++)
      maxdiff = std::max(maxdiff, std::fabs(kv.second[d] - restarted.x.at(kv.first)[d]));
  // the same arithmetic in the same order: bitwise, allow a few ulp of 15 mm
  EXPECT_LT(maxdiff, 1e-15);
  EXPECT_NEAR(restarted.dissipated / straight.dissipated, 1.0, 1e-12);
}

// Restart continuity: N steps, write_restart, read_restart, N steps equals a
// straight run of 2N steps (bond states identical, positions to round-off).

#include "lammps_test_env.h"

#include "atom.h"
#include "fix_peri_shale_bonds.h"
#include "modify.h"
#include "pair_peri_shale.h"

#include "gtest/gtest.h"

#include <cmath>
#include <filesystem>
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
      const auto t = fix->partner_tag(i, k);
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
      maxdiff = worst_of(maxdiff, std::fabs(kv.second[d] - restarted.x.at(kv.first)[d]));
  // the same arithmetic in the same order: bitwise, allow a few ulp of 15 mm
  EXPECT_LT(maxdiff, 1e-15);
  EXPECT_NEAR(restarted.dissipated / straight.dissipated, 1.0, 1e-12);
}

// A restart file written in the middle of a run (the restart command) holds
// LAMMPS's simulated time as of the run's start plus the steps since; after
// read_restart, the next run's set-up used to drop those steps (LAMMPS's
// Integrate::init sets the time's reference step without adding them), so
// the time restarted from the run's start and a load ramp started again.
// The continued run must equal the straight one: positions bit for bit and
// the same simulated time; and so must the run cut into pieces (the load's
// clock must not depend on how LAMMPS adds up the pieces' times).
TEST(Restart, MidRunFileKeepsTheTime)
{
  const std::string stem = scratch_dir() + "/midrun";
  auto plate = [] {
    auto c = opening_plate(30, 16, 0.0);
    c.insert(c.end(),
             {"region top block INF INF 7.5e-3 INF INF INF units box",
              "region bot block INF INF INF 0.5e-3 INF INF units box", "group top region top",
              "group bot region bot"});
    return c;
  };
  // a load ramped over 150 steps; the file at step 100 is in the ramp
  const std::vector<std::string> loads = {
      "fix pull top peri/shale/load traction 0 6e6 0 ramp 3e-6 nofail yes",
      "fix push bot peri/shale/load traction 0 -6e6 0 ramp 3e-6 nofail yes"};
  State straight, restarted, split;
  double t_straight = 0.0, t_restarted = 0.0, t_read = 0.0;
  {
    Lammps l;
    l.cmds(plate());
    l.cmds(loads);
    l.cmds({"restart 100 " + stem + ".*.restart", "run 200"});
    straight = snapshot(l);
    t_straight = l.eval("time");
  }
  {
    // the same run in three pieces (LAMMPS adds each piece's time at its end)
    Lammps l;
    l.cmds(plate());
    l.cmds(loads);
    l.cmds({"run 70", "run 60", "run 70"});
    split = snapshot(l);
  }
  {
    Lammps l;
    l.cmd("read_restart " + stem + ".100.restart");
    t_read = l.eval("time");
    l.cmds(loads);
    l.cmds({"fix 1 all nve", "run 100"});
    restarted = snapshot(l);
    t_restarted = l.eval("time");
  }
  EXPECT_DOUBLE_EQ(t_read, 100 * 2.0e-8);
  EXPECT_DOUBLE_EQ(t_restarted, t_straight);
  EXPECT_EQ(straight.broken, restarted.broken);
  double maxdiff = 0.0;
  for (const auto &kv : straight.x)
    for (int d = 0; d < 3; d++)
      maxdiff = worst_of(maxdiff, std::fabs(kv.second[d] - restarted.x.at(kv.first)[d]));
  EXPECT_EQ(maxdiff, 0.0);
  double splitdiff = 0.0;
  for (const auto &kv : straight.x)
    for (int d = 0; d < 3; d++)
      splitdiff = worst_of(splitdiff, std::fabs(kv.second[d] - split.x.at(kv.first)[d]));
  EXPECT_EQ(splitdiff, 0.0);
}

// The load's clock follows LAMMPS's time when that is reset: after
// reset_timestep back to an earlier step a ramped load starts again from zero (the clock's anchor
// moves, it does not extrapolate from the old one), and a plain split keeps
// the ramp where it was.
TEST(Restart, LoadClockFollowsResetTimestep)
{
  Lammps l;
  auto c = opening_plate(30, 16, 0.0);
  c.insert(c.end(),
           {"region top block INF INF 7.5e-3 INF INF INF units box", "group top region top",
            "fix pull top peri/shale/load traction 0 6e6 0 ramp 3e-6 nofail yes",
            "thermo_style custom step f_pull[2]"});
  l.cmds(c);
  l.cmds({"run 100", "run 0"});
  const double at100 = l.eval("f_pull[2]");
  l.cmds({"reset_timestep 50", "run 0"});    // (back in steps: LAMMPS zeroes its time)
  const double at0 = l.eval("f_pull[2]");
  l.cmds({"run 150"});
  const double full = l.eval("f_pull[2]");
  // the ramp: 100 of 150 steps, then 0 again, then the whole load
  EXPECT_NEAR(at100 / full, 100.0 / 150.0, 1e-12);
  EXPECT_EQ(at0, 0.0);
  EXPECT_GT(full, 0.0);
}

// A restart file holds each particle's partner tags only (format 5: two
// 32-bit tags to a double, the ends of broken bonds negative); the reference
// lengths come back from the reference positions at the next set-up, with
// the arithmetic the families were built with. Every entry's length must be
// the same bits as before the file, and the file's bond data exactly
// 8 (5 + ceil(n / 2)) bytes per particle of n entries: the file of the same
// body written before the families existed (5 doubles per particle) is
// smaller by 8 sum ceil(n / 2) bytes, no more, no less.
TEST(Restart, FileHoldsTheTagsAndTheLengthsComeBackBitwise)
{
  const std::string before = scratch_dir() + "/tags_before.restart";
  const std::string after = scratch_dir() + "/tags_after.restart";
  std::map<std::pair<LAMMPS_NS::tagint, int>, std::pair<LAMMPS_NS::tagint, double>> entries;
  long long words = 0;
  std::size_t nbroken = 0;
  {
    Lammps l;
    l.cmds(cracking_plate());
    l.cmd("write_restart " + before);
    l.cmd("run 150");
    l.cmd("write_restart " + after);
    auto *atom = l.lmp->atom;
    auto *fix = dynamic_cast<LAMMPS_NS::FixPeriShaleBonds *>(
        l.lmp->modify->get_fix_by_id(LAMMPS_NS::FixPeriShaleBonds::ID));
    for (int i = 0; i < atom->nlocal; i++) {
      const int n = fix->npartner_of()[i];
      words += (n + 1) / 2;
      for (int k = 0; k < n; k++) {
        const auto t = fix->partner_tag(i, k);
        if (t < 0) nbroken++;
        entries[{atom->tag[i], k}] = {t, fix->constants().xi(i, k)};
      }
    }
  }
  ASSERT_GT(nbroken, 0U);
  ASSERT_EQ(sizeof(LAMMPS_NS::tagint), 4U);    // (the default LAMMPS build: 32-bit tags)
  EXPECT_EQ(static_cast<long long>(std::filesystem::file_size(after)) -
                static_cast<long long>(std::filesystem::file_size(before)),
            8 * words);
  Lammps l;
  l.cmds({"read_restart " + after, "fix 1 all nve", "run 0"});
  auto *atom = l.lmp->atom;
  auto *fix = dynamic_cast<LAMMPS_NS::FixPeriShaleBonds *>(
      l.lmp->modify->get_fix_by_id(LAMMPS_NS::FixPeriShaleBonds::ID));
  std::size_t compared = 0, tags_differ = 0, lengths_differ = 0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < fix->npartner_of()[i]; k++) {
      const auto &e = entries.at({atom->tag[i], k});
      if (fix->partner_tag(i, k) != e.first) tags_differ++;
      // (broken entries need no length: nothing reads it)
      if (e.first > 0 && fix->constants().xi(i, k) != e.second) lengths_differ++;
      compared++;
    }
  EXPECT_EQ(compared, entries.size());
  EXPECT_EQ(tags_differ, 0U);
  EXPECT_EQ(lengths_differ, 0U);
}

// pair_style ... blocks no is a setting of the file like the others: the
// continued run computes no particle in a block (it came back as the
// default 'yes' before the file stored it)
TEST(Restart, FileKeepsTheBlocksSetting)
{
  const std::string file = scratch_dir() + "/restart_blocks.peri_shale";
  for (const char *setting : {"no", "yes"}) {
    {
      Lammps l;
      l.cmds(plate_2d(24, 16, 5.0e-4, 2.0e-3, "s s p", 1, std::string("blocks ") + setting));
      l.cmds({"pair_coeff * * " + potential_file() + " longmaxi", "fix 1 all nve", "thermo 100",
              "run 50", "write_restart " + file});
    }
    Lammps l;
    l.cmd("read_restart " + file);
    l.cmds({"fix 1 all nve", "thermo 100", "run 50"});
    const long steps = LAMMPS_NS::PairPeriShale::lookup(l.lmp)->particle_steps_in_blocks();
    if (std::string(setting) == "no")
      EXPECT_EQ(steps, 0);
    else
      EXPECT_GT(steps, 0);
  }
}

// Every LAMMPS command a user may put between runs either works with the
// same results as without it, or stops (or warns) with a clear message; and
// physically implausible input stops or warns instead of running into
// nonsense. The table of commands is in docs/pair_peri_shale.rst; the
// splits, restarts, rebalancing, sorting and renumbering are in
// test_reproducible (on 1 to 4 ranks).

#include "lammps_test_env.h"

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "exceptions.h"
#include "fix_peri_shale_bonds.h"
#include "fix_peri_shale_load.h"
#include "force.h"
#include "group.h"
#include "min.h"
#include "modify.h"
#include "neighbor.h"
#include "pair_peri_shale.h"
#include "update.h"

#include "gtest/gtest.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

using namespace PeriShaleTest;
using LAMMPS_NS::tagint;

namespace {
constexpr double DX = 5.0e-4;

std::string read_file(const std::string &path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// positions, velocities by tag, and broken bonds (tag pairs)

// a cracking plate driven by opening velocities (no load fix): commands up
// to fix nve, from the test harness
std::vector<std::string> cracking(const std::string &pair_extra = "")
{
  return opening_plate(30, 16, 6.0, pair_extra);
}

// straight run of 2 x 150 steps (as two runs: bitwise the same as one run,
// see test_reproducible)
TaggedState straight()
{
  Lammps l;
  l.cmds(cracking());
  l.cmds({"run 150", "run 150"});
  return tagged_snapshot(l);
}

// a plate under step tension on its top row, for the load and unit checks
std::vector<std::string> loaded(const std::string &material, const std::string &pair_extra = "")
{
  auto c = plate_2d(20, 10, DX, 4 * DX, "s s p", 1, pair_extra);
  c.emplace_back(material);
  c.insert(c.end(),
           {"region top block INF INF 9.5 INF INF INF", "group top region top",
            "region bot block INF INF INF 0.5 INF INF", "group bot region bot",
            "fix ptop top peri/shale/load traction 0 8e6 0",
            "fix pbot bot peri/shale/load traction 0 -8e6 0", "fix dt all peri/shale/timestep 0.8",
            "fix 1 all nve"});
  return c;
}
}    // namespace

// ---------------------------------------------------------------------------
// commands between runs
// ---------------------------------------------------------------------------

// pair_style and pair_coeff given again with the same horizon and material:
// the families stay and the run continues bitwise as without it
TEST(Commands, PairStyleRedefinedWithTheSameHorizon)
{
  const TaggedState ref = straight();
  Lammps l;
  l.cmds(cracking());
  l.cmds({"run 150", "pair_style peri/shale 2.0e-3",
          "pair_coeff * * " + potential_file() + " longmaxi", "run 150"});
  const TaggedState s = tagged_snapshot(l);
  ASSERT_GT(ref.broken.size(), 50u);
  EXPECT_EQ(s.atoms, ref.atoms);
  EXPECT_EQ(s.broken, ref.broken);
}

TEST(Commands, PairStyleWithAnotherHorizonOrStyleIsAnError)
{
  auto c = cracking();
  c.emplace_back("run 10");
  c.emplace_back("pair_style peri/shale 2.5e-3");
  c.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
  expect_error(c, "run 10", {"horizon", "0.0025", "0.002", "cannot change"});
  auto d = cracking();
  d.emplace_back("run 10");
  d.emplace_back("pair_style lj/cut 1.0e-3");
  d.emplace_back("pair_coeff * * 1.0 1.0e-4");
  expect_error(d, "run 10", {"bond families", "lj/cut", "clear"});
}

// new materials between runs act on the existing bonds, and the stable time
// step follows them: E x 4 halves it (dt ~ E^-1/2)
TEST(Commands, PairCoeffBetweenRunsRecomputesTheTimeStep)
{
  Lammps l;
  l.cmds(cracking());
  l.cmds({"fix dt all peri/shale/timestep 0.5", "run 0"});
  const double dt1 = l.eval("f_dt[1]");
  l.cmds({"run 0"});
  EXPECT_EQ(l.eval("f_dt[1]"), dt1);    // unchanged by a second run
  l.cmds({"pair_coeff * * " + potential_file() + " shale_ply1", "run 0"});
  // (40.84 / 8.58 GPa, the same density)
  EXPECT_NEAR(l.eval("f_dt[1]") / dt1, std::sqrt(8.58 / 40.84), 1e-12);
}

// the bond fix reads no pair style: the pair pushes its constants at every
// init, so a new material between runs reaches every entry's stiffness
// (c0 ~ E: the ratio of the moduli, to round-off) and nothing else changes
TEST(Commands, PairCoeffBetweenRunsReachesTheBondFix)
{
  Lammps l;
  l.cmds(cracking());
  l.cmds({"run 0"});
  auto *fix = bonds_of(l);
  const int nlocal = l.lmp->atom->nlocal;
  std::vector<double> k1;
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < fix->npartner_of()[i]; k++) k1.push_back(fix->constants().k(i, k));
  l.cmds({"pair_coeff * * " + potential_file() + " shale_ply1", "run 0"});
  std::size_t m = 0, nonzero = 0;
  for (int i = 0; i < nlocal; i++)
    for (int k = 0; k < fix->npartner_of()[i]; k++, m++) {
      const double k2 = fix->constants().k(i, k);
      if (k1[m] == 0.0) {
        EXPECT_EQ(k2, 0.0);
        continue;
      }
      nonzero++;
      EXPECT_NEAR(k2 / k1[m], 40.84 / 8.58, 1e-12 * 40.84 / 8.58);
    }
  EXPECT_EQ(m, k1.size());
  EXPECT_GT(nonzero, 1000u);
}

// peri/shale under pair_style hybrid/overlay: refused with a clear message
TEST(Commands, HybridIsRefused)
{
  auto c = plate_2d(10, 10, DX, 4 * DX, "s s p");
  c.back() = "pair_style hybrid/overlay peri/shale 2.0e-3 lj/cut 1.0e-3";
  c.emplace_back("pair_coeff * * peri/shale " + potential_file() + " longmaxi");
  c.emplace_back("pair_coeff * * lj/cut 1.0e-30 1.0e-4");
  c.emplace_back("fix 1 all nve");
  c.emplace_back("timestep 1e-8");
  expect_error(c, "run 0", {"peri/shale", "sub-style", "hybrid/overlay"});
}

TEST(Commands, RerunIsAnError)
{
  const std::string dump = scratch_dir() + "/rerun.dump";
  auto c = cracking();
  c.emplace_back("run 0");
  c.emplace_back("write_dump all atom " + dump);
  expect_error(c, "rerun " + dump + " dump x y", {"rerun", "peri/shale", "restart"});
}

// write_data says that bond states are not in the file (log and file)
TEST(Commands, WriteDataWarnsThatBondStatesAreNotKept)
{
  const std::string log = scratch_dir() + "/write_data.log";
  const std::string data = scratch_dir() + "/write_data.data";
  {
    Lammps l(MPI_COMM_WORLD, log);
    l.cmds(cracking());
    l.cmds({"run 150", "write_data " + data});
  }
  EXPECT_NE(read_file(log).find("not written to data files"), std::string::npos);
  EXPECT_NE(read_file(log).find("write_restart"), std::string::npos);
  EXPECT_NE(read_file(data).find("# PERI_SHALE: this file holds no bond states"),
            std::string::npos);
  // the file reads back (the comment is harmless) as an intact body
  Lammps l;
  l.cmds({"units si", "dimension 2", "boundary s s p", "atom_style peri", "atom_modify map array",
          "read_data " + data, "pair_style peri/shale 2.0e-3",
          "pair_coeff * * " + potential_file() + " longmaxi", "compute nb all peri/shale/bonds",
          "thermo_style custom step c_nb[2]", "run 0"});
  EXPECT_EQ(l.eval("c_nb[2]"), 0.0);
  EXPECT_EQ(l.lmp->atom->natoms, 31 * 17);
}

TEST(Commands, ReplicateAfterBondsIsAnError)
{
  auto c = cracking();
  c.emplace_back("run 0");
  expect_error(c, "replicate 2 1 1", {"replicate", "per-atom"});
}

// The bond families are built from a neighbor list: neigh_modify exclude
// before they exist would leave the excluded pairs without bonds (two plies
// with "exclude type 1 2" would not be bonded at all), so it is an error
// naming the command (and so is neigh_modify include, which would leave the
// particles outside its group without bonds). Set after the first run,
// exclude leaves every bond in place (the bonds follow their tags, not the
// list).
TEST(Commands, NeighborExclusionBeforeTheBondsIsAnError)
{
  auto c = cracking();
  c.emplace_back("neigh_modify exclude type 1 1");
  expect_error(c, "run 0", {"neigh_modify exclude", "no bond"});
  auto g = cracking();
  g.insert(g.begin() + 5, "atom_modify first upper");
  g.emplace_back("neigh_modify include upper");
  expect_error(g, "run 0", {"neigh_modify include", "no bonds"});

  Lammps l;
  l.cmds(cracking());
  l.cmds({"compute nb all peri/shale/bonds", "thermo_style custom step c_nb[3]", "run 0"});
  const double all = l.eval("c_nb[3]");
  ASSERT_GT(all, 1000.0);
  l.cmds({"neigh_modify exclude type 1 1", "run 10"});
  EXPECT_EQ(l.eval("c_nb[3]"), all);
}

// Particles created after the bond families were built (a hole filled in
// again) have no bonds: a warning names how many and one of them, once, and
// they are indeed without partners; the rest of the body keeps its bonds.
TEST(Commands, ParticlesCreatedAfterTheBondsWarn)
{
  const std::string log = scratch_dir() + "/created_after.log";
  Lammps l(MPI_COMM_WORLD, log);
  l.cmds(cracking());
  l.cmds({"run 0", "region hole block 19.5 22.5 4.5 7.5 INF INF", "delete_atoms region hole"});
  const auto kept = static_cast<LAMMPS_NS::tagint>(l.lmp->atom->natoms);
  l.cmds({"create_atoms 1 region hole", "set group all density 2550",
          "set region hole volume 1.25e-10", "run 10", "run 10"});
  auto *atom = l.lmp->atom;
  const int created = static_cast<int>(atom->natoms - kept);
  ASSERT_EQ(created, 9);    // 3 x 3 lattice sites
  const std::string text = read_file(log);
  const std::size_t at = text.find("were created after the bond families were built");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(text.find("were created after the bond", at + 1), std::string::npos);    // once
  EXPECT_NE(text.find("Pair peri/shale: 9 particles"), std::string::npos);
  auto *fix = dynamic_cast<LAMMPS_NS::FixPeriShaleBonds *>(
      l.lmp->modify->get_fix_by_id(LAMMPS_NS::FixPeriShaleBonds::ID));
  int without = 0, with = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    // (delete_atoms renumbered the rest to 1..kept; the new ones follow)
    if (atom->tag[i] > kept)
      without += (fix->npartner_of()[i] == 0);
    else
      with += (fix->npartner_of()[i] > 0);
  }
  EXPECT_EQ(without, created);
  EXPECT_EQ(with, atom->nlocal - created);
}

// The families' neighbor list is built on the current positions: particles
// moved from their reference positions before the first run by more than
// half the skin could miss bonds, and a warning says so, naming the
// particle; a body left in place (or moved less) builds without it.
TEST(Commands, DisplacedBeforeTheBondsWarns)
{
  const std::string log = scratch_dir() + "/displaced_before.log";
  {
    Lammps l(MPI_COMM_WORLD, log);
    l.cmds(cracking());
    l.cmds(
        {"neighbor 2.5e-4 bin", "displace_atoms all random 2e-4 2e-4 0 4711 units box", "run 0"});
  }
  std::string text = read_file(log);
  EXPECT_NE(text.find("from its reference position when the bond families are built"),
            std::string::npos);
  {
    Lammps l(MPI_COMM_WORLD, log);
    l.cmds(cracking());
    l.cmds(
        {"neighbor 2.5e-4 bin", "displace_atoms all random 5e-5 5e-5 0 4711 units box", "run 0"});
  }
  text = read_file(log);
  EXPECT_EQ(text.find("from its reference position"), std::string::npos);
}

// With contact the pair's own list has the contact range as its cutoff;
// the ghosts must still reach the horizon plus the skin, and LAMMPS's atom
// sort bins stay at half of that unless the user gave a size.
TEST(Commands, ContactListKeepsGhostsAndSortBins)
{
  const double delta = 4 * DX, skin = 2.5e-4;
  {
    Lammps l;
    l.cmds(cracking("contact yes"));
    l.cmds({"neighbor 2.5e-4 bin", "run 0"});
    EXPECT_GE(l.lmp->comm->get_comm_cutoff(), delta + skin);
    EXPECT_NEAR(l.lmp->atom->userbinsize, 0.5 * (delta + skin), 1e-9);
    EXPECT_LT(l.lmp->neighbor->cutneighmax, delta);    // the short list
  }
  {
    Lammps l;
    l.cmds(cracking("contact yes"));
    l.cmds({"neighbor 2.5e-4 bin", "atom_modify sort 1000 3e-3", "run 0"});
    EXPECT_EQ(l.lmp->atom->userbinsize, 3e-3);
  }
}

// clear ends the simulation: the same deck again gives the same result
TEST(Commands, ClearStartsAfresh)
{
  const TaggedState ref = straight();
  Lammps l;
  l.cmds(cracking());
  l.cmds({"run 100", "clear"});
  l.cmds(cracking());
  l.cmds({"run 150", "run 150"});
  EXPECT_EQ(tagged_snapshot(l).atoms, ref.atoms);
}

// displace_atoms moves the current positions (the reference stays): a
// rigid translation between runs leaves the crack unchanged
TEST(Commands, DisplaceAtomsRigidTranslation)
{
  const TaggedState ref = straight();
  Lammps l;
  l.cmds(cracking());
  l.cmds({"run 150", "displace_atoms all move 3.0e-3 -1.0e-3 0 units box", "run 150"});
  const TaggedState s = tagged_snapshot(l);
  EXPECT_EQ(s.broken, ref.broken);
  double worst = 0.0;
  for (const auto &kv : ref.atoms) {
    const auto &o = s.atoms.at(kv.first);
    worst = worst_of(worst, std::fabs(o[0] - 3.0e-3 - kv.second[0]));
    worst = worst_of(worst, std::fabs(o[1] + 1.0e-3 - kv.second[1]));
  }
  // round-off of the shifted coordinates (ulp of 2e-2 m ~ 3e-18 m), grown
  // over 150 steps of a cracking run
  EXPECT_LT(worst, 1.0e-12);
}

// change_box with remap moves the particles with the box (the bonds stretch
// with them); on shrink-wrapped boundaries LAMMPS re-wraps the box with a
// margin, so even 'scale 1.0' moves them, by micrometres here. The next
// set-up says so in the log (a displace_atoms by zero moves nothing and
// says nothing).
TEST(Commands, ChangeBoxRemapMovesParticlesAndTheLogSaysSo)
{
  const std::string log = scratch_dir() + "/change_box.log";
  {
    Lammps l(MPI_COMM_WORLD, log);
    l.cmds(cracking());
    l.cmds({"run 20", "displace_atoms all move 0 0 0 units box", "run 0"});
    l.cmds({"change_box all x scale 1.0 y scale 1.0 remap", "run 0"});
  }
  const std::string text = read_file(log);
  const std::string key = "particles moved since the last run (largest move ";
  const auto at = text.find(key);
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(text.find(key, at + 1), std::string::npos);    // (once: not after displace 0)
  const double largest = std::stod(text.substr(at + key.size()));
  const long count = std::stol(text.substr(text.rfind('\n', at) + 12));
  EXPECT_GT(largest, 1.0e-7);    // far above a rounding (1e-17 m)
  EXPECT_LT(largest, 1.0e-4);
  EXPECT_GT(count, 400);    // (of the 527 particles)

  // particles that cross a periodic boundary are wrapped at the next set-up:
  // no move, and no log line
  const std::string log2 = scratch_dir() + "/change_box_wrap.log";
  long wrapped = 0;
  {
    Lammps l(MPI_COMM_WORLD, log2);
    l.cmds(plate_2d(20, 10, DX, 4 * DX, "p p p", 1, ""));
    l.cmds({"pair_coeff * * " + potential_file() + " longmaxi",
            "velocity all set -150 0 0 units box", "fix 1 all nve", "timestep 1.0e-8", "run 200",
            "run 0"});
    for (int i = 0; i < l.lmp->atom->nlocal; i++)
      if ((l.lmp->atom->image[i] & IMGMASK) != IMGMAX) wrapped++;
  }
  EXPECT_GT(wrapped, 0);
  EXPECT_EQ(read_file(log2).find("particles moved"), std::string::npos);
}

// the positions kept at the end of a run (to undo LAMMPS's rounding of them
// by the next set-up) must not be put back on a later step of a run
// without set-up ('pre no'): a particle that moved by a few ulps since
// would be moved back. Here every particle drifts by about 30 ulps per
// step, and the pre-no run re-neighbors on every step.
TEST(Commands, PreNoRunDoesNotPutBackKeptPositions)
{
  auto final_state = [](const std::vector<std::string> &runs) {
    Lammps l;
    l.cmds(cracking());
    l.cmds({"velocity all set 0 0 0 units box", "velocity all set 2.5e-9 0 0 units box"});
    l.cmds(runs);
    std::map<long, std::array<double, 2>> xs;
    for (int i = 0; i < l.lmp->atom->nlocal; i++)
      xs[l.lmp->atom->tag[i]] = {l.lmp->atom->x[i][0], l.lmp->atom->x[i][1]};
    return xs;
  };
  const auto straight = final_state({"run 20"});
  const auto split =
      final_state({"run 10", "neigh_modify every 1 delay 0 check no", "run 10 pre no post no"});
  long differ = 0;
  for (const auto &kv : straight)
    if (split.at(kv.first) != kv.second) differ++;
  EXPECT_EQ(differ, 0);
}

// run_style respa: the pair style and the loads act at the outermost level
// (peridynamics has no fast forces to sub-cycle), so with two levels and
// one inner step the trajectory is velocity Verlet's: the same broken bonds
// and positions to round-off, for the opening plate and for the plate under
// step tension with fix peri/shale/timestep (which resets the levels' steps).
TEST(Commands, RespaIsVelocityVerlet)
{
  const TaggedState ref = straight();
  Lammps l;
  l.cmds(cracking());
  l.cmds({"run_style respa 2 1", "run 150", "run 150"});
  const TaggedState s = tagged_snapshot(l);
  EXPECT_EQ(s.broken, ref.broken);
  EXPECT_GT(ref.broken.size(), 50u);
  double worst = 0.0;
  for (const auto &kv : ref.atoms)
    worst = worst_of(worst, std::fabs(s.atoms.at(kv.first)[1] - kv.second[1]));
  EXPECT_LT(worst, 1.0e-12);

  auto loaded_run = [](bool respa) {
    Lammps m;
    m.cmds(loaded("pair_coeff * * " + potential_file() + " longmaxi"));
    if (respa) m.cmd("run_style respa 2 1");
    m.cmds({"thermo_style custom step f_ptop[2]", "run 200"});
    return std::make_pair(tagged_snapshot(m), m.eval("f_ptop[2]"));
  };
  const auto v = loaded_run(false), r = loaded_run(true);
  EXPECT_EQ(r.first.broken, v.first.broken);
  EXPECT_DOUBLE_EQ(r.second, v.second);
  double w2 = 0.0;
  for (const auto &kv : v.first.atoms)
    w2 = worst_of(w2, std::fabs(r.first.atoms.at(kv.first)[1] - kv.second[1]));
  EXPECT_LT(w2, 1.0e-12);
}

// change_box between runs: the bonds live in the reference configuration
// (x0 and the box they were built in), so a new box changes nothing. (In 2d
// LAMMPS refuses to change z, the thickness; the pair style would keep the
// thickness the bonds were built with.)
TEST(Commands, ChangeBoxBetweenRuns)
{
  const TaggedState ref = straight();
  Lammps l;
  l.cmds(cracking());
  l.cmds({"run 150", "change_box all boundary f f p", "change_box all x final -0.01 0.03 units box",
          "change_box all y final -0.01 0.02 units box", "run 150"});
  const TaggedState s = tagged_snapshot(l);
  EXPECT_EQ(s.atoms, ref.atoms);
  EXPECT_EQ(s.broken, ref.broken);
}

// create_atoms after the bonds exist: the new particle (between lattice
// sites) has no bonds and, without contact, no forces; the others run on
// exactly as before
TEST(Commands, CreatedAtomsHaveNoBonds)
{
  const TaggedState ref = straight();
  Lammps l;
  l.cmds(cracking());
  l.cmds({"run 150", "create_atoms 1 single 7.25e-3 2.25e-3 0 units box",
          "set atom 528 volume 1.25e-10", "set atom 528 density 2550", "run 150"});
  auto *atom = l.lmp->atom;
  ASSERT_EQ(atom->natoms, 31 * 17 + 1);
  const int i = atom->map(31 * 17 + 1);
  ASSERT_GE(i, 0);
  EXPECT_EQ(bonds_of(l)->npartner_of()[i], 0);
  TaggedState s = tagged_snapshot(l);
  s.atoms.erase(31 * 17 + 1);
  EXPECT_EQ(s.atoms, ref.atoms);
  EXPECT_EQ(s.broken, ref.broken);
}

// minimize: bonds do not break while it searches (its trial states are no
// history); the body relaxes back to zero bond energy
TEST(Commands, MinimizeDoesNotBreakBonds)
{
  auto setup = [](Lammps &l) {
    auto c = plate_2d(16, 16, DX, 4 * DX, "s s p");
    c.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
    l.cmds(c);
    // 8% of the spacing at random: far beyond the critical stretch (0.34%)
    l.cmds({"compute nb all peri/shale/bonds", "thermo_style custom step pe c_nb[2]",
            "fix 1 all nve", "timestep 1e-9", "run 0",
            "displace_atoms all random 4e-5 4e-5 0 8761 units box"});
  };
  {
    Lammps l;
    setup(l);
    l.cmd("run 1");
    EXPECT_GT(l.eval("c_nb[2]"), 100.0);    // a run breaks them
  }
  Lammps l;
  setup(l);
  // (min_modify dmax: the default 0.1 is in box units, metres here)
  l.cmds({"min_modify dmax 1.0e-6", "minimize 0 1e-12 2000 20000"});
  const double pe0 = l.lmp->update->minimize->einitial;
  EXPECT_GT(pe0, 0.0);
  EXPECT_EQ(l.eval("c_nb[2]"), 0.0);
  EXPECT_LT(l.eval("pe"), 1e-6 * pe0);
}

// the bonds and the atoms must belong together: a reference position
// changed behind the package's back is an error naming the particles
TEST(Commands, InconsistentBondsAreAnError)
{
  Lammps l;
  l.cmds(cracking());
  l.cmd("run 10");
  auto *atom = l.lmp->atom;
  const int i = atom->map(100);
  atom->x0[i][0] += 1.0e-4;
  std::string msg;
  try {
    l.cmd("run 10");
  } catch (LAMMPS_NS::LAMMPSException &e) {
    msg = e.what();
  }
  EXPECT_NE(msg.find("no longer match"), std::string::npos) << msg;
  EXPECT_NE(msg.find("particles"), std::string::npos) << msg;
}

// ---------------------------------------------------------------------------
// implausible input
// ---------------------------------------------------------------------------

TEST(Implausible, YoungsModulusInGPa)
{
  expect_error(loaded("pair_coeff 1 1 E 72 G0 3.8"), "run 0", {"E = 72", "GPa", "check_units"});
  expect_error(loaded("pair_coeff 1 1 E 8.58e9 KIC 0.99"), "run 0", {"KIC = 0.99", "MPa m^0.5"});
  expect_error(loaded("pair_coeff 1 1 E 8.58e9 G0 114 density 2.55"), "run 0",
               {"density = 2.55", "g/cm^3"});
}

// with the unit check off, a modulus in GPa makes particles fly: the run
// stops with a message (it used to hang in neighbor binning)
TEST(Implausible, BlownUpRunStops)
{
  auto c = loaded("pair_coeff 1 1 E 72 G0 3.8", "check_units no");
  expect_error(c, "run 3000", {"blown up", "reference position", "GPa"});
}

TEST(Implausible, HorizonTooSmall)
{
  for (double m : {0.8, 1.0, 1.2, 1.9}) {
    auto c = plate_2d(12, 12, DX, m * DX, "s s p");
    c.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
    c.emplace_back("fix 1 all nve");
    char mtext[32];
    snprintf(mtext, sizeof(mtext), "m = %g", m);
    expect_error(c, "run 0", {"horizon", mtext, "at least 2"});
  }
}

// a pre-crack outside the body, an explicit time step that the time step
// fix replaces, a loaded layer that comes off, a body in pieces: warnings
TEST(Implausible, Warnings)
{
  const std::string log = scratch_dir() + "/implausible.log";
  {
    Lammps l(MPI_COMM_WORLD, log);
    auto c = plate_2d(50, 20, 2 * DX, 8 * DX, "s s p", 1, "runaway 0");
    c.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
    l.cmds(c);
    l.cmds({"fix miss all peri/shale/crack segment 1.0 1.0 1.1 1.0",
            "region top block INF INF 19.5 INF INF INF", "group top region top",
            "region bot block INF INF INF 0.5 INF INF", "group bot region bot",
            "fix ptop top peri/shale/load traction 0 42.5e6 0",
            "fix pbot bot peri/shale/load traction 0 -42.5e6 0", "timestep 1e-8",
            "fix dt all peri/shale/timestep 0.8", "fix 1 all nve", "run 1500"});
  }
  const std::string text = read_file(log);
  EXPECT_NE(text.find("Fix peri/shale/crack miss cuts no bond"), std::string::npos);
  EXPECT_NE(text.find("the time step 1e-08 s set by the timestep command is replaced"),
            std::string::npos);
  EXPECT_NE(text.find("the loaded layer has come off the body"), std::string::npos);
  // a body blown apart by a huge initial velocity
  const std::string log2 = scratch_dir() + "/fragmented.log";
  {
    Lammps l(MPI_COMM_WORLD, log2);
    auto c = plate_2d(10, 10, DX, 4 * DX, "s s p", 1, "runaway 0");
    c.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
    l.cmds(c);
    l.cmds({"velocity all create 1.0e31 4928 dist gaussian", "fix dt all peri/shale/timestep 0.8",
            "fix 1 all nve", "run 200"});
  }
  EXPECT_NE(read_file(log2).find("have lost every bond: the body has fragmented"),
            std::string::npos);
}

// read_data ... add and fix deposit after the bonds exist: new particles
// have no bonds and (without contact) no forces; the others are unchanged
TEST(Commands, ReadDataAddAndDepositHaveNoBonds)
{
  const TaggedState ref = straight();
  const std::string data = scratch_dir() + "/one_atom.data";
  {
    std::ofstream out(data);
    out << "one extra particle\n\n1 atoms\n1 atom types\n\n"
        << "-0.001 0.016 xlo xhi\n-0.001 0.009 ylo yhi\n-2.5e-4 2.5e-4 zlo zhi\n\n"
        << "Atoms # peri\n\n1 1 1.25e-10 2550 7.25e-3 2.25e-3 0\n";
  }
  Lammps l;
  l.cmds(cracking());
  l.cmds({"run 150", "read_data " + data + " add append",
          "region drop block 2e-3 4e-3 2e-3 4e-3 -1e-4 1e-4 units box",
          "fix dep all deposit 1 1 50 4711 region drop near 1e-4 units box", "run 150"});
  auto *atom = l.lmp->atom;
  ASSERT_EQ(atom->natoms, 31 * 17 + 2);
  for (tagint t : {31 * 17 + 1, 31 * 17 + 2}) {
    const int i = atom->map(t);
    ASSERT_GE(i, 0);
    EXPECT_EQ(bonds_of(l)->npartner_of()[i], 0) << t;
  }
  TaggedState s = tagged_snapshot(l);
  s.atoms.erase(31 * 17 + 1);
  s.atoms.erase(31 * 17 + 2);
  EXPECT_EQ(s.atoms, ref.atoms);
  EXPECT_EQ(s.broken, ref.broken);
}

// a load fix with a no-fail zone defined after bonds broke: its zone is
// marked from the reference families (broken bonds count as members), i.e.
// every particle within one horizon of the group in the reference
// configuration, and it stays when the group changes later
TEST(Commands, NoFailZoneDefinedLater)
{
  Lammps l;
  l.cmds(cracking());
  l.cmds({"run 300", "region top block INF INF 15.5 INF INF INF", "group top region top",
          "fix load top peri/shale/load traction 0 1e6 0 nofail yes", "run 0"});
  auto *atom = l.lmp->atom;
  auto *load = l.lmp->modify->get_fix_by_id("load");
  ASSERT_NE(load, nullptr);
  const int *zone = dynamic_cast<LAMMPS_NS::FixPeriShaleLoad *>(load)->zone_flags();
  ASSERT_NE(zone, nullptr);
  const int topbit = l.lmp->group->bitmask[l.lmp->group->find("top")];
  long expect = 0, marked = 0, wrong = 0;
  for (int i = 0; i < atom->nlocal; i++) {
    bool in = false;
    for (int j = 0; j < atom->nlocal && !in; j++) {
      if (!(atom->mask[j] & topbit)) continue;
      const double d = std::hypot(atom->x0[i][0] - atom->x0[j][0], atom->x0[i][1] - atom->x0[j][1]);
      in = d <= 4 * DX * (1 + 1e-10);
    }
    expect += in;
    marked += zone[i];
    wrong += (zone[i] != 0) != in;
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(marked, 5 * 31);    // the top row and the four below it
  // the group grows; the zone does not
  l.cmds({"region more block INF INF 10.5 INF INF INF", "group top region more", "run 0"});
  long after = 0;
  for (int i = 0; i < atom->nlocal; i++) after += zone[i];
  EXPECT_EQ(after, marked);
}

// particles farther apart than the horizon (here the volumes suggest a much
// finer grid, so the m check cannot see it): no bond at all is an error
TEST(Implausible, NoBondsAtAll)
{
  auto c = plate_2d(10, 10, DX, 0.8 * DX, "s s p");
  c.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
  c.emplace_back("lattice none 1.0");
  c.emplace_back("set group all volume 1.0e-14");
  c.emplace_back("fix 1 all nve");
  expect_error(c, "run 0", {"no bonds were created", "horizon 0.0004"});
}

// a bedding plane's constants are kept in restart files
TEST(Commands, InterfaceSurvivesARestart)
{
  const std::string file = scratch_dir() + "/interface.restart";
  double sc = 0.0, c0 = 0.0;
  {
    Lammps l;
    auto c = plate_2d(12, 12, DX, 4 * DX, "s s p", 2);
    c.insert(c.end(),
             {"region up block INF INF 6.5 INF INF INF", "set region up type 2",
              "pair_coeff * * " + potential_file() + " shale_ply1 shale_ply2",
              "pair_coeff 1 2 interface G0 7.5 E 6e9", "fix 1 all nve", "run 0",
              "write_restart " + file});
    l.cmds(c);
    auto *pair = dynamic_cast<LAMMPS_NS::PairPeriShale *>(l.lmp->force->pair);
    sc = pair->critical_stretch(1, 2);
    c0 = pair->peak_modulus(1, 2);
  }
  Lammps l;
  l.cmds({"read_restart " + file, "fix 1 all nve", "run 0"});
  auto *pair = dynamic_cast<LAMMPS_NS::PairPeriShale *>(l.lmp->force->pair);
  EXPECT_EQ(pair->critical_stretch(1, 2), sc);
  EXPECT_EQ(pair->peak_modulus(1, 2), c0);
  EXPECT_GT(sc, 0.0);
}

// Laminated shale laid with the documented recipe (docs/Howto_peri_shale_bedding.rst):
// plies 5 mm thick at 45 deg, alternating types (here of one rock, so only
// the planes differ), a notch along x at mid-height and step tension on the
// top and bottom rows. Without bedding planes the crack runs straight on
// from the notch (mode I); with weak planes (G0 = 20 J/m^2 against 114 J/m^2
// in the rock) it turns into the 45 deg planes. Measured by the mean slope
// |y - y_tip| / (x - x_tip) of the damaged particles ahead of the notch tip.
TEST(Bedding, WeakPlanesSteerTheCrack)
{
  auto mean_slope = [](const std::string &iface) {
    const std::vector<std::string> plies = {
        "variable theta equal 45*PI/180", "variable t equal 5.0e-3",
        "variable ply atom 1+(floor((-x*sin(v_theta)+y*cos(v_theta))/v_t+1000)%2)",
        "set group all type v_ply"};
    std::vector<std::string> mat = {"pair_coeff * * " + potential_file() + " longmaxi longmaxi"};
    if (!iface.empty()) mat.push_back("pair_coeff 1 2 interface G0 " + iface);
    long n = 0;
    const double slope = notched_plate_crack_slope(plies, mat, 6e6, 2, &n);
    EXPECT_GT(n, 20) << iface;    // a crack grew ahead of the notch
    return slope;
  };
  const double weak = mean_slope("20.0");
  const double bulk = mean_slope("");
  std::printf("# mean crack slope ahead of the notch: weak 45 deg planes %.3f, no planes %.3f\n",
              weak, bulk);
  EXPECT_LT(bulk, 0.3);
  EXPECT_GT(weak, 0.6);
}

// After delete_atoms between runs the remaining particles' partner indices
// are not known until the next set-up (LAMMPS moved particles into the
// deleted ones' places); a per-atom compute that reads them stops with a
// message instead of writing strains from the wrong partners (it did), and
// after 'run 0' a particle more than a horizon from the deleted ones has
// the strain it had before, bit for bit (same positions, same partners).
TEST(Commands, StrainAfterDeleteAtomsNeedsRun0)
{
  auto c = cracking();
  c.insert(c.end(), {"compute str all peri/shale/strain/atom", "run 100"});
  const std::string dump = scratch_dir() + "/deleted.dump";
  auto strains = [](Lammps &l) {
    std::map<LAMMPS_NS::tagint, double> s;
    auto *str = l.lmp->modify->get_compute_by_id("str");
    for (int i = 0; i < l.lmp->atom->nlocal; i++)
      if (l.lmp->atom->x0[i][1] > 3.5e-3) s[l.lmp->atom->tag[i]] = str->array_atom[i][12];
    return s;
  };
  const std::vector<std::string> del = {"region gone block INF INF INF 2 INF INF",
                                        "delete_atoms region gone compress no"};
  auto d = c;
  d.insert(d.end(), del.begin(), del.end());
  expect_error(d, "write_dump all custom " + dump + " id c_str[13]",
               {"strain/atom", "delete_atoms", "run 0"});
  Lammps l;
  l.cmds(c);
  l.cmd("write_dump all custom " + dump + " id c_str[13]");
  const auto before = strains(l);
  l.cmds(del);
  l.cmds({"run 0", "write_dump all custom " + dump + " id c_str[13]"});
  const auto after = strains(l);
  ASSERT_GT(after.size(), 100U);
  long differ = 0, nonzero = 0;
  for (const auto &kv : after) {
    if (before.at(kv.first) != kv.second) differ++;
    if (kv.second != 0.0) nonzero++;
  }
  EXPECT_EQ(differ, 0);
  EXPECT_GT(nonzero, 100);
}

// 'run ... pre no' skips the set-up that finds the bond partners again; after
// a command that moved particles (here delete_atoms) the lists hold atom
// IDs until the next re-neighboring, and the force loop stops with a message
// instead of reading IDs as local indices (out of the atom arrays). (With
// LAMMPS's default neighbor checks the moved particles' displacement history
// usually triggers a re-neighboring on the first step, which finds the
// partners: here the checks are off.) With pre yes the same run works.
TEST(Commands, RunPreNoAfterDeleteAtomsIsAnError)
{
  auto c = cracking();
  c.insert(c.end(),
           {"neigh_modify every 100 delay 0 check no", "run 50",
            "region gone block INF INF INF 2 INF INF", "delete_atoms region gone compress no"});
  expect_error(c, "run 10 pre no", {"pre no", "pre yes", "delete"});
  Lammps l;
  l.cmds(c);
  l.cmd("run 10");
  EXPECT_EQ(l.lmp->update->ntimestep, 60);
}

// Particle volumes are part of the bonds (family volumes, damage, the
// stiffness): changing them after the first run gave damage from two
// different volumes (doubling every volume took the most damaged particle of
// a notched plate from 0.8125 to 0.625 and would give intact ones -1); it is
// an error naming a particle and both sums, and a split run without the
// change is unaffected.
TEST(Commands, VolumeChangedAfterTheBondsIsAnError)
{
  auto c = cracking();
  c.insert(c.end(), {"run 50", "set group all volume 2.5e-10"});
  expect_error(c, "run 10", {"volumes", "bond partners", "before the first run"});
  Lammps l;
  l.cmds(cracking());
  l.cmds({"run 50", "set group all volume 1.25e-10", "run 10"});
  EXPECT_EQ(l.lmp->update->ntimestep, 60);
}

// A particle that has bonds cannot become a type without a material (NULL in
// pair_coeff) after the first run: its bonds all broke at the next step as if
// the material had no strength (3 286 broken bonds instead of 669 in a
// notched plate when half of it changed type). An error names the particle
// and the type.
TEST(Commands, TypeWithoutMaterialAfterTheBondsIsAnError)
{
  auto c = opening_plate(30, 16, 6.0);
  // (two types: the second without a material)
  for (auto &line : c) {
    if (line.rfind("create_box", 0) == 0) line = "create_box 2 box";
    if (line.rfind("pair_coeff", 0) == 0) line += " NULL";
  }
  c.insert(c.end(),
           {"set type 2 density 2550", "run 20", "region half block 15 INF INF INF INF INF",
            "set region half type 2"});
  expect_error(c, "run 10", {"type 2", "no", "material", "before"});
}

// compute peri/shale/broken/local: every bond that broke is one row, once
// (the set of ID pairs is that of the broken entries), with the time, the
// midpoint inside the body and the stretch beyond the breaking one; the
// rows are taken: the next invocation has none
TEST(Commands, BrokenLocalLogsEveryBrokenBondOnce)
{
  Lammps l;
  l.cmds(cracking());
  l.cmds({"compute brk all peri/shale/broken/local", "compute nb all peri/shale/bonds",
          "thermo_style custom step c_nb[2]", "run 150", "run 150"});
  auto *brk = l.lmp->modify->get_compute_by_id("brk");
  ASSERT_NE(brk, nullptr);
  brk->compute_local();
  const int n = brk->size_local_rows;
  const TaggedState st = tagged_snapshot(l);
  ASSERT_GT(st.broken.size(), 10u);
  EXPECT_EQ(static_cast<double>(n), l.eval("c_nb[2]"));
  std::set<std::pair<tagint, tagint>> logged;
  const double sc = pair_of(l)->critical_stretch(1, 1);
  const double tend = 300 * l.lmp->update->dt;
  double **a = brk->array_local;
  for (int r = 0; r < n; r++) {
    const auto id1 = static_cast<tagint>(a[r][0]), id2 = static_cast<tagint>(a[r][1]);
    EXPECT_LT(id1, id2);
    logged.insert({id1, id2});
    EXPECT_GT(a[r][2], 0.0);
    EXPECT_LE(a[r][2], tend * (1 + 1e-12));
    EXPECT_GT(a[r][3], l.lmp->domain->boxlo[0]);
    EXPECT_LT(a[r][3], l.lmp->domain->boxhi[0]);
    EXPECT_GE(a[r][6], sc * (1 - 1e-12)) << id1 << "-" << id2;
    EXPECT_EQ(a[r][7], 0.0);
  }
  EXPECT_EQ(logged.size(), static_cast<std::size_t>(n));    // each once
  std::set<std::pair<tagint, tagint>> broken;
  for (const auto &b : st.broken)
    broken.insert({std::min(b.first, b.second), std::max(b.first, b.second)});
  EXPECT_EQ(logged, broken);
  l.cmd("run 0");
  brk->compute_local();
  EXPECT_EQ(brk->size_local_rows, 0);
}

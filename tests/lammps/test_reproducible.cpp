// Same cracks however a run is driven: a notched plate under step tension
// with a no-fail zone at the loaded rows (the hard case: the load tears bonds
// near those rows), run straight on 1 rank, and then split into two runs,
// continued from a restart file, rebalanced (balance, fix balance), with
// atoms sorted, with a different neighbor skin, with newton off, as run
// every, renumbered (reset_atoms id) or with a deletion compressed or not,
// on 1, 2, 3 and 4 ranks. Every variant must give bitwise the same
// positions, velocities, broken bonds and damage, particle by particle
// (particles named by lattice site: IDs depend on the decomposition).
//
// Started by mpirun -np 4; each variant runs on a sub-communicator.

#include "lammps_test_env.h"

#include "atom.h"
#include "compute.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "modify.h"
#include "pair_peri_shale.h"
#include "update.h"

#include "gtest/gtest.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

using namespace PeriShaleTest;
using LAMMPS_NS::tagint;

namespace {
constexpr double DX = 5.0e-4;
constexpr int NX = 64, NY = 32;    // 32 mm x 16 mm
constexpr int NSTEPS = 700;
const int &me = mpi_me, &nprocs = mpi_nprocs;

using Site = std::pair<long, long>;
struct State {
  std::map<Site, std::array<double, 7>> atoms;    // x, v, damage
  std::set<std::pair<Site, Site>> broken;
  long lost_entries = 0;
  long restored = 0;          // positions the bond fix put back after LAMMPS rounded them
  long in_blocks = 0;         // particles the bond blocks computed (all ranks, at the end)
  long block_steps = 0;       // particles x steps they computed (all ranks)
  long kept = 0;              // lists refreshed with the blocks kept (all ranks)
  double dissipated = 0.0;    // energy dissipated by broken bonds (all ranks)
  bool valid = false;
};

// the plate, up to (not including) the run
std::vector<std::string> plate(const std::string &extra_setup = "",
                               const std::string &pair_options = "")
{
  char buf[256];
  std::vector<std::string> c = {"units si", "dimension 2", "boundary s s p", "atom_style peri",
                                "atom_modify map array"};
  if (!extra_setup.empty()) c.push_back(extra_setup);
  snprintf(buf, sizeof(buf), "lattice sq %.17g origin 0.5 0.5 0.0", DX);
  c.emplace_back(buf);
  snprintf(buf, sizeof(buf), "region box block 0 %d 0 %d -0.5 0.5", NX, NY);
  c.emplace_back(buf);
  c.insert(c.end(), {"create_box 1 box", "create_atoms 1 box", "set group all density 2550"});
  snprintf(buf, sizeof(buf), "set group all volume %.17g", DX * DX * DX);
  c.emplace_back(buf);
  c.emplace_back("pair_style peri/shale 2.0e-3" + pair_options);
  c.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
  // a notch from the left edge to 10 mm, at mid-height
  c.emplace_back("fix notch all peri/shale/crack segment -1e-3 8e-3 10e-3 8e-3");
  snprintf(buf, sizeof(buf), "region top block INF INF %.17g INF INF INF units box", NY * DX - DX);
  c.emplace_back(buf);
  snprintf(buf, sizeof(buf), "region bot block INF INF INF %.17g INF INF units box", DX);
  c.emplace_back(buf);
  c.insert(c.end(), {"group top region top", "group bot region bot"});
  return c;
}

// what a restarted deck defines again, and the straight deck too
std::vector<std::string> run_fixes(const std::string &skin = "2.5e-4")
{
  return {"neighbor " + skin + " bin",
          "fix ptop top peri/shale/load traction 0 8e6 0 nofail yes",
          "fix pbot bot peri/shale/load traction 0 -8e6 0 nofail yes",
          "fix dt all peri/shale/timestep 0.8",
          "fix 1 all nve",
          "compute nb all peri/shale/bonds",
          "thermo_style custom step c_nb[2]",
          "thermo 100"};
}

State gather(Lammps &l, MPI_Comm comm)
{
  auto *atom = l.lmp->atom;
  auto *fix = dynamic_cast<LAMMPS_NS::FixPeriShaleBonds *>(
      l.lmp->modify->get_fix_by_id(LAMMPS_NS::FixPeriShaleBonds::ID));
  std::vector<double> xs;
  std::vector<long> bonds;
  for (int i = 0; i < atom->nlocal; i++) {
    xs.insert(xs.end(),
              {(double) atom->tag[i], atom->x0[i][0], atom->x0[i][1], atom->x[i][0], atom->x[i][1],
               atom->x[i][2], atom->v[i][0], atom->v[i][1], atom->v[i][2], fix->damage(i, false)});
    for (int k = 0; k < fix->npartner_of()[i]; k++) {
      const tagint t = fix->partner_tag(i, k);
      if (t < 0) bonds.insert(bonds.end(), {(long) atom->tag[i], (long) -t});
    }
  }
  int rank;
  MPI_Comm_rank(comm, &rank);
  const double dissipated = fix->dissipated_energy();    // (collective)
  long blocks = LAMMPS_NS::PairPeriShale::lookup(l.lmp)->particles_in_blocks(), blocks_all = 0;
  MPI_Allreduce(&blocks, &blocks_all, 1, MPI_LONG, MPI_SUM, comm);
  long bsteps = LAMMPS_NS::PairPeriShale::lookup(l.lmp)->particle_steps_in_blocks(), bsteps_all = 0;
  MPI_Allreduce(&bsteps, &bsteps_all, 1, MPI_LONG, MPI_SUM, comm);
  long kept = LAMMPS_NS::PairPeriShale::lookup(l.lmp)->blocks_kept(), kept_all = 0;
  MPI_Allreduce(&kept, &kept_all, 1, MPI_LONG, MPI_SUM, comm);
  auto allx = gather_to_root(xs, MPI_DOUBLE, comm);
  auto allb = gather_to_root(bonds, MPI_LONG, comm);
  State s;
  if (rank != 0) return s;
  s.restored = static_cast<long>(fix->restored_positions());
  s.in_blocks = blocks_all;
  s.block_steps = bsteps_all;
  s.kept = kept_all;
  s.dissipated = dissipated;
  std::map<long, Site> site;
  constexpr int W = 10;
  for (std::size_t k = 0; k < allx.size(); k += W) {
    const Site here{std::lround(allx[k + 1] / DX - 0.5), std::lround(allx[k + 2] / DX - 0.5)};
    site[std::lround(allx[k])] = here;
    s.atoms[here] = {allx[k + 3], allx[k + 4], allx[k + 5], allx[k + 6],
                     allx[k + 7], allx[k + 8], allx[k + 9]};
  }
  for (std::size_t k = 0; k < allb.size(); k += 2) {
    if (allb[k + 1] == -(long) LAMMPS_NS::FixPeriShaleBonds::LOST_PARTNER ||
        !site.count(allb[k + 1])) {
      s.lost_entries++;
      continue;
    }
    s.broken.insert({site.at(allb[k]), site.at(allb[k + 1])});
  }
  s.valid = true;
  return s;
}

// run a variant on the first n ranks of the world; its state on world rank 0
// the plate's rock with a tensile strength (the softening law)
const char *SOFT_ROCK = "pair_coeff 1 1 E 8.58e9 KIC 0.99e6 density 2550 strength 12e6";
// and heterogeneous (Weibull modulus and strength factors)
const char *WEIBULL_ROCK =
    "pair_coeff 1 1 E 8.58e9 KIC 0.99e6 density 2550 weibull_E 6 weibull_strength 4";

State variant(int n, const std::string &name)
{
  MPI_Comm comm;
  MPI_Comm_split(MPI_COMM_WORLD, me < n ? 0 : MPI_UNDEFINED, me, &comm);
  State s;
  if (me >= n) return s;
  const std::string restart =
      scratch_dir() + "/reproducible_" + name + "_" + std::to_string(n) + ".restart";
  const std::string half = std::to_string(NSTEPS / 2);
  {
    std::string setup;
    if (name == "sort") setup = "atom_modify sort 20 1.0e-3";
    if (name == "newton_off") setup = "newton off";
    Lammps l(comm);
    const bool no_blocks = (name == "no_blocks" || name == "bedding_no_blocks");
    const bool weibull = (name == "weibull" || name == "weibull_restart");
    const bool lattice = (name == "lattice" || name == "lattice_restart");
    const bool surface = (name == "surface" || name == "surface_restart");
    std::string pair_options;
    if (no_blocks) pair_options = " blocks no";
    const bool full = (name == "full_constants");
    if (full) pair_options = " constants full";
    if (weibull) pair_options = " seed 7";
    if (lattice) pair_options = " calibrate lattice";
    if (surface) pair_options = " surface energy";
    l.cmds(plate(setup, pair_options));
    if (weibull) l.cmd(WEIBULL_ROCK);
    const bool bedding =
        (name == "bedding" || name == "bedding_restart" || name == "bedding_no_blocks");
    if (bedding) l.cmd("pair_coeff 1 1 bedding 30 E_normal 5.148e9 G0_along 62.8 nu12 0.3");
    const bool softening = (name == "softening" || name == "softening_restart");
    if (softening) l.cmd(SOFT_ROCK);
    const bool state = (name == "state" || name == "state_restart");
    if (state) l.cmd("pair_coeff * * E 8.58e9 KIC 0.99e6 density 2550 nu 0.2");
    l.cmds(run_fixes(name == "skin" ? "1.0e-3" : "2.5e-4"));
    if (name == "adr") l.cmds({"unfix 1", "fix 1 all peri/shale/adr"});
    if (name == "thermo") {
      // energy and virial (global and per atom) tallied every 7 steps
      l.cmds({"compute pea all pe/atom", "compute spa all stress/atom NULL",
              "compute sum all reduce sum c_pea c_spa[1]",
              "thermo_style custom step pe press c_sum[1] c_sum[2]", "thermo 7"});
    }
    if (name == "frequent_reneighbor") l.cmd("neigh_modify every 10 delay 0 check no");
    if (name == "straight" || name == "sort" || name == "newton_off" || name == "skin" ||
        name == "frequent_reneighbor" || name == "thermo" || name == "bedding" || no_blocks ||
        name == "softening" || name == "weibull" || name == "adr" || name == "lattice" ||
        name == "surface" || name == "state" || full) {
      l.cmd("run " + std::to_string(NSTEPS));
    } else if (name == "two_runs") {
      l.cmds({"run " + half, "run " + half});
    } else if (name == "pre_no") {
      l.cmds({"run " + half, "run " + half + " pre no post no"});
    } else if (name == "pre_no_reneighbor") {
      // (re-neighboring on every step of a run without set-up: the positions
      // kept at the end of the last run are not those of these steps)
      l.cmds({"run " + half, "neigh_modify every 1 delay 0 check no",
              "run " + half + " pre no post no"});
    } else if (name == "every") {
      l.cmd("run " + std::to_string(NSTEPS) + " every 100 \"variable dummy equal 1\"");
    } else if (name == "balance") {
      // explicit cuts (2 or 3 ranks along x)
      l.cmds(
          {"run " + half, n == 2 ? "balance 1.0 x 0.35" : "balance 1.0 x 0.2 0.45", "run " + half});
    } else if (name == "balance_shift") {
      l.cmds({"run " + half, "balance 1.0 shift x 20 1.0", "run " + half});
    } else if (name == "fix_balance") {
      // recursive bisection every 50 steps (tiled communication)
      l.cmds(
          {"comm_style tiled", "fix bal all balance 50 1.0 rcb", "run " + std::to_string(NSTEPS)});
    } else if (name == "fix_balance_shift") {
      l.cmds({"fix bal all balance 50 1.0 shift x 10 1.0", "run " + std::to_string(NSTEPS)});
    } else if (name == "reset_ids") {
      l.cmds({"run " + half, "reset_atoms id sort yes", "run " + half});
    } else if (name == "restart" || name == "bedding_restart" || name == "softening_restart" ||
               name == "weibull_restart" || name == "lattice_restart" ||
               name == "surface_restart" || name == "state_restart") {
      l.cmds({"run " + half, "write_restart " + restart});
    } else if (name == "fix_balance_shift_restart") {
      l.cmds(
          {"fix bal all balance 50 1.0 shift x 10 1.0", "run " + half, "write_restart " + restart});
    }
    if (name != "restart" && name != "bedding_restart" && name != "fix_balance_shift_restart" &&
        name != "softening_restart" && name != "weibull_restart" && name != "lattice_restart" &&
        name != "surface_restart" && name != "state_restart")
      s = gather(l, comm);
  }
  if (name == "restart" || name == "bedding_restart" || name == "fix_balance_shift_restart" ||
      name == "softening_restart" || name == "weibull_restart" || name == "lattice_restart" ||
      name == "surface_restart" || name == "state_restart") {
    Lammps l(comm);
    l.cmd("read_restart " + restart);
    l.cmds(run_fixes());
    // (the rebalancing at the set-up rounds the positions read from the file)
    if (name == "fix_balance_shift_restart") l.cmd("fix bal all balance 50 1.0 shift x 10 1.0");
    l.cmd("run " + half);
    s = gather(l, comm);
  }
  MPI_Comm_free(&comm);
  return s;
}

// number of particles (sites) whose position, velocity or damage differs
// at all, and the largest difference in position
struct Diff {
  long atoms = 0;
  double dx = 0.0;
};
Diff compare(const State &a, const State &b)
{
  Diff d;
  for (const auto &kv : a.atoms) {
    const auto &o = b.atoms.at(kv.first);
    if (kv.second != o) d.atoms++;
    for (int k = 0; k < 3; k++) d.dx = worst_of(d.dx, std::fabs(kv.second[k] - o[k]));
  }
  return d;
}

// a state worth comparing: cracks grew from the notch, bonds tore, none of
// them within the no-fail zone of the loaded rows (one horizon)
void expect_cracked(const State &s)
{
  ASSERT_TRUE(s.valid);
  ASSERT_EQ(s.atoms.size(), static_cast<std::size_t>(NX * NY));
  EXPECT_GT(s.broken.size(), 400u);
  // (the zone's outer rows, 4 and NY - 5, may hold lost entries: bonds to
  // particles torn off beyond the horizon plus the skin)
  for (const auto &b : s.broken) {
    EXPECT_GT(b.first.second, 3);
    EXPECT_LT(b.first.second, NY - 4);
  }
}
}    // namespace

TEST(Reproducible, RankCounts)
{
  ASSERT_EQ(nprocs, 4) << "run this test under mpirun -np 4";
  const State ref = variant(1, "straight");
  if (me == 0) expect_cracked(ref);
  for (int n = 2; n <= 4; n++) {
    const State s = variant(n, "straight");
    if (me != 0) continue;
    const Diff d = compare(ref, s);
    EXPECT_EQ(d.atoms, 0) << n << " ranks: largest position difference " << d.dx;
    EXPECT_EQ(s.broken, ref.broken) << n << " ranks";
  }
}

// An anisotropic ply (pair_coeff 1 1 bedding, 30 deg): the direction
// factors are computed from reference vectors at re-neighboring, the same
// numbers on every rank, so the cracking run is bitwise the same on 1 to 4
// ranks, and when continued from a restart file on 2 ranks
TEST(Reproducible, AnisotropicPlyOnAnyRankCount)
{
  ASSERT_EQ(nprocs, 4) << "run this test under mpirun -np 4";
  const State ref = variant(1, "bedding");
  const State iso = variant(1, "straight");
  if (me == 0) {
    expect_cracked(ref);
    EXPECT_NE(iso.broken, ref.broken);    // (the ply cracks differently)
  }
  for (int n : {2, 4}) {
    const State s = variant(n, "bedding");
    if (me != 0) continue;
    const Diff d = compare(ref, s);
    EXPECT_EQ(d.atoms, 0) << n << " ranks: largest position difference " << d.dx;
    EXPECT_EQ(s.broken, ref.broken) << n << " ranks";
  }
  const State r = variant(2, "bedding_restart");
  if (me == 0) {
    const Diff d = compare(ref, r);
    EXPECT_EQ(d.atoms, 0) << "restart: largest position difference " << d.dx;
    EXPECT_EQ(r.broken, ref.broken) << "restart";
  }
}

// a variant of the plate on 1 rank (cracked, and unlike the reference
// variant `unlike` when given) against 2 and 4 ranks, and its restart
// variant on 3 ranks (when given): the same positions, velocities, damage
// and broken bonds, bit for bit
void expect_variant_on_any_rank_count(const std::string &name, const std::string &restart,
                                      const std::string &unlike)
{
  const State ref = variant(1, name);
  if (me == 0) expect_cracked(ref);
  if (!unlike.empty()) {
    const State other = variant(1, unlike);
    if (me == 0) EXPECT_NE(other.broken, ref.broken) << name << " against " << unlike;
  }
  for (int n : {2, 4}) {
    const State s = variant(n, name);
    if (me != 0) continue;
    const Diff d = compare(ref, s);
    EXPECT_EQ(d.atoms, 0) << name << ", " << n << " ranks: largest position difference " << d.dx;
    EXPECT_EQ(s.broken, ref.broken) << name << ", " << n << " ranks";
    // (the dissipated energy is summed over ranks: to round-off)
    EXPECT_NEAR(s.dissipated / ref.dissipated, 1.0, 1e-12) << name << ", " << n << " ranks";
  }
  if (restart.empty()) return;
  const State r = variant(3, restart);
  if (me != 0) return;
  const Diff d = compare(ref, r);
  EXPECT_EQ(d.atoms, 0) << restart << " on 3 ranks: largest position difference " << d.dx;
  EXPECT_EQ(r.broken, ref.broken) << restart << " on 3 ranks";
}

// The softening law: each end of a bond computes its damage from the same
// stretch, its stiffness from the same expression at re-neighboring and in
// the exact row, so the cracking run is bitwise the same on 1 to 4 ranks,
// and continued from a restart file (which holds the damage) on 3 ranks
TEST(Reproducible, SofteningOnAnyRankCount)
{
  ASSERT_EQ(nprocs, 4) << "run this test under mpirun -np 4";
  expect_variant_on_any_rank_count("softening", "softening_restart", "straight");
}

// Weibull heterogeneity: the factors are drawn from the seed and the
// reference positions when the bonds are built (the same on any
// decomposition; create_atoms's IDs are not, they were drawn from the IDs
// at first and differed on 2 ranks) and travel with the particles, the
// ghosts' by communication at re-neighboring
TEST(Reproducible, WeibullOnAnyRankCount)
{
  ASSERT_EQ(nprocs, 4) << "run this test under mpirun -np 4";
  expect_variant_on_any_rank_count("weibull", "weibull_restart", "straight");
}

// The lattice calibration (calibrate lattice): its correction is a pure
// function of the lattice and the horizon, the same numbers on every rank;
// it travels in the restart file (spacing and cell) and changes the run
// (the straight run's cracks differ)
TEST(Reproducible, LatticeCalibrationOnAnyRankCount)
{
  ASSERT_EQ(nprocs, 4) << "run this test under mpirun -np 4";
  expect_variant_on_any_rank_count("lattice", "lattice_restart", "straight");
}

// The surface correction (surface energy): each particle's factors are sums
// over its candidates in canonical order, the ghosts' come from their
// owners, and they travel and restart with the rows
TEST(Reproducible, SurfaceCorrectionOnAnyRankCount)
{
  ASSERT_EQ(nprocs, 4) << "run this test under mpirun -np 4";
  expect_variant_on_any_rank_count("surface", "surface_restart", "straight");
}

// The state-based model (nu): each particle's dilatation is a sum over its
// entries in canonical order, its coefficients go to the ghosts from their
// owners, and the weighted volumes travel and restart with the rows
TEST(Reproducible, StateBasedOnAnyRankCount)
{
  ASSERT_EQ(nprocs, 4) << "run this test under mpirun -np 4";
  expect_variant_on_any_rank_count("state", "state_restart", "straight");
}

// Adaptive dynamic relaxation (fix peri/shale/adr): its damping is a
// fixed-point sum over all particles, so the quasi-static cracking run is
// bitwise the same on 1, 2 and 4 ranks
TEST(Reproducible, AdrOnAnyRankCount)
{
  ASSERT_EQ(nprocs, 4) << "run this test under mpirun -np 4";
  expect_variant_on_any_rank_count("adr", "", "");
}

// The network limit of the time step (timestep_estimate network): a Lanczos
// iteration whose inner products are fixed-point sums and whose start vector
// hashes positions, so it is bitwise the same on 1 to 4 ranks, and 2 ranks
// with tiled communication.
// (and for the state-based model, whose iteration also sends each
// particle's linearised dilatation to the ghosts)
TEST(Reproducible, NetworkTimestep)
{
  ASSERT_EQ(nprocs, 4) << "run this test under mpirun -np 4";
  for (const bool state : {false, true}) {
    auto limit = [state](int n, bool tiled) {
      MPI_Comm comm;
      MPI_Comm_split(MPI_COMM_WORLD, me < n ? 0 : MPI_UNDEFINED, me, &comm);
      double dt = 0.0;
      if (me >= n) return dt;
      {
        Lammps l(comm);
        l.cmds(plate(tiled ? "comm_style tiled" : "", " timestep_estimate network"));
        if (state) l.cmd("pair_coeff * * E 8.58e9 KIC 0.99e6 density 2550 nu 0.2");
        if (tiled) l.cmd("balance 1.0 rcb");
        l.cmds(run_fixes());
        l.cmd("run 0");
        auto *fix = dynamic_cast<LAMMPS_NS::FixPeriShaleBonds *>(
            l.lmp->modify->get_fix_by_id(LAMMPS_NS::FixPeriShaleBonds::ID));
        dt = fix->network_limit_timestep();
        EXPECT_EQ(l.lmp->update->dt, 0.8 * dt);
      }
      MPI_Comm_free(&comm);
      return dt;
    };
    const double ref = limit(1, false);
    // a free plate with a notch: above the directional bound
    if (me == 0) EXPECT_GT(ref, 1.0e-7);
    for (int n = 2; n <= 4; n++) {
      const double dt = limit(n, false);
      if (me == 0) EXPECT_EQ(dt, ref) << n << " ranks";
    }
    const double tiled = limit(2, true);
    if (me == 0) EXPECT_EQ(tiled, ref) << "2 ranks, tiled";
  }
}

// Compression with contact: a notched plate squeezed by 40 MPa, crack
// faces and fragments pressed together (the contact force sums each
// particle's pairs in the canonical order, from a full neighbor list),
// with a restart in the middle: bitwise the same on 1, 2 and 3 ranks.
TEST(Reproducible, ContactUnderCompression)
{
  auto run = [](int n, bool restart) {
    MPI_Comm comm;
    MPI_Comm_split(MPI_COMM_WORLD, me < n ? 0 : MPI_UNDEFINED, me, &comm);
    State s;
    if (me >= n) return s;
    const std::string file = scratch_dir() + "/contact_" + std::to_string(n) + ".restart";
    auto fixes = [] {
      return std::vector<std::string>{"neighbor 2.5e-4 bin",
                                      "fix ptop top peri/shale/load traction 0 -40e6 0 nofail yes",
                                      "fix pbot bot peri/shale/load traction 0 40e6 0 nofail yes",
                                      "fix dt all peri/shale/timestep 0.8", "fix 1 all nve"};
    };
    {
      Lammps l(comm);
      auto c = plate();
      for (auto &line : c)
        if (line.rfind("pair_style", 0) == 0) line += " contact yes";
      l.cmds(c);
      l.cmds(fixes());
      l.cmd("run " + std::to_string(NSTEPS / 2));
      if (restart) {
        l.cmd("write_restart " + file);
      } else {
        l.cmd("run " + std::to_string(NSTEPS / 2));
        s = gather(l, comm);
      }
    }
    if (restart) {
      Lammps l(comm);
      l.cmd("read_restart " + file);
      l.cmds(fixes());
      l.cmd("run " + std::to_string(NSTEPS / 2));
      s = gather(l, comm);
    }
    MPI_Comm_free(&comm);
    return s;
  };
  const State ref = run(1, false);
  if (me == 0) {
    ASSERT_TRUE(ref.valid);
    EXPECT_GT(ref.broken.size(), 200u);
  }
  for (int n : {2, 3})
    for (bool restart : {false, true}) {
      const State s = run(n, restart);
      if (me != 0) continue;
      const Diff d = compare(ref, s);
      EXPECT_EQ(d.atoms, 0) << n << " ranks, restart " << restart << ": largest difference "
                            << d.dx;
      EXPECT_EQ(s.broken, ref.broken) << n << " ranks, restart " << restart;
    }
}

// A 3d body: S1's notched plate as a slab periodic in z (coarse: dx 1 mm,
// 8 layers, a polygon notch through the thickness), under step tension
// with no-fail zones, 160 steps straight on 1 rank against 2 and 3 ranks,
// each also continued from a restart file after 80 steps: positions,
// velocities and broken bonds bitwise the same (particles named by lattice
// site).
TEST(Reproducible, SlabIn3dWithRestart)
{
  constexpr double H = 1.0e-3;
  auto slab = [] {
    return std::vector<std::string>{
        "units si",
        "dimension 3",
        "boundary s s p",
        "atom_style peri",
        "atom_modify map array",
        "lattice sc 1e-3 origin 0.5 0.5 0.5",
        "region box block 0 40 0 16 0 9",
        "create_box 1 box",
        "create_atoms 1 box",
        "set group all density 2550",
        "set group all volume 1e-9",
        "pair_style peri/shale 4.0e-3",
        "pair_coeff * * " + potential_file() + " longmaxi",
        "fix notch all peri/shale/crack polygon 4 -1e-3 8e-3 -5e-3 15e-3 8e-3 -5e-3 15e-3 8e-3 "
        "14e-3 -1e-3 8e-3 14e-3",
        "region top block INF INF 15e-3 INF INF INF units box",
        "region bot block INF INF INF 1e-3 INF INF units box",
        "group top region top",
        "group bot region bot"};
  };
  auto fixes = [] {
    return std::vector<std::string>{"neighbor 5e-4 bin",
                                    "fix ptop top peri/shale/load traction 0 8e6 0 nofail yes",
                                    "fix pbot bot peri/shale/load traction 0 -8e6 0 nofail yes",
                                    "fix dt all peri/shale/timestep 0.8", "fix 1 all nve"};
  };
  using Site3 = std::array<long, 3>;
  struct State3 {
    std::map<Site3, std::array<double, 6>> atoms;
    std::set<std::pair<Site3, Site3>> broken;
  };
  auto gather3 = [&](Lammps &l, MPI_Comm comm) {
    auto *atom = l.lmp->atom;
    auto *fix = dynamic_cast<LAMMPS_NS::FixPeriShaleBonds *>(
        l.lmp->modify->get_fix_by_id(LAMMPS_NS::FixPeriShaleBonds::ID));
    std::vector<double> xs;
    std::vector<long> bonds;
    for (int i = 0; i < atom->nlocal; i++) {
      xs.insert(xs.end(),
                {(double) atom->tag[i], atom->x0[i][0], atom->x0[i][1], atom->x0[i][2],
                 atom->x[i][0], atom->x[i][1], atom->x[i][2], atom->v[i][0], atom->v[i][1],
                 atom->v[i][2]});
      for (int k = 0; k < fix->npartner_of()[i]; k++)
        if (fix->partner_tag(i, k) < 0)
          bonds.insert(bonds.end(), {(long) atom->tag[i], (long) -fix->partner_tag(i, k)});
    }
    int rank;
    MPI_Comm_rank(comm, &rank);
    const double dissipated = fix->dissipated_energy();    // (collective)
    long blocks = LAMMPS_NS::PairPeriShale::lookup(l.lmp)->particles_in_blocks(), blocks_all = 0;
    MPI_Allreduce(&blocks, &blocks_all, 1, MPI_LONG, MPI_SUM, comm);
    long bsteps = LAMMPS_NS::PairPeriShale::lookup(l.lmp)->particle_steps_in_blocks(),
         bsteps_all = 0;
    MPI_Allreduce(&bsteps, &bsteps_all, 1, MPI_LONG, MPI_SUM, comm);
    auto allx = gather_to_root(xs, MPI_DOUBLE, comm);
    auto allb = gather_to_root(bonds, MPI_LONG, comm);
    State3 st;
    if (rank != 0) return st;
    std::map<long, Site3> site;
    for (std::size_t k = 0; k < allx.size(); k += 10) {
      const Site3 here{std::lround(allx[k + 1] / H - 0.5), std::lround(allx[k + 2] / H - 0.5),
                       std::lround(allx[k + 3] / H - 0.5)};
      site[std::lround(allx[k])] = here;
      st.atoms[here] = {allx[k + 4], allx[k + 5], allx[k + 6],
                        allx[k + 7], allx[k + 8], allx[k + 9]};
    }
    for (std::size_t k = 0; k < allb.size(); k += 2)
      if (site.count(allb[k + 1])) st.broken.insert({site.at(allb[k]), site.at(allb[k + 1])});
    return st;
  };
  auto run = [&](int n, bool restart) {
    MPI_Comm comm;
    MPI_Comm_split(MPI_COMM_WORLD, me < n ? 0 : MPI_UNDEFINED, me, &comm);
    State3 st;
    if (me >= n) return st;
    const std::string file = scratch_dir() + "/slab3d_" + std::to_string(n) + ".restart";
    {
      Lammps l(comm);
      l.cmds(slab());
      l.cmds(fixes());
      l.cmd("run 80");
      if (restart)
        l.cmd("write_restart " + file);
      else {
        l.cmd("run 80");
        st = gather3(l, comm);
      }
    }
    if (restart) {
      Lammps l(comm);
      l.cmd("read_restart " + file);
      l.cmds(fixes());
      l.cmd("run 80");
      st = gather3(l, comm);
    }
    MPI_Comm_free(&comm);
    return st;
  };
  const State3 ref = run(1, false);
  if (me == 0) {
    ASSERT_EQ(ref.atoms.size(), 40u * 16u * 9u);
    EXPECT_GT(ref.broken.size(), 100u);
  }
  for (int n : {1, 2, 3})
    for (bool restart : {false, true}) {
      if (n == 1 && !restart) continue;
      const State3 st = run(n, restart);
      if (me != 0) continue;
      long differ = 0;
      for (const auto &kv : ref.atoms)
        if (st.atoms.at(kv.first) != kv.second) differ++;
      EXPECT_EQ(differ, 0) << n << " ranks, restart " << restart;
      EXPECT_EQ(st.broken, ref.broken) << n << " ranks, restart " << restart;
    }
}

// The crack-tip compute's output (vector, branch tips with their speeds)
// is the same on 1 to 3 ranks: the damaged particles reach rank 0 in an
// order that depends on the decomposition, and the compute sorts them
// before grouping them and measuring paths along the cracks.
TEST(Reproducible, CrackTipsOnAnyRankCount)
{
  auto tips = [](int n) {
    MPI_Comm comm;
    MPI_Comm_split(MPI_COMM_WORLD, me < n ? 0 : MPI_UNDEFINED, me, &comm);
    std::vector<double> out;
    if (me >= n) return out;
    {
      Lammps l(comm);
      l.cmds(plate());
      l.cmds(run_fixes());
      l.cmds({"compute tips all peri/shale/crack/tips window 2e-6",
              "thermo_style custom step c_tips[1] c_tips[11] c_tips[12]", "thermo 50"});
      for (int k = 0; k < 14; k++) {
        l.cmd("run 50");
        auto *c = l.lmp->modify->get_compute_by_id("tips");
        c->compute_vector();
        c->compute_local();
        if (me == 0) {
          out.insert(out.end(), c->vector, c->vector + c->size_vector);
          for (int r = 0; r < c->size_local_rows; r++)
            out.insert(out.end(), c->array_local[r], c->array_local[r] + c->size_local_cols);
        }
      }
    }
    MPI_Comm_free(&comm);
    return out;
  };
  const auto ref = tips(1);
  if (me == 0) ASSERT_GT(ref.size(), 14u * 13u);
  for (int n : {2, 3}) {
    const auto got = tips(n);
    if (me == 0) EXPECT_EQ(got, ref) << n << " ranks";
  }
}

TEST(Reproducible, SplitsOfARun)
{
  const State ref = variant(1, "straight");
  const std::vector<std::pair<std::string, std::vector<int>>> cases = {
      {"two_runs", {1, 2}},
      {"pre_no", {1, 3}},
      {"every", {1, 2}},
      {"restart", {1, 2, 4}},
      {"pre_no_reneighbor", {1, 2}},
      {"balance", {2, 3}},
      {"fix_balance", {2, 4}},
      {"sort", {1, 2}},
      {"newton_off", {2}},
      {"reset_ids", {1, 3}},
      {"thermo", {1, 2}}};
  for (const auto &c : cases)
    for (int n : c.second) {
      const State s = variant(n, c.first);
      if (me != 0) continue;
      ASSERT_TRUE(s.valid) << c.first;
      const Diff d = compare(ref, s);
      EXPECT_EQ(d.atoms, 0) << c.first << " on " << n << " ranks: largest position difference "
                            << d.dx;
      EXPECT_EQ(s.broken, ref.broken) << c.first << " on " << n << " ranks";
      EXPECT_EQ(s.lost_entries, ref.lost_entries) << c.first << " on " << n << " ranks";
    }
}

// delete_atoms renumbers the remaining atoms by default (compress yes): the
// families follow the new IDs, so a hole drilled between two runs gives the
// same result with compress yes as with compress no, on 1 and 2 ranks
TEST(Reproducible, DeleteAtomsCompress)
{
  std::map<std::string, State> out;
  for (int n : {1, 2})
    for (const std::string compress : {"no", "yes"}) {
      MPI_Comm comm;
      MPI_Comm_split(MPI_COMM_WORLD, me < n ? 0 : MPI_UNDEFINED, me, &comm);
      if (me >= n) continue;
      Lammps l(comm);
      l.cmds(plate());
      l.cmds(run_fixes());
      l.cmds({"run 200", "region hole sphere 22e-3 8e-3 0 2.1e-3 units box",
              "delete_atoms region hole compress " + compress, "run 400"});
      State s = gather(l, comm);
      if (me == 0) out[compress + std::to_string(n)] = s;
      MPI_Comm_free(&comm);
    }
  if (me != 0) return;
  const State &ref = out.at("no1");
  ASSERT_TRUE(ref.valid);
  // the hole removed particles, and their bonds are gone for the others
  EXPECT_LT(ref.atoms.size(), static_cast<std::size_t>(NX * NY - 20));
  EXPECT_GT(ref.lost_entries, 100);
  for (const auto &key : {"yes1", "no2", "yes2"}) {
    const State &s = out.at(key);
    const Diff d = compare(ref, s);
    EXPECT_EQ(d.atoms, 0) << key << ": largest position difference " << d.dx;
    EXPECT_EQ(s.broken, ref.broken) << key;
    EXPECT_EQ(s.lost_entries, ref.lost_entries) << key;
  }
}

// balance and fix balance with the shift style convert every position to a
// box fraction and back (LAMMPS does so for any pair style), which moves
// particles by up to an ulp; the bond fix puts them back (before this, the
// runs agreed to 1e-15 m only, and a cracking scene diverged from there).
TEST(Reproducible, BalanceShiftIsBitwiseTheSame)
{
  const State ref = variant(1, "straight");
  for (const std::string name : {"balance_shift", "fix_balance_shift", "fix_balance_shift_restart"})
    for (int n : {2, 3}) {
      const State s = variant(n, name);
      if (me != 0) continue;
      ASSERT_TRUE(s.valid);
      const Diff d = compare(ref, s);
      EXPECT_EQ(d.atoms, 0) << name << " on " << n << " ranks: largest difference " << d.dx;
      EXPECT_EQ(s.broken, ref.broken) << name << " on " << n << " ranks";
      // (LAMMPS did round positions: the test is not empty)
      EXPECT_GT(s.restored, 0) << name << " on " << n << " ranks";
      printf("# %s on %d ranks: %ld positions put back\n", name.c_str(), n, s.restored);
    }
}

// The bond blocks (particles on the lattice computed eight at a time) give
// the bits of the bond rows: the cracking plate with and without them, on 1
// and 2 ranks, isotropic and with an anisotropic ply (per-row breaking
// stretches), is the same trajectory and the same broken bonds, and the
// same dissipated energy to the last bit (summed in the order the bonds
// break: with the blocks' breaking rows taken after the others it differed)
TEST(Reproducible, BondBlocksChangeNoBit)
{
  ASSERT_GE(nprocs, 2) << "run this test under mpirun -np 2 or more";
  for (const std::string &kind : {"", "bedding"}) {
    for (int n = 1; n <= 2; n++) {
      const State on = variant(n, kind.empty() ? "straight" : kind);
      const State off = variant(n, kind.empty() ? "no_blocks" : "bedding_no_blocks");
      if (me != 0) continue;
      SCOPED_TRACE(kind + " on " + std::to_string(n) + " ranks");
      expect_cracked(on);
      // (the blocks computed a good share of the 2048 particles' 700 steps:
      // 18 to 39 %; as the plate tears LAMMPS re-neighbors every few steps,
      // and the rows take over)
      EXPECT_GT(on.block_steps, 2048L * NSTEPS / 10);
      EXPECT_EQ(off.block_steps, 0);
      // (and while bonds broke, some re-neighborings kept the blocks, the
      // rows computing the particles that broke one: 1 to 7 times here)
      EXPECT_GT(on.kept, 0);
      const Diff d = compare(on, off);
      EXPECT_EQ(d.atoms, 0) << "largest position difference " << d.dx;
      EXPECT_EQ(on.broken, off.broken);
      EXPECT_GT(on.dissipated, 0.0);
      EXPECT_EQ(on.dissipated, off.dissipated);
    }
  }
}

// the lengths and stiffnesses as shared pairs (the default: 8 bytes per
// entry with the partner) or two doubles per entry (constants full): the
// same numbers, so the same trajectory, broken bonds and dissipated energy
// to the last bit, on 1 and 2 ranks (atoms migrate: their rows arrive with
// the partners only and get their lengths again)
TEST(Reproducible, EntryConstantsSharedOrFull)
{
  ASSERT_GE(nprocs, 2) << "run this test under mpirun -np 2 or more";
  for (int n = 1; n <= 2; n++) {
    const State shared = variant(n, "straight");
    const State full = variant(n, "full_constants");
    if (me != 0) continue;
    SCOPED_TRACE(std::to_string(n) + " ranks");
    expect_cracked(shared);
    const Diff d = compare(shared, full);
    EXPECT_EQ(d.atoms, 0) << "largest position difference " << d.dx;
    EXPECT_EQ(shared.broken, full.broken);
    EXPECT_GT(shared.dissipated, 0.0);
    EXPECT_EQ(shared.dissipated, full.dissipated);
  }
}

// Re-neighboring every 10 steps: a build of the blocks would cost more than
// they save, so after the first the rows compute everything (no particle in
// a block at the end) - and the trajectory is the straight run's, bit for bit
TEST(Reproducible, BondBlocksStandAsideWhenReneighboringIsFrequent)
{
  const State ref = variant(1, "straight");
  const State often = variant(1, "frequent_reneighbor");
  if (me != 0) return;
  expect_cracked(often);
  EXPECT_GT(ref.block_steps, 2048L * NSTEPS / 10);
  // (the first 10 steps, before the first re-neighboring)
  EXPECT_LE(often.block_steps, 2048L * 10);
  EXPECT_EQ(often.in_blocks, 0);
  const Diff d = compare(ref, often);
  EXPECT_EQ(d.atoms, 0) << "largest position difference " << d.dx;
  EXPECT_EQ(ref.broken, often.broken);
  EXPECT_EQ(ref.dissipated, often.dissipated);
}

// Fluid pressure under rate control (fix peri/shale/fluid) in a growing
// crack: the wet region follows the broken bonds across rank boundaries and
// the pressure comes from fixed-point sums, so the run is bitwise the same on
// 1 to 4 ranks, and continued from a restart file on 3 ranks.
namespace {
State fluid_variant(int n, bool restart, double *pressure)
{
  MPI_Comm comm;
  MPI_Comm_split(MPI_COMM_WORLD, me < n ? 0 : MPI_UNDEFINED, me, &comm);
  State s;
  if (me >= n) return s;
  const std::string file = scratch_dir() + "/reproducible_fluid_" + std::to_string(n) + ".restart";
  constexpr int na = 8;
  const std::vector<std::string> again = {"fix 1 all nve", "fix dt all peri/shale/timestep 0.4"};
  const std::string fluid = fluid_fix(na, "rate 4.0e-4");
  {
    Lammps l(comm);
    l.cmds(fluid_strip(na));
    l.cmds(again);
    l.cmd(fluid);
    if (restart) {
      l.cmds({"run 1700", "write_restart " + file});
    } else {
      l.cmd("run 3400");
      s = gather(l, comm);
      *pressure = l.eval("f_fl[1]");
    }
  }
  if (restart) {
    Lammps l(comm);
    l.cmd("read_restart " + file);
    l.cmds(again);
    l.cmd(fluid);
    l.cmd("run 1700");
    s = gather(l, comm);
    *pressure = l.eval("f_fl[1]");
  }
  MPI_Comm_free(&comm);
  return s;
}
}    // namespace

TEST(Reproducible, FluidOnAnyRankCount)
{
  ASSERT_EQ(nprocs, 4) << "run this test under mpirun -np 4";
  double pref = 0.0;
  const State ref = fluid_variant(1, false, &pref);
  if (me == 0) {
    ASSERT_TRUE(ref.valid);
    EXPECT_GT(ref.broken.size(), 700u);    // (the notch: 325 bonds, 650 ends; it grew)
  }
  for (int n : {2, 3, 4}) {
    double p = 0.0;
    const State s = fluid_variant(n, false, &p);
    if (me != 0) continue;
    const Diff d = compare(ref, s);
    EXPECT_EQ(d.atoms, 0) << n << " ranks: largest position difference " << d.dx;
    EXPECT_EQ(s.broken, ref.broken) << n << " ranks";
    EXPECT_EQ(p, pref) << n << " ranks";
  }
  double p = 0.0;
  const State r = fluid_variant(3, true, &p);
  if (me == 0) {
    const Diff d = compare(ref, r);
    EXPECT_EQ(d.atoms, 0) << "restart on 3 ranks: largest position difference " << d.dx;
    EXPECT_EQ(r.broken, ref.broken) << "restart on 3 ranks";
    EXPECT_EQ(p, pref) << "restart on 3 ranks";
  }
}

// Serial against 2 MPI ranks, in one program started by mpirun -np 2: the
// same cracking run on both ranks and on rank 0 alone must give the same set
// of broken bonds and positions that agree to round-off; the two ends of
// every bond must hold it in the same state; newton on and off agree.

#include "lammps_test_env.h"

#include "atom.h"
#include "exceptions.h"
#include "fix_peri_shale_bonds.h"
#include "modify.h"

#include "gtest/gtest.h"

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

using namespace PeriShaleTest;
using LAMMPS_NS::tagint;

namespace {
constexpr double DX = 5.0e-4;
const int &me = mpi_me, &nprocs = mpi_nprocs;

// Atom IDs from create_atoms depend on the decomposition, so particles are
// named by their lattice indices (reference position / dx) instead.
using Site = std::pair<long, long>;
struct State {
  std::map<Site, std::array<double, 3>> x;
  std::set<std::pair<Site, Site>> broken;
  long nintact_ends = 0;
  // particles whose bond summary (kept by the kernel) differs from a recount
  long summary_mismatches = 0;
  // damage summed over all particles (from the summary), and the bonds
  // counted broken by compute peri/shale/bonds
  double damage_sum = 0.0, broken_compute = 0.0;
};

// gather positions and bond states of all ranks of `comm` to its rank 0
State gather(Lammps &l, MPI_Comm comm)
{
  auto *atom = l.lmp->atom;
  auto *fix = dynamic_cast<LAMMPS_NS::FixPeriShaleBonds *>(
      l.lmp->modify->get_fix_by_id(LAMMPS_NS::FixPeriShaleBonds::ID));
  std::vector<double> xs;
  std::vector<long> bonds;
  long nintact = 0;
  const long mismatches = check_bond_summary(l.lmp).mismatches;
  double damage = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    damage += fix->damage(i, false);
    xs.insert(xs.end(),
              {(double) atom->tag[i], atom->x[i][0], atom->x[i][1], atom->x[i][2], atom->x0[i][0],
               atom->x0[i][1]});
    for (int k = 0; k < fix->npartner_of()[i]; k++) {
      const tagint t = fix->partner_tag(i, k);
      if (t < 0)
        bonds.insert(bonds.end(), {(long) atom->tag[i], (long) -t});
      else
        nintact++;
    }
  }
  auto allx = gather_to_root(xs, MPI_DOUBLE, comm);
  auto allb = gather_to_root(bonds, MPI_LONG, comm);
  long sum = 0, allmismatches = 0;
  double alldamage = 0.0;
  MPI_Reduce(&nintact, &sum, 1, MPI_LONG, MPI_SUM, 0, comm);
  MPI_Reduce(&mismatches, &allmismatches, 1, MPI_LONG, MPI_SUM, 0, comm);
  MPI_Reduce(&damage, &alldamage, 1, MPI_DOUBLE, MPI_SUM, 0, comm);
  State s;
  s.summary_mismatches = allmismatches;
  s.damage_sum = alldamage;
  s.broken_compute = l.eval("c_nb[2]");
  std::map<tagint, Site> site;
  for (std::size_t k = 0; k < allx.size(); k += 6) {
    const Site here{std::lround(allx[k + 4] / DX), std::lround(allx[k + 5] / DX)};
    site[(tagint) allx[k]] = here;
    s.x[here] = {allx[k + 1], allx[k + 2], allx[k + 3]};
  }
  for (std::size_t k = 0; k < allb.size(); k += 2)
    s.broken.insert({site.at(allb[k]), site.at(allb[k + 1])});
  s.nintact_ends = sum;
  return s;
}

State run_plate(MPI_Comm comm, const std::string &newton)
{
  Lammps l(comm);
  l.cmd("newton " + newton);
  l.cmds(opening_plate(40, 16, 7.0));
  l.cmds({"compute nb all peri/shale/bonds", "thermo_style custom step c_nb[2]", "thermo 100",
          "run 1000"});
  return gather(l, comm);
}

double max_position_difference(const State &a, const State &b)
{
  double m = 0.0;
  for (const auto &kv : a.x)
    for (int d = 0; d < 3; d++) m = worst_of(m, std::fabs(kv.second[d] - b.x.at(kv.first)[d]));
  return m;
}

double max_crack_x(const State &s)
{
  double m = 0.0;
  for (const auto &b : s.broken) m = std::max(m, s.x.at(b.first)[0]);
  return m;
}
}    // namespace

TEST(Mpi, SerialAgainstTwoRanks)
{
  ASSERT_EQ(nprocs, 2) << "run this test under mpirun -np 2";
  const State par_on = run_plate(MPI_COMM_WORLD, "on");
  const State par_off = run_plate(MPI_COMM_WORLD, "off");
  if (me != 0) return;
  const State ser = run_plate(MPI_COMM_SELF, "on");

  // 41 x 17 lattice points (shrink-wrapped box includes both edges)
  ASSERT_EQ(ser.x.size(), 697u);
  ASSERT_EQ(par_on.x.size(), 697u);
  ASSERT_EQ(par_off.x.size(), 697u);
  // the crack crossed the boundary between the two ranks' subdomains (x = 10 mm)
  EXPECT_GT(max_crack_x(ser), 0.0105) << max_crack_x(ser);
  EXPECT_GT(ser.broken.size(), 200u);

  // identical bond states
  EXPECT_EQ(ser.broken, par_on.broken);
  EXPECT_EQ(ser.broken, par_off.broken);
  EXPECT_EQ(ser.nintact_ends, par_on.nintact_ends);
  // both ends of every broken bond agree (each bond is stored at both ends)
  for (const auto *s : {&ser, &par_on, &par_off})
    for (const auto &b : s->broken) EXPECT_TRUE(s->broken.count({b.second, b.first}));
  // the per-particle bond summary the kernel keeps (for damage and the bond
  // counts) equals a recount on every rank, also for bonds to ghosts
  for (const auto *s : {&ser, &par_on, &par_off}) {
    EXPECT_EQ(s->summary_mismatches, 0);
    EXPECT_DOUBLE_EQ(s->broken_compute, 0.5 * s->broken.size());
    // damage: the same bonds, so the same sum up to the decremented volumes' ulps
    EXPECT_NEAR(s->damage_sum, ser.damage_sum, 1e-12 * ser.damage_sum);
  }
  EXPECT_GT(ser.damage_sum, 10.0);

  // positions: every particle sums its bonds in the same canonical order on
  // any number of ranks, so they are bitwise the same
  EXPECT_EQ(max_position_difference(ser, par_on), 0.0);
  EXPECT_EQ(max_position_difference(ser, par_off), 0.0);
  // newton on/off: the kernel is the same, and so are the results
  EXPECT_EQ(max_position_difference(par_on, par_off), 0.0);
}

namespace {
// the lines after "ITEM: ATOMS" of a dump file (the box bounds of a
// shrink-wrapped box follow LAMMPS's last re-neighboring, not the physics)
std::vector<std::string> dump_atoms(const std::string &file)
{
  std::ifstream in(file);
  std::vector<std::string> lines;
  std::string line;
  bool atoms = false;
  while (std::getline(in, line)) {
    if (atoms) lines.push_back(line);
    if (line.rfind("ITEM: ATOMS", 0) == 0) atoms = true;
  }
  return lines;
}
}    // namespace

// A per-atom compute that reads bond partners (peri/shale/strain/atom),
// written by write_dump between runs after LAMMPS commands that move atoms
// between ranks: balance leaves no ghosts (LAMMPS rebuilds them only at the
// next set-up), so the partners on the other rank cannot be known and the
// compute stops with a message (it used to write zeros and wrong strains for
// the particles whose partners had moved: 291 of 800 in a 2-rank deck);
// so does displace_atoms, even a rigid shift that moves no particle to the
// other rank (it used to write strains from the ghosts' old positions);
// write_restart rebuilds the ghosts, and the compute's values must then be
// those after 'run 0', bit for bit.
TEST(Mpi, StrainBetweenRunsAfterAtomsMoved)
{
  ASSERT_EQ(nprocs, 2) << "run this test under mpirun -np 2";
  const std::string a = scratch_dir() + "/moved_a.dump", b = scratch_dir() + "/moved_b.dump";
  const std::string file = scratch_dir() + "/moved.restart";
  const std::string dump =
      " id c_str[1] c_str[2] c_str[4] c_str[13] modify sort id format float %.17g";
  Lammps l(MPI_COMM_WORLD);
  l.cmds(opening_plate(40, 16, 7.0));
  l.cmds({"compute str all peri/shale/strain/atom", "run 300", "balance 1.0 x 0.3"});
  auto expect_stop = [&](const std::string &after) {
    std::string msg;
    try {
      l.cmd("write_dump all custom " + a + dump);
    } catch (LAMMPS_NS::LAMMPSException &e) {
      msg = e.what();
    }
    EXPECT_NE(msg.find("strain/atom"), std::string::npos) << after << ": " << msg;
    EXPECT_NE(msg.find("run 0"), std::string::npos) << after << ": " << msg;
    if (!msg.empty()) l.cmd("undump WRITE_DUMP");    // (write_dump leaves it behind)
  };
  expect_stop("balance");
  // a rigid shift along the cut moves no particle to the other rank, but
  // LAMMPS clears the ghosts, and their old positions were read (118 of 800
  // wrong strains in a 2-rank deck for a shift across the cut)
  l.cmds({"run 0", "displace_atoms all move 0 1e-5 0 units box"});
  expect_stop("displace_atoms");
  l.cmds({"write_restart " + file, "write_dump all custom " + a + dump, "run 0",
          "write_dump all custom " + b + dump});
  if (me != 0) return;
  const auto before = dump_atoms(a), after = dump_atoms(b);
  ASSERT_EQ(before.size(), 697u);
  EXPECT_EQ(before, after);
  // (the strains are not trivial: the plate is cracking)
  long nonzero = 0;
  for (const auto &line : after)
    if (line.find(" 0 0 0 0") == std::string::npos) nonzero++;
  EXPECT_GT(nonzero, 600);
}

// A state-based material from the material file (glass_nu: nu on its line)
// on 2 ranks: rank 0 reads the file and sends every rank the material with
// its Poisson ratio (it once sent no nu: rank 1 took the bond-based path
// and the first force call waited forever); the run's pe then equals the
// serial run's to round-off (the same bits of every force, the sum's order
// aside)
TEST(Mpi, StateBasedMaterialFromTheFile)
{
  ASSERT_EQ(nprocs, 2) << "run this test under mpirun -np 2";
  auto pe = [](MPI_Comm comm) {
    Lammps l(comm);
    l.cmds(plate_2d(20, 12, DX, 3.0 * DX, "s s p", 1, ""));
    l.cmds({"pair_coeff * * " + potential_file() + " glass_nu", "set group all density 2440",
            "displace_atoms all ramp x 0.0 2.0e-6 x 0.0 0.01 units box", "run 0"});
    return l.eval("pe");
  };
  const double two = pe(MPI_COMM_WORLD);
  if (me != 0) return;
  const double one = pe(MPI_COMM_SELF);
  EXPECT_GT(one, 0.0);
  EXPECT_NEAR(two, one, 1e-12 * one);
}

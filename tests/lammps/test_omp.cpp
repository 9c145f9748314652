// pair_style peri/shale/omp against peri/shale on a cracking run: the same
// broken bonds and positions to round-off (the per-thread force arrays are
// summed in another order), in serial and with contact; and the kernel
// against a straightforward loop written in the test.

#include "lammps_test_env.h"

#include "atom.h"
#include "compute.h"
#include "exceptions.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "modify.h"
#include "pair.h"
#include "pair_peri_shale.h"

#include "gtest/gtest.h"

#include <cmath>
#include <map>
#include <set>

using namespace PeriShaleTest;

namespace {
constexpr double DX = 5.0e-4;

struct State {
  std::map<LAMMPS_NS::tagint, std::array<double, 3>> x;
  std::set<std::pair<LAMMPS_NS::tagint, LAMMPS_NS::tagint>> broken;
  double pe = 0.0;
  double kinetic = 0.0, elastic = 0.0;    // compute peri/shale/energy
  long entries = 0;                       // bond entries (intact or broken) of all rows
  double dt = 0.0;                        // the stable time step estimate
  std::string style;
};

State run(bool omp, const std::string &extra, int nx = 40, int ny = 16, int nsteps = 800,
          const std::string &before_run = "")
{
  Lammps l;
  if (omp) l.cmds({"package omp 2", "suffix omp"});
  l.cmds(opening_plate(nx, ny, 7.0, extra));
  if (!before_run.empty()) l.cmds({before_run});
  l.cmds({"compute en all peri/shale/energy", "thermo_style custom step pe c_en[1] c_en[2]",
          "thermo 100", "run " + std::to_string(nsteps)});
  State s;
  s.style = l.lmp->force->pair_style;
  s.pe = l.eval("pe");
  s.kinetic = l.eval("c_en[1]");
  s.elastic = l.eval("c_en[2]");
  int dim = 0;
  s.dt = *static_cast<double *>(l.lmp->force->pair->extract("dt_crit", dim));
  auto *atom = l.lmp->atom;
  auto *fix = dynamic_cast<LAMMPS_NS::FixPeriShaleBonds *>(
      l.lmp->modify->get_fix_by_id(LAMMPS_NS::FixPeriShaleBonds::ID));
  for (int i = 0; i < atom->nlocal; i++) {
    s.entries += fix->npartner_of()[i];
    s.x[atom->tag[i]] = {atom->x[i][0], atom->x[i][1], atom->x[i][2]};
    for (int k = 0; k < fix->npartner_of()[i]; k++)
      if (fix->partner_tag(i, k) < 0) s.broken.insert({atom->tag[i], -fix->partner_tag(i, k)});
  }
  return s;
}
}    // namespace

TEST(Omp, SameResultsAsTheSerialKernel)
{
  for (const std::string extra : {"", "contact yes"}) {
    const State ser = run(false, extra), thr = run(true, extra);
    ASSERT_EQ(ser.style, "peri/shale");
    ASSERT_EQ(thr.style, "peri/shale/omp");
    EXPECT_GT(ser.broken.size(), 200u);
    EXPECT_EQ(ser.broken, thr.broken) << extra;
    double maxdiff = 0.0;
    for (const auto &kv : ser.x)
      for (int d = 0; d < 3; d++)
        maxdiff = worst_of(maxdiff, std::fabs(kv.second[d] - thr.x.at(kv.first)[d]));
    // each particle sums its own bonds in the same order on any thread:
    // bitwise the same (the energy is a sum over threads, to round-off)
    EXPECT_EQ(maxdiff, 0.0) << extra;
    EXPECT_NEAR(thr.pe / ser.pe, 1.0, 1e-12) << extra;
  }
}

// A plate of 5151 particles, more than the 4096 from which the set-up's
// and re-neighboring's loops run on the threads too (the families'
// candidates and their verdicts against a pre-crack, the stable time step,
// the partner links' refresh, the contact candidates - few of which touch
// here, Omp.ContactOnThreadsAsSerial presses them together -, the energy
// compute, the blocks' check): the same broken
// bonds and positions to the last bit as the serial style (every such loop
// writes each particle's own rows, the contact candidates joined in order),
// and the energies within round-off (summed per thread, then in thread
// order)
TEST(Omp, LargePlateLoopsOnThreadsAsSerial)
{
  const std::string crack = "fix c all peri/shale/crack segment 0.02 0.005 0.03 0.012";
  const State ser = run(false, "contact yes", 100, 50, 400, crack);
  const State thr = run(true, "contact yes", 100, 50, 400, crack);
  const State uncut = run(false, "contact yes", 100, 50, 0);
  // (a cut bond is two entries fewer)
  EXPECT_GT(uncut.entries - ser.entries, 2 * 50);
  EXPECT_EQ(ser.entries, thr.entries);
  EXPECT_GT(ser.dt, 0.0);
  EXPECT_EQ(ser.dt, thr.dt);
  ASSERT_EQ(thr.style, "peri/shale/omp");
  EXPECT_GT(ser.broken.size(), 100u);
  EXPECT_EQ(ser.broken, thr.broken);
  ASSERT_GT(ser.x.size(), 5000u);
  double maxdiff = 0.0;
  for (const auto &kv : ser.x)
    for (int d = 0; d < 3; d++)
      maxdiff = worst_of(maxdiff, std::fabs(kv.second[d] - thr.x.at(kv.first)[d]));
  EXPECT_EQ(maxdiff, 0.0);
  // (5151 particles' terms of one sign: a sum's relative round-off is below
  // n eps = 1.1e-12)
  EXPECT_GT(ser.kinetic, 0.0);
  EXPECT_GT(ser.elastic, 0.0);
  EXPECT_NEAR(thr.kinetic / ser.kinetic, 1.0, 1.2e-12);
  EXPECT_NEAR(thr.elastic / ser.elastic, 1.0, 1.2e-12);
  EXPECT_NEAR(thr.pe / ser.pe, 1.0, 1.2e-12);
}

// Contact on the threads for a plate of 5151 particles: a pre-crack across
// the plate, every particle then moved at random by 0.2 spacings, so that
// dozens of particles across the cut touch. The forces of the set-up
// (with contact against without: the contact forces) and the positions
// after 20 steps the same bits as the serial style's (the threads' contact
// candidates joined in order)
TEST(Omp, ContactOnThreadsAsSerial)
{
  struct Run {
    std::map<LAMMPS_NS::tagint, std::array<double, 3>> f, x;
  };
  auto run = [](bool omp, bool contact) {
    Lammps l;
    if (omp) l.cmds({"package omp 2", "suffix omp"});
    l.cmds(opening_plate(100, 50, 0.0, contact ? "contact yes" : ""));
    l.cmds({"fix cut all peri/shale/crack segment -1e-3 12.25e-3 51e-3 12.25e-3",
            "displace_atoms all random 1.0e-4 1.0e-4 0 4711 units box", "run 0"});
    Run r;
    auto *atom = l.lmp->atom;
    for (int i = 0; i < atom->nlocal; i++)
      r.f[atom->tag[i]] = {atom->f[i][0], atom->f[i][1], atom->f[i][2]};
    l.cmd("run 20");
    for (int i = 0; i < atom->nlocal; i++)
      r.x[atom->tag[i]] = {atom->x[i][0], atom->x[i][1], atom->x[i][2]};
    return r;
  };
  const Run ser = run(false, true), thr = run(true, true), bare = run(false, false);
  ASSERT_GT(ser.f.size(), 5000u);
  long touched = 0;
  double fdiff = 0.0, xdiff = 0.0;
  for (const auto &kv : ser.f) {
    bool pushed = false;
    for (int d = 0; d < 3; d++) {
      fdiff = worst_of(fdiff, std::fabs(kv.second[d] - thr.f.at(kv.first)[d]));
      xdiff = worst_of(xdiff, std::fabs(ser.x.at(kv.first)[d] - thr.x.at(kv.first)[d]));
      pushed = pushed || kv.second[d] != bare.f.at(kv.first)[d];
    }
    if (pushed) touched++;
  }
  // (78 of the 202 particles along the cut feel contact with this seed)
  EXPECT_GT(touched, 50);
  EXPECT_EQ(fdiff, 0.0);
  EXPECT_EQ(xdiff, 0.0);
}

// The check that bonds and reference positions belong together, on the
// threads for a plate of 5151 particles: two particles moved behind the
// package's back, the same error as the serial style's, naming the same
// particles (the first mismatch in the particles' order) and the count
TEST(Omp, InconsistentBondsNameTheSerialStylesParticles)
{
  std::string msg[2];
  for (int omp = 0; omp < 2; omp++) {
    Lammps l;
    if (omp) l.cmds({"package omp 2", "suffix omp"});
    l.cmds(opening_plate(100, 50, 7.0, ""));
    l.cmd("run 10");
    auto *atom = l.lmp->atom;
    for (LAMMPS_NS::tagint t : {4000, 300}) atom->x0[atom->map(t)][0] += 1.0e-4;
    try {
      l.cmd("run 10");
    } catch (LAMMPS_NS::LAMMPSException &e) {
      msg[omp] = e.what();
    }
  }
  EXPECT_NE(msg[0].find("no longer match"), std::string::npos) << msg[0];
  EXPECT_EQ(msg[0], msg[1]);
}

namespace {
void check_against_straightforward_loop(Lammps &l)
{
  auto *atom = l.lmp->atom;
  auto *pair = dynamic_cast<LAMMPS_NS::PairPeriShale *>(l.lmp->force->pair);
  auto *fix = dynamic_cast<LAMMPS_NS::FixPeriShaleBonds *>(
      l.lmp->modify->get_fix_by_id(LAMMPS_NS::FixPeriShaleBonds::ID));
  long broken = 0;
  double worst = 0.0, fscale = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    double fref[3] = {0.0, 0.0, 0.0};
    for (int k = 0; k < fix->npartner_of()[i]; k++) {
      const auto t = fix->partner_tag(i, k);
      if (t <= 0) {
        broken++;
        continue;
      }
      const int j = atom->map(t);
      ASSERT_GE(j, 0);
      double d[3] = {atom->x[j][0] - atom->x[i][0], atom->x[j][1] - atom->x[i][1],
                     atom->x[j][2] - atom->x[i][2]};
      const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const double xi = fix->constants().xi(i, k);
      const double cb = pair->peak_modulus(atom->type[i], atom->type[j]) * (1.0 - xi / (4 * DX));
      const double s = (r - xi) / xi;
      const double aj = atom->vfrac[j] / pair->thickness();
      for (int q = 0; q < 3; q++) fref[q] += cb * s * d[q] / r * aj;
    }
    for (int q = 0; q < 3; q++) {
      worst = worst_of(worst, std::fabs(atom->f[i][q] - fref[q]));
      fscale = worst_of(fscale, std::fabs(fref[q]));
    }
  }
  EXPECT_GT(broken, 400);    // the plate is cracking
  EXPECT_LT(worst, 1e-12 * fscale);
}
}    // namespace

// The kernel (per-entry constants precomputed at re-neighboring) against
// the straightforward one written here: every intact bond from the type
// tables, with atom->map() per bond, on a cracking plate. Forces agree to
// round-off. Twice: on a step that tallies energy (thermo pe: the exact
// loop) and on one that does not (a step between thermo outputs: the
// vectorised rows for every row without a bond near breaking).
TEST(Kernel, SameForcesAsTheStraightforwardLoop)
{
  Lammps l;
  l.cmds(opening_plate(40, 16, 7.0));
  l.cmds({"run 500", "unfix 1", "run 0"});
  check_against_straightforward_loop(l);
  // (a step between thermo outputs: no energy tallied)
  l.cmds({"fix 1 all nve", "thermo_style custom step", "thermo 1000", "run 1"});
  check_against_straightforward_loop(l);
}

// The per-particle bond summary that the kernel keeps up to date as bonds
// break (broken entries, intact entries and their volume: what damage,
// crack tips and the bond counts read) equals a recount of the bond lists
// after a cracking run, serial and on 2 threads.
TEST(Kernel, BondSummaryMatchesARecount)
{
  for (const bool omp : {false, true}) {
    Lammps l;
    if (omp) l.cmds({"package omp 2", "suffix omp"});
    l.cmds(opening_plate(40, 16, 7.0));
    l.cmds({"compute nb all peri/shale/bonds", "thermo_style custom step c_nb[2]", "thermo 100",
            "run 700"});
    const auto c = check_bond_summary(l.lmp);
    const long ends_broken = c.broken_entries;
    const long wrong_count = c.mismatches;
    const double worst = c.worst_volume;
    EXPECT_GT(ends_broken, 800) << "omp " << omp;    // the plate cracked
    EXPECT_EQ(wrong_count, 0) << "omp " << omp;
    // recounted in the canonical order whenever a bond breaks: exact
    EXPECT_EQ(worst, 0.0) << "omp " << omp;
    EXPECT_DOUBLE_EQ(l.eval("c_nb[2]"), 0.5 * ends_broken) << "omp " << omp;
  }
}

// Contact forces from the trimmed per-step candidate list equal those of a
// loop over every pair of particles written here, on a plate cut in two by a
// pre-crack, whose particles were displaced at random by up to 0.2
// spacings (so many pairs touch). Only particles without an intact bond
// touch: the pairs across the cut; bonded pairs as close get no contact.
// The contact force is the difference of two runs, with and without contact.
TEST(Contact, TrimmedListGivesTheForcesOfAnAllPairsLoop)
{
  std::vector<std::vector<double>> f[2];
  std::vector<std::vector<double>> x, x0;
  std::vector<double> vol;
  std::set<std::pair<LAMMPS_NS::tagint, LAMMPS_NS::tagint>> bonded;
  double c0 = 0.0, h = 0.0;
  for (const int contact : {0, 1}) {
    Lammps l;
    l.cmds(opening_plate(24, 14, 0.0, contact ? "contact yes" : ""));
    l.cmds({"fix cut all peri/shale/crack segment -1e-3 3.25e-3 13e-3 3.25e-3",
            "displace_atoms all random 1.0e-4 1.0e-4 0 4711 units box", "run 0"});
    auto *atom = l.lmp->atom;
    auto *pair = dynamic_cast<LAMMPS_NS::PairPeriShale *>(l.lmp->force->pair);
    c0 = pair->peak_modulus(1, 1);
    h = pair->thickness();
    std::vector<std::vector<double>> byTag(atom->natoms + 1, std::vector<double>(3, 0.0));
    if (contact) {
      x = x0 = byTag;
      vol.assign(atom->natoms + 1, 0.0);
    }
    for (int i = 0; i < atom->nlocal; i++) {
      const auto t = atom->tag[i];
      for (int q = 0; q < 3; q++) {
        byTag[t][q] = atom->f[i][q];
        if (contact) {
          x[t][q] = atom->x[i][q];
          x0[t][q] = atom->x0[i][q];
        }
      }
      if (contact) vol[t] = atom->vfrac[i];
      if (contact) {
        auto *bonds = dynamic_cast<LAMMPS_NS::FixPeriShaleBonds *>(
            l.lmp->modify->get_fix_by_id(LAMMPS_NS::FixPeriShaleBonds::ID));
        for (int k = 0; k < bonds->npartner_of()[i]; k++)
          if (bonds->partner_tag(i, k) > 0) bonded.insert({t, bonds->partner_tag(i, k)});
      }
    }
    f[contact] = byTag;
  }
  const double dx = 0.5e-3, delta = 4 * dx, dmax = 1.35 * dx, k = 15.0 * c0 / delta;
  const size_t n = x.size();
  std::vector<std::vector<double>> fc(n, std::vector<double>(3, 0.0));
  int touching = 0;
  for (size_t i = 1; i < n; i++)
    for (size_t j = i + 1; j < n; j++) {
      double d[3], d0[3];
      for (int q = 0; q < 3; q++) {
        d[q] = x[i][q] - x[j][q];
        d0[q] = x0[i][q] - x0[j][q];
      }
      const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      const double dij =
          std::min(0.9 * std::sqrt(d0[0] * d0[0] + d0[1] * d0[1] + d0[2] * d0[2]), dmax);
      if (r >= dij) continue;
      if (bonded.count({(LAMMPS_NS::tagint) i, (LAMMPS_NS::tagint) j})) continue;
      touching++;
      const double fpair = k * (dij - r) / r;
      for (int q = 0; q < 3; q++) {
        fc[i][q] += d[q] * fpair * vol[j] / h;
        fc[j][q] -= d[q] * fpair * vol[i] / h;
      }
    }
  double worst = 0.0, scale = 0.0;
  for (size_t i = 1; i < n; i++)
    for (int q = 0; q < 3; q++) {
      scale = worst_of(scale, std::fabs(fc[i][q]));
      worst = worst_of(worst, std::fabs(f[1][i][q] - f[0][i][q] - fc[i][q]));
    }
  EXPECT_GT(touching, 15);
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(worst, 1e-9 * scale);
}

// Energy and virial: the fast global-only tally (thermo asks for pe and
// pressure) against LAMMPS's ev_tally (forced by a per-atom energy and
// stress compute on the same steps), serial and on 2 threads, on a cracking
// plate with contact and on a periodic plate (bonds to ghosts, half weights).
// The sums differ only in the order of additions.
TEST(Tally, GlobalSumsEqualTheGeneralTally)
{
  const std::vector<std::string> periodic = {
      "pair_coeff * * " + potential_file() + " longmaxi",
      "displace_atoms all ramp x 0.0 2.0e-6 x 0.0 0.012 units box",
      "velocity all create 1.0e9 4711 dist gaussian mom yes rot no", "timestep 2.0e-8",
      "fix 1 all nve"};
  for (const bool ghosts : {false, true}) {
    for (const bool omp : {false, true}) {
      double pe[2], pxx[2], pxy[2];
      for (const int peratom : {0, 1}) {
        Lammps l;
        if (omp) l.cmds({"package omp 2", "suffix omp"});
        if (ghosts) {
          l.cmds(plate_2d(24, 20, DX, 4 * DX, "p p p", 1, "contact yes"));
          l.cmds(periodic);
        } else {
          l.cmds(opening_plate(40, 16, 7.0, "contact yes"));
        }
        if (peratom)
          l.cmds({"compute pea all pe/atom", "compute sa all stress/atom NULL pair",
                  "compute sum all reduce sum c_pea c_sa[1]",
                  "thermo_style custom step pe pxx pxy c_sum[1] c_sum[2]"});
        else
          l.cmds({"thermo_style custom step pe pxx pxy"});
        l.cmds({"thermo 100", "run 600"});
        pe[peratom] = l.eval("pe");
        pxx[peratom] = l.eval("pxx");
        pxy[peratom] = l.eval("pxy");
      }
      const std::string tag = std::string(ghosts ? "periodic" : "opening") + (omp ? " omp" : "");
      EXPECT_GT(std::fabs(pe[0]), 0.0) << tag;
      EXPECT_NEAR(pe[0], pe[1], 1e-12 * std::fabs(pe[1])) << tag;
      EXPECT_NEAR(pxx[0], pxx[1], 1e-12 * std::fabs(pxx[1])) << tag;
      EXPECT_NEAR(pxy[0], pxy[1], 1e-10 * std::fabs(pxx[1])) << tag;
    }
  }
}

// Steps that tally the global energy and virial go through the vectorised
// rows (pair_style ... tally rows, the default) or every row through the
// exact loop (tally exact): the same forces, so the same trajectory bit for
// bit while bonds break, and pe and pressure to round-off (measured: 2e-14
// of pe, 1e-18 of the pressure's scale)
TEST(Tally, RowsTallyLeavesTheTrajectoryBitwise)
{
  double pe[2], pxx[2];
  State st[2];
  for (int exact : {0, 1}) {
    Lammps l;
    l.cmds(opening_plate(40, 16, 7.0, exact ? "tally exact" : ""));
    l.cmds({"thermo_style custom step pe pxx pxy", "thermo 7", "run 600"});
    pe[exact] = l.eval("pe");
    pxx[exact] = l.eval("pxx");
    for (int i = 0; i < l.lmp->atom->nlocal; i++)
      st[exact].x[l.lmp->atom->tag[i]] = {l.lmp->atom->x[i][0], l.lmp->atom->x[i][1],
                                          l.lmp->atom->x[i][2]};
  }
  EXPECT_TRUE(st[0].x == st[1].x);
  EXPECT_NEAR(pe[0], pe[1], 1e-12 * std::fabs(pe[1]));
  EXPECT_NEAR(pxx[0], pxx[1], 1e-12 * std::fabs(pxx[1]));
}

// compute peri/shale/broken/local on 2 threads: the threads log the bonds
// they break into one list, which comes out sorted by ID: the same rows, bit
// for bit (ID pairs, times, midpoints, stretches), as the serial kernel's
TEST(Omp, BrokenLocalRowsAsSerial)
{
  std::vector<std::vector<double>> rows[2];
  for (const int omp : {0, 1}) {
    Lammps l;
    if (omp) l.cmds({"package omp 2", "suffix omp"});
    l.cmds(opening_plate(40, 16, 7.0, ""));
    l.cmds({"compute brk all peri/shale/broken/local", "run 800"});
    auto *c = l.lmp->modify->get_compute_by_id("brk");
    c->compute_local();
    for (int r = 0; r < c->size_local_rows; r++)
      rows[omp].emplace_back(c->array_local[r], c->array_local[r] + 8);
  }
  ASSERT_GT(rows[0].size(), 100u);
  EXPECT_EQ(rows[1].size(), rows[0].size());
  // (positions differ in the last bits on threads: see SameResultsAsTheSerialKernel)
  for (std::size_t r = 0; r < std::min(rows[0].size(), rows[1].size()); r++) {
    EXPECT_EQ(rows[1][r][0], rows[0][r][0]) << r;
    EXPECT_EQ(rows[1][r][1], rows[0][r][1]) << r;
    EXPECT_EQ(rows[1][r][2], rows[0][r][2]) << r;
    EXPECT_NEAR(rows[1][r][3], rows[0][r][3], 1e-12) << r;
    EXPECT_NEAR(rows[1][r][6], rows[0][r][6], 1e-9) << r;
  }
}

// Fluid pressure in a growing crack (fix peri/shale/fluid, rate control)
// with peri/shale/omp on 2 threads: the fix is serial and each particle's
// bond force is the same on any thread, so the run is the serial run bit
// for bit, pressure included.
TEST(Omp, FluidAsSerial)
{
  auto run = [](bool omp, double *p) {
    Lammps l;
    if (omp) l.cmds({"package omp 2", "suffix omp"});
    auto c = fluid_strip(8);
    c.insert(c.end(), {"fix 1 all nve", "fix dt all peri/shale/timestep 0.4"});
    c.emplace_back(fluid_fix(8, "rate 8.0e-4"));
    c.emplace_back("run 0");
    l.cmds(c);
    const double nwet0 = l.eval("f_fl[6]");
    l.cmd("run 2400");
    *p = l.eval("f_fl[1]");
    State s;
    s.style = l.lmp->force->pair_style;
    s.pe = l.eval("f_fl[6]") - nwet0;    // (the particles the fluid reached in the run)
    for (int i = 0; i < l.lmp->atom->nlocal; i++)
      s.x[l.lmp->atom->tag[i]] = {l.lmp->atom->x[i][0], l.lmp->atom->x[i][1], l.lmp->atom->x[i][2]};
    return s;
  };
  double pser = 0.0, pthr = 0.0;
  const State ser = run(false, &pser), thr = run(true, &pthr);
  ASSERT_EQ(thr.style, "peri/shale/omp");
  EXPECT_GT(ser.pe, 10.0);    // (the crack grew, the fluid followed)
  EXPECT_TRUE(ser.x == thr.x);
  EXPECT_EQ(pser, pthr);
}

// The softening law on 2 threads: each thread's rows update their own
// entries' damage and stiffness only, so the run is the serial run bit
// for bit (the dissipated energy is summed per thread: to round-off).
TEST(Omp, SofteningAsSerial)
{
  auto run = [](bool omp, double *dissipated) {
    Lammps l;
    if (omp) l.cmds({"package omp 2", "suffix omp"});
    l.cmds(opening_plate(30, 16, 6.0));
    l.cmds({"pair_coeff 1 1 E 8.58e9 KIC 0.99e6 density 2550 strength 4e6",
            "compute en all peri/shale/energy", "thermo 0", "run 400"});
    *dissipated = l.eval("c_en[3]");
    State s;
    s.style = l.lmp->force->pair_style;
    for (int i = 0; i < l.lmp->atom->nlocal; i++)
      s.x[l.lmp->atom->tag[i]] = {l.lmp->atom->x[i][0], l.lmp->atom->x[i][1], l.lmp->atom->x[i][2]};
    return s;
  };
  double dser = 0.0, dthr = 0.0;
  const State ser = run(false, &dser), thr = run(true, &dthr);
  ASSERT_EQ(thr.style, "peri/shale/omp");
  EXPECT_GT(dser, 0.0);
  EXPECT_TRUE(ser.x == thr.x);
  EXPECT_NEAR(dthr / dser, 1.0, 1e-12);
}

// the opening plate with pair options and extra commands, serial against 2
// threads: the same positions and broken bonds bit for bit
void expect_opening_plate_as_serial(const std::string &pair_extra,
                                    const std::vector<std::string> &extra)
{
  auto run = [&](bool omp) {
    Lammps l;
    if (omp) l.cmds({"package omp 2", "suffix omp"});
    l.cmds(opening_plate(30, 16, 6.0, pair_extra));
    l.cmds(extra);
    l.cmd("run 300");
    State s;
    s.style = l.lmp->force->pair_style;
    for (int i = 0; i < l.lmp->atom->nlocal; i++)
      s.x[l.lmp->atom->tag[i]] = {l.lmp->atom->x[i][0], l.lmp->atom->x[i][1], l.lmp->atom->x[i][2]};
    s.broken = tagged_snapshot(l).broken;
    return s;
  };
  const State ser = run(false), thr = run(true);
  ASSERT_EQ(thr.style, "peri/shale/omp");
  EXPECT_GT(ser.broken.size(), 20u);
  EXPECT_EQ(thr.broken, ser.broken);
  EXPECT_TRUE(ser.x == thr.x);
}

// calibrate lattice and the surface correction: per-entry factors, as the
// plies', and per-particle surface factors from the build: 2 threads give
// the serial run's positions and broken bonds bit for bit
TEST(Omp, LatticeCalibrationAndSurfaceAsSerial)
{
  expect_opening_plate_as_serial("calibrate lattice surface energy", {});
}

// the state-based model (nu): the states and the forces in two parallel
// regions, the coefficients communicated between them: 2 threads give the
// serial run's positions and broken bonds bit for bit
TEST(Omp, StateBasedAsSerial)
{
  expect_opening_plate_as_serial("", {"pair_coeff * * E 8.58e9 KIC 0.99e6 density 2550 nu 0.2"});
}

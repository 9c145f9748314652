// Loads, pre-existing cracks, the stable time step and contact, driven
// through the LAMMPS library interface.

#include "lammps_test_env.h"

#include "atom.h"
#include "compute.h"
#include "exceptions.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "modify.h"
#include "pair_peri_shale.h"
#include "peri_shale_physics.h"
#include "update.h"

#include "gtest/gtest.h"

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

using namespace PeriShaleTest;

namespace {
constexpr double PI = 3.14159265358979323846;
constexpr double DX = 5.0e-4;
constexpr double DELTA = 2.0e-3;
constexpr double E_LM = 8.58e9;
constexpr double RHO = 2550.0;

std::vector<std::string> plate(int nx, int ny, const std::string &boundary = "s s p",
                               const std::string &extra = "")
{
  auto c = plate_2d(nx, ny, DX, DELTA, boundary, 1, extra);
  c.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
  return c;
}

std::string read_file(const std::string &path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// independent crossing test: solve p + t (q - p) = a + u (b - a) for t, u
bool crosses(double px, double py, double qx, double qy, double ax, double ay, double bx, double by)
{
  const double rx = qx - px, ry = qy - py, sx = bx - ax, sy = by - ay;
  const double den = rx * sy - ry * sx;
  if (den == 0.0) return false;
  const double t = ((ax - px) * sy - (ay - py) * sx) / den;
  const double u = ((ax - px) * ry - (ay - py) * rx) / den;
  return t > 0.0 && t < 1.0 && u >= 0.0 && u <= 1.0;
}
}    // namespace

// ------------------------------------------------------------------ load

// Total applied force = traction x loaded length (per unit thickness in 2d),
// to round-off; the pressure form pushes into the body.
TEST(Load, TotalForceIsTractionTimesLength)
{
  Lammps l;
  l.cmds(plate(20, 10));
  l.cmds({"region top block INF INF 9.5 INF INF INF", "group top region top",
          "region bot block INF INF INF 0.5 INF INF", "group bot region bot",
          "fix up top peri/shale/load traction 0 8.5e6 0",
          "fix down bot peri/shale/load pressure 3.0e6 ylo", "fix 1 all nve", "timestep 1e-8",
          "thermo_style custom step f_up[1] f_up[2] f_down[2]", "run 0"});
  const double ntop = 21, length = ntop * DX;    // 21 particles of a 20-spacing row
  EXPECT_NEAR(l.eval("f_up[2]") / (8.5e6 * length), 1.0, 1e-14);
  EXPECT_EQ(l.eval("f_up[1]"), 0.0);
  // pressure on the ylo face pushes up (into the body)
  EXPECT_NEAR(l.eval("f_down[2]") / (3.0e6 * length), 1.0, 1e-14);
}

// The load acts on its group as it is at each run: after the group changes
// between runs the total force is the traction times the new layer's
// length (the fix keeps its group's atoms between re-neighborings)
TEST(Load, FollowsItsGroupAcrossRuns)
{
  Lammps l;
  l.cmds(plate(20, 10));
  l.cmds({"region top block INF INF 9.5 INF INF INF", "group top region top",
          "fix up top peri/shale/load traction 0 8.5e6 0", "fix 1 all nve", "timestep 1e-8",
          "thermo_style custom step f_up[2]", "run 20"});
  EXPECT_NEAR(l.eval("f_up[2]") / (8.5e6 * 21 * DX), 1.0, 1e-14);
  l.cmds({"region right block 9.5 INF 9.5 INF INF INF", "group top clear", "group top region right",
          "run 20"});
  EXPECT_NEAR(l.eval("f_up[2]") / (8.5e6 * 11 * DX), 1.0, 1e-14);
}

// The fix keeps its group's local indices between re-neighborings: with the
// atoms sorted at every re-neighboring (every step here) the loaded row
// moves exactly as without sorting (velocities, load energy and work to
// the last bit); a stale list would push other particles
TEST(Load, SameParticlesWhenAtomsAreSortedEveryStep)
{
  auto run = [](bool sort) {
    Lammps l;
    l.cmds(plate(20, 10));
    l.cmds({"region top block INF INF 9.5 INF INF INF", "group top region top",
            "fix up top peri/shale/load traction 0 8.5e6 0", "fix 1 all nve", "timestep 1e-8",
            "compute vt top reduce max vy", "compute vb all reduce min vy",
            "thermo_style custom step f_up[2] f_up[3] f_up[4] c_vt c_vb"});
    if (sort) l.cmds({"atom_modify sort 1 0.0012", "neigh_modify every 1 delay 0 check no"});
    l.cmds({"run 200"});
    return std::array<double, 4>{l.eval("c_vt"), l.eval("c_vb"), l.eval("f_up[3]"),
                                 l.eval("f_up[4]")};
  };
  const auto plain = run(false), sorted = run(true);
  EXPECT_GT(plain[0], 0.0);
  for (int c = 0; c < 4; c++) EXPECT_EQ(plain[c], sorted[c]) << "value " << c;
}

// Work of the load for a rigid translation of the loaded layer: force times
// displacement, to round-off.
TEST(Load, WorkForRigidTranslation)
{
  Lammps l;
  l.cmds(plate(20, 10));
  l.cmds({"region top block INF INF 9.5 INF INF INF", "group top region top",
          "group rest subtract all top", "fix up top peri/shale/load traction 2.0e6 -1.0e6 0",
          "fix mv top move linear 0.3 0.2 0 units box", "fix 1 rest nve", "timestep 1e-8",
          "thermo_style custom step f_up[1] f_up[2] f_up[4]", "run 500"});
  const double length = 21 * DX;
  const double fx = 2.0e6 * length, fy = -1.0e6 * length;
  const double t = 500 * 1e-8;
  const double expect = fx * 0.3 * t + fy * 0.2 * t;
  EXPECT_NEAR(l.eval("f_up[4]") / expect, 1.0, 1e-12);
}

// Start time and ramp: zero before t0, linear over the ramp, then held.
TEST(Load, StartAndRamp)
{
  Lammps l;
  l.cmds(plate(20, 10));
  l.cmds({"region top block INF INF 9.5 INF INF INF", "group top region top",
          "fix up top peri/shale/load traction 0 1.0e6 0 start 1.0e-6 ramp 2.0e-6", "fix 1 all nve",
          "timestep 1e-8", "thermo_style custom step f_up[2]", "thermo 1"});
  const double full = 1.0e6 * 21 * DX;
  l.cmd("run 50");    // t = 0.5 us
  EXPECT_EQ(l.eval("f_up[2]"), 0.0);
  l.cmd("run 150");    // t = 2 us: half way up the ramp
  EXPECT_NEAR(l.eval("f_up[2]") / full, 0.5, 1e-9);
  l.cmd("run 200");    // t = 4 us: held
  EXPECT_NEAR(l.eval("f_up[2]") / full, 1.0, 1e-14);
}

// A time history from an equal-style variable.
TEST(Load, VariableHistory)
{
  Lammps l;
  l.cmds(plate(20, 10));
  l.cmds({"region top block INF INF 9.5 INF INF INF", "group top region top",
          "variable sy equal 1.0e6*sin(2*PI*time/1.0e-5)",
          "fix up top peri/shale/load traction 0 v_sy 0", "fix 1 all nve", "timestep 1e-8",
          "thermo_style custom step f_up[2]", "run 250"});
  EXPECT_NEAR(l.eval("f_up[2]") / (1.0e6 * 21 * DX), 1.0, 1e-9);    // t = T/4
}

// A time history written with step*dt (instead of LAMMPS's time, which
// LAMMPS adds up run by run, so that a split run sees other last digits) is
// bitwise the same however the run is split: the recommendation of the doc
// page. Straight against split in three, serially: every position the same.
TEST(Load, StepTimesDtHistoryIsTheSameInSplitRuns)
{
  auto state = [](const std::vector<std::string> &runs) {
    Lammps l;
    l.cmds(plate(20, 10));
    l.cmds({"region top block INF INF 9.5 INF INF INF", "group top region top",
            "variable sy equal 4.0e7*step*dt/3.0e-6",
            "fix up top peri/shale/load traction 0 v_sy 0", "fix 1 all nve", "timestep 1.3e-8"});
    l.cmds(runs);
    // by atom ID (LAMMPS may sort the atoms at a run's set-up)
    const auto *atom = l.lmp->atom;
    std::vector<double> xv(4 * atom->natoms);
    for (int i = 0; i < atom->nlocal; i++)
      for (int d = 0; d < 2; d++) {
        xv[4 * (atom->tag[i] - 1) + d] = atom->x[i][d];
        xv[4 * (atom->tag[i] - 1) + 2 + d] = atom->v[i][d];
      }
    return xv;
  };
  const auto straight = state({"run 250"});
  const auto split = state({"run 37", "run 101", "run 112"});
  ASSERT_EQ(straight.size(), split.size());
  long differ = 0;
  for (std::size_t k = 0; k < straight.size(); k++)
    if (straight[k] != split[k]) differ++;
  EXPECT_EQ(differ, 0);
}

// Times (s) at which the mean vy of the probes c_v1 and c_v2 first reaches
// half of vinc (linear interpolation between samples 2 steps apart); -1
// for a probe the wave did not reach within nmax samples.
void arrival_times(Lammps &l, double vinc, int nmax, double *tarrive)
{
  double tprev = 0.0, vprev[2] = {0.0, 0.0};
  tarrive[0] = tarrive[1] = -1.0;
  for (int k = 0; k < nmax && tarrive[1] < 0; k++) {
    l.cmd("run 2");
    const double t = l.eval("time"), v[2] = {l.eval("c_v1"), l.eval("c_v2")};
    for (int p = 0; p < 2; p++)
      if (tarrive[p] < 0 && v[p] >= 0.5 * vinc)
        tarrive[p] = tprev + (t - tprev) * (0.5 * vinc - vprev[p]) / (v[p] - vprev[p]);
    tprev = t;
    vprev[0] = v[0];
    vprev[1] = v[1];
  }
}

// A step load sends a plane wave up a laterally periodic plate (plane
// stress, uniaxial strain). Classical speed c = sqrt(E / (rho (1 - nu^2))),
// nu = 1/3. The prediction for the discrete PD body, derived here: the
// m = 4 lattice gives the long-wave speed c_L = sqrt(S2 / 2 rho) and the
// dispersion omega = c_L k (1 - beta k^2), beta = S4 / (24 S2), with S2, S4
// lattice sums of the bond stiffness; a step front then spreads as an Airy
// integral and its half-amplitude point lags x = c_L t by
// zeta_h (3 beta c_L t)^(1/3), zeta_h = -0.4097 (where the Airy integral
// from zeta to infinity is 1/2). The arrival time difference between two
// probes must match that prediction within 1.5% (2-step sampling: 0.3%; the
// remaining 1% allows for the finite amplitude and the lattice's
// higher-order dispersion), and the classical speed within 3%.
TEST(Load, PlaneWaveArrivalTime)
{
  Lammps l;
  l.cmds(plate(12, 130, "p s p"));
  const double nu = 1.0 / 3.0, sigma = 1.0e6;
  const double c = std::sqrt(E_LM / (RHO * (1 - nu * nu)));
  const double c0 = PeriShale::conical_c0(PeriShale::Model::PLANE_STRESS, E_LM, DELTA);
  double s2 = 0.0, s4 = 0.0;
  for (int a = -4; a <= 4; a++)
    for (int b = -4; b <= 4; b++) {
      const double xi = DX * std::sqrt(a * a + b * b), y = b * DX;
      if (xi == 0.0 || xi > DELTA * (1 + 1e-10)) continue;
      const double k = c0 * (1 - xi / DELTA) / (xi * xi * xi) * DX * DX;
      s2 += k * y * y * y * y;
      s4 += k * y * y * y * y * y * y;
    }
  const double cl = std::sqrt(s2 / (2 * RHO)), beta = s4 / (24 * s2), zeta = -0.4097;
  auto predicted = [&](double d) {
    double t = d / cl;
    for (int it = 0; it < 60; it++) t = (d - zeta * std::cbrt(3 * beta * cl * t)) / cl;
    return t;
  };
  l.cmds({"region bot block INF INF INF 0.5 INF INF", "group bot region bot",
          "region p1 block INF INF 29.5 30.5 INF INF", "group p1 region p1",
          "region p2 block INF INF 89.5 90.5 INF INF", "group p2 region p2",
          "fix push bot peri/shale/load traction 0 1.0e6 0", "fix 1 all nve", "timestep 2e-8",
          "compute v1 p1 reduce ave vy", "compute v2 p2 reduce ave vy",
          "thermo_style custom step c_v1 c_v2", "thermo 2", "run 0"});
  double tarrive[2];
  arrival_times(l, sigma / (RHO * c), 800, tarrive);    // half the velocity behind the front
  ASSERT_GT(tarrive[1], 0.0) << "the wave never reached the far probe";
  const double dt_meas = tarrive[1] - tarrive[0];
  EXPECT_NEAR(dt_meas / (predicted(90 * DX) - predicted(30 * DX)), 1.0, 0.015);
  EXPECT_NEAR((60 * DX / dt_meas) / c, 1.0, 0.03);
  EXPECT_LT(cl, c);    // the lattice is slightly softer than the continuum
}

// A step load in 2d plane strain and in a 3d column periodic in x and z
// (both nu = 1/4): the uniaxial-strain wave runs at the classical
// sqrt(M / rho), M = E (1 - nu) / ((1 + nu)(1 - 2 nu)) = 1.2 E, in both
// models, measured between two probes 30 spacings apart (half-amplitude
// crossings; 3% as for the plane-stress wave above), and the two speeds
// agree within the same 3%.
TEST(Load, PlaneStrainAndThreeDWaveSpeeds)
{
  const double c = std::sqrt(1.2 * E_LM / RHO), sigma = 1.0e6;
  double speed[2] = {0.0, 0.0};
  for (int d = 0; d < 2; d++) {
    Lammps l;
    if (d == 0) {
      l.cmds(plate(12, 60, "p s p", "model plane_strain"));
    } else {
      l.cmds({"units si", "dimension 3", "boundary p s p", "atom_style peri",
              "atom_modify map array", "lattice sc 5e-4", "region box block 0 9 0 60 0 9",
              "create_box 1 box", "create_atoms 1 box", "set group all density 2550",
              "set group all volume 1.25e-10", "pair_style peri/shale 2.0e-3 model 3d",
              "pair_coeff * * " + potential_file() + " longmaxi"});
    }
    l.cmds({"region bot block INF INF INF 0.5 INF INF", "group bot region bot",
            "region p1 block INF INF 14.5 15.5 INF INF", "group p1 region p1",
            "region p2 block INF INF 44.5 45.5 INF INF", "group p2 region p2",
            "fix push bot peri/shale/load traction 0 1.0e6 0", "fix 1 all nve",
            "fix dt all peri/shale/timestep 0.8", "compute v1 p1 reduce ave vy",
            "compute v2 p2 reduce ave vy", "thermo_style custom step c_v1 c_v2", "thermo 2",
            "run 0"});
    double tarrive[2];
    arrival_times(l, sigma / (RHO * c), 600, tarrive);
    ASSERT_GT(tarrive[1], 0.0) << "the wave never reached the far probe, model " << d;
    speed[d] = 30 * DX / (tarrive[1] - tarrive[0]);
    EXPECT_NEAR(speed[d] / c, 1.0, 0.03) << (d ? "3d" : "plane strain");
  }
  std::printf("# uniaxial-strain wave speed: plane strain %.1f m/s, 3d %.1f m/s, classical %.1f\n",
              speed[0], speed[1], c);
  EXPECT_NEAR(speed[1] / speed[0], 1.0, 0.03);
}

// ------------------------------------------------------------------ cracks

// Bonds removed by crack segments equal an independent count: a straight
// segment that ends inside the body, and an oblique one.
TEST(Crack, RemovesTheBondsThatCrossIt)
{
  struct Seg {
    double ax, ay, bx, by;
  } segs[] = {{-1.0 * DX, 10.5 * DX, 12.37 * DX, 10.5 * DX},      // from the edge, ends inside
              {4.23 * DX, 3.17 * DX, 15.71 * DX, 16.93 * DX}};    // oblique, both ends inside
  // (tips are off every bond line: a tip exactly on a bond is a tie that
  // round-off decides either way)
  // lattice 0..20 x 0..20 (21 x 21 particles)
  for (const auto &sg : segs) {
    long expect = 0;
    for (int i = 0; i <= 20; i++)
      for (int j = 0; j <= 20; j++)
        for (int k = 0; k <= 20; k++)
          for (int m = 0; m <= 20; m++) {
            if (i * 21 + j >= k * 21 + m) continue;
            const double dxl = (k - i) * DX, dyl = (m - j) * DX;
            if (std::sqrt(dxl * dxl + dyl * dyl) > DELTA * (1 + 1e-10)) continue;
            if (crosses(i * DX, j * DX, k * DX, m * DX, sg.ax, sg.ay, sg.bx, sg.by)) expect++;
          }
    ASSERT_GT(expect, 50);
    Lammps with, without;
    without.cmds(plate(20, 20));
    with.cmds(plate(20, 20));
    char buf[256];
    snprintf(buf, sizeof(buf), "fix notch all peri/shale/crack segment %.17g %.17g %.17g %.17g",
             sg.ax, sg.ay, sg.bx, sg.by);
    with.cmd(buf);
    for (Lammps *l : {&with, &without})
      l->cmds({"compute nb all peri/shale/bonds", "thermo_style custom step c_nb[3]", "run 0"});
    EXPECT_EQ(without.eval("c_nb[3]") - with.eval("c_nb[3]"), (double) expect) << buf;
  }
}

// Pre-cut bonds count as broken in the damage (default), so the notch shows
// in damage maps; with "damage no" they are simply absent.
TEST(Crack, PreCutBondsInTheDamage)
{
  for (bool counted : {true, false}) {
    Lammps l;
    l.cmds(plate(20, 20));
    l.cmd(std::string("fix notch all peri/shale/crack segment -0.001 0.00525 0.02 0.00525 "
                      "damage ") +
          (counted ? "yes" : "no"));
    l.cmds({"compute d all peri/shale/damage/atom", "region mid block 8 12 9.9 10.1 INF INF",
            "group mid region mid", "compute dmax mid reduce max c_d[1]",
            "compute dmin mid reduce min c_d[1]", "thermo_style custom step c_dmax c_dmin",
            "run 0"});
    // a particle just below the full-width cut: the share of its 48
    // partners above it (rows 1 to 4 up): 9+7+7+... counted directly
    long above = 0;
    for (int a = -4; a <= 4; a++)
      for (int b = 1; b <= 4; b++)
        if (a * a + b * b <= 16) above++;
    if (counted) {
      EXPECT_NEAR(l.eval("c_dmax"), above / 48.0, 1e-12);    // all volumes equal
      EXPECT_NEAR(l.eval("c_dmin"), above / 48.0, 1e-12);
    } else
      EXPECT_EQ(l.eval("c_dmax"), 0.0);
  }
}

// A pre-crack with contact on is a closed crack: the log says so (and how
// to make an open notch); without contact it says nothing of it
TEST(Crack, LogSaysPreCracksAreClosedWithContact)
{
  auto run = [](const char *contact, const std::string &name) {
    const std::string log = scratch_dir() + "/" + name;
    {
      Lammps l(MPI_COMM_WORLD, log);
      l.cmds(plate(20, 20, "s s p", contact));
      l.cmds({"fix notch all peri/shale/crack segment -0.001 0.00525 0.005 0.00525", "run 0"});
    }
    return read_file(log);
  };
  const std::string with = run("contact yes", "crack_contact.log");
  const std::string without = run("", "crack_no_contact.log");
  EXPECT_NE(with.find("pre-cracks with contact: their faces are in contact"), std::string::npos);
  EXPECT_NE(with.find("for an open notch delete the particles"), std::string::npos);
  EXPECT_EQ(without.find("pre-cracks with contact"), std::string::npos);
}

// A crack that ends exactly where bonds cross its line (half way between
// two particles, by the lattice's symmetry) leaves the verdict on those
// bonds to round-off: the log warns, naming the fix and the bonds; the
// same crack ending 1e-4 spacing further on draws no warning.
TEST(Crack, WarnsWhenAnEndLiesOnABond)
{
  auto run = [](const char *end, const std::string &name) {
    const std::string log = scratch_dir() + "/" + name;
    {
      Lammps l(MPI_COMM_WORLD, log);
      l.cmds(plate(20, 20, "s s p", ""));
      l.cmds(
          {std::string("fix notch all peri/shale/crack segment -0.001 0.00525 ") + end + " 0.00525",
           "run 0"});
    }
    return read_file(log);
  };
  const std::string tie = run("0.005", "crack_end_tie.log");
  const std::string off = run("0.00500005", "crack_end_off.log");
  EXPECT_NE(tie.find("Fix peri/shale/crack notch:"), std::string::npos);
  EXPECT_NE(tie.find("bonds pass through an end of its cracks"), std::string::npos);
  EXPECT_EQ(off.find("bonds pass through an end"), std::string::npos);
}

// A crack along a row of particles cuts only the bonds that cross it
// between the rows beside it: the log warns, naming the fix and how many
// particles lie on it; a crack between rows draws no warning. (Counted
// directly: partners within the horizon one to four rows up of a particle
// below the line, for the row on the line none.)
TEST(Crack, WarnsWhenParticlesLieOnIt)
{
  // (y <= 0: no crack)
  auto run = [](double y, const std::string &name) {
    const std::string log = scratch_dir() + "/" + name;
    double removed = 0.0;
    {
      Lammps l(MPI_COMM_WORLD, log);
      l.cmds(plate(20, 20));
      char buf[200];
      snprintf(buf, sizeof(buf), "fix notch all peri/shale/crack segment -0.001 %.17g 0.02 %.17g",
               y, y);
      if (y > 0.0) l.cmd(buf);
      l.cmds({"compute nb all peri/shale/bonds", "thermo_style custom step c_nb[3]", "run 0"});
      removed = l.eval("c_nb[3]");
    }
    return std::make_pair(removed, read_file(log));
  };
  const double none = run(-1.0, "crack_none.log").first;
  const auto between = run(10.5 * DX, "crack_between_rows.log");
  const auto on = run(10.0 * DX, "crack_on_a_row.log");
  EXPECT_EQ(between.second.find("lie on its cracks"), std::string::npos);
  EXPECT_NE(on.second.find("Fix peri/shale/crack notch: 21 particles lie on its cracks"),
            std::string::npos);
  // the bonds each crack removes, counted on the 21 x 21 lattice: rows j <
  // m within the horizon (4 spacings), cut when j < y < m strictly (a bond
  // with an end on the crack line is not cut)
  auto expected = [](double yrow) {
    long n = 0;
    for (int i = 0; i <= 20; i++)
      for (int j = 0; j <= 20; j++)
        for (int k = 0; k <= 20; k++)
          for (int m = j + 1; m <= 20; m++)
            if ((k - i) * (k - i) + (m - j) * (m - j) <= 16 && j < yrow && yrow < m) n++;
    return n;
  };
  EXPECT_EQ(none - between.first, (double) expected(10.5));
  EXPECT_EQ(none - on.first, (double) expected(10.0));
  EXPECT_GT(expected(10.5), 1.8 * expected(10.0));    // about half as many on the row
}

TEST(Crack, BadInput)
{
  auto c = plate(10, 10);
  expect_error(c, "fix c all peri/shale/crack segment 0.001 0.001 0.001 0.001",
               {"peri/shale/crack", "zero length", "0.001"});
  expect_error(c, "fix c all peri/shale/crack segment 0.001 0.001 0.002", {"peri/shale/crack"});
  expect_error(c, "fix c all peri/shale/crack line 0 0 1 1", {"peri/shale/crack", "line"});
  expect_error(c, "fix c all peri/shale/crack polygon 3 0 0 0 1 0 0 0 1 0",
               {"peri/shale/crack", "polygon is for 3d"});
  expect_error(c, "fix c all peri/shale/crack segment 0 0 1 1 damage maybe", {"maybe"});
  auto after = c;
  after.emplace_back("fix 1 all nve");
  after.emplace_back("run 0");
  expect_error(after, "fix c all peri/shale/crack segment 0 0 0.001 0.001",
               {"peri/shale/crack", "bond families already exist", "before the first run"});
}

TEST(Load, BadInput)
{
  auto c = plate(10, 10);
  c.emplace_back("region top block INF INF 9.5 INF INF INF");
  c.emplace_back("group top region top");
  expect_error(c, "fix f top peri/shale/load traction 0 1e6 0 ramp -1e-6",
               {"peri/shale/load", "ramp", "-1e-6"});
  expect_error(c, "fix f top peri/shale/load traction 0 1e6 0 spin 2", {"peri/shale/load", "spin"});
  expect_error(c, "fix f top peri/shale/load pressure 1e6 top", {"peri/shale/load", "top"});
  expect_error(c, "fix f top peri/shale/load pressure 1e6 zhi", {"zhi", "2d"});
  expect_error(c, "fix f top peri/shale/load traction 0 1e6 5", {"z component", "2d"});
  expect_error(c, "fix f top peri/shale/load push 1e6", {"peri/shale/load", "push"});
  expect_error(c, "fix f top peri/shale/load traction 0 1e6 0 layer 0", {"layer", "0"});
  auto v = c;
  v.emplace_back("fix f top peri/shale/load traction 0 v_nosuch 0");
  v.emplace_back("fix 1 all nve");
  expect_error(v, "run 0", {"peri/shale/load", "variable nosuch does not exist"});
  auto t = c;
  t.emplace_back("fix 1 all nve");
  expect_error(t, "fix dt all peri/shale/timestep 1.5", {"peri/shale/timestep", "1.5"});
}

// A load on particles far from the boundary is accepted with a warning.
TEST(Load, WarnsWhenNotABoundaryLayer)
{
  const std::string log = scratch_dir() + "/load_warning.log";
  {
    Lammps l(MPI_COMM_WORLD, log);
    l.cmds(plate(20, 20));
    l.cmds({"region mid block INF INF 9.5 10.5 INF INF", "group mid region mid",
            "fix f mid peri/shale/load traction 0 1e6 0", "fix 1 all nve", "timestep 1e-8",
            "run 0"});
  }
  EXPECT_NE(read_file(log).find("farther than the layer thickness"), std::string::npos);
}

// No-fail zone: with nofail yes no bond within one horizon of the loaded
// layer breaks even under a load that tears the row off without it.
TEST(Load, NoFailZone)
{
  auto run = [](bool nofail) {
    Lammps l;
    l.cmds(plate(30, 20));
    l.cmds({"region top block INF INF 19.5 INF INF INF", "group top region top",
            std::string("fix up top peri/shale/load traction 0 2.0e8 0 nofail ") +
                (nofail ? "yes" : "no"),
            "compute d all peri/shale/damage/atom", "region band block INF INF 15.5 INF INF INF",
            "group band region band", "compute dband band reduce max c_d[1]",
            "thermo_style custom step c_dband", "fix 1 all nve", "timestep 2e-8", "run 200"});
    return l.eval("c_dband");
  };
  EXPECT_GT(run(false), 0.3);    // the loaded rows tear off
  EXPECT_EQ(run(true), 0.0);     // no bond near the loaded edge broke
}

// ------------------------------------------------------------------ time step

// 2 / omega_max of the infinite m = 4 square lattice in plane stress (E_LM,
// RHO): the largest eigenvalue of the 2x2 dynamical matrix
// D(k) = sum_j V k_j (1 - cos k.xi) e e^T / rho over the Brillouin zone, with
// k_j = c(xi)/xi, or contact_scale c0 / delta for the nearest and diagonal
// neighbours when that is larger (a closed contact instead of the bond)
static double lattice_verlet_limit_2d(double contact_scale = 0.0)
{
  const double c0 = PeriShale::conical_c0(PeriShale::Model::PLANE_STRESS, E_LM, DELTA);
  const int R = 4;
  double wmax2 = 0.0;
  const int nk = 80;
  for (int ka = 0; ka <= nk; ka++)
    for (int kb = 0; kb <= nk; kb++) {
      const double kx = PI * ka / nk / DX, ky = PI * kb / nk / DX;
      double xx = 0.0, xy = 0.0, yy = 0.0;
      for (int a = -R; a <= R; a++)
        for (int b = -R; b <= R; b++) {
          const double xi = DX * std::sqrt(a * a + b * b);
          if (xi == 0.0 || xi > DELTA * (1 + 1e-10)) continue;
          double kj = c0 * (1 - xi / DELTA) / xi;
          if (xi < 1.5 * DX) kj = std::max(kj, contact_scale * c0 / DELTA);
          const double w = DX * DX * kj * (1 - std::cos(kx * a * DX + ky * b * DX)) / (xi * xi);
          xx += w * a * a * DX * DX;
          xy += w * a * b * DX * DX;
          yy += w * b * b * DX * DX;
        }
      const double tr = xx + yy, det = xx * yy - xy * xy;
      wmax2 = std::max(wmax2, (0.5 * tr + std::sqrt(std::max(0.25 * tr * tr - det, 0.0))) / RHO);
    }
  return 2.0 / std::sqrt(wmax2);
}

// An unbreakable periodic m = 4 lattice (huge G0: an instability must show
// as growing energy, not as bonds that break and stop it) with random
// velocities, fix nve and fix peri/shale/timestep 1.0, after `run 0`
static void unbreakable_lattice(Lammps &l, const std::string &pair_extra)
{
  auto c = plate_2d(16, 16, DX, DELTA, "p p p", 1, "check_units no" + pair_extra);
  c.emplace_back("pair_coeff 1 1 E 8.58e9 G0 1.0e12");
  l.cmds(c);
  l.cmds({"velocity all create 2.0e24 87287 dist gaussian", "fix 1 all nve",
          "fix dt all peri/shale/timestep 1.0", "thermo_style custom step etotal f_dt[1]",
          "run 0"});
}

// the largest |E/E0 - 1| over nblocks runs of `every` steps from now (with
// the time step `factor` x dt, the fix peri/shale/timestep removed), or
// HUGE_VAL once the run blows up
static double worst_energy_error(Lammps &l, double dt, int nblocks, int every)
{
  char buf[64];
  snprintf(buf, sizeof(buf), "timestep %.17g", dt);
  l.cmds({"unfix dt", "thermo_style custom step etotal", buf, "run 0"});
  const double e0 = l.eval("etotal");
  double worst = 0.0;
  for (int k = 0; k < nblocks; k++) {
    try {
      l.cmd("run " + std::to_string(every));
    } catch (LAMMPS_NS::LAMMPSException &) {
      return HUGE_VAL;    // atoms flew out of the box: blown up
    }
    const double e = l.eval("etotal") / e0;
    if (!std::isfinite(e)) return HUGE_VAL;
    worst = worst_of(worst, std::fabs(e - 1.0));
  }
  return worst;
}

// The reported critical time step matches the formula evaluated here. The
// estimate bounds the highest lattice frequency from above, so the true
// limit of velocity Verlet, 2 / omega_max, lies above it (1.70 x at m = 4,
// computed here): a run at 0.9 and one at 1.5 of the estimate stay bounded
// (the second after a warning), one just above the true limit blows up.
TEST(Timestep, StableEstimate)
{
  const double c0 = PeriShale::conical_c0(PeriShale::Model::PLANE_STRESS, E_LM, DELTA);
  double sum = 0.0;
  const int R = 4;
  for (int a = -R; a <= R; a++)
    for (int b = -R; b <= R; b++) {
      const double xi = DX * std::sqrt(a * a + b * b);
      if (xi == 0.0 || xi > DELTA * (1 + 1e-10)) continue;
      sum += DX * DX * c0 * (1 - xi / DELTA) / xi;
    }
  const double dtcrit = std::sqrt(2.0 * RHO / sum);

  auto energy_growth = [&](double factor, const std::string &log) {
    Lammps l(MPI_COMM_WORLD, log);
    unbreakable_lattice(l, "");
    EXPECT_NEAR(l.eval("f_dt[1]") / dtcrit, 1.0, 1e-12);
    // the largest |E/E0 - 1| over 1000 steps, sampled every 50
    return worst_energy_error(l, factor * dtcrit, 20, 50);
  };
  // The true limit of velocity Verlet on this lattice, 2 / omega_max, from
  // the largest eigenvalue of the dynamical matrix over the Brillouin zone:
  // the estimate is conservative by a factor 1.70 at m = 4.
  const double ratio_true = lattice_verlet_limit_2d() / dtcrit;
  EXPECT_NEAR(ratio_true, 1.70, 0.01);

  const std::string log_ok = scratch_dir() + "/dt_ok.log",
                    log_warn = scratch_dir() + "/dt_warn.log";
  const std::string log_bad = scratch_dir() + "/dt_bad.log";
  const double stable = energy_growth(0.9, log_ok);
  const double conservative = energy_growth(1.5, log_warn);
  const double unstable = energy_growth(1.2 * ratio_true, log_bad);
  // velocity Verlet below its limit: the energy error is bounded (large
  // close to the limit), above it the energy grows without bound
  EXPECT_LT(stable, 0.5);
  EXPECT_LT(conservative, 2.0);
  EXPECT_GT(unstable, 1e6);
  EXPECT_EQ(read_file(log_ok).find("exceeds"), std::string::npos);
  EXPECT_NE(read_file(log_warn).find("WARNING: Pair peri/shale: timestep"), std::string::npos);
  EXPECT_NE(read_file(log_bad).find("WARNING: Pair peri/shale: timestep"), std::string::npos);
}

// The directional bound (pair_style keyword timestep_estimate directional):
// on the periodic m = 4 lattice every family is isotropic, so it is exactly
// sqrt(2) times Silling and Askari's estimate, below the true limit (1.70 x,
// test above); a run at 0.99 of it stays bounded over 4000 steps, in 3d the
// factor is sqrt(3).
TEST(Timestep, DirectionalBound)
{
  Lammps l;
  unbreakable_lattice(l, " timestep_estimate directional");
  auto *bonds = bonds_of(l);
  EXPECT_NEAR(bonds->directional_timestep() / bonds->silling_askari_timestep(), std::sqrt(2.0),
              1e-10);
  EXPECT_EQ(l.eval("f_dt[1]"), bonds->directional_timestep());
  const double worst = worst_energy_error(l, 0.99 * bonds->directional_timestep(), 40, 100);
  // bounded: the energy error of velocity Verlet at 0.82 of its limit is
  // large but does not grow (as at 1.5 x the estimate in the test above)
  EXPECT_LT(worst, 2.0);

  Lammps l3;
  l3.cmds({"units si", "dimension 3", "boundary p p p", "atom_style peri", "atom_modify map array",
           "lattice sc 5e-4", "region box block 0 10 0 10 0 10", "create_box 1 box",
           "create_atoms 1 box", "set group all density 2550", "set group all volume 1.25e-10",
           "pair_style peri/shale 2.0e-3 timestep_estimate directional",
           "pair_coeff 1 1 E 8.58e9 G0 100", "fix 1 all nve", "run 0"});
  auto *b3 = bonds_of(l3);
  EXPECT_NEAR(b3->directional_timestep() / b3->silling_askari_timestep(), std::sqrt(3.0), 1e-10);
}

// The network limit (timestep_estimate network): the Lanczos estimate of
// 2 / omega_max of the actual bond network. On the periodic 16 x 16 lattice
// it matches the Brillouin-zone value of the infinite lattice (the 16-periodic
// modes include the zone corner and edges where the maximum lies) to the
// Lanczos tolerance (0.1 %, from above); velocity Verlet at 0.9 of it stays
// bounded over 4000 steps and blows up at 1.05 of it. Bonds breaking only
// lower the network's stiffness, so the limit of the reference network
// stays valid as a crack grows.
TEST(Timestep, NetworkLimit)
{
  const double limit = lattice_verlet_limit_2d();
  auto energy_error = [&](double factor, double *dtnet) {
    Lammps l;
    unbreakable_lattice(l, " timestep_estimate network");
    *dtnet = bonds_of(l)->network_limit_timestep();
    EXPECT_EQ(l.eval("f_dt[1]"), *dtnet);
    return worst_energy_error(l, factor * (*dtnet), 40, 100);
  };
  double dtnet = 0.0;
  const double stable = energy_error(0.9, &dtnet);
  EXPECT_GE(dtnet / limit, 1.0 - 1e-12);
  EXPECT_LT(dtnet / limit, 1.001);
  EXPECT_LT(stable, 2.0);
  EXPECT_GT(energy_error(1.05, &dtnet), 1e6);

  // with contact on, the nearest and diagonal neighbours count with the
  // larger of bond and closed contact (contact_scale 15: the limit falls to
  // 0.443 x the bonds')
  Lammps l;
  auto c = plate_2d(16, 16, DX, DELTA, "p p p", 1,
                    "check_units no timestep_estimate network contact yes");
  c.emplace_back("pair_coeff 1 1 E 8.58e9 G0 1.0e12");
  l.cmds(c);
  l.cmds({"fix 1 all nve", "run 0"});
  const double with_contact = bonds_of(l)->network_limit_timestep();
  const double expected = lattice_verlet_limit_2d(15.0);
  EXPECT_GE(with_contact / expected, 1.0 - 1e-12);
  EXPECT_LT(with_contact / expected, 1.001);
  EXPECT_NEAR(with_contact / limit, 0.443, 0.005);
}

TEST(Timestep, ErrorWhenAsked)
{
  auto c = plate(10, 10, "s s p", "timestep_check error");
  c.emplace_back("fix 1 all nve");
  c.emplace_back("timestep 1.0e-6");
  expect_error(c, "run 0", {"peri/shale", "timestep 1e-06", "exceeds", "stable time step"});
}

// ------------------------------------------------------------------ contact

// Two blocks with no bonds between them driven into each other: with
// contact on, no two particles of different blocks come closer than half a
// lattice spacing; without it they pass through each other.
// ------------------------------------------------------------------ crack tips

// Branch tips of a crack growing from a notch (plate 32 x 16 mm, 8 MPa step
// tension, no-fail rows): compute peri/shale/crack/tips reports the crack's
// two ends as tips, the moving one within a horizon of the crack front (the
// largest x of the damaged particles, vector 5), the other at the notch
// tip, standing still; the moving tip's speed over a 6 us window equals the
// front's advance over those 6 us to within two lattice spacings per window
// (the tip is a centroid half a horizon behind the front, which can shift by
// a spacing as the front's shape changes, and a track can be younger than
// the window: the two move alike but not identically).
TEST(CrackTips, TipsAndSpeedOfAGrowingCrack)
{
  Lammps l;
  l.cmds({"units si",
          "dimension 2",
          "boundary s s p",
          "atom_style peri",
          "atom_modify map array",
          "lattice sq 5e-4 origin 0.5 0.5 0.0",
          "region box block 0 64 0 32 -0.5 0.5",
          "create_box 1 box",
          "create_atoms 1 box",
          "set group all density 2550",
          "set group all volume 1.25e-10",
          "pair_style peri/shale 2.0e-3",
          "pair_coeff * * " + potential_file() + " longmaxi",
          "fix notch all peri/shale/crack segment -1e-3 8e-3 10e-3 8e-3",
          "region top block INF INF 15.5e-3 INF INF INF units box",
          "region bot block INF INF INF 0.5e-3 INF INF units box",
          "group top region top",
          "group bot region bot",
          "fix ptop top peri/shale/load traction 0 8e6 0 nofail yes",
          "fix pbot bot peri/shale/load traction 0 -8e6 0 nofail yes",
          "fix dt all peri/shale/timestep 0.8",
          "fix 1 all nve",
          "compute tips all peri/shale/crack/tips window 6e-6",
          "thermo_style custom step c_tips[1]",
          "run 0"});
  auto *compute = l.lmp->modify->get_compute_by_id("tips");
  const double dt = l.lmp->update->dt;
  const int every = static_cast<int>(std::lround(1.0e-6 / dt));
  std::vector<double> front_t, front_x;
  double speed = -1.0, tipx = 0.0, left = 0.0, leftspeed = -1.0;
  int ntips = 0;
  for (int k = 0; k < 30; k++) {
    l.cmd("run " + std::to_string(every));
    compute->compute_vector();
    compute->compute_local();
    front_t.push_back(l.lmp->update->atime +
                      (l.lmp->update->ntimestep - l.lmp->update->atimestep) * dt);
    front_x.push_back(compute->vector[4]);
    ntips = compute->size_local_rows;
    if (ntips >= 2 && compute->vector[0] == 1.0) {
      // the row with the larger x is the moving tip
      double **t = compute->array_local;
      const int a = (t[0][1] > t[1][1]) ? 0 : 1;
      tipx = t[a][1];
      speed = t[a][4];
      left = t[1 - a][1];
      leftspeed = t[1 - a][4];
    }
  }
  ASSERT_GE(ntips, 2);
  ASSERT_GT(front_x.back(), 14e-3);    // the crack grew 4 mm or more
  EXPECT_EQ(compute->vector[10], ntips);
  EXPECT_NEAR(tipx, front_x.back(), 2.0e-3);
  EXPECT_NEAR(left, 10.0e-3, 2.0e-3);    // at the notch tip
  EXPECT_LT(leftspeed, 50.0);
  const int n = static_cast<int>(front_x.size());
  const double advance = (front_x[n - 1] - front_x[n - 7]) / (front_t[n - 1] - front_t[n - 7]);
  EXPECT_NEAR(speed, advance, 2.0 * 5.0e-4 / (front_t[n - 1] - front_t[n - 7]));
  EXPECT_GT(speed, 100.0);
}

TEST(Contact, BlocksDoNotInterpenetrate)
{
  auto min_gap = [](bool contact) {
    Lammps l;
    l.cmds({"units si",
            "dimension 2",
            "boundary s s p",
            "atom_style peri",
            "atom_modify map array",
            "lattice sq 0.0005",
            "region box block 0 27 0 10 -0.5 0.5",
            "create_box 1 box",
            "region a block 0 10 0 10 INF INF",
            "region b block 17 27 0 10 INF INF",
            "create_atoms 1 region a",
            "create_atoms 1 region b",
            "group a region a",
            "group b region b",
            "set group all density 2550",
            "set group all volume 1.25e-10",
            std::string("pair_style peri/shale 0.002 contact ") + (contact ? "yes" : "no"),
            "pair_coeff * * " + potential_file() + " longmaxi",
            "velocity a set 40 0 0 units box",
            "velocity b set -40 0 0 units box",
            "fix 1 all nve",
            "timestep 2e-8",
            "thermo 100",
            "run 0"});
    auto *atom = l.lmp->atom;
    double gap = 1.0;
    for (int step = 0; step < 60; step++) {
      l.cmd("run 100");
      double xmax_a = -1.0, xmin_b = 1.0;
      for (int i = 0; i < atom->nlocal; i++) {
        if (atom->x0[i][0] < 0.006)
          xmax_a = std::max(xmax_a, atom->x[i][0]);
        else
          xmin_b = std::min(xmin_b, atom->x[i][0]);
      }
      gap = std::min(gap, xmin_b - xmax_a);
    }
    return gap;
  };
  EXPECT_GT(min_gap(true), 0.5 * DX);
  EXPECT_LT(min_gap(false), 0.0);
}

// With contact off a tension run is bit-identical to one that never names it.
TEST(Contact, OffIsTheDefault)
{
  auto run = [](const std::string &extra) {
    Lammps l;
    l.cmds(opening_plate(30, 16, 6.0, extra));
    l.cmd("run 300");
    std::map<LAMMPS_NS::tagint, std::array<double, 2>> x;
    auto *atom = l.lmp->atom;
    for (int i = 0; i < atom->nlocal; i++) x[atom->tag[i]] = {atom->x[i][0], atom->x[i][1]};
    return x;
  };
  EXPECT_TRUE(run("") == run("contact no"));
}

// A forgotten "set ... volume" (create_atoms leaves 1 m^3, 8e9 lattice
// cells) is an error; volumes a few percent off the cell are warned about.
TEST(BadInput, VolumeThatDoesNotMatchTheLattice)
{
  auto c = plate(10, 10);
  c.emplace_back("set group all volume 1.0");
  c.emplace_back("fix 1 all nve");
  c.emplace_back("timestep 1e-9");
  expect_error(c, "run 0", {"volume", "8e+09 times the lattice", "set ... volume"});
  const std::string log = scratch_dir() + "/volume_warning.log";
  {
    Lammps l(MPI_COMM_WORLD, log);
    auto c5 = plate(10, 10);
    c5.emplace_back("set group all volume 1.3125e-10");    // 5% above the cell
    l.cmds(c5);
    l.cmds({"fix 1 all nve", "timestep 1e-9", "run 0"});
  }
  EXPECT_NE(read_file(log).find("differs from the lattice cell"), std::string::npos);
  const std::string ok = scratch_dir() + "/volume_ok.log";
  {
    Lammps l(MPI_COMM_WORLD, ok);
    l.cmds(plate(10, 10));
    l.cmds({"fix 1 all nve", "timestep 1e-9", "run 0"});
  }
  EXPECT_EQ(read_file(ok).find("differs from the lattice cell"), std::string::npos);
}

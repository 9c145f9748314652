// pair_style peri/shale driven through the LAMMPS library interface:
// constants, homogeneous stretch, fracture-energy calibration, inter-layer
// bonds, thickness independence, energy conservation.

#include "lammps_test_env.h"

#include "atom.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "modify.h"
#include "pair_peri_shale.h"
#include "peri_shale_physics.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstdlib>
#include <map>

using namespace PeriShaleTest;
using PeriShale::Model;

namespace {
constexpr double PI = 3.14159265358979323846;
constexpr double DX = 5.0e-4;
constexpr double DELTA = 2.0e-3;    // m = 4, the paper's default
constexpr double E_LM = 8.58e9;
constexpr double KIC = 0.99e6;

std::vector<std::string> box_3d(int n, double dx, double delta, const std::string &extra = "")
{
  char buf[256];
  std::vector<std::string> c = {"units si", "dimension 3", "boundary p p p", "atom_style peri",
                                "atom_modify map array"};
  snprintf(buf, sizeof(buf), "lattice sc %.17g", dx);
  c.emplace_back(buf);
  snprintf(buf, sizeof(buf), "region box block 0 %d 0 %d 0 %d", n, n, n);
  c.emplace_back(buf);
  c.emplace_back("create_box 1 box");
  c.emplace_back("create_atoms 1 box");
  c.emplace_back("set group all density 2550");
  snprintf(buf, sizeof(buf), "set group all volume %.17g", dx * dx * dx);
  c.emplace_back(buf);
  snprintf(buf, sizeof(buf), "pair_style peri/shale %.17g %s", delta, extra.c_str());
  c.emplace_back(buf);
  return c;
}

// lattice sum over one particle's family of f(xi_vec) for the square/cubic lattice
template <class F> double family_sum(int dim, double dx, double delta, F f)
{
  const int R = static_cast<int>(delta / dx) + 1;
  double s = 0.0;
  for (int i = -R; i <= R; i++)
    for (int j = -R; j <= R; j++)
      for (int k = (dim == 3 ? -R : 0); k <= (dim == 3 ? R : 0); k++) {
        const double x = i * dx, y = j * dx, z = k * dx;
        const double xi = std::sqrt(x * x + y * y + z * z);
        if (xi == 0.0 || xi > delta * (1 + 1e-10)) continue;
        s += f(x, y, z, xi);
      }
  return s;
}

// energy per unit length of the bonds of an ideal square lattice (m = 4)
// that cross a line between two rows, each at the stretch sc, for a bond
// micro-modulus c0: the lattice form of G = sc^2 c0 delta^4 / 20
double crossing_lattice_energy(double c0, double sc)
{
  double e = 0.0;
  for (int yi = -5; yi <= 0; yi++)
    for (int xj = -5; xj <= 5; xj++)
      for (int yj = 1; yj <= 6; yj++) {
        const double xi = DX * std::hypot(xj, yj - yi);
        if (xi > DELTA * (1 + 1e-10)) continue;
        e += 0.5 * c0 * (1 - xi / DELTA) * sc * sc * xi * DX * DX * DX;
      }
  return e;
}

struct ModelCase {
  const char *word;
  Model model;
};
const ModelCase MODELS[] = {{"plane_stress", Model::PLANE_STRESS},
                            {"plane_strain", Model::PLANE_STRAIN},
                            {"3d", Model::THREE_D}};

std::vector<std::string> body_for(const ModelCase &mc)
{
  const std::string kw = std::string("model ") + mc.word;
  if (mc.model == Model::THREE_D) return box_3d(12, DX, DELTA, kw);
  return plate_2d(20, 20, DX, DELTA, "p p p", 1, kw);
}
}    // namespace

// c0 and s0 as the running style computed them, against the spec's closed forms
TEST(PairPeriShale, ConstantsMatchClosedForms)
{
  for (const auto &mc : MODELS) {
    Lammps l;
    l.cmds(body_for(mc));
    l.cmd("pair_coeff * * " + potential_file() + " longmaxi");
    l.cmd("run 0");
    int dim = 0;
    auto c0 = static_cast<double **>(pair_of(l)->extract("c0", dim));
    auto sc = static_cast<double **>(pair_of(l)->extract("sc", dim));
    ASSERT_EQ(dim, 2);
    const double d3 = DELTA * DELTA * DELTA;
    double c_exp, s_exp;
    if (mc.model == Model::PLANE_STRESS) {
      const double g0 = KIC * KIC / E_LM;
      c_exp = 36.0 * E_LM / (PI * d3);
      s_exp = std::sqrt(5.0 * PI * g0 / (9.0 * E_LM * DELTA));
    } else if (mc.model == Model::PLANE_STRAIN) {
      const double g0 = KIC * KIC * (1 - 1.0 / 16) / E_LM;
      c_exp = 192.0 * E_LM / (5.0 * PI * d3);
      s_exp = std::sqrt(25.0 * PI * g0 / (48.0 * E_LM * DELTA));
    } else {
      const double g0 = KIC * KIC * (1 - 1.0 / 16) / E_LM;
      c_exp = 60.0 * E_LM / (PI * d3 * DELTA);
      s_exp = std::sqrt(g0 / (E_LM * DELTA));
    }
    // same formulas, other grouping of the operations: a few ulp
    EXPECT_NEAR(c0[1][1] / c_exp, 1.0, 1e-14) << mc.word;
    EXPECT_NEAR(sc[1][1] / s_exp, 1.0, 1e-14) << mc.word;
  }
}

// Step 0 already has the bond families (built before the first force call).
TEST(PairPeriShale, FamiliesExistAtStepZero)
{
  Lammps l;
  l.cmds(plate_2d(20, 20, DX, DELTA, "p p p"));
  l.cmd("pair_coeff * * " + potential_file() + " longmaxi");
  l.cmd("compute nb all peri/shale/bonds");
  // stretch the current positions; the reference positions x0 stay
  l.cmd("displace_atoms all ramp x 0.0 1.0e-6 x 0.0 0.01 units box");
  l.cmd("thermo_style custom step pe c_nb[1]");
  l.cmd("run 0");
  EXPECT_EQ(l.eval("c_nb[1]"), 400.0 * 48 / 2);
  EXPECT_GT(l.eval("pe"), 0.0);    // forces and energy at step 0 came from bonds
}

// Memory of the bond lists: 24 bytes per partner slot (4-byte tag, reference
// length, the kernel's stiffness, local index) and 60
// bytes of per-particle numbers (36, and the position kept across LAMMPS's
// rounding of positions), in rows for the local atoms only (plus a
// slack of 1/64 + 16 rows), and a 4-byte no-fail flag and an ID (to
// follow renumbering; 4 bytes, counted as 8 here) per atom slot, ghosts included. On a periodic lattice every family
// has the same 48 partners (no padding). Rows for the ghosts too, as
// LAMMPS's per-atom arrays have them, would cost more than all of this.
TEST(PairPeriShale, BondListMemoryPerEntry)
{
  Lammps l;
  l.cmds(plate_2d(40, 40, DX, DELTA, "p p p"));
  l.cmd("pair_coeff * * " + potential_file() + " longmaxi");
  l.cmd("run 0");
  auto *fix = dynamic_cast<LAMMPS_NS::FixPeriShaleBonds *>(
      l.lmp->modify->get_fix_by_id(LAMMPS_NS::FixPeriShaleBonds::ID));
  auto *atom = l.lmp->atom;
  const double nlocal = atom->nlocal, nall = atom->nlocal + atom->nghost;
  ASSERT_EQ(fix->max_partner(), 48);
  ASSERT_GT(nall, 1.3 * nlocal);    // the periodic box has many ghosts
  const double row = 24.0 * 48 + 60.0;
  const double bound = row * (nlocal + std::floor(nlocal / 64) + 16) + 12.0 * atom->nmax;
  EXPECT_LE(fix->memory_usage(), bound);
  EXPECT_LT(fix->memory_usage(), row * nall);
}

// Homogeneous isotropic stretch of a periodic body: energy density and stress
// against the classical values. Tolerance: the m = 4 lattice quadrature error
// of the horizon integral (computed here: 1.5% in 2D, 0.4% in 3D), plus O(s).
TEST(PairPeriShale, HomogeneousStretch)
{
  const double s = 1.0e-4;
  for (const auto &mc : MODELS) {
    Lammps l;
    l.cmds(body_for(mc));
    l.cmd("pair_coeff * * " + potential_file() + " longmaxi");
    l.cmd("compute p all pressure NULL virial");
    l.cmd("thermo_style custom step pe c_p[1] c_p[2]");
    l.cmd("run 0");    // families in the reference box; then stretch box and body
    char buf[128];
    snprintf(buf, sizeof(buf), "change_box all x scale %.17g y scale %.17g %s remap", 1 + s, 1 + s,
             mc.model == Model::THREE_D ? "z scale 1.0001" : "");
    l.cmd(buf);
    l.cmd("run 0");
    const int dim = PeriShale::model_dimension(mc.model);
    const double natoms = static_cast<double>(l.lmp->atom->natoms);
    const double c0 = PeriShale::conical_c0(mc.model, E_LM, DELTA);
    const double vol = (dim == 3) ? DX * DX * DX : DX * DX;    // partner measure
    // the discrete value this lattice must give exactly
    const double w_lattice =
        0.5 * family_sum(dim, DX, DELTA, [&](double, double, double, double xi) {
          return 0.5 * c0 * (1 - xi / DELTA) * s * s * xi * vol;
        });
    const double sxx_lattice = 0.5 *
        family_sum(dim, DX, DELTA,
                   [&](double x, double, double, double xi) {
                     return c0 * (1 - xi / DELTA) * s * (1 + s) * x * x / xi * vol;
                   }) /
        std::pow(1 + s, dim);
    const double w_pd = l.eval("pe") / natoms;
    const double sxx_pd = -l.eval("c_p[1]");
    EXPECT_NEAR(w_pd / w_lattice, 1.0, 1e-9) << mc.word;
    EXPECT_NEAR(sxx_pd / sxx_lattice, 1.0, 1e-9) << mc.word;

    const double w_classical = PeriShale::classical_isotropic_energy_density(mc.model, E_LM, s);
    const double nu = PeriShale::poisson_ratio(mc.model);
    double sxx_classical = 0.0;
    if (mc.model == Model::PLANE_STRESS) sxx_classical = E_LM * s / (1 - nu);
    if (mc.model == Model::PLANE_STRAIN) sxx_classical = E_LM * s / ((1 + nu) * (1 - 2 * nu));
    if (mc.model == Model::THREE_D) sxx_classical = E_LM * s / (1 - 2 * nu);
    const double quad_err = std::fabs(w_lattice / w_classical - 1.0);
    EXPECT_LT(quad_err, dim == 3 ? 0.005 : 0.016) << mc.word;
    EXPECT_NEAR(w_pd / w_classical, 1.0, quad_err + 1e-6) << mc.word;
    EXPECT_NEAR(sxx_pd / sxx_classical, 1.0, quad_err + 3 * s) << mc.word;
  }
}

// 2d plane strain against 3d (both nu = 1/4): an in-plane isotropic stretch
// with no strain in z of a 3d periodic box, and the same stretch of the 2d
// plane-strain plate, against classical plane strain, W = 2 (lambda + mu) s^2
// = 1.6 E s^2. Each model equals its own lattice sum to 1e-9; each lattice
// sum differs from the continuum by its quadrature error at m = 4 (computed
// here), so the two models agree within the sum of the two errors.
TEST(PairPeriShale, PlaneStrainAgainstThreeD)
{
  const double s = 1.0e-4;
  const double w_classical = 1.6 * E_LM * s * s;
  double w[2] = {0.0, 0.0}, err[2] = {0.0, 0.0};
  for (int d = 0; d < 2; d++) {
    const bool three = (d == 1);
    Lammps l;
    l.cmds(three ? box_3d(12, DX, DELTA, "model 3d")
                 : plate_2d(20, 20, DX, DELTA, "p p p", 1, "model plane_strain"));
    l.cmds({"pair_coeff * * " + potential_file() + " longmaxi", "thermo_style custom step pe",
            "run 0"});
    char buf[128];
    snprintf(buf, sizeof(buf), "change_box all x scale %.17g y scale %.17g remap", 1 + s, 1 + s);
    l.cmd(buf);
    l.cmd("run 0");
    const Model model = three ? Model::THREE_D : Model::PLANE_STRAIN;
    const double c0 = PeriShale::conical_c0(model, E_LM, DELTA);
    const double vol = three ? DX * DX * DX : DX * DX;
    const double w_lattice =
        0.5 * family_sum(three ? 3 : 2, DX, DELTA, [&](double x, double y, double z, double xi) {
          const double r = std::sqrt((1 + s) * (1 + s) * (x * x + y * y) + z * z);
          const double sb = (r - xi) / xi;
          return 0.5 * c0 * (1 - xi / DELTA) * sb * sb * xi * vol;
        });
    w[d] = l.eval("pe") / static_cast<double>(l.lmp->atom->natoms);
    EXPECT_NEAR(w[d] / w_lattice, 1.0, 1e-9) << (three ? "3d" : "plane strain");
    err[d] = std::fabs(w_lattice / w_classical - 1.0);
    EXPECT_LT(err[d], 0.02);
  }
  std::printf("# plane strain %.6g, 3d %.6g J/m^3 (classical %.6g); quadrature errors %.4f, "
              "%.4f\n",
              w[0], w[1], w_classical, err[0], err[1]);
  EXPECT_NEAR(w[1] / w[0], 1.0, err[0] + err[1] + 1e-3);
}

// The G0 calibration: the energy of all bonds crossing a straight line, each
// at the critical stretch, per unit line length, equals G0 within the m = 4
// lattice quadrature error of the crossing integral (2.7%, computed here).
TEST(PairPeriShale, FractureEnergyOfACut)
{
  Lammps l;
  l.cmds(plate_2d(20, 20, DX, DELTA, "p p p"));
  l.cmd("pair_coeff * * " + potential_file() + " longmaxi");
  l.cmd("run 0");
  auto *pair = pair_of(l);
  auto *fix = bonds_of(l);
  auto *atom = l.lmp->atom;
  const double ycut = 10.5 * DX;
  const double s0 = pair->critical_stretch(1, 1);
  std::map<LAMMPS_NS::tagint, int> index;
  for (int i = 0; i < atom->nlocal; i++) index[atom->tag[i]] = i;
  double energy = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->x0[i][1] > ycut) continue;
    for (int k = 0; k < fix->npartner_of()[i]; k++) {
      const int j = index.at(fix->partner_tag(i, k));
      double d[3] = {atom->x0[j][0] - atom->x0[i][0], atom->x0[j][1] - atom->x0[i][1], 0.0};
      pair->minimum_image(d);
      // crosses the cut (and not its periodic image at y = 0)
      if (atom->x0[i][1] + d[1] <= ycut || d[1] <= 0.0) continue;
      const double xi = fix->constants().xi(i, k);
      const double a = atom->vfrac[i] / pair->thickness();
      energy += pair->bond_energy(1, 1, xi * (1 + s0), xi) * a * a;
    }
  }
  const double g0_per_length = energy / (20 * DX);
  const double g0 = KIC * KIC / E_LM;
  const double c0 = PeriShale::conical_c0(Model::PLANE_STRESS, E_LM, DELTA);
  // the same sum over an ideal lattice, independent of the style's families
  const double lattice = crossing_lattice_energy(c0, s0);
  EXPECT_NEAR(g0_per_length / lattice, 1.0, 1e-9);
  const double quad_err = std::fabs(lattice / g0 - 1.0);
  EXPECT_LT(quad_err, 0.03);
  EXPECT_NEAR(g0_per_length / g0, 1.0, quad_err + 1e-9);
}

// A bedding plane (pair_coeff 1 2 interface G0 g): breaking every bond
// across it costs g per unit length, up to the same lattice quadrature
// error as a cut through one material (the same bonds, the same conical
// kernel, one micro-modulus); the plies' own bonds keep their constants.
TEST(PairPeriShale, InterfaceFractureEnergyOfACut)
{
  const double g_iface = 10.0;
  for (const std::string e_part : {"", " E 5.0e9"}) {
    Lammps l;
    auto c = plate_2d(20, 20, DX, DELTA, "p p p", 2);
    c.insert(c.end(),
             {"region up block INF INF 10.5 INF INF INF", "set region up type 2",
              "pair_coeff * * " + potential_file() + " shale_ply1 shale_ply2",
              "pair_coeff 1 2 interface G0 10.0" + e_part, "run 0"});
    l.cmds(c);
    auto *pair = pair_of(l);
    auto *fix = bonds_of(l);
    auto *atom = l.lmp->atom;
    const double c0 = e_part.empty() ? 0.5 *
            (PeriShale::conical_c0(Model::PLANE_STRESS, 40.84e9, DELTA) +
             PeriShale::conical_c0(Model::PLANE_STRESS, 17.12e9, DELTA))
                                     : PeriShale::conical_c0(Model::PLANE_STRESS, 5.0e9, DELTA);
    EXPECT_NEAR(pair->peak_modulus(1, 2) / c0, 1.0, 1e-14);
    // the plies' own bonds: their single-material constants
    EXPECT_EQ(
        pair->critical_stretch(1, 1),
        PeriShale::critical_stretch(Model::PLANE_STRESS, 40.84e9, KIC * KIC / 40.84e9, DELTA));
    EXPECT_EQ(
        pair->critical_stretch(2, 2),
        PeriShale::critical_stretch(Model::PLANE_STRESS, 17.12e9, KIC * KIC / 17.12e9, DELTA));
    const double sc = pair->critical_stretch(1, 2);
    const double ycut = 10.5 * DX;
    std::map<LAMMPS_NS::tagint, int> index;
    for (int i = 0; i < atom->nlocal; i++) index[atom->tag[i]] = i;
    double energy = 0.0;
    for (int i = 0; i < atom->nlocal; i++) {
      if (atom->x0[i][1] > ycut) continue;
      ASSERT_EQ(atom->type[i], 1);
      for (int k = 0; k < fix->npartner_of()[i]; k++) {
        const int j = index.at(fix->partner_tag(i, k));
        double d[3] = {atom->x0[j][0] - atom->x0[i][0], atom->x0[j][1] - atom->x0[i][1], 0.0};
        pair->minimum_image(d);
        if (atom->x0[i][1] + d[1] <= ycut || d[1] <= 0.0) continue;
        ASSERT_EQ(atom->type[j], 2);
        const double xi = fix->constants().xi(i, k);
        const double a = atom->vfrac[i] / pair->thickness();
        energy += pair->bond_energy(1, 2, xi * (1 + sc), xi) * a * a;
      }
    }
    const double g_per_length = energy / (20 * DX);
    const double lattice = crossing_lattice_energy(c0, sc);
    EXPECT_NEAR(g_per_length / lattice, 1.0, 1e-9) << e_part;
    const double quad_err = std::fabs(lattice / g_iface - 1.0);
    EXPECT_LT(quad_err, 0.03) << e_part;
    EXPECT_NEAR(g_per_length / g_iface, 1.0, quad_err + 1e-9) << e_part;
  }
}

// Inter-layer bonds: a single bond between two particles of different plies.
TEST(PairPeriShale, InterlayerBondBreaksTogetherAtTheRuleStretch)
{
  const PeriShale::BondMaterial p1{40.84e9, KIC * KIC / 40.84e9}, p2{17.12e9, KIC * KIC / 17.12e9};
  for (const char *rule : {"min", "energy", "max"}) {
    PeriShale::InterlayerRule r;
    PeriShale::parse_interlayer_rule(rule, r);
    const auto expect = PeriShale::bond_constants(Model::PLANE_STRESS, p1, p2, DELTA, r);
    for (double factor : {0.999, 1.001}) {
      Lammps l;
      l.cmds(
          {"units si", "dimension 2", "boundary f f p", "atom_style peri", "atom_modify map array",
           "region box block 0 0.01 0 0.01 -0.00025 0.00025", "create_box 2 box",
           "create_atoms 1 single 0.004 0.005 0", "create_atoms 2 single 0.0045 0.005 0",
           "set type 1 density 2486", "set type 2 density 2507", "set group all volume 1.25e-10",
           std::string("pair_style peri/shale 0.002 interlayer ") + rule,
           "pair_coeff * * " + potential_file() + " shale_ply1 shale_ply2",
           "compute nb all peri/shale/bonds", "thermo_style custom step c_nb[1] c_nb[2]", "run 0"});
      int dim;
      auto c0 = static_cast<double **>(pair_of(l)->extract("c0", dim));
      auto sc = static_cast<double **>(pair_of(l)->extract("sc", dim));
      const double c1 = PeriShale::conical_c0(Model::PLANE_STRESS, 40.84e9, DELTA);
      const double c2 = PeriShale::conical_c0(Model::PLANE_STRESS, 17.12e9, DELTA);
      EXPECT_NEAR(c0[1][2] / (0.5 * (c1 + c2)), 1.0, 1e-14);
      EXPECT_EQ(c0[1][2], c0[2][1]);
      EXPECT_EQ(sc[1][2], expect.sc);
      EXPECT_EQ(l.eval("c_nb[1]"), 1.0);
      // stretch the bond to factor * sc and compute forces once
      char buf[128];
      snprintf(buf, sizeof(buf), "displace_atoms all move 0 0 0 units box");
      l.cmd(buf);
      snprintf(buf, sizeof(buf), "group right id 2");
      l.cmd(buf);
      snprintf(buf, sizeof(buf), "displace_atoms right move %.17g 0 0 units box",
               0.0005 * factor * expect.sc);
      l.cmd(buf);
      l.cmd("run 0");
      const bool broken = factor > 1.0;
      EXPECT_EQ(l.eval("c_nb[1]"), broken ? 0.0 : 1.0) << rule << " " << factor;
      EXPECT_EQ(l.eval("c_nb[2]"), broken ? 1.0 : 0.0) << rule << " " << factor;
      // both ends hold the bond in the same state
      auto *fix = bonds_of(l);
      ASSERT_EQ(fix->npartner_of()[0], 1);
      ASSERT_EQ(fix->npartner_of()[1], 1);
      EXPECT_EQ(fix->partner_tag(0, 0) > 0, fix->partner_tag(1, 0) > 0);
    }
  }
}

// The energy the kernel tallies (pe) and the energy a breaking bond
// dissipates use the same micro-modulus as the force: the bond model's,
// bit for bit (they used 1 - xi * (1/delta), the stiffness 1 - xi/delta,
// which differ in the last bit for some lengths, e.g. 0.45, 0.9, 1.3 mm
// at delta = 2 mm).
TEST(PairPeriShale, EnergiesUseTheForcesMicroModulusBitForBit)
{
  int checked = 0;
  for (int k = 1; k < 40; k++) {
    for (const double factor : {0.5, 1.001}) {
      char buf[160];
      Lammps l;
      l.cmds({"units si", "dimension 2", "boundary f f p", "atom_style peri",
              "atom_modify map array", "region box block 0 0.01 0 0.01 -0.00025 0.00025",
              "create_box 1 box", "create_atoms 1 single 0.004 0.005 0"});
      snprintf(buf, sizeof(buf), "create_atoms 1 single %.17g 0.005 0", 0.004 + k * 0.00005);
      l.cmd(buf);
      l.cmds({"set group all density 2486", "set group all volume 1.25e-10",
              "pair_style peri/shale 0.002 tally exact",
              "pair_coeff * * " + potential_file() + " shale_ply1", "run 0"});
      auto *fix = bonds_of(l);
      auto *pair = pair_of(l);
      if (fix->npartner_of()[0] != 1) continue;    // beyond the horizon
      const double xi = fix->constants().xi(0, 0);
      l.cmd("group right id 2");
      snprintf(buf, sizeof(buf), "displace_atoms right move %.17g 0 0 units box",
               xi * factor * pair->critical_stretch(1, 1));
      l.cmd(buf);
      l.cmds({"thermo_style custom step pe", "run 0"});
      const double r = l.lmp->atom->x[1][0] - l.lmp->atom->x[0][0];
      const double a = l.lmp->atom->vfrac[0] * pair->inv_thickness();
      const double w = pair->bond_energy(1, 1, r, xi);
      if (factor < 1.0) {
        // pe: each end tallies half of 0.5 w (a_i + a_j) (the exact loop's
        // bits; the vectorised rows' tally, from the entry's stiffness, to
        // a few ulp)
        EXPECT_EQ(l.eval("pe"), 0.5 * w * (a + a)) << "xi " << xi;
        l.cmds({"pair_style peri/shale 0.002 tally rows",
                "pair_coeff * * " + potential_file() + " shale_ply1", "run 0"});
        EXPECT_NEAR(l.eval("pe"), 0.5 * w * (a + a), 1e-15 * w * a) << "xi " << xi;
      } else {
        EXPECT_EQ(fix->npartner_of()[0], 1);
        EXPECT_LT(fix->partner_tag(0, 0), 0) << "xi " << xi;
        // each end dissipates half of w a_i a_j
        EXPECT_EQ(fix->dissipated_energy(), 0.5 * w * a * a + 0.5 * w * a * a) << "xi " << xi;
      }
      checked++;
    }
  }
  EXPECT_EQ(checked, 2 * 39);
}

// Equal materials on two types give exactly the inner-layer bond.
TEST(PairPeriShale, EqualMaterialsGiveInnerLayerBond)
{
  Lammps l;
  l.cmds(plate_2d(10, 10, DX, DELTA, "p p p", 2));
  l.cmd("pair_coeff * * " + potential_file() + " longmaxi longmaxi");
  l.cmd("run 0");
  int dim;
  auto c0 = static_cast<double **>(pair_of(l)->extract("c0", dim));
  auto sc = static_cast<double **>(pair_of(l)->extract("sc", dim));
  EXPECT_EQ(c0[1][2], c0[1][1]);
  EXPECT_EQ(sc[1][2], sc[1][1]);
}

// Displacements and damage do not depend on the 2D thickness h: the same plate
// with h = dx (volume dx^3, thickness from the box) and with h = 7 dx
// (volume 7 dx^3, thickness keyword) under the same opening velocity field.
TEST(PairPeriShale, ThicknessIndependence)
{
  auto run = [](double h, bool keyword) {
    Lammps l;
    char buf[128];
    snprintf(buf, sizeof(buf), "thickness %.17g", h);
    auto c = plate_2d(30, 16, DX, DELTA, "s s p", 1, keyword ? buf : "");
    if (keyword) {
      snprintf(buf, sizeof(buf), "set group all volume %.17g", DX * DX * h);
      c.emplace_back(buf);
    }
    l.cmds(c);
    l.cmds({"pair_coeff * * " + potential_file() + " longmaxi",
            "region upper block INF 12 8 INF INF INF", "group upper region upper",
            "region lower block INF 12 INF 8 INF INF", "group lower region lower",
            "velocity upper set 0 8 0 units box", "velocity lower set 0 -8 0 units box",
            "compute d all peri/shale/damage/atom", "compute nb all peri/shale/bonds",
            "thermo_style custom step c_nb[2]", "timestep 2.0e-8", "fix 1 all nve", "run 300"});
    std::vector<double> out;
    auto *atom = l.lmp->atom;
    std::map<LAMMPS_NS::tagint, int> index;
    for (int i = 0; i < atom->nlocal; i++) index[atom->tag[i]] = i;
    for (auto &kv : index) {
      out.push_back(atom->x[kv.second][0]);
      out.push_back(atom->x[kv.second][1]);
    }
    out.push_back(l.eval("c_nb[2]"));
    return out;
  };
  const auto a = run(DX, false);
  const auto b = run(7 * DX, true);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_GT(a.back(), 100.0);       // bonds did break
  EXPECT_EQ(a.back(), b.back());    // same number of broken bonds
  double maxdiff = 0.0;
  for (std::size_t k = 0; k + 1 < a.size(); k++)
    maxdiff = worst_of(maxdiff, std::fabs(a[k] - b[k]));
  // areas V/h agree to 1 ulp; after 300 steps positions agree to round-off
  EXPECT_LT(maxdiff, 1e-12 * DX * 1e3);
}

// An intact body conserves etotal (density convention) and the physical
// energy balance; drift over 2000 steps at dt = 0.3 dt_crit.
TEST(PairPeriShale, EnergyConservationIntactBody)
{
  Lammps l;
  l.cmds(plate_2d(20, 20, DX, DELTA, "p p p"));
  l.cmds({"pair_coeff * * " + potential_file() + " longmaxi",
          "velocity all create 2.0e24 4928459 dist gaussian", "compute en all peri/shale/energy",
          "thermo_style custom step ke pe etotal c_en[1] c_en[2] c_en[5]", "timestep 2.0e-8",
          "fix 1 all nve", "run 0"});
  const double e0 = l.eval("etotal"), b0 = l.eval("c_en[5]");
  const double k0 = l.eval("c_en[1]");
  l.cmd("run 2000");
  const double e1 = l.eval("etotal"), b1 = l.eval("c_en[5]");
  EXPECT_GT(l.eval("c_en[2]"), 0.1 * k0);    // energy moved into the bonds
  // velocity Verlet: O(dt^2) energy error, bounded, no drift
  EXPECT_NEAR(e1 / e0, 1.0, 2e-3);
  EXPECT_NEAR(b1 / b0, 1.0, 2e-3);
  // physical = density convention x particle area (uniform lattice)
  EXPECT_NEAR(l.eval("c_en[1]") / (l.eval("ke") * DX * DX), 1.0, 1e-12);
}

// The shape-tensor strain of an affinely stretched periodic body is the
// applied strain at every particle, and its stress is Hooke's law.
TEST(PairPeriShale, StrainComputeOfAHomogeneousStretch)
{
  Lammps l;
  l.cmds(plate_2d(20, 20, DX, DELTA, "p p p"));
  l.cmds({"pair_coeff * * " + potential_file() + " longmaxi", "run 0",
          "change_box all x scale 1.001 y scale 0.9995 remap",
          "compute st all peri/shale/strain/atom", "compute exx all reduce max c_st[1]",
          "compute exxmin all reduce min c_st[1]", "compute eyy all reduce ave c_st[2]",
          "compute sxx all reduce ave c_st[7]", "compute exy all reduce max c_st[4]",
          "thermo_style custom step c_exx c_exxmin c_eyy c_sxx c_exy", "run 0"});
  EXPECT_NEAR(l.eval("c_exx"), 1e-3, 1e-12);
  EXPECT_NEAR(l.eval("c_exxmin"), 1e-3, 1e-12);
  EXPECT_NEAR(l.eval("c_eyy"), -5e-4, 1e-12);
  EXPECT_NEAR(std::fabs(l.eval("c_exy")), 0.0, 1e-12);
  const double nu = 1.0 / 3.0;
  EXPECT_NEAR(l.eval("c_sxx") / (E_LM / (1 - nu * nu) * (1e-3 - nu * 5e-4)), 1.0, 1e-9);
}

// The bond blocks on a periodic plate moving as a whole through the x
// boundary (LAMMPS wraps the particles that cross it; their reference
// positions stay): every particle is still in a block after each
// re-neighboring (40 % had lost theirs after the first wrap, their cells
// clashing with their partners' images)
TEST(PairPeriShale, BondBlocksKeepParticlesWrappedThroughAPeriodicBoundary)
{
  Lammps l;
  l.cmds(plate_2d(40, 20, DX, DELTA, "p p p"));
  l.cmd("pair_coeff * * " + potential_file() + " longmaxi");
  l.cmds({"timestep 1.0e-8", "velocity all set 2500.0 0.0 0.0 units box",
          "neigh_modify every 50 delay 0 check no", "fix 1 all nve", "thermo 1000", "run 0",
          "run 200"});
  auto *pair = LAMMPS_NS::PairPeriShale::lookup(l.lmp);
  ASSERT_NE(pair, nullptr);
  // (the plate moved 10 spacings: a quarter of it went through)
  int wrapped = 0;
  for (int i = 0; i < l.lmp->atom->nlocal; i++)
    if (l.lmp->atom->x[i][0] < l.lmp->atom->x0[i][0]) wrapped++;
  EXPECT_GT(wrapped, 150);
  EXPECT_EQ(pair->particles_in_blocks(), 800);
  // (every force call: the 200 steps and the set-ups of run 0 and run 200,
  // which tally the global energy and virial, as the last step does: the
  // blocks tally them)
  EXPECT_EQ(pair->particle_steps_in_blocks(), 800L * 202);
}

// The blocks' memory rule: with less memory than a build needs
// (PERI_SHALE_BLOCKS_MEMORY, GB per node, in place of MemAvailable) the
// blocks stand aside and the rows compute every particle, the same run bit
// for bit as blocks no; with enough, they compute
TEST(Pair, BlocksStandAsideWhenMemoryIsShort)
{
  auto run = [](const char *gb, const std::string &options, long *in_blocks) {
    if (gb)
      setenv("PERI_SHALE_BLOCKS_MEMORY", gb, 1);
    else
      unsetenv("PERI_SHALE_BLOCKS_MEMORY");
    Lammps l;
    l.cmds(opening_plate(30, 16, 6.0, options));
    l.cmd("run 200");
    *in_blocks = LAMMPS_NS::PairPeriShale::lookup(l.lmp)->particles_in_blocks();
    unsetenv("PERI_SHALE_BLOCKS_MEMORY");
    return tagged_snapshot(l);
  };
  long short_blocks = -1, plenty_blocks = -1, none_blocks = -1;
  // (the plate's build wants about 20 bytes x 23 000 entries: 0.5 MB)
  const auto short_mem = run("0.0001", "", &short_blocks);
  const auto plenty = run("100", "", &plenty_blocks);
  const auto none = run(nullptr, "blocks no", &none_blocks);
  EXPECT_EQ(short_blocks, 0);
  EXPECT_GT(plenty_blocks, 300);
  EXPECT_EQ(none_blocks, 0);
  ASSERT_GT(none.broken.size(), 20u);
  EXPECT_EQ(short_mem.atoms, none.atoms);
  EXPECT_EQ(short_mem.broken, none.broken);
  EXPECT_EQ(plenty.atoms, none.atoms);
}

// calibrate lattice in LAMMPS: the stiffness tensor a bulk particle of the
// lattice has (its energy density under affine strains, as LAMMPS's pe/atom
// reports it: no code of the calibration) against the tensor asked for, for
// isotropic rock at integer and non-integer m in 2d and 3d and for plies at
// an angle to the lattice; the energy of a cut pulled apart against G0; the
// continuum default untouched; restart; bad input.

#include "lammps_test_env.h"

#include "atom.h"
#include "fix_peri_shale_bonds.h"
#include "peri_shale_bedding.h"

#include "gtest/gtest.h"

#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

using namespace PeriShaleTest;
using PeriShale::Model;

namespace {
constexpr double PI = 3.14159265358979323846;
constexpr double DX = 0.5e-3;
constexpr double E_LM = 8.58e9;    // longmaxi
constexpr double KIC = 0.99e6;
const char *LONGMAXI = "E 8.58e9 KIC 0.99e6 density 2550";

using Voigt = std::array<std::array<double, 6>, 6>;

// a free plate (2d) or cube (3d) of n particles a side, horizon m dx
std::vector<std::string> body(int dim, int n, double m, const std::string &pair_extra)
{
  if (dim == 2) return plate_2d(n, n, DX, m * DX, "s s p", 1, pair_extra);
  return cube_3d(n, DX, m * DX, "s s s", pair_extra);
}

// the ID of the particle nearest the body's centre
long central_id(Lammps &l, int dim, int n)
{
  auto *atom = l.lmp->atom;
  long best = -1;
  double bd = HUGE_VAL;
  for (int i = 0; i < atom->nlocal; i++) {
    double d = 0.0;
    for (int k = 0; k < dim; k++) d += std::pow(atom->x[i][k] - 0.5 * n * DX, 2);
    if (d < bd) {
      bd = d;
      best = atom->tag[i];
    }
  }
  return best;
}

// the Voigt stiffness of the central particle: its energy density W (pe/atom)
// under the affine strains e_a and e_a + e_b (amplitude 1e-6, engineering
// shears), C_aa = 2 W(e_a) / e^2, C_ab = (W(e_a + e_b) - W(e_a) - W(e_b)) / e^2
Voigt measured_stiffness(int dim, double m, const std::string &pair_extra,
                         const std::vector<std::string> &coeffs)
{
  const int n = 2 * static_cast<int>(std::ceil(m)) + 5;
  Lammps l;
  l.cmds(body(dim, n, m, pair_extra));
  l.cmds(coeffs);
  const long id = central_id(l, dim, n);
  l.cmds({"compute pea all pe/atom", "fix ref all store/state 0 x y z",
          fmt::format("group centre id {}", id), "compute w centre reduce sum c_pea",
          "thermo_style custom step c_w", "thermo 1", "run 0"});
  const int nv = (dim == 2) ? 3 : 6;
  const double e = 1.0e-6;
  auto energy = [&](const std::array<double, 6> &v) {
    // the strain tensor of the Voigt vector (2d: e11 e22 g12; 3d: e11 e22
    // e33 g23 g13 g12), a displacement u = eps x about the centre
    double eps[3][3] = {};
    if (dim == 2) {
      eps[0][0] = v[0];
      eps[1][1] = v[1];
      eps[0][1] = eps[1][0] = 0.5 * v[2];
    } else {
      for (int k = 0; k < 3; k++) eps[k][k] = v[k];
      eps[1][2] = eps[2][1] = 0.5 * v[3];
      eps[0][2] = eps[2][0] = 0.5 * v[4];
      eps[0][1] = eps[1][0] = 0.5 * v[5];
    }
    // positions from the stored reference ones: x = x_ref + eps x_ref
    const char *xyz[3] = {"x", "y", "z"};
    for (int i = 0; i < dim; i++) {
      std::string u = fmt::format("f_ref[{}]", i + 1);
      for (int j = 0; j < dim; j++) u += fmt::format("+({:.17g})*f_ref[{}]", eps[i][j], j + 1);
      l.cmds({fmt::format("variable p{} atom {}", xyz[i], u),
              fmt::format("set group all {} v_p{}", xyz[i], xyz[i])});
    }
    l.cmd("run 0");
    return l.eval("c_w");
  };
  Voigt c{};
  std::vector<double> wa(nv);
  for (int a = 0; a < nv; a++) {
    std::array<double, 6> v{};
    v[a] = e;
    wa[a] = energy(v);
    c[a][a] = 2.0 * wa[a] / (e * e);
  }
  for (int a = 0; a < nv; a++)
    for (int b = a + 1; b < nv; b++) {
      std::array<double, 6> v{};
      v[a] = v[b] = e;
      c[a][b] = c[b][a] = (energy(v) - wa[a] - wa[b]) / (e * e);
    }
  return c;
}

// Voigt index of the tensor pair (i, j)
int voigt(int dim, int i, int j)
{
  if (i == j) return i;
  if (dim == 2) return 2;
  return (i + j == 1) ? 5 : ((i + j == 2) ? 4 : 3);    // (0 1) -> 5, (0 2) -> 4, (1 2) -> 3
}

// the Voigt matrix of a fully symmetric tensor C_ijkl
Voigt to_voigt(int dim, const double (&t)[3][3][3][3])
{
  Voigt v{};
  for (int i = 0; i < dim; i++)
    for (int j = 0; j < dim; j++)
      for (int k = 0; k < dim; k++)
        for (int l = 0; l < dim; l++) v[voigt(dim, i, j)][voigt(dim, k, l)] = t[i][j][k][l];
  return v;
}

// the tensor asked for: an isotropic bond-based solid (C11 = 9E/8, C12 =
// C66 = 3E/8 in plane stress; 6E/5 and 2E/5 in 3d), or a ply's closed form
// rotated from its bedding frame (R's columns: the bedding's axes)
void isotropic_tensor(int dim, double e, double (&t)[3][3][3][3])
{
  const double lam = (dim == 2) ? 3.0 * e / 8.0 : 2.0 * e / 5.0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      for (int k = 0; k < 3; k++)
        for (int l = 0; l < 3; l++)
          t[i][j][k][l] = (i < dim && j < dim && k < dim && l < dim)
              ? lam * ((i == j) * (k == l) + (i == k) * (j == l) + (i == l) * (j == k))
              : 0.0;
}

void rotated(const double (&r)[3][3], const double (&in)[3][3][3][3], double (&out)[3][3][3][3])
{
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      for (int k = 0; k < 3; k++)
        for (int l = 0; l < 3; l++) {
          double s = 0.0;
          for (int p = 0; p < 3; p++)
            for (int q = 0; q < 3; q++)
              for (int u = 0; u < 3; u++)
                for (int w = 0; w < 3; w++)
                  s += r[i][p] * r[j][q] * r[k][u] * r[l][w] * in[p][q][u][w];
          out[i][j][k][l] = s;
        }
}

// the largest |measured - asked| over the components, relative to C11
double worst(int dim, const Voigt &got, const Voigt &want)
{
  const int nv = (dim == 2) ? 3 : 6;
  double c11 = 0.0, w = 0.0;
  for (int a = 0; a < dim; a++) c11 = std::max(c11, want[a][a]);
  for (int a = 0; a < nv; a++)
    for (int b = 0; b < nv; b++) w = std::max(w, std::fabs(got[a][b] - want[a][b]) / c11);
  return w;
}

// an opening plate with these pair_style options, run 100 steps, written to
// a restart file and run 100 more, against the same continued from the
// file (no pair_style again): the same atoms and broken bonds, bit for bit;
// check(l) on the first instance (may be null)
void expect_restart_bitwise(const std::string &options, void (*check)(Lammps &))
{
  const std::string file = scratch_dir() + "/lattice_calibration_" +
      std::to_string(std::hash<std::string>()(options) % 100000) + ".restart";
  TaggedState straight, continued;
  {
    Lammps l;
    l.cmds(opening_plate(30, 16, 6.0, options));
    l.cmd("run 100");
    if (check) check(l);
    l.cmd("write_restart " + file);
    l.cmd("run 100");
    straight = tagged_snapshot(l);
  }
  {
    Lammps l;
    l.cmds({"read_restart " + file, "timestep 2.0e-8", "fix 1 all nve", "run 100"});
    continued = tagged_snapshot(l);
  }
  ASSERT_GT(straight.broken.size(), 20u);
  EXPECT_EQ(continued.atoms, straight.atoms);
  EXPECT_EQ(continued.broken, straight.broken);
}
}    // namespace

// isotropic rock: the continuum calibration's errors on the lattice (the
// issue's table: C11 -3.3 % at m = 3, +0.9 % at 3.3, -1.2 % at 4) become the
// strain's own nonlinearity (amplitude 1e-6: a few 1e-6 of C11); bound
// 0.05 % (the target is 0.5 %)
TEST(LatticeCalibration, IsotropicTensorAsAsked)
{
  for (int dim : {2, 3})
    for (double m : {2.5, 3.0, 3.3, 4.0}) {
      if (dim == 3 && m > 3.0) continue;
      double t[3][3][3][3];
      isotropic_tensor(dim, E_LM, t);
      const Voigt want = to_voigt(dim, t);
      const std::vector<std::string> rock = {std::string("pair_coeff 1 1 ") + LONGMAXI};
      const double before = worst(dim, measured_stiffness(dim, m, "", rock), want);
      const double after = worst(dim, measured_stiffness(dim, m, "calibrate lattice", rock), want);
      printf("isotropic %dd m = %.1f: largest component error %.3f %% of C11 (continuum), "
             "%.5f %% (lattice)\n",
             dim, m, 100 * before, 100 * after);
      EXPECT_LT(after, 5e-4) << dim << "d m = " << m;
      EXPECT_GT(before, 0.005) << dim << "d m = " << m;    // (the continuum's: 1 % to 7 %)
    }
}

// the 2d ply (E 23.4 / E_normal 9.1 GPa, nu12 0.35) with its bedding
// at 37 deg to the lattice: continuum up to 10 % off at m = 3, the lattice
// calibration within 0.05 % of C11 in every component at m = 3 and 3.3;
// and a 3d transversely isotropic ply with its normal along (1, 2, 3)
TEST(LatticeCalibration, PlyTensorAsAskedAtAnyAngle)
{
  {
    PeriShale::BeddingInput in;
    in.angle_deg = 37.0;
    in.e_along = 23.4e9;
    in.e_normal = 9.1e9;
    in.nu12 = 0.35;
    in.g0_across = in.g0_along = 100.0;
    const auto bed = PeriShale::bedding_constants(Model::PLANE_STRESS, in);
    double tb[3][3][3][3] = {}, t[3][3][3][3];
    tb[0][0][0][0] = bed.c11;
    tb[1][1][1][1] = bed.c22;
    tb[0][0][1][1] = tb[1][1][0][0] = tb[0][1][0][1] = tb[1][0][1][0] = tb[0][1][1][0] =
        tb[1][0][0][1] = bed.c12;
    const double r[3][3] = {{bed.dir[0], -bed.dir[1], 0}, {bed.dir[1], bed.dir[0], 0}, {0, 0, 1}};
    rotated(r, tb, t);
    const Voigt want = to_voigt(2, t);
    const std::vector<std::string> ply = {"pair_coeff 1 1 E 23.4e9 G0 100 density 2550",
                                          "pair_coeff 1 1 bedding 37 E_normal 9.1e9 nu12 0.35"};
    for (double m : {3.0, 3.3}) {
      const double before = worst(2, measured_stiffness(2, m, "", ply), want);
      const double after = worst(2, measured_stiffness(2, m, "calibrate lattice", ply), want);
      printf("2d ply at 37 deg, m = %.1f: largest component error %.3f %% of C11 (continuum), "
             "%.5f %% (lattice)\n",
             m, 100 * before, 100 * after);
      EXPECT_LT(after, 5e-4) << "m = " << m;
      EXPECT_GT(before, 0.03) << "m = " << m;
    }
  }
  {
    PeriShale::BeddingInput in;
    in.normal[0] = 1;
    in.normal[1] = 2;
    in.normal[2] = 3;
    in.e_along = 20e9;
    in.e_normal = 10e9;
    in.g0_across = in.g0_along = 100.0;
    const auto bed = PeriShale::bedding_constants(Model::THREE_D, in);
    // the bedding frame: axes 1, 2 in the plane, 3 along the normal
    double tb[3][3][3][3] = {}, t[3][3][3][3];
    tb[0][0][0][0] = tb[1][1][1][1] = bed.c11;
    tb[2][2][2][2] = bed.c33;
    auto sym = [&](int a, int b, double v) {
      tb[a][a][b][b] = tb[b][b][a][a] = tb[a][b][a][b] = tb[b][a][b][a] = tb[a][b][b][a] =
          tb[b][a][a][b] = v;
    };
    sym(0, 1, bed.c12);
    sym(0, 2, bed.c13);
    sym(1, 2, bed.c13);
    const double s = std::sqrt(14.0), nrm[3] = {1 / s, 2 / s, 3 / s};
    // e1 perpendicular to n, e2 = n x e1
    double e1[3] = {nrm[1], -nrm[0], 0.0};
    const double l1 = std::hypot(e1[0], e1[1]);
    e1[0] /= l1;
    e1[1] /= l1;
    const double e2[3] = {nrm[1] * e1[2] - nrm[2] * e1[1], nrm[2] * e1[0] - nrm[0] * e1[2],
                          nrm[0] * e1[1] - nrm[1] * e1[0]};
    const double r[3][3] = {{e1[0], e2[0], nrm[0]}, {e1[1], e2[1], nrm[1]}, {e1[2], e2[2], nrm[2]}};
    rotated(r, tb, t);
    const Voigt want = to_voigt(3, t);
    const std::vector<std::string> ply = {"pair_coeff 1 1 E 20e9 G0 100 density 2550",
                                          "pair_coeff 1 1 bedding 1 2 3 E_normal 10e9"};
    const double before = worst(3, measured_stiffness(3, 3.0, "", ply), want);
    const double after = worst(3, measured_stiffness(3, 3.0, "calibrate lattice", ply), want);
    printf("3d ply, normal (1, 2, 3), m = 3: largest component error %.3f %% of C11 "
           "(continuum), %.5f %% (lattice)\n",
           100 * before, 100 * after);
    EXPECT_LT(after, 5e-4);
  }
}

// pulling the halves of a plate apart (as in the softening tests): the energy
// the bonds across the line held when they broke, per unit length, is G0 to
// the brittle bond's one-step overshoot (0.3 %) with the lattice
// calibration; -6.7 % (m = 3) and -1.3 % (m = 3.3) with the continuum's
TEST(LatticeCalibration, CutEnergyIsG0)
{
  auto cut = [](double m, const std::string &extra) {
    Lammps l;
    auto c = plate_2d(40, 40, DX, m * DX, "p s p", 1, extra);
    c.insert(
        c.end(),
        {std::string("pair_coeff 1 1 ") + LONGMAXI, "region upper block INF INF 20 INF INF INF",
         "group upper region upper", "group lower subtract all upper",
         "compute en all peri/shale/energy", "fix up upper move linear 0 1.0 0 units box",
         "fix dn lower move linear 0 -1.0 0 units box", "timestep 1.0e-8", "thermo 0", "run 8000"});
    l.cmds(c);
    return l.eval("c_en[3]") / (40 * DX) / (KIC * KIC / E_LM);
  };
  for (double m : {3.0, 3.3}) {
    const double lat = cut(m, "calibrate lattice"), cont = cut(m, "");
    printf("cut energy / G0 at m = %.1f: %.4f (continuum), %.4f (lattice)\n", m, cont, lat);
    EXPECT_NEAR(lat, 1.0, 0.006) << m;
    EXPECT_LT(cont, 0.995) << m;
  }
}

// the continuum calibration is the default and 'calibrate continuum' says
// so: bitwise the same run; the lattice's changes it
TEST(LatticeCalibration, ContinuumIsTheDefault)
{
  auto run = [](const std::string &extra) {
    Lammps l;
    l.cmds(opening_plate(30, 16, 6.0, extra));
    l.cmd("run 200");
    return tagged_snapshot(l);
  };
  const auto ref = run("");
  const auto cont = run("calibrate continuum");
  const auto lat = run("calibrate lattice");
  ASSERT_GT(ref.broken.size(), 20u);
  EXPECT_EQ(cont.atoms, ref.atoms);
  EXPECT_EQ(cont.broken, ref.broken);
  EXPECT_NE(lat.atoms, ref.atoms);
}

// the calibration's lattice is in the restart file: a run continued from
// one is the straight run, bit for bit, without pair_style again
TEST(LatticeCalibration, SurvivesARestart)
{
  expect_restart_bitwise("calibrate lattice", nullptr);
}

TEST(LatticeCalibration, BadInput)
{
  auto plate = plate_2d(20, 20, DX, 3 * DX, "s s p");
  plate.pop_back();
  expect_error(plate, fmt::format("pair_style peri/shale {} calibrate grid", 3 * DX),
               {"calibrate must be continuum or lattice", "grid"});
  // particles off the square lattice: a hexagonal one of the same volume
  expect_error({"units si", "dimension 2", "boundary s s p", "atom_style peri",
                "atom_modify map array", "lattice hex 0.5e-3", "region box block 0 12 0 8 -0.5 0.5",
                "create_box 1 box", "create_atoms 1 box", "set group all density 2550",
                "set group all volume 1.25e-10", "pair_style peri/shale 1.5e-3 calibrate lattice",
                std::string("pair_coeff 1 1 ") + LONGMAXI},
               "run 0", {"calibrate lattice", "partners", "not on that lattice"});
  // particles of two volumes
  auto mixed = plate_2d(20, 20, DX, 3 * DX, "s s p", 1, "calibrate lattice");
  mixed.insert(mixed.end(),
               {std::string("pair_coeff 1 1 ") + LONGMAXI,
                "region left block INF 5 INF INF INF INF", "group left region left",
                "set group left volume 1.3e-10"});
  expect_error(mixed, "run 0", {"calibrate lattice", "one volume", "1.3e-10"});
  // a strength: the softening law is the continuum's
  auto soft = plate_2d(20, 20, DX, 3 * DX, "s s p", 1, "calibrate lattice");
  soft.emplace_back(std::string("pair_coeff 1 1 ") + LONGMAXI + " strength 5e6");
  expect_error(soft, "run 0", {"calibrate lattice does not take strengths"});
}

// The surface correction (surface energy): the energy density, under a
// uniaxial strain along a free edge, of the particles of the edge row and
// the next, relative to the bulk's: 0.76 and 0.975 without the correction
// (the missing half family), 0.993 and 1.065 with it (the energy method is
// exact for no row: a bond between the first two rows takes the mean of
// their factors); across the edge 0.50 and 0.71 without, 0.75 and 0.92
// with it; the bulk, farther than two horizons from every edge, untouched
// to the bit
namespace {
std::array<double, 4> edge_profile(const std::string &surface, bool along)
{
  Lammps l;
  auto c = plate_2d(40, 20, DX, 3 * DX, "s s p", 1, "surface " + surface);
  c.insert(c.end(), {std::string("pair_coeff 1 1 ") + LONGMAXI, "compute pea all pe/atom"});
  // rows 0 and 1 (edge y = 0) and 10 (the middle), x from 15 to 25 spacings
  for (int r : {0, 1, 10})
    c.insert(c.end(),
             {fmt::format("region r{0} block 15 25 {1} {2} INF INF", r, r - 0.5, r + 0.5),
              fmt::format("group r{0} region r{0}", r),
              fmt::format("compute w{0} r{0} reduce ave c_pea", r)});
  c.insert(c.end(),
           {"thermo_style custom step c_w0 c_w1 c_w10", "run 0",
            along ? "variable p atom x*1.0001" : "variable p atom y*1.0001",
            along ? "set group all x v_p" : "set group all y v_p", "run 0"});
  l.cmds(c);
  const double bulk = l.eval("c_w10");
  return {l.eval("c_w0") / bulk, l.eval("c_w1") / bulk, bulk, 0.0};
}
}    // namespace

TEST(SurfaceCorrection, EdgeRowsNearTheBulkStiffness)
{
  const auto none = edge_profile("none", true), energy = edge_profile("energy", true);
  printf("strain along the edge: rows 0, 1 / bulk %.4f %.4f (none), %.4f %.4f (energy)\n", none[0],
         none[1], energy[0], energy[1]);
  EXPECT_LT(none[0], 0.8);
  EXPECT_NEAR(energy[0], 1.0, 0.02);
  EXPECT_NEAR(energy[1], 1.0, 0.08);
  EXPECT_EQ(energy[2], none[2]);    // the bulk's, bit for bit
  const auto none_y = edge_profile("none", false), energy_y = edge_profile("energy", false);
  printf("strain across the edge: rows 0, 1 / bulk %.4f %.4f (none), %.4f %.4f (energy)\n",
         none_y[0], none_y[1], energy_y[0], energy_y[1]);
  // (across the edge half the bonds are gone, 0.50; the correction brings
  // 0.75: a bond from the edge row takes the mean of its ends' factors,
  // about 2 and 1)
  EXPECT_LT(none_y[0], 0.55);
  EXPECT_GT(energy_y[0], none_y[0] + 0.2);
  EXPECT_LT(energy_y[1], 1.0);
  EXPECT_EQ(energy_y[2], none_y[2]);
}

// the factors are kept in the restart file: a continued run is the straight
// one bit for bit; bad input
TEST(SurfaceCorrection, RestartAndBadInput)
{
  expect_restart_bitwise("surface energy", [](Lammps &l) {
    ASSERT_NE(bonds_of(l)->surface_factors(), nullptr);
  });

  auto plate = plate_2d(20, 20, DX, 3 * DX, "s s p");
  plate.pop_back();
  expect_error(plate, fmt::format("pair_style peri/shale {} surface volume", 3 * DX),
               {"surface must be none or energy", "volume"});
  // given after the bonds were built without it
  auto late = plate_2d(20, 20, DX, 3 * DX, "s s p");
  late.insert(late.end(),
              {std::string("pair_coeff 1 1 ") + LONGMAXI, "run 0",
               fmt::format("pair_style peri/shale {} surface energy", 3 * DX),
               std::string("pair_coeff 1 1 ") + LONGMAXI});
  expect_error(late, "run 0", {"surface energy", "built without the surface correction"});
}

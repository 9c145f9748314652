// Anisotropic plies (pair_coeff I I bedding) in LAMMPS: with equal
// constants the run is today's isotropic one bit for bit; the directional
// stiffness of the lattice and the fracture energy of straight cuts at
// several angles to the bedding against the closed forms of the model; the
// constants survive a restart; bad input stops with a message naming it.

#include "lammps_test_env.h"

#include "atom.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "modify.h"
#include "pair_peri_shale.h"
#include "peri_shale_bedding.h"

#include "gtest/gtest.h"

#include <array>
#include <cmath>
#include <map>
#include <set>

using namespace PeriShaleTest;
using LAMMPS_NS::tagint;
using PeriShale::Model;

namespace {
constexpr double PI = 3.14159265358979323846;
constexpr double DX = 5.0e-4;
constexpr double DELTA = 2.0e-3;    // m = 4
constexpr double E_LM = 8.58e9;     // longmaxi
constexpr double KIC = 0.99e6;

// elastic energy density of particle 0 of a periodic plate under the
// affine uniaxial strain eps along the angle alpha (rad) from x: the
// half-bond energies of its family (with the bonds' direction factors)
double uniaxial_energy(Lammps &l, double alpha, double eps)
{
  auto *atom = l.lmp->atom;
  auto *pair = pair_of(l);
  auto *fix = bonds_of(l);
  std::map<tagint, int> index;
  for (int i = 0; i < atom->nlocal; i++) index[atom->tag[i]] = i;
  const double e[2] = {cos(alpha), sin(alpha)};
  const int i = 0;
  double w = 0.0;
  for (int k = 0; k < fix->npartner_of()[i]; k++) {
    const int j = index.at(fix->partner_tag(i, k));
    double d[3] = {atom->x0[j][0] - atom->x0[i][0], atom->x0[j][1] - atom->x0[i][1], 0.0};
    pair->minimum_image(d);
    const double de = d[0] * e[0] + d[1] * e[1];
    const double fd[2] = {d[0] + eps * de * e[0], d[1] + eps * de * e[1]};
    const double r = std::hypot(fd[0], fd[1]);
    const double xi = fix->constants().xi(i, k);
    const double g = fix->bond_factor() ? fix->bond_factor()[i][k] : 1.0;
    w += 0.5 * pair->bond_energy(1, 1, r, xi, g) * atom->vfrac[j] / pair->thickness();
  }
  return w;
}

// per unit length, the critical energies of the bonds that cross the line
// y = 10.5 dx of a periodic plate (each bond once, from its lower end)
double cut_energy(Lammps &l)
{
  auto *atom = l.lmp->atom;
  auto *pair = pair_of(l);
  auto *fix = bonds_of(l);
  std::map<tagint, int> index;
  for (int i = 0; i < atom->nlocal; i++) index[atom->tag[i]] = i;
  const double ycut = 10.5 * DX;
  double energy = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->x0[i][1] > ycut) continue;
    for (int k = 0; k < fix->npartner_of()[i]; k++) {
      const int j = index.at(fix->partner_tag(i, k));
      double d[3] = {atom->x0[j][0] - atom->x0[i][0], atom->x0[j][1] - atom->x0[i][1], 0.0};
      pair->minimum_image(d);
      if (atom->x0[i][1] + d[1] <= ycut || d[1] <= 0.0) continue;
      const double xi = fix->constants().xi(i, k);
      const double sc = fix->bond_breaking_stretch() ? fix->bond_breaking_stretch()[i][k]
                                                     : pair->critical_stretch(1, 1);
      const double g = fix->bond_factor() ? fix->bond_factor()[i][k] : 1.0;
      const double a = atom->vfrac[i] / pair->thickness();
      energy += pair->bond_energy(1, 1, xi * (1 + sc), xi, g) * a * a;
    }
  }
  return energy / (20 * DX);
}

std::vector<std::string> cube_3d(int n)
{
  return PeriShaleTest::cube_3d(n, DX, DELTA, "p p p");
}

std::vector<std::string> periodic_plate(const std::string &bedding)
{
  auto c = plate_2d(20, 20, DX, DELTA, "p p p", 1);
  c.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
  if (!bedding.empty()) c.emplace_back("pair_coeff 1 1 bedding " + bedding);
  c.emplace_back("run 0");
  return c;
}
}    // namespace

// with equal constants (the defaults of E_normal and G0_along) a ply is the
// isotropic material, bit for bit, through cracking
TEST(Bedding, EqualConstantsGiveTheIsotropicRunBitForBit)
{
  TaggedState ref, s;
  {
    Lammps l;
    l.cmds(opening_plate(30, 16, 6.0));
    l.cmd("run 300");
    ref = tagged_snapshot(l);
  }
  {
    Lammps l;
    auto c = opening_plate(30, 16, 6.0);
    c.insert(c.end() - 3, "pair_coeff 1 1 bedding 30");
    l.cmds(c);
    l.cmd("run 300");
    ASSERT_NE(bonds_of(l)->bond_factor(), nullptr);    // the anisotropic path ran
    s = tagged_snapshot(l);
  }
  ASSERT_GT(ref.broken.size(), 50u);
  EXPECT_EQ(s.atoms, ref.atoms);
  EXPECT_EQ(s.broken, ref.broken);
}

// the lattice's energy under uniaxial strain at angles 0 to 90 deg from the
// bedding, relative to the isotropic material of the same E_eq on the same
// lattice (which cancels most of the lattice quadrature error of m = 4),
// against C'11(alpha) / C11_iso of the closed form
TEST(Bedding, DirectionalStiffnessAgainstTheClosedForm)
{
  for (const char *extra : {"E_normal 4.29e9", "E_normal 4.29e9 nu12 0.4", "E_normal 17.16e9"})
    for (double bed_deg : {0.0, 30.0}) {
      Lammps l;
      l.cmds(periodic_plate(fmt::format("{} {}", bed_deg, extra)));
      PeriShale::BeddingInput in;
      in.angle_deg = bed_deg;
      in.e_along = E_LM;
      in.g0_across = in.g0_along = KIC * KIC / E_LM;
      sscanf(extra, "E_normal %lf nu12 %lf", &in.e_normal, &in.nu12);
      const auto bed = PeriShale::bedding_constants(Model::PLANE_STRESS, in);
      Lammps iso;
      auto c = plate_2d(20, 20, DX, DELTA, "p p p", 1);
      c.emplace_back(fmt::format("pair_coeff 1 1 E {:.17g} G0 100", bed.e_equiv));
      c.emplace_back("run 0");
      iso.cmds(c);
      for (double a_deg : {0.0, 30.0, 45.0, 60.0, 90.0}) {
        const double alpha = a_deg * PI / 180.0;
        const double ratio = uniaxial_energy(l, alpha, 1e-4) / uniaxial_energy(iso, alpha, 1e-4);
        const double expect =
            PeriShale::bedding_uniaxial_modulus(bed, alpha - bed_deg * PI / 180.0) /
            (9.0 / 8.0 * bed.e_equiv);
        // tolerance: the ratio cancels the lattice's error on the isotropic
        // part; what remains is its quadrature error on the harmonics of g.
        // The square m = 4 lattice integrates the cos 2psi part to within
        // 0.7 % of its amplitude a and the cos 4psi part (which shares the
        // lattice's own four-fold symmetry) to within 4.5 % of b (measured
        // over these angles: 0.34 % at a = 0.5, b = 0; 1.4 % at b = 0.32):
        // bound 0.2 % + 1 % |a| + 5 % |b|
        const double tol = (0.002 + 0.01 * std::fabs(bed.a) + 0.05 * std::fabs(bed.b)) * expect;
        EXPECT_NEAR(ratio, expect, tol) << extra << " bedding " << bed_deg << " strain " << a_deg;
      }
    }
}

// breaking every bond across a straight line costs G(phi) = G0_eq (1 +
// r2/3 cos 2phi) per unit length, phi the angle between the line's normal
// and the bedding: G0 across the bedding, G0_along along it, up to the
// m = 4 lattice quadrature error: that of the isotropic calibration (the
// same lattice, -2.7 %, bound 3 % as for a cut through one isotropic
// material) plus that of the cos 2psi part of the critical energy, whose
// amplitude is r2/3 of G0_eq: within 6 % of it (measured 4.2 % at r2 =
// 0.75 over these angles)
TEST(Bedding, FractureEnergyOfCutsAtSeveralAngles)
{
  const double g_across = KIC * KIC / E_LM;    // the material's G0
  const double g_along = 0.6 * g_across;
  Lammps iso;
  iso.cmds(periodic_plate(""));
  const double quad = cut_energy(iso) / g_across - 1.0;    // the lattice's own error
  EXPECT_LT(std::fabs(quad), 0.03);
  for (double bed_deg : {0.0, 30.0, 60.0, 90.0}) {
    Lammps l;
    l.cmds(periodic_plate(fmt::format("{} G0_along {:.17g}", bed_deg, g_along)));
    PeriShale::BeddingInput in;
    in.angle_deg = bed_deg;
    in.e_along = in.e_normal = E_LM;
    in.g0_across = g_across;
    in.g0_along = g_along;
    const auto bed = PeriShale::bedding_constants(Model::PLANE_STRESS, in);
    // the cut's normal is y: its angle to the bedding
    const double phi = (90.0 - bed_deg) * PI / 180.0;
    const double expect = PeriShale::bedding_fracture_energy(bed, phi);
    const double got = cut_energy(l);
    const double harmonic = 0.06 * std::fabs(bed.r2) / 3.0;
    EXPECT_NEAR(got / expect, 1.0, 0.03 + harmonic) << bed_deg;
    // and the isotropic lattice's own relative error, up to the harmonic's
    EXPECT_NEAR(got / expect - 1.0, quad, harmonic + 0.002) << bed_deg;
  }
}

// the plies' constants come back from a restart file: the same factors
TEST(Bedding, SurvivesARestart)
{
  const std::string file = scratch_dir() + "/bedding.restart";
  std::vector<double> g1, s1;
  {
    Lammps l;
    l.cmds(periodic_plate("25 E_normal 5e9 G0_along 80 nu12 0.35"));
    auto *fix = bonds_of(l);
    for (int k = 0; k < fix->npartner_of()[0]; k++) {
      g1.push_back(fix->bond_factor()[0][k]);
      s1.push_back(fix->bond_breaking_stretch()[0][k]);
    }
    l.cmd("write_restart " + file);
  }
  Lammps l;
  l.cmds({"read_restart " + file, "run 0"});
  auto *fix = bonds_of(l);
  ASSERT_NE(fix->bond_factor(), nullptr);
  auto *atom = l.lmp->atom;
  int i0 = -1;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->tag[i] == 1) i0 = i;
  ASSERT_GE(i0, 0);
  ASSERT_EQ(static_cast<std::size_t>(fix->npartner_of()[i0]), g1.size());
  for (std::size_t k = 0; k < g1.size(); k++) {
    EXPECT_EQ(fix->bond_factor()[i0][k], g1[k]);
    EXPECT_EQ(fix->bond_breaking_stretch()[i0][k], s1[k]);
  }
}

TEST(Bedding, BadInput)
{
  auto plate = plate_2d(10, 10, DX, DELTA, "p p p", 1);
  plate.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
  expect_error(plate, "pair_coeff 1 1 bedding 30 E_normal -1e9",
               {"bedding", "E_normal", "-1e9", "> 0"});
  expect_error(plate, "pair_coeff 1 1 bedding 30 Ex 1e9", {"unknown keyword", "Ex"});
  expect_error(plate, "pair_coeff 1 1 bedding", {"bedding"});
  auto far = plate;
  far.emplace_back("pair_coeff 1 1 bedding 30 E_normal 1e9");
  expect_error(far, "run 0", {"type 1", "longmaxi", "E_normal 1e+09", "between 1/5 and 5"});
  auto tough = plate;
  tough.emplace_back("pair_coeff 1 1 bedding 30 G0_along 1000");
  expect_error(tough, "run 0", {"type 1", "G0_along 1000", "factor of 2"});
  auto strain = plate_2d(10, 10, DX, DELTA, "p p p", 1, "model plane_strain");
  strain.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
  strain.emplace_back("pair_coeff 1 1 bedding 30 E_normal 5e9");
  expect_error(strain, "run 0", {"plane stress", "plane_strain"});
  auto cube = cube_3d(10);
  cube.emplace_back("pair_coeff * * " + potential_file() + " longmaxi");
  expect_error(cube, "pair_coeff 1 1 bedding 0 0 0 E_normal 5e9", {"bedding", "normal", "0 0 0"});
  expect_error(cube, "pair_coeff 1 1 bedding 30 E_normal 5e9",
               {"bedding", "3d", "normal nx ny nz", "E_normal", "component 2"});
  // a 2d deck given a normal
  expect_error(plate, "pair_coeff 1 1 bedding 0 0 1 E_normal 5e9",
               {"bedding", "2d", "one angle", "extra number 0"});
  auto nu3 = cube;
  nu3.emplace_back("pair_coeff 1 1 bedding 0 0 1 E_normal 5e9 nu12 0.3");
  expect_error(nu3, "run 0", {"type 1", "nu12", "2d only"});
}

// a crack from an edge notch under tension runs straight in the isotropic
// rock and turns towards the bedding (45 deg) in an anisotropic ply that is
// weaker along it (G0_along = 0.55 G0; examples/bedding, -var aniso 1): the
// mean slope |y - y_tip| / (x - x_tip) of the damaged particles ahead of the
// notch tip
TEST(Bedding, AnisotropicPlyTurnsTheCrackTowardsTheBedding)
{
  auto mean_slope = [](bool aniso) {
    std::vector<std::string> mat = {"pair_coeff * * " + potential_file() + " longmaxi"};
    if (aniso) mat.push_back("pair_coeff 1 1 bedding 45 E_normal 5.148e9 G0_along 62.8 nu12 0.3");
    long n = 0;
    const double slope = notched_plate_crack_slope({}, mat, 3e6, 1, &n);
    EXPECT_GT(n, 20) << aniso;    // a crack grew ahead of the notch
    return slope;
  };
  const double iso = mean_slope(false);
  const double ply = mean_slope(true);
  std::printf("# mean crack slope ahead of the notch: isotropic %.3f, 45 deg ply %.3f\n", iso, ply);
  EXPECT_LT(iso, 0.1);
  EXPECT_GT(ply, 0.4);
}

// 3d: the cube's energy under uniaxial strain along the bedding plane, along
// its normal and at 45 deg, relative to the isotropic material of the same
// E_eq on the same lattice, against C'11 of the closed form; and the
// critical energy of bonds across a plane for the bedding normal along,
// across and at 45 deg to the plane's normal
namespace {
double uniaxial_energy_3d(Lammps &l, const double *e, double eps)
{
  auto *atom = l.lmp->atom;
  auto *pair = pair_of(l);
  auto *fix = bonds_of(l);
  std::map<tagint, int> index;
  for (int i = 0; i < atom->nlocal; i++) index[atom->tag[i]] = i;
  double w = 0.0;
  for (int k = 0; k < fix->npartner_of()[0]; k++) {
    const int j = index.at(fix->partner_tag(0, k));
    double d[3];
    for (int c = 0; c < 3; c++) d[c] = atom->x0[j][c] - atom->x0[0][c];
    pair->minimum_image(d);
    const double de = d[0] * e[0] + d[1] * e[1] + d[2] * e[2];
    double fd[3];
    for (int c = 0; c < 3; c++) fd[c] = d[c] + eps * de * e[c];
    const double r = std::sqrt(fd[0] * fd[0] + fd[1] * fd[1] + fd[2] * fd[2]);
    const double g = fix->bond_factor() ? fix->bond_factor()[0][k] : 1.0;
    w += 0.5 * pair->bond_energy(1, 1, r, fix->constants().xi(0, k), g) * atom->vfrac[j];
  }
  return w;
}
// per unit area, the critical energies of the bonds across the plane z = 6.5 dx
double cut_energy_3d(Lammps &l)
{
  auto *atom = l.lmp->atom;
  auto *pair = pair_of(l);
  auto *fix = bonds_of(l);
  std::map<tagint, int> index;
  for (int i = 0; i < atom->nlocal; i++) index[atom->tag[i]] = i;
  const double zcut = 6.5 * DX;
  double energy = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    if (atom->x0[i][2] > zcut) continue;
    for (int k = 0; k < fix->npartner_of()[i]; k++) {
      const int j = index.at(fix->partner_tag(i, k));
      double d[3];
      for (int c = 0; c < 3; c++) d[c] = atom->x0[j][c] - atom->x0[i][c];
      pair->minimum_image(d);
      if (atom->x0[i][2] + d[2] <= zcut || d[2] <= 0.0) continue;
      const double xi = fix->constants().xi(i, k);
      const double sc = fix->bond_breaking_stretch() ? fix->bond_breaking_stretch()[i][k]
                                                     : pair->critical_stretch(1, 1);
      const double g = fix->bond_factor() ? fix->bond_factor()[i][k] : 1.0;
      energy += pair->bond_energy(1, 1, xi * (1 + sc), xi, g) * atom->vfrac[i] * atom->vfrac[j];
    }
  }
  return energy / (12 * DX * 12 * DX);
}
}    // namespace

TEST(Bedding3d, DirectionalStiffnessAgainstTheClosedForm)
{
  PeriShale::BeddingInput in;
  in.e_along = E_LM;
  in.e_normal = 0.6 * E_LM;
  in.g0_across = in.g0_along = 100.0;
  const auto bed = PeriShale::bedding_constants(Model::THREE_D, in);
  Lammps l, iso;
  auto c = cube_3d(12);
  c.emplace_back(fmt::format("pair_coeff 1 1 E {:.17g} G0 100", E_LM));
  c.emplace_back(fmt::format("pair_coeff 1 1 bedding 0 0 1 E_normal {:.17g}", 0.6 * E_LM));
  c.emplace_back("run 0");
  l.cmds(c);
  auto ci = cube_3d(12);
  ci.emplace_back(fmt::format("pair_coeff 1 1 E {:.17g} G0 100", bed.e_equiv));
  ci.emplace_back("run 0");
  iso.cmds(ci);
  for (double a_deg : {0.0, 30.0, 45.0, 90.0}) {
    const double al = a_deg * PI / 180.0;
    const double e[3] = {cos(al), 0.0, sin(al)};
    const double ratio = uniaxial_energy_3d(l, e, 1e-4) / uniaxial_energy_3d(iso, e, 1e-4);
    const double expect = PeriShale::bedding_uniaxial_modulus(bed, al) / (6.0 / 5.0 * bed.e_equiv);
    // the same bound as in 2d for the P2 harmonic: 0.2 % + 1 % |a|
    EXPECT_NEAR(ratio, expect, (0.002 + 0.01 * std::fabs(bed.a)) * expect) << a_deg;
  }
}

TEST(Bedding3d, FractureEnergyOfCutsAtSeveralAngles)
{
  const double g_across = 100.0, g_along = 75.0;
  Lammps iso;
  auto ci = cube_3d(12);
  ci.emplace_back("pair_coeff 1 1 E 8.58e9 G0 100");
  ci.emplace_back("run 0");
  iso.cmds(ci);
  const double quad = cut_energy_3d(iso) / g_across - 1.0;    // the lattice's own error
  for (double phi_deg : {0.0, 45.0, 90.0}) {
    // the bedding normal at phi from the plane's normal z
    const double phi = phi_deg * PI / 180.0;
    Lammps l;
    auto c = cube_3d(12);
    c.emplace_back("pair_coeff 1 1 E 8.58e9 G0 100");
    c.emplace_back(fmt::format("pair_coeff 1 1 bedding {:.17g} 0 {:.17g} G0_along {}", sin(phi),
                               cos(phi), g_along));
    c.emplace_back("run 0");
    l.cmds(c);
    PeriShale::BeddingInput in;
    in.e_along = in.e_normal = 8.58e9;
    in.g0_across = g_across;
    in.g0_along = g_along;
    const auto bed = PeriShale::bedding_constants(Model::THREE_D, in);
    const double expect = PeriShale::bedding_fracture_energy(bed, phi);
    const double got = cut_energy_3d(l);
    // as in 2d: the isotropic lattice's error (-1.5 % here), plus that of
    // the P2 part, whose amplitude is r2/4 of G0_eq: within 10 % of it on
    // the simple cubic m = 4 lattice (measured 8.1 % at phi = 0, 1.8 % at
    // 45 deg, 3.0 % at 90 deg)
    const double harmonic = 0.10 * std::fabs(bed.r2) / 4.0;
    EXPECT_NEAR(got / expect - 1.0, quad, harmonic + 0.002) << phi_deg;
  }
  EXPECT_LT(std::fabs(quad), 0.05);
}

// A standing longitudinal wave of wavelength L along x in a periodic strip
// (v_x = v0 sin(2 pi x / L) at t = 0): the velocity at x = L/4 is v0 cos(w t),
// its first zero at t = pi / (2 w) gives the phase speed w L / (2 pi). Along
// the bedding (bedding angle 0) and across it (90 deg), where the wave is
// purely longitudinal, the speed is sqrt(C11 / rho) and sqrt(C22 / rho):
// relative to the isotropic material of the same E_eq on the same lattice
// (which cancels the lattice's and the horizon's dispersion, k delta = 0.13)
// the ratio is sqrt(C'11 / C11_iso) within half the stiffness bound
TEST(Bedding, WaveSpeedAlongAndAcrossTheBedding)
{
  const int nx = 200, ny = 10;
  auto speed = [&](const std::vector<std::string> &coeffs) {
    Lammps l;
    auto c = plate_2d(nx, ny, DX, DELTA, "p p p", 1);
    c.insert(c.end(), coeffs.begin(), coeffs.end());
    c.insert(c.end(),
             {fmt::format("variable vx atom 0.01*sin(2*PI*x/{:.17g})", nx * DX),
              "velocity all set v_vx 0 0", "fix 1 all nve", "timestep 2e-8",
              fmt::format("region probe block {:.17g} {:.17g} INF INF INF INF units box",
                          (nx / 4 - 0.5) * DX, (nx / 4 + 0.5) * DX),
              "group probe region probe", "compute vp probe reduce ave vx", "run 0"});
    l.cmds(c);
    double t_prev = 0.0, v_prev = l.eval("c_vp");
    for (int n = 0; n < 4000; n++) {
      l.cmd("run 1 pre no post no");
      const double t = l.eval("time"), v = l.eval("c_vp");
      if (v <= 0.0) {
        const double t0 = t_prev + (t - t_prev) * v_prev / (v_prev - v);    // zero crossing
        const double omega = 0.5 * PI / t0;
        return omega * nx * DX / (2.0 * PI);
      }
      t_prev = t;
      v_prev = v;
    }
    return 0.0;
  };
  PeriShale::BeddingInput in;
  in.e_along = E_LM;
  in.e_normal = 4.29e9;
  in.nu12 = 0.4;
  in.g0_across = in.g0_along = 100.0;
  const auto bed = PeriShale::bedding_constants(Model::PLANE_STRESS, in);
  const double iso = speed({fmt::format("pair_coeff 1 1 E {:.17g} G0 100", bed.e_equiv)});
  ASSERT_GT(iso, 0.0);
  // the isotropic lattice itself: sqrt(C11 / rho), C11 = 9 E / 8, within its
  // quadrature (1.5 %) and dispersion errors
  EXPECT_NEAR(iso / std::sqrt(9.0 / 8.0 * bed.e_equiv / 2550.0), 1.0, 0.02);
  for (double bed_deg : {0.0, 90.0}) {
    const double c =
        speed({fmt::format("pair_coeff 1 1 E {:.17g} G0 100", E_LM),
               fmt::format("pair_coeff 1 1 bedding {} E_normal 4.29e9 nu12 0.4", bed_deg)});
    const double expect =
        std::sqrt(PeriShale::bedding_uniaxial_modulus(bed, -bed_deg * PI / 180.0) /
                  (9.0 / 8.0 * bed.e_equiv));
    const double tol = 0.5 * (0.002 + 0.01 * std::fabs(bed.a) + 0.05 * std::fabs(bed.b));
    EXPECT_NEAR(c / iso / expect, 1.0, tol) << bed_deg;
  }
}

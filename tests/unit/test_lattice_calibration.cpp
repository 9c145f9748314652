// The calibration against the discrete family (calibrate lattice): the
// lattice sums of a bulk particle, written here without the calibration's
// code, against the continuum's closed forms: before the correction the
// errors the continuum calibration leaves (-3.3 % for C11 at m = 3 in 2d),
// after it the tensor and the axis-aligned cut energies exact, for
// isotropic materials and plies in 2d and 3d at integer and non-integer m;
// a tensor the lattice cannot reach is reported; bad input.

#include "peri_shale_bedding.h"
#include "peri_shale_lattice_calibration.h"
#include "peri_shale_surface.h"

#include "gtest/gtest.h"

#include <cmath>
#include <vector>

using namespace PeriShale;

namespace {
constexpr double PI = 3.14159265358979323846;
constexpr double DX = 1.0e-3;

double one(const double *)
{
  return 1.0;
}

// the bulk family, by brute force over a cube of offsets (the builder's
// rule: within the horizon, exactly-on-the-horizon included)
std::vector<std::array<double, 3>> family(int dim, double m)
{
  std::vector<std::array<double, 3>> f;
  const int n = static_cast<int>(m) + 2;
  for (int i = -n; i <= n; i++)
    for (int j = -n; j <= n; j++)
      for (int k = (dim == 3 ? -n : 0); k <= (dim == 3 ? n : 0); k++) {
        const double r = std::sqrt(double(i * i + j * j + k * k));
        if (r > 0 && r <= m * (1 + 1e-12)) f.push_back({{i * DX, j * DX, k * DX}});
      }
  return f;
}

struct Sums {
  double tensor[3][3][3][3] = {};    // sum_b c_b xi a n n n n (c_b with (1 - xi/delta), no c0)
  double cut[3] = {};                // per unit area of a cut normal to each axis
};

// the lattice's stiffness tensor and cut energies with bond factors stiff(n)
// and energy(n) (energy: the critical energy's factor, mu h)
template <class F, class G> Sums lattice_sums(int dim, double m, F stiff, G energy)
{
  Sums s;
  const double delta = m * DX, a = std::pow(DX, dim);
  for (const auto &p : family(dim, m)) {
    const double xi = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const double n[3] = {p[0] / xi, p[1] / xi, p[2] / xi};
    const double c = (1 - xi / delta) * xi * a;
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++)
        for (int k = 0; k < 3; k++)
          for (int l = 0; l < 3; l++)
            s.tensor[i][j][k][l] += c * stiff(n) * n[i] * n[j] * n[k] * n[l];
    for (int k = 0; k < dim; k++)
      if (p[k] > 0) s.cut[k] += p[k] * c * energy(n);
  }
  return s;
}

LatticeSpec spec(int dim)
{
  return LatticeSpec{DX, std::pow(DX, dim)};
}

// the 2d ply (E 23.4 / E_normal 9.1 GPa, nu12 0.35) with its bedding
// at 37 deg to the lattice, G0_along g_along (G0 100 J/m^2)
Bedding rotated_ply(double g_along = 100.0)
{
  BeddingInput in;
  in.angle_deg = 37.0;
  in.e_along = 23.4e9;
  in.e_normal = 9.1e9;
  in.nu12 = 0.35;
  in.g0_across = 100.0;
  in.g0_along = g_along;
  return bedding_constants(Model::PLANE_STRESS, in);
}
}    // namespace

TEST(LatticeCalibration, FamilySizes)
{
  EXPECT_EQ(lattice_family(2, DX, 3 * DX).size(), 28u);    // (3,0) on the horizon counts
  EXPECT_EQ(lattice_family(3, DX, 3 * DX).size(), 122u);
  for (double m : {2.0, 2.5, 3.3, 4.0, 5.0})
    EXPECT_EQ(lattice_family(2, DX, m * DX).size(), family(2, m).size()) << m;
  EXPECT_EQ(lattice_family(3, DX, 3.3 * DX).size(), family(3, 3.3).size());
}

// continuum, 2d: C_1111 = pi delta^3 / 16, C_1122 = pi delta^3 / 48 (in these
// units), cut energy delta^4 / 10; 3d: C_1111 = pi delta^4 / 25, C_1122 =
// pi delta^4 / 75, cut pi delta^5 / 30
TEST(LatticeCalibration, IsotropicBecomesExact)
{
  for (int dim : {2, 3})
    for (double m : {2.0, 2.5, 3.0, 3.3, 3.5, 4.0, 5.0}) {
      if (dim == 3 && m > 4) continue;
      const double delta = m * DX;
      const double c1111 = (dim == 2) ? PI * std::pow(delta, 3) / 16 : PI * std::pow(delta, 4) / 25;
      const double gcut = (dim == 2) ? std::pow(delta, 4) / 10 : PI * std::pow(delta, 5) / 30;
      const auto c = lattice_correction(dim, delta, spec(dim), one, one);
      const auto before = lattice_sums(dim, m, one, one);
      if (dim == 2 && m == 3.0) {
        EXPECT_NEAR(before.tensor[0][0][0][0] / c1111 - 1, -0.0333, 5e-4);    // the table
        EXPECT_NEAR(before.cut[1] / gcut - 1, -0.0668, 5e-4);
      }
      const auto after = lattice_sums(
          dim, m,
          [&](const double *n) {
            return lattice_stiffness_factor(c, n);
          },
          [&](const double *n) {
            return lattice_energy_factor(c, n);
          });
      for (int i = 0; i < dim; i++)
        for (int j = 0; j < dim; j++) {
          const double want = (i == j) ? c1111 : c1111 / 3;
          EXPECT_NEAR(after.tensor[i][i][j][j] / c1111, want / c1111, 1e-10) << dim << " " << m;
          EXPECT_NEAR(after.tensor[i][j][i][j] / c1111, want / c1111, 1e-10) << dim << " " << m;
          // (no odd moments: C_1112 and the like vanish)
          EXPECT_NEAR(after.tensor[i][i][i][j] / c1111, (i == j) ? 1.0 : 0.0, 1e-10);
        }
      for (int k = 0; k < dim; k++) EXPECT_NEAR(after.cut[k] / gcut, 1.0, 1e-10) << dim << " " << m;
      EXPECT_LT(c.residual, 1e-12);
      EXPECT_GT(c.min_factor, 0.7);
    }
}

// a 2d ply (E 23.4 / E_normal 9.1 GPa, nu12 0.35, G0_along 0.6 of G0) at
// 37 deg: the continuum targets are the closed forms of the bedding model
// rotated by 37 deg, and the corrected lattice reaches them at m = 2.5,
// 3, 3.3 and 4
TEST(LatticeCalibration, RotatedPlyBecomesExact)
{
  const Bedding bed = rotated_ply(60.0);
  auto g = [&](const double *n) {
    return bedding_factors(bed, n).g;
  };
  auto h = [&](const double *n) {
    const auto f = bedding_factors(bed, n);
    return f.g * f.q * f.q;
  };
  for (double m : {2.5, 3.0, 3.3, 4.0}) {
    const double delta = m * DX;
    const auto c = lattice_correction(2, delta, spec(2), g, h);
    EXPECT_LT(c.residual, 1e-10) << m;
    const auto after = lattice_sums(
        2, m,
        [&](const double *n) {
          return g(n) * lattice_stiffness_factor(c, n);
        },
        [&](const double *n) {
          return h(n) * lattice_energy_factor(c, n);
        });
    // the closed form in the bedding frame, rotated: C'_ijkl = R R R R C
    const double iso = PI * std::pow(delta, 3) / 16 / (9.0 / 8.0 * bed.e_equiv);
    double cb[2][2][2][2] = {};
    cb[0][0][0][0] = bed.c11 * iso;
    cb[1][1][1][1] = bed.c22 * iso;
    for (int i = 0; i < 2; i++)
      for (int j = 0; j < 2; j++)
        if (i != j) cb[i][i][j][j] = cb[i][j][i][j] = cb[i][j][j][i] = bed.c12 * iso;
    const double r[2][2] = {{bed.dir[0], -bed.dir[1]}, {bed.dir[1], bed.dir[0]}};
    for (int i = 0; i < 2; i++)
      for (int j = 0; j < 2; j++)
        for (int k = 0; k < 2; k++)
          for (int l = 0; l < 2; l++) {
            double want = 0.0;
            for (int p = 0; p < 2; p++)
              for (int q = 0; q < 2; q++)
                for (int s = 0; s < 2; s++)
                  for (int t = 0; t < 2; t++)
                    want += r[i][p] * r[j][q] * r[k][s] * r[l][t] * cb[p][q][s][t];
            EXPECT_NEAR(after.tensor[i][j][k][l] / (bed.c11 * iso), want / (bed.c11 * iso), 1e-9)
                << m << " " << i << j << k << l;
          }
    // cut normal y makes 53 deg with the bedding, normal x 37 deg; the
    // closed form G(phi) in units of the isotropic one
    const double gcut = std::pow(delta, 4) / 10;
    EXPECT_NEAR(after.cut[0] / gcut, bedding_fracture_energy(bed, 37 * PI / 180) / bed.g0_equiv,
                1e-9);
    EXPECT_NEAR(after.cut[1] / gcut, bedding_fracture_energy(bed, 53 * PI / 180) / bed.g0_equiv,
                1e-9);
  }
}

// a 3d transversely isotropic ply with its normal along (1, 2, 3): the
// fitted tensor equals the continuum's, its residual vanishes
TEST(LatticeCalibration, TiltedPly3dBecomesExact)
{
  BeddingInput in;
  in.normal[0] = 1;
  in.normal[1] = 2;
  in.normal[2] = 3;
  in.e_along = 20e9;
  in.e_normal = 10e9;
  in.g0_across = 100;
  in.g0_along = 70;
  const Bedding bed = bedding_constants(Model::THREE_D, in);
  auto g = [&](const double *n) {
    return bedding_factors(bed, n).g;
  };
  auto h = [&](const double *n) {
    const auto f = bedding_factors(bed, n);
    return f.g * f.q * f.q;
  };
  for (double m : {2.0, 3.0, 3.3}) {
    const auto c = lattice_correction(3, m * DX, spec(3), g, h);
    EXPECT_LT(c.residual, 1e-10) << m;
    for (int i = 0; i < 15; i++)
      EXPECT_NEAR(c.after[i] / c.target[0], c.target[i] / c.target[0], 1e-10);
    // the continuum's C33 (along the normal) by the closed form: C11_iso (1 + 4a/7)
    const double nrm = std::sqrt(14.0);
    const double nn[3] = {1 / nrm, 2 / nrm, 3 / nrm};
    double mom[15];
    degree4_monomials(3, nn, mom);
    double c_nn = 0.0;    // C'_nnnn = sum over monomials of the multinomial count
    int k = 0;
    for (int a = 4; a >= 0; a--)
      for (int b = 4 - a; b >= 0; b--) {
        const int cc = 4 - a - b;
        const double mult = 24.0 / (std::tgamma(a + 1) * std::tgamma(b + 1) * std::tgamma(cc + 1));
        c_nn += mult * mom[k] * c.target[k];
        k++;
      }
    const double iso = PI * std::pow(m * DX, 4) / 25;
    EXPECT_NEAR(c_nn / iso, 1 + 4 * bed.a / 7, 1e-10);
  }
}

// at m = 2 the square lattice's bonds point along four directions only: it
// cannot hold C_1112 apart from C_1222 (their difference is the sin 4theta
// harmonic), which a rotated ply with a cos 4psi part (nu12 given) needs:
// the residual says how far the nearest reachable tensor is
TEST(LatticeCalibration, UnreachableTensorIsReported)
{
  const Bedding bed = rotated_ply();
  auto g = [&](const double *n) {
    return bedding_factors(bed, n).g;
  };
  const auto c = lattice_correction(2, 2 * DX, spec(2), g, one);
  EXPECT_EQ(c.partners, 12);
  EXPECT_GT(c.residual, 0.01);
  // the isotropic tensor it can reach
  EXPECT_LT(lattice_correction(2, 2 * DX, spec(2), one, one).residual, 1e-12);
}

TEST(LatticeCalibration, BadInput)
{
  EXPECT_THROW(lattice_correction(2, 0.5 * DX, spec(2), one, one), std::invalid_argument);
  EXPECT_THROW(lattice_correction(4, 3 * DX, spec(2), one, one), std::invalid_argument);
  EXPECT_THROW(lattice_correction(2, 3 * DX, LatticeSpec{DX, 0.0}, one, one),
               std::invalid_argument);
  const LatticeCorrection none;
  const double n[3] = {0.6, 0.8, 0};
  EXPECT_EQ(lattice_stiffness_factor(none, n), 1.0);
  EXPECT_EQ(lattice_energy_factor(none, n), 1.0);
}

// The surface correction's pure parts (peri_shale_surface.h): a full family
// has factors exactly 1 and its bonds 1; a particle on a straight free
// edge (the partners with y < 0 missing) gets the bulk's moments over its
// own, larger across the edge than along it; the bond factor is the ellipse
// through the two ends' mean axis factors
TEST(SurfaceCorrection, FactorsOfTheBulkAndOfAnEdge)
{
  const double m = 3.0, delta = m * DX;
  double bulk[3], s[3] = {0, 0, 0}, g[3];
  bulk_surface_moments(2, delta, spec(2), bulk);
  for (const auto &p : family(2, m)) add_surface_moments(2, p.data(), DX * DX, delta, s);
  surface_factors(2, s, bulk, true, g);
  EXPECT_EQ(g[0], 1.0);
  EXPECT_EQ(g[1], 1.0);
  const double d[3] = {0.3e-3, 0.4e-3, 0};
  EXPECT_EQ(surface_bond_factor(2, g, g, d), 1.0);
  // (the same sums, not flagged full: the bulk's own moments, to round-off)
  surface_factors(2, s, bulk, false, g);
  EXPECT_NEAR(g[0], 1.0, 1e-14);
  // an edge particle: the half family y >= 0 (y = 0 counted whole)
  double e[3] = {0, 0, 0};
  for (const auto &p : family(2, m))
    if (p[1] >= 0) add_surface_moments(2, p.data(), DX * DX, delta, e);
  surface_factors(2, e, bulk, false, g);
  EXPECT_GT(g[1], 1.9);    // across the edge: about half the moment is gone
  EXPECT_GT(g[0], 1.0);
  EXPECT_LT(g[0], g[1]);
  // the bond factor along the axes is the axis factor, between them the ellipse's
  const double one[3] = {1, 1, 1};
  const double ax[3] = {DX, 0, 0}, ay[3] = {0, DX, 0}, diag[3] = {DX, DX, 0};
  EXPECT_NEAR(surface_bond_factor(2, g, g, ax), g[0], 1e-15);
  EXPECT_NEAR(surface_bond_factor(2, g, g, ay), g[1], 1e-15);
  EXPECT_NEAR(surface_bond_factor(2, g, g, diag),
              1.0 / std::sqrt(0.5 / (g[0] * g[0]) + 0.5 / (g[1] * g[1])), 1e-15);
  EXPECT_NEAR(surface_bond_factor(2, g, one, ay), 0.5 * (g[1] + 1), 1e-15);
}

// the unreached components are named with the asked and the nearest values
TEST(LatticeCalibration, UnreachedComponentsAreNamed)
{
  const Bedding bed = rotated_ply();
  auto g = [&](const double *n) {
    return bedding_factors(bed, n).g;
  };
  const auto c = lattice_correction(2, 2 * DX, spec(2), g, one);
  const std::string text = unreached_components(c, 1.0e9, 0.005);
  EXPECT_NE(text.find("C1112 asked"), std::string::npos) << text;
  EXPECT_NE(text.find("C1222 asked"), std::string::npos) << text;
  EXPECT_EQ(text.find("C1111"), std::string::npos) << text;    // (the axes are reached)
  EXPECT_EQ(unreached_components(lattice_correction(2, 3 * DX, spec(2), g, one), 1e9, 0.005), "");
}

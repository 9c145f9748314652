// The linear peridynamic solid's pure parts (peri_shale_lps.h): at the
// bond-based Poisson ratio it is the paper's conical model (the same c0 and
// critical stretch in each of the three models); the cap fraction against
// its closed form in 3d; on the lattice, the energy of homogeneous strains
// gives the Poisson ratio asked for (0.15, 0.25, 0.3) to the lattice's
// quadrature error, and the dilatation is exact; bad input.

#include "peri_shale_lps.h"
#include "peri_shale_physics.h"
#include "peri_shale_state_rows.h"

#include "gtest/gtest.h"

#include <array>
#include <cmath>
#include <vector>

using namespace PeriShale;

namespace {
constexpr double PI = 3.14159265358979323846;
constexpr double DX = 1.0e-3;

// the lattice's energy density of a bulk particle under the small strain
// eps (linear extensions e = xi n.eps.n), and its dilatation
double lattice_energy(const LpsModuli &k, double m, const double (&eps)[3][3], double *theta_out)
{
  const int dim = k.dim, n = static_cast<int>(m) + 1;
  const double delta = m * DX, v = std::pow(DX, dim);
  struct Bond {
    double xi, e;
  };
  std::vector<Bond> fam;
  double mw = 0.0, tsum = 0.0;
  for (int i = -n; i <= n; i++)
    for (int j = -n; j <= n; j++)
      for (int l = (dim == 3 ? -n : 0); l <= (dim == 3 ? n : 0); l++) {
        const double p[3] = {i * DX, j * DX, l * DX};
        const double xi = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        if (xi == 0.0 || xi > delta * (1 + 1e-12)) continue;
        double s = 0.0;
        for (int a = 0; a < 3; a++)
          for (int b = 0; b < 3; b++) s += p[a] * eps[a][b] * p[b];
        const double e = s / xi;
        const double w = lps_influence(xi, delta);
        mw += w * xi * xi * v;
        tsum += w * xi * e * v;
        fam.push_back({xi, e});
      }
  const double theta = dim * tsum / mw;
  double dev = 0.0;
  for (const auto &b : fam) {
    const double ed = b.e - theta * b.xi / dim;
    dev += lps_influence(b.xi, delta) * ed * ed * v;
  }
  if (theta_out) *theta_out = theta;
  return lps_energy_density(k, theta, mw, dev);
}
}    // namespace

TEST(Lps, BondBasedLimitIsThePapersModel)
{
  const double e = 8.58e9, g0 = 114.2, delta = 2e-3;
  for (Model model : {Model::PLANE_STRESS, Model::PLANE_STRAIN, Model::THREE_D}) {
    const LpsModuli k = lps_moduli(model, e, poisson_ratio(model));
    const int d = k.dim;
    // the equivalent conical micro-modulus's peak: 2 d (d + 2) mu / m
    const double c0 = 2.0 * d * (d + 2) * k.shear / lps_weighted_volume(d, delta);
    EXPECT_NEAR(c0 / conical_c0(model, e, delta), 1.0, 1e-12) << model_name(model);
    EXPECT_NEAR(lps_critical_stretch(k, g0, delta) / critical_stretch(model, e, g0, delta), 1.0,
                1e-9)
        << model_name(model);
  }
}

// 3d: f(z) = 2 pi int_z^delta (1 - xi/delta)(xi^3 - z xi^2) dxi / (pi delta^4 / 5)
TEST(Lps, CapFractionAgainstItsClosedForm)
{
  const double delta = 1.0;
  for (double z : {0.0, 0.1, 0.37, 0.5, 0.8, 0.99, 1.0}) {
    auto prim = [&](double x) {
      return x * x * x * x / 4 - x * x * x * x * x / (5 * delta) - z * x * x * x / 3 +
          z * x * x * x * x / (4 * delta);
    };
    const double want = 2 * PI * (prim(delta) - prim(z)) / (PI * std::pow(delta, 4) / 5);
    EXPECT_NEAR(lps_cap_fraction(3, z, delta), want, 1e-12) << z;
  }
  EXPECT_NEAR(lps_cap_fraction(2, 0.0, 1.0), 0.5, 1e-15);
  double last = 0.5;
  for (double z = 0.05; z < 1.0; z += 0.05) {
    const double f = lps_cap_fraction(2, z, 1.0);
    EXPECT_LT(f, last);
    last = f;
  }
}

// the Poisson ratio of the lattice: C12 / C11 (2d: (K - mu)/(K + mu) = nu in
// plane stress) and C12 / (C11 + C12) in 3d, from the energies of axial and
// biaxial strains; the dilatation is exact on the square and cubic lattices
// (their second moments are isotropic), the deviatoric part carries the
// lattice's fourth-moment error: within 0.02 of nu at m = 3 and 4
TEST(Lps, PoissonRatioOnTheLattice)
{
  for (Model model : {Model::PLANE_STRESS, Model::THREE_D})
    for (double nu : {0.15, 0.25, 0.3})
      for (double m : {3.0, 4.0}) {
        const LpsModuli k = lps_moduli(model, 10e9, nu);
        const double s = 1e-4;
        double x[3][3] = {}, xy[3][3] = {};
        x[0][0] = s;
        xy[0][0] = xy[1][1] = s;
        double theta = 0.0;
        const double w1 = lattice_energy(k, m, x, &theta);
        EXPECT_NEAR(theta / s, 1.0, 1e-12);
        const double w2 = lattice_energy(k, m, xy, nullptr);
        const double c11 = 2 * w1 / (s * s), c12 = (w2 - 2 * w1) / (s * s);
        const double got = (k.dim == 2) ? c12 / c11 : c12 / (c11 + c12);
        printf("%s nu %.2f m %.0f: lattice nu %.4f, C11 / continuum %.4f\n", model_name(model), nu,
               m, got, c11 / ((k.dim == 2) ? k.bulk + k.shear : k.bulk + 4 * k.shear / 3));
        EXPECT_NEAR(got, nu, 0.02) << model_name(model) << " nu " << nu << " m " << m;
        // and the continuum's C11 (2d: K + mu; 3d: K + 4 mu / 3) to the
        // lattice's error
        const double c11c = (k.dim == 2) ? k.bulk + k.shear : k.bulk + 4 * k.shear / 3;
        EXPECT_NEAR(c11 / c11c, 1.0, 0.05) << model_name(model) << " nu " << nu << " m " << m;
      }
}

TEST(Lps, BadInput)
{
  EXPECT_THROW(lps_moduli(Model::THREE_D, 1e9, 0.5), std::invalid_argument);
  EXPECT_THROW(lps_moduli(Model::PLANE_STRAIN, 1e9, 0.6), std::invalid_argument);
  EXPECT_NO_THROW(lps_moduli(Model::PLANE_STRESS, 1e9, 0.6));
  EXPECT_THROW(lps_moduli(Model::PLANE_STRESS, 1e9, -1.0), std::invalid_argument);
  EXPECT_THROW(lps_moduli(Model::THREE_D, 0.0, 0.25), std::invalid_argument);
  EXPECT_THROW(lps_critical_stretch(lps_moduli(Model::THREE_D, 1e9, 0.25), 0.0, 1e-3),
               std::invalid_argument);
}

// the energy density from the family sums P, Q, R is the one from theta and
// the deviatoric sum: sum w (e - theta xi / d)^2 V expands to P - 2 theta Q
// / d + theta^2 R / d^2 (the kernel's dissipation and energy use the sums)
TEST(Lps, EnergyFromFamilySums)
{
  const LpsModuli k = lps_moduli(Model::THREE_D, 20e9, 0.3);
  const double w[3] = {2.0, 1.5, 0.7}, xi[3] = {1e-3, 1.4e-3, 2.1e-3}, e[3] = {1e-6, -3e-7, 2e-6};
  double p = 0.0, q = 0.0, r = 0.0;
  for (int b = 0; b < 3; b++) {
    p += w[b] * e[b] * e[b];
    q += w[b] * xi[b] * e[b];
    r += w[b] * xi[b] * xi[b];
  }
  const double m = 1.3 * r;    // (some bonds broken: R < m)
  const double theta = 3.0 * q / m;
  double dev = 0.0;
  for (int b = 0; b < 3; b++) dev += w[b] * std::pow(e[b] - theta * xi[b] / 3.0, 2);
  EXPECT_NEAR(lps_energy_density_of_sums(k, m, p, q, r) / lps_energy_density(k, theta, m, dev), 1.0,
              1e-12);
  // the dilatation coefficient vanishes at the bond-based ratio
  EXPECT_NEAR(lps_dilatation_coefficient(lps_moduli(Model::THREE_D, 20e9, 0.25)) / 20e9, 0.0,
              1e-15);
  EXPECT_NEAR(lps_dilatation_coefficient(lps_moduli(Model::PLANE_STRESS, 20e9, 1.0 / 3.0)) / 20e9,
              0.0, 1e-15);
  // the cut integral gives the critical stretch: G0 = s_c^2 I
  const double sc = lps_critical_stretch(k, 50.0, 2e-3);
  EXPECT_NEAR(sc * sc * lps_cut_integral(k, 2e-3) / 50.0, 1.0, 1e-12);
}

// the vectorised state rows against plain loops: the same sums and force to
// round-off, broken entries ignored even when their reference length and
// factor are NaN (a restart stores neither: NaN once made every sum NaN)
TEST(StateRows, MatchPlainLoopsAndIgnoreBrokenEntries)
{
  const int n = 29, natoms = 40;
  std::vector<double> x(3 * natoms), coef(3 * natoms), xi(n), wa(n);
  std::vector<int> j(n);
  unsigned s = 12345u;
  auto uni = [&s]() {
    s = s * 1664525u + 1013904223u;
    return (s >> 8) * (1.0 / 16777216.0);
  };
  for (int a = 0; a < natoms; a++)
    for (int c = 0; c < 3; c++) {
      x[3 * a + c] = 1e-3 * uni();
      coef[3 * a + c] = 1e12 * (uni() - 0.3);
    }
  const double nan = std::nan("");
  for (int k = 0; k < n; k++) {
    j[k] = (k % 5 == 3) ? -(k + 2) : 1 + (k % (natoms - 1));
    const int jj = j[k] < 0 ? 0 : j[k];
    double d2 = 0.0;
    for (int c = 0; c < 3; c++) d2 += std::pow(x[3 * jj + c] - x[c], 2);
    xi[k] = j[k] < 0 ? nan : std::sqrt(d2) * (1.0 - 1e-4 * uni());
    wa[k] = j[k] < 0 ? nan : 1e-9 * (1.0 + uni());
  }
  for (int dim : {2, 3}) {
    const StateRow row{n, j.data(), xi.data(), wa.data(), x.data(), 0};
    std::vector<double> len(n + 8), scratch(state_row_scratch(n));
    double pqr[3], f[3];
    state_row_lengths(row, dim, len.data());
    state_row_sums(row, len.data(), scratch.data(), pqr);
    state_row_force(row, dim, coef.data(), scratch.data(), f);
    double p = 0, q = 0, r = 0, g[3] = {0, 0, 0};
    for (int k = 0; k < n; k++) {
      if (j[k] < 0) continue;
      double d[3] = {0, 0, 0}, l2 = 0;
      for (int c = 0; c < dim; c++) {
        d[c] = x[3 * j[k] + c] - x[c];
        l2 += d[c] * d[c];
      }
      const double l = std::sqrt(l2), e = l - xi[k];
      p += wa[k] * e * e;
      q += wa[k] * xi[k] * e;
      r += wa[k] * xi[k] * xi[k];
      const double fk =
          ((coef[1] + coef[3 * j[k] + 1]) * e + (coef[0] + coef[3 * j[k]]) * xi[k]) * wa[k] / l;
      for (int c = 0; c < 3; c++) g[c] += fk * d[c];
    }
    EXPECT_NEAR(pqr[0] / p, 1.0, 1e-12) << dim;
    EXPECT_NEAR(pqr[1] / q, 1.0, 1e-12) << dim;
    EXPECT_NEAR(pqr[2] / r, 1.0, 1e-12) << dim;
    const double gmax = std::max(std::fabs(g[0]), std::fabs(g[1]));
    for (int c = 0; c < 3; c++) EXPECT_NEAR(f[c], g[c], 1e-12 * gmax) << dim << " " << c;
    // the quick test: no intact entry beyond the row's stretch here
    double pqr2[3];
    EXPECT_EQ(state_row_states(row, dim, 1.0, 1.0, len.data(), scratch.data(), pqr2), 0);
    EXPECT_EQ(pqr2[1], pqr[1]);
    EXPECT_EQ(state_row_states(row, dim, -0.5, 1.0, len.data(), scratch.data(), pqr2), 1);
  }
}

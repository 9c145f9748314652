/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   The calibration against the discrete family (see
   peri_shale_lattice_calibration.h).
------------------------------------------------------------------------- */

#include "peri_shale_lattice_calibration.h"

#include "peri_shale_numerics.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace PeriShale {

namespace {
  constexpr double PI = 3.14159265358979323846;

  // the integral of f(n) over the unit circle (dim 2) or sphere (dim 3),
  // or over its half n_axis > 0 (axis >= 0): exact for the polynomials of
  // degree <= 8 the model's factors and the monomials make
  double sphere_integral(int dim, int axis, const DirectionFunction &f)
  {
    std::vector<double> t, w;
    double sum = 0.0;
    if (dim == 2) {
      if (axis < 0) {
        const int n = 64;
        for (int k = 0; k < n; k++) {
          const double th = 2.0 * PI * k / n;
          const double v[3] = {cos(th), sin(th), 0.0};
          sum += f(v);
        }
        return sum * 2.0 * PI / n;
      }
      gauss_legendre(32, -0.5 * PI, 0.5 * PI, t, w);
      for (std::size_t k = 0; k < t.size(); k++) {
        double v[3] = {0.0, 0.0, 0.0};
        v[axis] = cos(t[k]);
        v[1 - axis] = sin(t[k]);
        sum += w[k] * f(v);
      }
      return sum;
    }
    // 3d: t = n . pole, phi about the pole (the pole z, or the axis)
    const int pole = (axis < 0) ? 2 : axis;
    const int e1 = (pole + 1) % 3, e2 = (pole + 2) % 3;
    gauss_legendre(16, (axis < 0) ? -1.0 : 0.0, 1.0, t, w);
    const int nphi = 32;
    for (std::size_t k = 0; k < t.size(); k++) {
      const double s = sqrt(std::max(0.0, 1.0 - t[k] * t[k]));
      double ring = 0.0;
      for (int p = 0; p < nphi; p++) {
        const double ph = 2.0 * PI * p / nphi;
        double v[3];
        v[pole] = t[k];
        v[e1] = s * cos(ph);
        v[e2] = s * sin(ph);
        ring += f(v);
      }
      sum += w[k] * ring * 2.0 * PI / nphi;
    }
    return sum;
  }

  std::string num(double v)
  {
    char buf[32];
    snprintf(buf, sizeof(buf), "%.6g", v);
    return buf;
  }
}    // namespace

int degree4_monomials(int dim, const double *n, double *m)
{
  if (dim == 2) {
    const double x = n[0], y = n[1];
    m[0] = x * x * x * x;
    m[1] = x * x * x * y;
    m[2] = x * x * y * y;
    m[3] = x * y * y * y;
    m[4] = y * y * y * y;
    return 5;
  }
  int k = 0;
  for (int a = 4; a >= 0; a--)
    for (int b = 4 - a; b >= 0; b--) {
      const int c = 4 - a - b;
      m[k++] = std::pow(n[0], a) * std::pow(n[1], b) * std::pow(n[2], c);
    }
  return k;
}

std::vector<std::array<double, 3>> lattice_family(int dim, double dx, double delta)
{
  std::vector<std::array<double, 3>> fam;
  if (!(dx > 0.0) || !(delta > 0.0)) return fam;
  const double cut = delta * (1.0 + 1.0e-10);
  const int n = static_cast<int>(std::floor(cut / dx)) + 1;
  const int nz = (dim == 3) ? n : 0;
  for (int i = -n; i <= n; i++)
    for (int j = -n; j <= n; j++)
      for (int k = -nz; k <= nz; k++) {
        if (i == 0 && j == 0 && k == 0) continue;
        const std::array<double, 3> p{{i * dx, j * dx, k * dx}};
        if (sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) <= cut) fam.push_back(p);
      }
  return fam;
}

double lattice_stiffness_factor(const LatticeCorrection &c, const double *n)
{
  if (c.dim == 0) return 1.0;
  double m[15];
  const int nm = degree4_monomials(c.dim, n, m);
  double l = 1.0;
  for (int j = 0; j < nm; j++) l += c.x[j] * m[j];
  return l;
}

double lattice_energy_factor(const LatticeCorrection &c, const double *n)
{
  if (c.dim == 0) return 1.0;
  double mu = 0.0;
  for (int l = 0; l < c.dim; l++) mu += c.mu[l] * n[l] * n[l];
  return mu;
}

std::string unreached_components(const LatticeCorrection &c, double scale, double tol)
{
  if (c.dim == 0) return std::string();
  const int diag[3] = {0, (c.dim == 2) ? 4 : 9, 14};
  double c11 = 0.0;
  for (int k = 0; k < c.dim; k++) c11 = std::max(c11, c.target[diag[k]]);
  std::string out;
  int k = 0;
  // (the monomials' order of degree4_monomials: the exponents of n1, n2, n3)
  for (int a = 4; a >= 0; a--)
    for (int b = 4 - a; b >= 0; b--) {
      const int e3 = 4 - a - b;
      if (c.dim == 2 && e3 > 0) continue;
      const int i = k++;
      if (!(std::fabs(c.after[i] - c.target[i]) > tol * c11)) continue;
      const std::string name =
          "C" + std::string(a, '1') + std::string(b, '2') + std::string(e3, '3');
      char buf[96];
      snprintf(buf, sizeof(buf), "%s asked %.4g GPa, nearest %.4g GPa", name.c_str(),
               scale * c.target[i] * 1e-9, scale * c.after[i] * 1e-9);
      if (!out.empty()) out += "; ";
      out += buf;
    }
  return out;
}

LatticeCorrection lattice_correction(int dim, double delta, const LatticeSpec &spec,
                                     const DirectionFunction &g, const DirectionFunction &h)
{
  if (dim != 2 && dim != 3) throw std::invalid_argument("lattice calibration: dim must be 2 or 3");
  const auto fam = lattice_family(dim, spec.dx, delta);
  if (fam.empty() || !(spec.cell > 0.0))
    throw std::invalid_argument("calibrate lattice: the horizon " + num(delta) +
                                " m holds no partner of the lattice of spacing " + num(spec.dx) +
                                " m");
  LatticeCorrection c;
  c.dim = dim;
  c.partners = static_cast<int>(fam.size());
  const int nm = (dim == 2) ? 5 : 15;
  const double dvol = std::pow(spec.dx, dim);    // the lattice's volume per particle

  // the continuum's targets
  const double rc = std::pow(delta, dim + 1) * (1.0 / (dim + 1) - 1.0 / (dim + 2));
  const double rg = std::pow(delta, dim + 2) * (1.0 / (dim + 2) - 1.0 / (dim + 3));
  for (int i = 0; i < nm; i++)
    c.target[i] = rc * sphere_integral(dim, -1, [&](const double *n) {
                    double m[15];
                    degree4_monomials(dim, n, m);
                    return g(n) * m[i];
                  });
  for (int k = 0; k < dim; k++)
    c.g_target[k] = rg * sphere_integral(dim, k, [&](const double *n) {
                      return n[k] * h(n);
                    });

  // the lattice's sums: the stiffness moments and their Gram matrix, the
  // cut energies' matrix M_kl (cut normal k, factor n_l^2)
  Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(nm, nm);
  Eigen::VectorXd moments = Eigen::VectorXd::Zero(nm);
  Eigen::Matrix3d cut = Eigen::Matrix3d::Zero();
  for (const auto &p : fam) {
    const double xi = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const double n[3] = {p[0] / xi, p[1] / xi, p[2] / xi};
    const double shape = std::max(0.0, 1.0 - xi / delta);
    double m[15];
    degree4_monomials(dim, n, m);
    const double w = shape * xi * spec.cell * g(n);
    for (int i = 0; i < nm; i++) {
      moments[i] += w * m[i];
      for (int j = 0; j < nm; j++) gram(i, j) += w * m[i] * m[j];
    }
    const double e = shape * xi * spec.cell * spec.cell / dvol * h(n);
    for (int k = 0; k < dim; k++)
      if (p[k] > 0.0)
        for (int l = 0; l < dim; l++) cut(k, l) += p[k] * e * n[l] * n[l];
  }
  for (int i = 0; i < nm; i++) c.before[i] = moments[i];
  for (int k = 0; k < dim; k++) c.g_before[k] = cut.row(k).head(dim).sum();

  // L: the smallest coefficients that make the moments the target's
  Eigen::VectorXd rhs(nm);
  for (int i = 0; i < nm; i++) rhs[i] = c.target[i] - moments[i];
  const Eigen::VectorXd x = gram.completeOrthogonalDecomposition().solve(rhs);
  const Eigen::VectorXd after = moments + gram * x;
  double c11 = 0.0;
  for (int i = 0; i < nm; i++) {
    c.x[i] = x[i];
    c.after[i] = after[i];
  }
  // (the diagonal moments n_k^4: 0 and 4 in 2d; 0, 9 and 14 in 3d)
  const int diag[3] = {0, (dim == 2) ? 4 : 9, 14};
  for (int k = 0; k < dim; k++) c11 = std::max(c11, c.target[diag[k]]);
  c.residual = 0.0;
  for (int i = 0; i < nm; i++)
    c.residual = std::max(c.residual, std::fabs(c.after[i] - c.target[i]) / c11);

  // mu: the cut energies along the axes the continuum's
  const Eigen::MatrixXd mcut = cut.topLeftCorner(dim, dim);
  Eigen::VectorXd gt(dim);
  for (int k = 0; k < dim; k++) gt[k] = c.g_target[k];
  const Eigen::VectorXd mu = mcut.colPivHouseholderQr().solve(gt);
  for (int k = 0; k < dim; k++) c.mu[k] = mu[k];
  const Eigen::VectorXd gafter = mcut * mu;
  for (int k = 0; k < dim; k++) c.g_after[k] = gafter[k];

  c.min_factor = HUGE_VAL;
  for (const auto &p : fam) {
    const double xi = sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const double n[3] = {p[0] / xi, p[1] / xi, p[2] / xi};
    c.min_factor =
        std::min({c.min_factor, lattice_stiffness_factor(c, n), lattice_energy_factor(c, n)});
  }
  if (!(c.min_factor > 0.0) || !std::isfinite(c.residual))
    throw std::invalid_argument("calibrate lattice: the correction of the lattice of spacing " +
                                num(spec.dx) + " m with horizon " + num(delta) +
                                " m would make a bond's stiffness or energy " + num(c.min_factor) +
                                " times the continuum's (not positive)");
  return c;
}

}    // namespace PeriShale

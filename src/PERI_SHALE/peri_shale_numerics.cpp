/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "peri_shale_numerics.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>

namespace PeriShale {

double tridiagonal_max_eigenvalue(const std::vector<double> &alpha, const std::vector<double> &beta)
{
  const int n = static_cast<int>(alpha.size());
  if (n == 0) return 0.0;
  if (n == 1) return alpha[0];
  Eigen::VectorXd d = Eigen::Map<const Eigen::VectorXd>(alpha.data(), n);
  Eigen::VectorXd e = Eigen::Map<const Eigen::VectorXd>(beta.data(), n - 1);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver;
  solver.computeFromTridiagonal(d, e, Eigen::EigenvaluesOnly);
  return solver.eigenvalues().maxCoeff();
}

int fixed_point_shift(double max_abs_term, double nterms)
{
  if (!(max_abs_term > 0.0) || !std::isfinite(max_abs_term)) return 0;
  // |term| < 2^e, n terms < 2^b: keep the sum below 2^62
  const int e = std::ilogb(max_abs_term) + 1;
  const int b = std::ilogb(std::max(nterms, 1.0)) + 2;
  return 62 - b - e;
}

long long to_fixed_point(double term, int shift)
{
  return std::llround(std::ldexp(term, shift));
}

double from_fixed_point(long long sum, int shift)
{
  return std::ldexp(static_cast<double>(sum), -shift);
}

std::uint64_t splitmix64(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double hash_uniform(unsigned long long key)
{
  const std::uint64_t z = splitmix64(key);
  // 53 random bits -> [0, 1) -> [-1, 1)
  return 2.0 * std::ldexp(static_cast<double>(z >> 11), -53) - 1.0;
}

std::vector<int> balanced_ranges(const int *w, int n, int nparts)
{
  std::vector<int> first(nparts + 1, n);
  first[0] = 0;
  double total = 0.0;
  for (int i = 0; i < n; i++) total += w[i] + 1.0;
  double sum = 0.0;
  int t = 1;
  for (int i = 0; i < n && t < nparts; i++) {
    while (t < nparts && sum >= total * t / nparts) first[t++] = i;
    sum += w[i] + 1.0;
  }
  return first;
}

double position_rounding(double scale)
{
  return 64.0 * std::numeric_limits<double>::epsilon() * scale;
}

/* ----------------------------------------------------------------------
   Gauss-Legendre: Newton on the Legendre polynomial from the Chebyshev
   guesses
------------------------------------------------------------------------- */

void gauss_legendre(int n, double a, double b, std::vector<double> &t, std::vector<double> &w)
{
  t.assign(n, 0.0);
  w.assign(n, 0.0);
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < n; i++) {
    double z = cos(pi * (i + 0.75) / (n + 0.5)), dp = 1.0;
    for (int it = 0; it < 100; it++) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; k++) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::fabs(dz) < 1e-16) break;
    }
    t[i] = 0.5 * (a + b) + 0.5 * (b - a) * z;
    w[i] = (b - a) / ((1.0 - z * z) * dp * dp);
  }
}

}    // namespace PeriShale

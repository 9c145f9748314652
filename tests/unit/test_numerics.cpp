/* ----------------------------------------------------------------------
   PERI_SHALE: unit tests of the numerical helpers (no LAMMPS):
   peri_shale_numerics.h
------------------------------------------------------------------------- */

#include "peri_shale_numerics.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace PeriShale;

namespace {
constexpr double PI = 3.14159265358979323846;
}

// ---------------------------------------------------------------- threads

// Fixed equal shares: the parts cover 0..n-1 in order, each of floor(n /
// nparts) or one more items, also for counts near 2^31 (no int overflow)
TEST(Numerics, ShareBeginCutsEqualParts)
{
  for (int n : {0, 1, 7, 5151, 45000, 2147483000})
    for (int nparts : {1, 2, 3, 16}) {
      EXPECT_EQ(PeriShale::share_begin(n, 0, nparts), 0);
      EXPECT_EQ(PeriShale::share_begin(n, nparts, nparts), n);
      for (int t = 0; t < nparts; t++) {
        const int size =
            PeriShale::share_begin(n, t + 1, nparts) - PeriShale::share_begin(n, t, nparts);
        EXPECT_GE(size, n / nparts) << n << " " << t << "/" << nparts;
        EXPECT_LE(size, n / nparts + 1) << n << " " << t << "/" << nparts;
      }
    }
}

// Ranges of equal weight (w + 1 per item): the starts, and each range's
// weight within the largest item weight of the mean, on even, skewed (the
// slab's: the lower-tag half computes more bonds), random and tiny inputs.
TEST(Numerics, BalancedRangesEqualShares)
{
  auto check = [](const std::vector<int> &w, int nparts) {
    const int n = static_cast<int>(w.size());
    const auto first = PeriShale::balanced_ranges(w.data(), n, nparts);
    ASSERT_EQ(static_cast<int>(first.size()), nparts + 1);
    EXPECT_EQ(first.front(), 0);
    EXPECT_EQ(first.back(), n);
    double total = 0.0, wmax = 0.0;
    for (int x : w) {
      total += x + 1.0;
      wmax = std::max(wmax, x + 1.0);
    }
    for (int t = 0; t < nparts; t++) {
      ASSERT_LE(first[t], first[t + 1]);
      double part = 0.0;
      for (int i = first[t]; i < first[t + 1]; i++) part += w[i] + 1.0;
      EXPECT_LE(std::fabs(part - total / nparts), wmax + 1e-9) << "part " << t << " of " << nparts;
    }
  };
  check(std::vector<int>(10, 0), 2);
  EXPECT_EQ(PeriShale::balanced_ranges(std::vector<int>(10, 0).data(), 10, 2),
            (std::vector<int>{0, 5, 10}));
  std::vector<int> skewed(1000);
  for (int i = 0; i < 1000; i++) skewed[i] = (i < 500) ? 30 : 22;
  for (int nparts : {2, 3, 8}) check(skewed, nparts);
  const auto half = PeriShale::balanced_ranges(skewed.data(), 1000, 2);
  EXPECT_LT(half[1], 500);    // the heavier first half: the split falls before item 500
  std::mt19937 gen(7);
  std::uniform_int_distribution<int> dist(0, 60);
  std::vector<int> rnd(777);
  for (auto &x : rnd) x = dist(gen);
  for (int nparts : {1, 2, 5, 16}) check(rnd, nparts);
  check(std::vector<int>{5}, 4);    // fewer items than ranges
  check(std::vector<int>{}, 2);     // none
}

// Fixed-point sums: the same bits whatever the order or the split of the
// terms, and exact to n 2^-shift against a long-double sum.
TEST(Numerics, FixedPointSumIsOrderFree)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> t(100000);
  double tmax = 0.0;
  for (double &v : t) {
    v = u(rng) * std::exp(8.0 * u(rng)) * 1.0e-9;
    tmax = std::max(tmax, std::fabs(v));
  }
  const int shift = fixed_point_shift(tmax, static_cast<double>(t.size()));
  long long forward = 0, backward = 0, halves[2] = {0, 0};
  long double exact = 0.0L;
  for (std::size_t k = 0; k < t.size(); k++) {
    forward += to_fixed_point(t[k], shift);
    backward += to_fixed_point(t[t.size() - 1 - k], shift);
    halves[k % 2] += to_fixed_point(t[k], shift);
    exact += t[k];
  }
  EXPECT_EQ(forward, backward);
  EXPECT_EQ(forward, halves[0] + halves[1]);
  EXPECT_NEAR(from_fixed_point(forward, shift), static_cast<double>(exact),
              t.size() * std::ldexp(1.0, -shift));
  // the scale keeps the largest possible sum below 2^62
  EXPECT_LT(t.size() * tmax * std::ldexp(1.0, shift), std::ldexp(1.0, 62));
  EXPECT_GT(t.size() * tmax * std::ldexp(1.0, shift), std::ldexp(1.0, 59));
  EXPECT_EQ(fixed_point_shift(0.0, 10.0), 0);
}

// The Lanczos matrix's largest eigenvalue against the closed form of the
// tridiagonal Toeplitz matrix (a on the diagonal, b beside it):
// a + 2 |b| cos(pi / (n + 1)).
TEST(Numerics, TridiagonalMaxEigenvalue)
{
  for (int n : {1, 2, 7, 50}) {
    const double a = 3.0, b = -1.25;
    std::vector<double> alpha(n, a), beta(n - 1, b);
    EXPECT_NEAR(tridiagonal_max_eigenvalue(alpha, beta),
                a + 2.0 * std::fabs(b) * std::cos(PI / (n + 1)), 1e-12)
        << n;
  }
  EXPECT_EQ(tridiagonal_max_eigenvalue({}, {}), 0.0);
}

// The start vector's hash: reproducible, in [-1, 1), mean 0, variance 1/3.
TEST(Numerics, HashUniform)
{
  double sum = 0.0, sq = 0.0, lo = 1.0, hi = -1.0;
  const int n = 200000;
  for (int k = 0; k < n; k++) {
    const double v = hash_uniform(static_cast<unsigned long long>(k));
    sum += v;
    sq += v * v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_EQ(hash_uniform(12345ULL), hash_uniform(12345ULL));
  EXPECT_NE(hash_uniform(12345ULL), hash_uniform(12346ULL));
  EXPECT_GE(lo, -1.0);
  EXPECT_LT(hi, 1.0);
  // mean and variance within 5 standard errors
  EXPECT_NEAR(sum / n, 0.0, 5.0 * std::sqrt(1.0 / 3.0 / n));
  EXPECT_NEAR(sq / n, 1.0 / 3.0, 5.0 * std::sqrt(4.0 / 45.0 / n));
}

// LAMMPS's balance (shift style) turns each coordinate into a box fraction
// and back: lamda = (x - lo) / prd, x' = prd lamda + lo (Domain::x2lamda,
// lamda2x, orthogonal box). Every such change stays within
// position_rounding(), which stays below 1e-13 of the coordinates' size
// (a real move, by displace_atoms or set, is far larger).
TEST(Numerics, PositionRoundingBoundsTheBoxFractionRoundTrip)
{
  std::mt19937_64 gen(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  int changed = 0;
  for (const double lo : {0.0, 2.4e-4, -0.5, 17.0, -3.0e3})
    for (const double prd : {0.016, 0.15, 2.0, 40.0}) {
      const double hi = lo + prd, hinv = 1.0 / prd;
      for (int n = 0; n < 20000; n++) {
        const double x = lo + prd * u(gen);
        const double lamda = hinv * (x - lo);
        const double back = prd * lamda + lo;
        if (back != x) changed++;
        const double bound =
            PeriShale::position_rounding(std::fabs(lo) + std::fabs(hi) + std::fabs(x));
        EXPECT_LE(std::fabs(back - x), bound) << lo << " " << prd << " " << x;
        worst = std::max(worst, std::fabs(back - x) / bound);
        EXPECT_LT(bound, 1.0e-13 * (std::fabs(lo) + std::fabs(hi) + std::fabs(x)));
      }
    }
  EXPECT_GT(changed, 1000);    // (the round trip does change coordinates)
  EXPECT_LT(worst, 0.25);      // (a factor 4 of room at least)
}

// Gauss-Legendre with n points integrates polynomials of degree 2n - 1
// exactly on any interval, and its weights sum to the interval's length
TEST(Numerics, GaussLegendreIsExactForItsDegree)
{
  std::vector<double> t, w;
  for (int n : {3, 16, 48}) {
    PeriShale::gauss_legendre(n, -0.5, 2.0, t, w);
    double len = 0.0, moment = 0.0;
    for (int k = 0; k < n; k++) {
      len += w[k];
      moment += w[k] * std::pow(t[k], 2 * n - 1);
    }
    EXPECT_NEAR(len, 2.5, 1e-13) << n;
    const double want = (std::pow(2.0, 2 * n) - std::pow(-0.5, 2 * n)) / (2 * n);
    EXPECT_NEAR(moment / want, 1.0, 1e-12) << n;
  }
}

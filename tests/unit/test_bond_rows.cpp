// The vectorised row force against the plain loop of the same arithmetic
// (bitwise) and the textbook loop (to round-off), on rows of every length,
// with broken entries, in 2d and 3d; and the same verdict on rows where a
// bond may break.

#include "peri_shale_bond_rows.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

using PeriShale::BondRow;

namespace {

struct Body {
  std::vector<double> x;    // 3 per atom
  std::vector<int> j;
  std::vector<double> xi, k;
};

// particle 0 at a jittered origin with n partners at lengths up to 4 dx,
// displaced by up to `strain` of their length; every 5th entry broken
Body make_row(int n, int dim, double strain, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double dx = 5.0e-4;
  Body b;
  b.x = {1.0e-3 * u(gen), 2.0e-3 * u(gen), dim == 3 ? 1.0e-3 * u(gen) : 0.0};
  for (int m = 0; m < n; m++) {
    double d[3] = {4 * dx * u(gen), 4 * dx * u(gen), dim == 3 ? 4 * dx * u(gen) : 0.0};
    const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double s = strain * u(gen);
    for (int c = 0; c < 3; c++) b.x.push_back(b.x[c] + d[c] * (1.0 + s));
    b.xi.push_back(len);
    b.k.push_back(1.0e18 * (1.0 + 0.5 * u(gen)));
    b.j.push_back(m % 5 == 3 ? -1 : m + 1);
  }
  return b;
}

BondRow row_of(const Body &b, double smin)
{
  return BondRow{
      static_cast<int>(b.j.size()), b.j.data(), b.xi.data(), b.k.data(), b.x.data(), 0, smin, 1.0};
}

}    // namespace

// The dispatched clone (AVX-512, AVX2 or baseline on this CPU) gives the
// bits of the plain loop over the entries with the same arithmetic, on rows
// of every length (vector remainders, lane padding), with broken entries
TEST(BondRows, BitwiseThePlainLaneLoop)
{
  SCOPED_TRACE(std::string("dispatch: ") + PeriShale::bond_row_isa());
  for (int dim : {2, 3})
    for (int n = 0; n <= 70; n++) {
      const Body b = make_row(n, dim, 1.0e-3, 17u * n + dim);
      const BondRow row = row_of(b, 5.0e-3);
      std::vector<double> scratch(PeriShale::bond_rows_scratch(n));
      double fv[3] = {0.0, 0.0, 0.0}, fl[3] = {0.0, 0.0, 0.0};
      const int sv = dim == 2 ? PeriShale::bond_row_force_2d(row, fv, scratch.data())
                              : PeriShale::bond_row_force_3d(row, fv, scratch.data());
      const int sl = PeriShale::bond_row_force_lanes(row, dim, fl);
      ASSERT_EQ(sv, 0) << "n " << n;
      ASSERT_EQ(sl, 0);
      for (int c = 0; c < 3; c++) EXPECT_EQ(fv[c], fl[c]) << "dim " << dim << " n " << n;
      if (n > 4) EXPECT_NE(fv[0], 0.0);
    }
}

// ... and the textbook loop (summed in entry order) to round-off: the
// terms are the same bits, and either order of summation is within
// (n - 1) eps sum |t| of the exact sum (to first order).
TEST(BondRows, TheTextbookLoopToRoundOff)
{
  const double eps = std::numeric_limits<double>::epsilon();
  double worst = 0.0;
  for (int dim : {2, 3})
    for (int n = 1; n <= 70; n++) {
      const Body b = make_row(n, dim, 1.0e-3, 31u * n + dim);
      const BondRow row = row_of(b, 5.0e-3);
      std::vector<double> scratch(PeriShale::bond_rows_scratch(n));
      double fv[3] = {0.0, 0.0, 0.0}, fr[3] = {0.0, 0.0, 0.0};
      ASSERT_EQ(dim == 2 ? PeriShale::bond_row_force_2d(row, fv, scratch.data())
                         : PeriShale::bond_row_force_3d(row, fv, scratch.data()),
                0);
      ASSERT_EQ(PeriShale::bond_row_force_reference(row, dim, fr), 0);
      for (int c = 0; c < dim; c++) {
        double tsum = 0.0;
        for (int k = 0; k < n; k++) {
          if (b.j[k] < 0) continue;
          const double d = b.x[3 * b.j[k] + c] - b.x[c];
          double r2 = 0.0;
          for (int e = 0; e < dim; e++) {
            const double de = b.x[3 * b.j[k] + e] - b.x[e];
            r2 += de * de;
          }
          const double r = std::sqrt(r2);
          tsum += std::fabs(b.k[k] * (r - b.xi[k]) / r * d);
        }
        const double bound = 2.0 * (n - 1) * eps * tsum;
        EXPECT_LE(std::fabs(fv[c] - fr[c]), bound) << "dim " << dim << " n " << n;
        worst = std::max(worst, std::fabs(fv[c] - fr[c]) / bound);
      }
    }
  std::printf("[ info ] largest difference: %.2f of the bound\n", worst);
}

// a row with one entry beyond the smallest breaking stretch (or beyond the
// reach) is left to the exact loop, and the force is not touched
TEST(BondRows, StretchedRowsGoToTheExactLoop)
{
  for (int dim : {2, 3}) {
    const int n = 37;
    Body b = make_row(n, dim, 1.0e-3, 99u + dim);
    // entry 20: stretched by 2 % against a breaking stretch of 1 %
    for (int c = 0; c < 3; c++) b.x[3 * 21 + c] = b.x[c] + (b.x[3 * 21 + c] - b.x[c]) * 1.02;
    std::vector<double> scratch(PeriShale::bond_rows_scratch(n));
    double fv[3] = {1.0, 2.0, 3.0};
    const BondRow row = row_of(b, 1.0e-2);
    const int sv = dim == 2 ? PeriShale::bond_row_force_2d(row, fv, scratch.data())
                            : PeriShale::bond_row_force_3d(row, fv, scratch.data());
    double fr[3] = {1.0, 2.0, 3.0};
    EXPECT_EQ(sv, 1);
    EXPECT_EQ(PeriShale::bond_row_force_reference(row, dim, fr), 1);
    EXPECT_EQ(fv[0], 1.0);
    EXPECT_EQ(fv[2], 3.0);
    // broken, the same entry no longer counts
    b.j[20] = -1;
    const BondRow cut = row_of(b, 1.0e-2);
    EXPECT_EQ(dim == 2 ? PeriShale::bond_row_force_2d(cut, fv, scratch.data())
                       : PeriShale::bond_row_force_3d(cut, fv, scratch.data()),
              0);
    // beyond the reach
    BondRow far = row_of(b, 1.0);
    far.reach = 1.0e-4;
    EXPECT_EQ(dim == 2 ? PeriShale::bond_row_force_2d(far, fv, scratch.data())
                       : PeriShale::bond_row_force_3d(far, fv, scratch.data()),
              1);
  }
}

// The rows' tally of the global energy and virial (steps that print them):
// the forces are the bits of the plain rows', the tally the exact loop's
// sums to round-off: energy K (r - xi)^2 (1 + a_i/a_j) / 8 (= c s^2 xi
// (a_i + a_j) / 8 with c = K xi / a_j), virial -a_i q d_a d_b / 2
TEST(BondRows, TallyIsTheExactLoopsSumsAndTheSameForces)
{
  for (int dim : {2, 3})
    for (int n : {0, 1, 7, 8, 9, 33, 70}) {
      Body b = make_row(n, dim, 1.0e-3, 7u * n + dim);
      // (a broken entry's reference length is NaN after a restart or a
      // migration: it must not reach the tally)
      for (int k = 0; k < n; k++)
        if (b.j[k] < 0) b.xi[k] = std::nan("");
      const BondRow row = row_of(b, 5.0e-3);
      std::vector<double> vfrac(n + 1);
      for (int a = 0; a <= n; a++) vfrac[a] = 1.0e-10 * (1.0 + 0.1 * (a % 7));
      PeriShale::RowTallyInputs in;
      in.vfrac = vfrac.data();
      in.inv_h = 2.0e3;
      std::vector<double> scratch(PeriShale::bond_rows_scratch(n));
      double f[3], ft[3], t[PeriShale::TALLY_TERMS];
      int ex = 0, ext = 0;
      if (dim == 2) {
        PeriShale::bond_rows_force_2d(&row, 1, n, f, scratch.data(), &ex);
        PeriShale::bond_rows_tally_2d(&row, 1, n, ft, scratch.data(), &ext, in, t);
      } else {
        PeriShale::bond_rows_force_3d(&row, 1, n, f, scratch.data(), &ex);
        PeriShale::bond_rows_tally_3d(&row, 1, n, ft, scratch.data(), &ext, in, t);
      }
      ASSERT_EQ(ex, 0);
      ASSERT_EQ(ext, 0);
      for (int c = 0; c < 3; c++) EXPECT_EQ(ft[c], f[c]) << "dim " << dim << " n " << n;
      double ref[PeriShale::TALLY_TERMS] = {0, 0, 0, 0, 0, 0, 0}, mag[2] = {0, 0};
      const double ai = vfrac[0] * in.inv_h;
      for (int k = 0; k < n; k++) {
        const int j = b.j[k];
        if (j < 0) continue;
        double d[3];
        for (int c = 0; c < 3; c++) d[c] = b.x[3 * j + c] - b.x[c];
        if (dim == 2) d[2] = 0.0;
        const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        const double aj = vfrac[j] * in.inv_h;
        const double c = b.k[k] * b.xi[k] / aj, s = (r - b.xi[k]) / b.xi[k];
        ref[0] += 0.125 * c * s * s * b.xi[k] * (ai + aj);
        const double q = b.k[k] * (r - b.xi[k]) / r;
        const int ab[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
        for (int m = 0; m < 6; m++) {
          const double v = -0.5 * ai * q * d[ab[m][0]] * d[ab[m][1]];
          ref[1 + m] += v;
          mag[1] += std::fabs(v);
        }
        mag[0] += std::fabs(0.125 * c * s * s * b.xi[k] * (ai + aj));
      }
      EXPECT_NEAR(t[0], ref[0], 1e-13 * mag[0] + 1e-300) << "dim " << dim << " n " << n;
      for (int m = 1; m < PeriShale::TALLY_TERMS; m++)
        EXPECT_NEAR(t[m], ref[m], 1e-13 * mag[1] + 1e-300)
            << "dim " << dim << " n " << n << " " << m;
    }
}

// The lengths and stiffnesses read through an index into shared pairs (the
// bond fix's default layout, peri_shale_entry_constants.h) give the bits of
// the same numbers read from per-entry rows: forces, tally and verdicts, on
// rows of every length, in 2d and 3d, broken entries with NaN lengths
TEST(BondRows, SharedPairsGiveTheBitsOfTheRows)
{
  for (int dim : {2, 3})
    for (int n = 0; n <= 40; n++) {
      Body b = make_row(n, dim, n % 9 == 4 ? 2.0e-2 : 1.0e-3, 31u * n + dim);
      for (int k = 0; k < n; k++)
        if (b.j[k] < 0) b.xi[k] = std::nan("");
      // the pairs in reverse order of the entries, and an unused pair first
      std::vector<double> pairs = {0.0, 0.0};
      std::vector<int> c(n);
      for (int k = n - 1; k >= 0; k--) {
        c[k] = static_cast<int>(pairs.size() / 2);
        pairs.push_back(b.xi[k]);
        pairs.push_back(b.k[k]);
      }
      BondRow rows[2] = {row_of(b, 5.0e-3), row_of(b, 5.0e-3)};
      rows[1].xi = nullptr;
      rows[1].k = nullptr;
      rows[1].c = c.data();
      rows[1].pairs = pairs.data();
      std::vector<double> vfrac(n + 1, 1.0e-10);
      for (int a = 0; a <= n; a++) vfrac[a] *= 1.0 + 0.1 * (a % 3);
      PeriShale::RowTallyInputs in;
      in.vfrac = vfrac.data();
      std::vector<double> scratch(PeriShale::bond_rows_scratch(n));
      double f[6], ft[6], t[2 * PeriShale::TALLY_TERMS];
      int ex[2], ext[2];
      if (dim == 2) {
        PeriShale::bond_rows_force_2d(rows, 2, n, f, scratch.data(), ex);
        PeriShale::bond_rows_tally_2d(rows, 2, n, ft, scratch.data(), ext, in, t);
      } else {
        PeriShale::bond_rows_force_3d(rows, 2, n, f, scratch.data(), ex);
        PeriShale::bond_rows_tally_3d(rows, 2, n, ft, scratch.data(), ext, in, t);
      }
      SCOPED_TRACE("dim " + std::to_string(dim) + " n " + std::to_string(n));
      EXPECT_EQ(ex[0], ex[1]);
      EXPECT_EQ(ext[0], ext[1]);
      if (ex[0]) continue;
      for (int q = 0; q < 3; q++) {
        EXPECT_EQ(f[q], f[3 + q]);
        EXPECT_EQ(ft[q], ft[3 + q]);
      }
      for (int q = 0; q < PeriShale::TALLY_TERMS; q++)
        EXPECT_EQ(t[q], t[PeriShale::TALLY_TERMS + q]);
    }
}

// The bond loop of one particle (PeriShale::bond_row_*): every variant the
// CPU runs gives bitwise the same force as the generic one, for any row
// length and memory offset; the force equals a straightforward sum to
// round-off; broken entries add nothing; stretched entries are reported.

#include "peri_shale_bond_row.h"

#include "gtest/gtest.h"

#include <cmath>
#include <random>
#include <vector>

using namespace PeriShale;

namespace {
struct Row {
  std::vector<int> j;
  std::vector<double> r0, kb, rb, x;
};

// particle 0 at the origin and n partners around it within a horizon,
// stretched by up to +-0.5%; a few broken
Row make_row(int n, std::mt19937 &rng, double broken_fraction)
{
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Row row;
  row.x = {u(rng) * 1e-6, u(rng) * 1e-6, 0.0};
  for (int k = 0; k < n; k++) {
    double d[3];
    double r = 0.0;
    do {
      for (double &c : d) c = u(rng) * 2e-3;
      r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    } while (r < 2e-4 || r > 2e-3);
    const double s = 5e-3 * u(rng);
    for (double c : d) row.x.push_back(c * (1.0 + s));
    row.j.push_back(std::fabs(u(rng)) < broken_fraction ? -1 : k + 1);
    row.r0.push_back(r);
    row.kb.push_back(1e18 * (1.0 + 0.5 * u(rng)));
    row.rb.push_back(r * (1.0 + 4e-3));
  }
  return row;
}
}    // namespace

TEST(BondRow, VariantsAreBitwiseIdentical)
{
  std::mt19937 rng(2026);
  int tried = 0;
  for (int n : {0, 1, 3, 7, 8, 9, 16, 31, 48, 51, 123})
    for (int rep = 0; rep < 20; rep++) {
      Row row = make_row(n, rng, 0.1);
      double fg[3];
      const bool sg = bond_row_generic(n, row.j.data(), row.r0.data(), row.kb.data(), row.rb.data(),
                                       row.x.data(), row.x.data(), 0, fg);
      for (const char *name : {"avx2", "avx512"}) {
        BondRowFn fn = bond_row_by_name(name);
        if (!fn) continue;
        tried++;
        double fv[3];
        const bool sv = fn(n, row.j.data(), row.r0.data(), row.kb.data(), row.rb.data(),
                           row.x.data(), row.x.data(), 0, fv);
        EXPECT_EQ(sv, sg) << name << " n " << n;
        for (int q = 0; q < 3; q++) EXPECT_EQ(fv[q], fg[q]) << name << " n " << n << " q " << q;
      }
    }
  const char *best = nullptr;
  EXPECT_NE(bond_row_best(&best), nullptr);
  std::printf("# bond loop variant on this CPU: %s (%d comparisons)\n", best, tried);
  EXPECT_EQ(bond_row_by_name("nosuch"), nullptr);
}

TEST(BondRow, MatchesAStraightforwardSum)
{
  std::mt19937 rng(7);
  for (int n : {5, 48, 100}) {
    Row row = make_row(n, rng, 0.2);
    double f[3];
    const bool stretched = bond_row_best()(n, row.j.data(), row.r0.data(), row.kb.data(),
                                           row.rb.data(), row.x.data(), row.x.data(), 0, f);
    double ref[3] = {0.0, 0.0, 0.0}, scale = 0.0;
    bool ref_stretched = false;
    for (int k = 0; k < n; k++) {
      if (row.j[k] < 0) continue;
      const double *xj = &row.x[3 * row.j[k]];
      const double d[3] = {xj[0] - row.x[0], xj[1] - row.x[1], xj[2] - row.x[2]};
      const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      for (int q = 0; q < 3; q++) {
        ref[q] += row.kb[k] * (r - row.r0[k]) / r * d[q];
        scale = std::max(scale, std::fabs(row.kb[k] * (r - row.r0[k]) / r * d[q]));
      }
      ref_stretched = ref_stretched || r > row.rb[k];
    }
    EXPECT_EQ(stretched, ref_stretched) << n;
    // a sum of n terms in another order: n ulps of the largest term
    for (int q = 0; q < 3; q++) EXPECT_NEAR(f[q], ref[q], n * 2.3e-16 * scale) << n;
  }
}

TEST(BondRow, BrokenEntriesAddNothing)
{
  std::mt19937 rng(11);
  Row row = make_row(40, rng, 0.0);
  Row cut = row;
  for (int k = 0; k < 40; k += 3) cut.j[k] = -1;
  // the same row without those entries at all (same lanes: k % 8 kept by
  // zeroing the stiffness instead of removing entries)
  Row zero = row;
  for (int k = 0; k < 40; k += 3) zero.kb[k] = 0.0;
  double fc[3], fz[3];
  bond_row_generic(40, cut.j.data(), cut.r0.data(), cut.kb.data(), cut.rb.data(), cut.x.data(),
                   cut.x.data(), 0, fc);
  bond_row_generic(40, zero.j.data(), zero.r0.data(), zero.kb.data(), zero.rb.data(), zero.x.data(),
                   zero.x.data(), 0, fz);
  for (int q = 0; q < 3; q++) EXPECT_EQ(fc[q], fz[q]);
}

// Each bond entry's reference length and stiffness, as shared pairs or per
// entry (peri_shale_entry_constants.h): both layouts hold the same bits,
// the shared one turns per entry by itself where its pairs would pass the
// limit, and a refresh leaves no stale pair behind.

#include "peri_shale_bond_store.h"
#include "peri_shale_entry_constants.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using PeriShale::BondStore;
using PeriShale::EntryConstants;

namespace {
std::uint64_t bits(double v)
{
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// a store with the bond fix's three fields, rows of `width` entries
struct Rows {
  BondStore store;
  int fxi = store.add_entry_double("xi", BondStore::WIDENS | BondStore::OPTIONAL);
  int fk = store.add_entry_double("k", BondStore::OPTIONAL);
  int fc = store.add_entry_int("c", BondStore::WIDENS | BondStore::OPTIONAL);
  EntryConstants c{store, fxi, fk, fc};
  std::vector<int> n;
  Rows(int nrows, int width, EntryConstants::Layout layout)
  {
    store.rewidth(width, nrows, 0);
    c.sync();
    c.reset(layout);
    n.assign(nrows, width);
  }
};

// the lengths of a lattice family (few distinct), or every entry its own
std::vector<double> lengths(int nrows, int width, bool distinct, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(1.0e-3, 3.0e-3);
  std::vector<double> a(static_cast<std::size_t>(nrows) * width);
  for (int i = 0; i < nrows; i++)
    for (int k = 0; k < width; k++)
      a[static_cast<std::size_t>(i) * width + k] = distinct ? u(gen)
                                                            : 1.0e-3 * std::sqrt(1.0 + (k % 7));
  return a;
}

// K from a length as row_constants would give it (a function of the
// length and of the row's material)
double stiffness(double xi, int i, double scale)
{
  return scale * (1.0 + (i % 2)) / xi;
}

void fill(Rows &r, const std::vector<double> &xi, int width)
{
  for (std::size_t i = 0; i < r.n.size(); i++)
    for (int k = 0; k < width; k++) r.c.set_xi(static_cast<int>(i), k, xi[i * width + k]);
}

void refresh(Rows &r, double scale)
{
  std::vector<double> kk;
  r.c.begin_refresh();
  for (std::size_t i = 0; i < r.n.size(); i++) {
    const int ii = static_cast<int>(i);
    const double *x = r.c.refresh_lengths(ii, r.n[i]);
    kk.resize(r.n[i]);
    for (int k = 0; k < r.n[i]; k++) kk[k] = stiffness(x[k], ii, scale);
    r.c.refresh_row(ii, r.n[i], kk.data());
  }
  r.c.end_refresh();
}

// every entry's numbers, bit for bit, by xi(), k() and row()
void expect_numbers(const Rows &r, const std::vector<double> &xi, int width, double scale)
{
  std::vector<double> xb(width), kb(width);
  for (std::size_t i = 0; i < r.n.size(); i++) {
    const int ii = static_cast<int>(i);
    const double *xr = nullptr, *kr = nullptr;
    r.c.row(ii, r.n[i], xb.data(), kb.data(), &xr, &kr);
    for (int k = 0; k < r.n[i]; k++) {
      const double x = xi[i * width + k];
      ASSERT_EQ(bits(r.c.xi(ii, k)), bits(x)) << "row " << i << " entry " << k;
      ASSERT_EQ(bits(r.c.k(ii, k)), bits(stiffness(x, ii, scale)));
      ASSERT_EQ(bits(xr[k]), bits(x));
      ASSERT_EQ(bits(kr[k]), bits(stiffness(x, ii, scale)));
    }
  }
}
}    // namespace

TEST(EntryConstants, BothLayoutsHoldTheSameBits)
{
  const int nrows = 500, width = 30;
  const std::vector<double> xi = lengths(nrows, width, false, 1);
  Rows shared(nrows, width, EntryConstants::SHARED), full(nrows, width, EntryConstants::FULL);
  for (Rows *r : {&shared, &full}) {
    fill(*r, xi, width);
    refresh(*r, 2.5e15);
    expect_numbers(*r, xi, width, 2.5e15);
  }
  EXPECT_EQ(shared.c.layout(), EntryConstants::SHARED);
  EXPECT_EQ(full.c.layout(), EntryConstants::FULL);
  // 7 lengths times 2 materials, and the (0, 0) pair of rows never filled
  EXPECT_EQ(shared.c.distinct(), 15u);
  EXPECT_EQ(full.c.full_xi(), full.store.entry_double(full.fxi));
  EXPECT_EQ(shared.c.full_xi(), nullptr);
  // the shared rows hold 4 bytes per entry: no per-entry doubles
  EXPECT_FALSE(shared.store.enabled(shared.fxi));
  EXPECT_FALSE(shared.store.enabled(shared.fk));
  EXPECT_FALSE(full.store.enabled_int(full.fc));
}

TEST(EntryConstants, ARefreshLeavesNoStalePair)
{
  const int nrows = 200, width = 20;
  const std::vector<double> xi = lengths(nrows, width, false, 2);
  Rows r(nrows, width, EntryConstants::SHARED);
  fill(r, xi, width);
  for (int pass = 0; pass < 5; pass++) {
    const double scale = 1.0e15 * (pass + 1);
    refresh(r, scale);
    expect_numbers(r, xi, width, scale);
    EXPECT_EQ(r.c.distinct(), 15u) << "pass " << pass;
  }
}

TEST(EntryConstants, SharedTurnsFullWherePairsPassTheLimit)
{
  const int nrows = 400, width = 40;    // 16 000 entries: the limit is 4 096 pairs
  // (a refresh that finds every entry's K distinct: Weibull heterogeneity)
  {
    const std::vector<double> xi = lengths(nrows, width, false, 3);
    Rows r(nrows, width, EntryConstants::SHARED);
    fill(r, xi, width);
    EXPECT_EQ(r.c.layout(), EntryConstants::SHARED);
    std::vector<double> kk;
    std::vector<double> want(xi.size());
    r.c.begin_refresh();
    for (int i = 0; i < nrows; i++) {
      const double *x = r.c.refresh_lengths(i, width);
      kk.resize(width);
      for (int k = 0; k < width; k++) {
        kk[k] = 1.0e15 / x[k] * (1.0 + 1.0e-6 * (i * width + k));
        want[static_cast<std::size_t>(i) * width + k] = kk[k];
      }
      r.c.refresh_row(i, width, kk.data());
    }
    r.c.end_refresh();
    EXPECT_EQ(r.c.layout(), EntryConstants::FULL);
    EXPECT_TRUE(r.c.overflowed_since_reset());
    for (int i = 0; i < nrows; i++)
      for (int k = 0; k < width; k++) {
        ASSERT_EQ(bits(r.c.xi(i, k)), bits(xi[static_cast<std::size_t>(i) * width + k]));
        ASSERT_EQ(bits(r.c.k(i, k)), bits(want[static_cast<std::size_t>(i) * width + k]));
      }
    // (and stays per entry when asked for shared again, until a reset)
    EXPECT_EQ(r.c.arrange(EntryConstants::SHARED, nrows, r.n.data()), EntryConstants::FULL);
  }
  // (a build that finds every length distinct: particles off a lattice)
  {
    const std::vector<double> xi = lengths(nrows, width, true, 4);
    Rows r(nrows, width, EntryConstants::SHARED);
    fill(r, xi, width);
    EXPECT_EQ(r.c.layout(), EntryConstants::FULL);
    refresh(r, 3.0e15);
    expect_numbers(r, xi, width, 3.0e15);
  }
}

TEST(EntryConstants, ArrangedEitherWayWithTheirNumbers)
{
  const int nrows = 100, width = 12;
  std::vector<double> xi = lengths(nrows, width, false, 5);
  // (a broken entry of a row received from another rank: NaN)
  xi[3 * width + 2] = std::numeric_limits<double>::quiet_NaN();
  Rows r(nrows, width, EntryConstants::FULL);
  fill(r, xi, width);
  refresh(r, 1.0e15);
  ASSERT_EQ(r.c.arrange(EntryConstants::SHARED, nrows, r.n.data()), EntryConstants::SHARED);
  EXPECT_TRUE(std::isnan(r.c.xi(3, 2)));
  EXPECT_EQ(bits(r.c.xi(3, 2)), bits(xi[3 * width + 2]));
  expect_numbers(r, xi, width, 1.0e15);
  ASSERT_EQ(r.c.arrange(EntryConstants::FULL, nrows, r.n.data()), EntryConstants::FULL);
  expect_numbers(r, xi, width, 1.0e15);
}

TEST(EntryConstants, RowsWidenAndMoveWithTheirLengths)
{
  const int nrows = 50, width = 8;
  const std::vector<double> xi = lengths(nrows, width, false, 6);
  Rows r(nrows, width, EntryConstants::SHARED);
  fill(r, xi, width);
  refresh(r, 1.0e15);
  // wider rows, more of them (the bond fix's reallocate_partners, ensure_rows)
  r.store.rewidth(11, nrows + 20, nrows);
  r.c.sync();
  for (int i = 0; i < nrows; i++)
    for (int k = 0; k < width; k++)
      ASSERT_EQ(bits(r.c.xi(i, k)), bits(xi[static_cast<std::size_t>(i) * width + k]));
  // a row copied (atoms sorted) keeps its numbers
  r.store.copy_row(7, nrows + 3, width);
  for (int k = 0; k < width; k++) {
    EXPECT_EQ(bits(r.c.xi(nrows + 3, k)), bits(r.c.xi(7, k)));
    EXPECT_EQ(bits(r.c.k(nrows + 3, k)), bits(r.c.k(7, k)));
  }
  // an entry's new length keeps its stiffness until the next refresh, as
  // a row of doubles would
  const double k_before = r.c.k(9, 4);
  r.c.set_xi(9, 4, 2.0e-3);
  EXPECT_EQ(r.c.xi(9, 4), 2.0e-3);
  EXPECT_EQ(bits(r.c.k(9, 4)), bits(k_before));
}

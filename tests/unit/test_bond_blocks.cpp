// The bond blocks against the bond rows, bitwise, on a lattice with
// jittered positions: every variant this CPU has (AVX-512, AVX2, baseline),
// 2d and 3d, rows near the edges (other patterns), rows with a broken entry
// (left to the rows), a periodic direction, and the same verdict where a
// bond may break. And what the build keeps out of the blocks.

#include "peri_shale_bond_blocks.h"
#include "peri_shale_bond_rows.h"
#include "peri_shale_bond_store.h"
#include "peri_shale_entry_constants.h"
#include "peri_shale_lattice_blocks.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <string>
#include <vector>

using namespace PeriShale;

namespace {

// a lattice of nx x ny x nz sites, spacing dx, horizon m spacings; families
// as the package keeps them (canonical order: by the reference vector);
// positions jittered by `jitter` of dx. Atom IDs = indices; a periodic x
// direction is written with the periodic images' reference vectors.
struct Lattice {
  int dim, nx, ny, nz, n;
  double dx = 1.0e-3;
  bool periodic_x;
  std::vector<double> x0, x;
  std::vector<int> npartner, nbroken;
  std::vector<std::vector<int>> link;
  std::vector<std::vector<double>> r0, kb;
  std::vector<int *> plink;
  std::vector<double *> pr0, pkb;
  std::vector<double> smin;

  Lattice(int dim_, int nx_, int ny_, int nz_, double m, double jitter, bool px, unsigned seed) :
      dim(dim_), nx(nx_), ny(ny_), nz(dim_ == 3 ? nz_ : 1), periodic_x(px)
  {
    n = nx * ny * nz;
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto id = [&](int a, int b, int c) {
      return a + nx * (b + ny * c);
    };
    x0.resize(3 * n);
    x.resize(3 * n);
    for (int c = 0; c < nz; c++)
      for (int b = 0; b < ny; b++)
        for (int a = 0; a < nx; a++) {
          const int i = id(a, b, c);
          const double p[3] = {0.1 + a * dx, -0.2 + b * dx, dim == 3 ? 0.05 + c * dx : 0.0};
          for (int d = 0; d < 3; d++) {
            x0[3 * i + d] = p[d];
            x[3 * i + d] = (d < dim) ? p[d] + jitter * dx * u(gen) : 0.0;
          }
        }
    const int mi = static_cast<int>(m), mz = dim == 3 ? mi : 0;
    link.resize(n);
    r0.resize(n);
    kb.resize(n);
    for (int c = 0; c < nz; c++)
      for (int b = 0; b < ny; b++)
        for (int a = 0; a < nx; a++) {
          const int i = id(a, b, c);
          struct E {
            double d[3];
            int j;
          };
          std::vector<E> es;
          for (int p = -mi; p <= mi; p++)
            for (int q = -mi; q <= mi; q++)
              for (int s = -mz; s <= mz; s++) {
                if ((p == 0 && q == 0 && s == 0) || p * p + q * q + s * s > m * m) continue;
                int aa = a + p;
                const int bb = b + q, cc = c + s;
                if (px) aa = (aa + nx) % nx;
                if (aa < 0 || bb < 0 || cc < 0 || aa >= nx || bb >= ny || cc >= nz) continue;
                const int j = id(aa, bb, cc);
                E e;
                for (int d = 0; d < 3; d++) e.d[d] = x0[3 * j + d] - x0[3 * i + d];
                if (px) e.d[0] -= nx * dx * std::round(e.d[0] / (nx * dx));
                e.j = j;
                es.push_back(e);
              }
          std::sort(es.begin(), es.end(), [](const E &l, const E &r) {
            if (l.d[0] != r.d[0]) return l.d[0] < r.d[0];
            if (l.d[1] != r.d[1]) return l.d[1] < r.d[1];
            return l.d[2] < r.d[2];
          });
          for (const E &e : es) {
            link[i].push_back(e.j);
            const double len = bond_vector_length(e.d);
            r0[i].push_back(len);
            kb[i].push_back(1.0e18 * (1.0 - len / ((m + 0.5) * dx)) / len);
          }
        }
    npartner.resize(n);
    nbroken.assign(n, 0);
    smin.assign(n, 5.0e-3);
    for (int i = 0; i < n; i++) npartner[i] = static_cast<int>(link[i].size());
    refresh();
  }
  void refresh()
  {
    plink.resize(n);
    pr0.resize(n);
    pkb.resize(n);
    for (int i = 0; i < n; i++) {
      plink[i] = link[i].data();
      pr0[i] = r0[i].data();
      pkb[i] = kb[i].data();
    }
  }
  // a broken entry holds the partner's negated ID (ID = index + 1), as
  // the bond fix keeps it
  void break_entry(int i, int k)
  {
    link[i][k] = -(link[i][k] + 1);
    nbroken[i]++;
  }
  // both ends of the bond of entry k of i
  void break_bond(int i, int k)
  {
    const int j = link[i][k];
    for (int m = 0; m < npartner[j]; m++)
      if (link[j][m] == i) break_entry(j, m);
    break_entry(i, k);
  }
  // the lengths and stiffnesses as the bond fix holds them (shared pairs,
  // or per entry with `full`), copied from r0 and kb at each view()
  struct Constants {
    PeriShale::BondStore store;
    int fxi =
        store.add_entry_double("xi", PeriShale::BondStore::WIDENS | PeriShale::BondStore::OPTIONAL);
    int fk = store.add_entry_double("k", PeriShale::BondStore::OPTIONAL);
    int fc =
        store.add_entry_int("c", PeriShale::BondStore::WIDENS | PeriShale::BondStore::OPTIONAL);
    PeriShale::EntryConstants c{store, fxi, fk, fc};
  };
  mutable std::vector<std::shared_ptr<Constants>> constants;
  bool full = false;
  const PeriShale::EntryConstants *constants_now() const
  {
    constants.push_back(std::make_shared<Constants>());
    Constants &cs = *constants.back();
    int w = 1;
    for (int i = 0; i < n; i++) w = std::max(w, npartner[i]);
    cs.store.rewidth(w, n, 0);
    cs.c.reset(PeriShale::EntryConstants::FULL);
    for (int i = 0; i < n; i++)
      for (int k = 0; k < npartner[i]; k++) {
        cs.c.full_xi()[i][k] = r0[i][k];
        cs.c.full_k()[i][k] = kb[i][k];
      }
    if (!full) cs.c.arrange(PeriShale::EntryConstants::SHARED, n, npartner.data());
    return &cs.c;
  }
  LatticeRowsView view() const
  {
    LatticeRowsView v;
    v.nlocal = v.nall = n;
    v.x0 = x0.data();
    v.npartner = npartner.data();
    v.link = plink.data();
    v.constants = constants_now();
    v.nbroken = nbroken.data();
    v.smin = smin.data();
    v.prd[0] = nx * dx;
    v.periodic[0] = periodic_x;
    // (a 2d body as LAMMPS has it: periodic in z, one spacing thick)
    if (dim == 2) {
      v.periodic[2] = 1;
      v.prd[2] = dx;
    }
    if (find_broken)
      v.broken_partner = [](int l) {
        return -l - 1;
      };
    return v;
  }
  bool find_broken = false;
  BondRow row(int i, double reach) const
  {
    return BondRow{npartner[i], link[i].data(), r0[i].data(), kb[i].data(), x.data(),
                   i,           smin[i],        reach};
  }
};

// every block cell in use: the blocks' force (or verdict) against the row's
void expect_blocks_equal_rows(const Lattice &lat, const LatticeBlocks &lb, BondBlockKernel kernel,
                              double reach, long &cells, long &flagged)
{
  LatticeBlocks g = lb;    // (a copy: the grid is filled here)
  for (const auto &c : g.copy)
    for (int d = 0; d < 3; d++) g.grid[d][c.second] = lat.x[3 * c.first + d];
  const double *grid[3] = {g.grid[0].data(), g.grid[1].data(), g.grid[2].data()};
  int stride = 0;
  for (int i = 0; i < lat.n; i++) stride = std::max(stride, lat.npartner[i]);
  std::vector<double> scratch(bond_rows_scratch(stride));
  for (std::size_t b = 0; b < g.blocks.size(); b++) {
    double f[3 * BLOCK_CELLS];
    const unsigned sus = kernel(g.blocks[b], grid, reach, f, nullptr);
    for (int l = 0; l < BLOCK_CELLS; l++) {
      const int i = g.cell_atom[b * BLOCK_CELLS + l];
      if (i < 0) continue;
      EXPECT_EQ(g.cell_nbroken[b * BLOCK_CELLS + l], lat.nbroken[i]);
      cells++;
      double fr[3] = {0.0, 0.0, 0.0};
      const BondRow row = lat.row(i, reach);
      const int exact = lat.dim == 2 ? bond_row_force_2d(row, fr, scratch.data())
                                     : bond_row_force_3d(row, fr, scratch.data());
      ASSERT_EQ(exact, static_cast<int>((sus >> l) & 1u)) << "atom " << i;
      if (exact) {
        flagged++;
        continue;
      }
      for (int d = 0; d < 3; d++)
        EXPECT_EQ(0, std::memcmp(&fr[d], &f[d * BLOCK_CELLS + l], sizeof(double)))
            << "atom " << i << " component " << d << ": row " << fr[d] << " block "
            << f[d * BLOCK_CELLS + l];
    }
  }
}

}    // namespace

TEST(BondBlocks, BitwiseTheRows)
{
  for (const char *isa : {"avx512f", "avx2", "default"})
    for (int dim : {2, 3}) {
      BondBlockKernel kernel = bond_block_kernel(dim, isa);
      if (!kernel) continue;
      SCOPED_TRACE(std::string(isa) + " " + std::to_string(dim) + "d");
      // 2d: 30 x 20 sites, horizon 3.015 (the paper's m = 3); 3d: 14 x 9 x 9, m = 2.25
      Lattice lat = dim == 2 ? Lattice(2, 30, 20, 1, 3.015, 1.0e-3, false, 7)
                             : Lattice(3, 14, 9, 9, 2.25, 1.0e-3, false, 8);
      lat.break_entry(lat.n / 2 + 3, 4);    // a broken entry: that row stays with the rows
      LatticeBlocks lb;
      build_lattice_blocks(lat.view(), lb);
      EXPECT_EQ(lb.in_block[lat.n / 2 + 3], 0);
      ASSERT_GT(lb.rows_in_blocks, lat.n / 2);
      long cells = 0, flagged = 0;
      expect_blocks_equal_rows(lat, lb, kernel, 1.0, cells, flagged);
      EXPECT_EQ(cells, lb.rows_in_blocks);
      EXPECT_EQ(flagged, 0);
    }
}

// Positions jittered by 0.4 % of the spacing: some bonds may break
// (stretch above 5e-3), and a reach below some lengths: the blocks flag
// exactly the rows the rows flag
TEST(BondBlocks, SameVerdictWhereBondsMayBreak)
{
  for (int dim : {2, 3}) {
    BondBlockKernel kernel = bond_block_kernel(dim);
    Lattice lat = dim == 2 ? Lattice(2, 24, 16, 1, 3.015, 4.0e-3, false, 11)
                           : Lattice(3, 12, 9, 9, 2.25, 4.0e-3, false, 12);
    LatticeBlocks lb;
    build_lattice_blocks(lat.view(), lb);
    long cells = 0, flagged = 0;
    expect_blocks_equal_rows(lat, lb, kernel, 1.0, cells, flagged);
    EXPECT_GT(flagged, 0);
    EXPECT_LT(flagged, cells);
    long cells2 = 0, flagged2 = 0;
    // (just below the longest bond: 3 dx in 2d, sqrt(5) dx in 3d)
    const double reach = 0.999 * (dim == 2 ? 3.0 : std::sqrt(5.0)) * lat.dx;
    expect_blocks_equal_rows(lat, lb, kernel, reach, cells2, flagged2);
    EXPECT_GT(flagged2, flagged) << "cells " << cells << " dim " << dim;
  }
}

// A periodic x direction (families through the boundary): rows at both
// ends have the interior's pattern, and the partners across the boundary
// are the same atoms as cells on the other side of the grid: the build
// must not put one atom in two cells. Here the lattice is 1 rank's whole
// box, so those rows stay with the rows; the others are in blocks.
TEST(BondBlocks, PeriodicImagesOnOneRankStayWithTheRows)
{
  Lattice lat(2, 32, 12, 1, 3.015, 1.0e-3, true, 5);
  LatticeBlocks lb;
  build_lattice_blocks(lat.view(), lb);
  long cells = 0, flagged = 0;
  expect_blocks_equal_rows(lat, lb, bond_block_kernel(2), 1.0, cells, flagged);
  EXPECT_GT(cells, 0);
  for (int i = 0; i < lat.n; i++) {
    const int a = i % lat.nx;
    if (a < 3 || a >= lat.nx - 3) EXPECT_EQ(lb.in_block[i], 0) << "atom " << i;
  }
}

// Particles off the lattice (one moved in its reference position by a
// third of the spacing): it and the rows that reach it stay with the rows
TEST(BondBlocks, ParticlesOffTheLatticeStayWithTheRows)
{
  Lattice lat(2, 24, 16, 1, 3.015, 1.0e-3, false, 3);
  const int odd = 8 * 24 + 12;
  lat.x0[3 * odd] += lat.dx / 3.0;
  LatticeBlocks lb;
  build_lattice_blocks(lat.view(), lb);
  EXPECT_EQ(lb.in_block[odd], 0);
  for (int i = 0; i < lat.n; i++)
    for (int k = 0; k < lat.npartner[i]; k++)
      if (lat.link[i][k] == odd) EXPECT_EQ(lb.in_block[i], 0) << "atom " << i;
  long cells = 0, flagged = 0;
  expect_blocks_equal_rows(lat, lb, bond_block_kernel(2), 1.0, cells, flagged);
  EXPECT_GT(cells, lat.n / 3);
}

// Particles with broken bonds (the partner still on the rank) stay in their
// blocks, the broken entries masked: the same bits as the rows, which skip
// them; the damaged blocks carry masks, the others none
TEST(BondBlocks, DamagedParticlesStayInBlocks)
{
  for (int dim : {2, 3}) {
    Lattice lat = dim == 2 ? Lattice(2, 30, 20, 1, 3.015, 1.0e-3, false, 21)
                           : Lattice(3, 16, 10, 9, 2.25, 1.0e-3, false, 22);
    lat.find_broken = true;
    // a crack: every bond crossing the plane y = (ny/2 - 1/2) spacings, x < 10
    const int yc = lat.ny / 2 - 1;
    long cut = 0;
    for (int i = 0; i < lat.n; i++) {
      const int a = i % lat.nx, b = (i / lat.nx) % lat.ny;
      if (b > yc || a >= 10) continue;
      for (int k = 0; k < lat.npartner[i]; k++) {
        const int j = lat.link[i][k];
        if (j >= 0 && (j / lat.nx) % lat.ny > yc) {
          lat.break_bond(i, k);
          cut++;
        }
      }
    }
    ASSERT_GT(cut, 20);
    LatticeBlocks lb;
    build_lattice_blocks(lat.view(), lb);
    long damaged_in = 0, masked = 0;
    for (int i = 0; i < lat.n; i++)
      if (lat.nbroken[i] && lb.in_block[i]) damaged_in++;
    for (const auto &b : lb.blocks)
      if (b.live) masked++;
    EXPECT_GT(damaged_in, 10) << dim << "d";
    EXPECT_GT(masked, 0);
    EXPECT_LT(masked, static_cast<long>(lb.blocks.size()));
    for (const char *isa : {"avx512f", "avx2", "default"}) {
      BondBlockKernel kernel = bond_block_kernel(dim, isa);
      if (!kernel) continue;
      SCOPED_TRACE(std::string(isa) + " " + std::to_string(dim) + "d");
      long cells = 0, flagged = 0;
      expect_blocks_equal_rows(lat, lb, kernel, 1.0, cells, flagged);
      EXPECT_EQ(cells, lb.rows_in_blocks);
    }
  }
}

// The edge columns (each x column of its own family shape: no run along x)
// in a second grid whose blocks run along y; together with the first grid
// every particle but the corners' is in a block, and both give the rows'
// bits
TEST(BondBlocks, EdgeColumnsInBlocksAlongY)
{
  Lattice lat(2, 30, 40, 1, 3.015, 1.0e-3, false, 31);
  LatticeBlocks bx, by;
  build_lattice_blocks(lat.view(), bx);
  LatticeRowsView v = lat.view();
  v.skip = bx.in_block.data();
  v.fast_axis = 1;
  build_lattice_blocks(v, by);
  long both = 0, edge_in_x = 0, edge_in_y = 0;
  for (int i = 0; i < lat.n; i++) {
    const int a = i % lat.nx, b = i / lat.nx;
    const bool edge = (a < 3 || a >= lat.nx - 3);
    const bool corner = edge && (b < 3 || b >= lat.ny - 3);
    if (bx.in_block[i] && by.in_block[i]) both++;
    if (edge && bx.in_block[i]) edge_in_x++;
    if (edge && !corner && by.in_block[i]) edge_in_y++;
    if (!corner) EXPECT_TRUE(bx.in_block[i] || by.in_block[i]) << "atom " << i;
  }
  EXPECT_EQ(both, 0);
  EXPECT_EQ(edge_in_x, 0);
  EXPECT_EQ(edge_in_y, 6L * (lat.ny - 6));
  long cells = 0, flagged = 0;
  expect_blocks_equal_rows(lat, bx, bond_block_kernel(2), 1.0, cells, flagged);
  expect_blocks_equal_rows(lat, by, bond_block_kernel(2), 1.0, cells, flagged);
  EXPECT_EQ(cells, bx.rows_in_blocks + by.rows_in_blocks);
}

// The blocks' constants are columns of one shared table: on a lattice few
// columns are distinct (the slab of bench/in.slab: 264 of 116 800), each
// block entry's column holds its cells' lengths and stiffnesses bit for bit
// (0 for unused cells, padding and broken entries); with a stiffness of
// its own per bond (a random modulus) nearly every column is distinct and
// the blocks still give the rows' bits
TEST(BondBlocks, BlocksShareTheirColumns)
{
  for (bool random_k : {false, true}) {
    SCOPED_TRACE(random_k ? "random K" : "one K per length");
    Lattice lat(3, 24, 12, 10, 2.25, 1.0e-3, false, 41);
    if (random_k) {
      std::mt19937 gen(7);
      std::uniform_real_distribution<double> u(0.5, 1.5);
      for (auto &row : lat.kb)
        for (double &k : row) k *= u(gen);
      lat.refresh();
    }
    LatticeBlocks lb;
    build_lattice_blocks(lat.view(), lb);
    ASSERT_FALSE(lb.blocks.empty());
    const std::size_t distinct = lb.cols.size() / BLOCK_COLUMN, used = lb.col.size();
    if (random_k)
      EXPECT_GT(distinct, used * 9 / 10);
    else
      EXPECT_LT(distinct * 50, used) << distinct << " distinct of " << used;
    for (std::size_t b = 0; b < lb.blocks.size(); b++) {
      const BondBlock &blk = lb.blocks[b];
      ASSERT_EQ(blk.cols, lb.cols.data());
      for (int k = 0; k < blk.npad; k++) {
        ASSERT_LT(blk.col[k], distinct);
        const double *c = blk.cols + static_cast<std::size_t>(BLOCK_COLUMN) * blk.col[k];
        for (int l = 0; l < BLOCK_CELLS; l++) {
          const int i = lb.cell_atom[b * BLOCK_CELLS + l];
          const bool on = i >= 0 && k < lat.npartner[i] && lat.link[i][k] >= 0;
          const double xi = on ? lat.r0[i][k] : 0.0, kb = on ? lat.kb[i][k] : 0.0;
          ASSERT_EQ(0, std::memcmp(c + l, &xi, sizeof(double))) << "block " << b << " entry " << k;
          ASSERT_EQ(0, std::memcmp(c + BLOCK_CELLS + l, &kb, sizeof(double)));
        }
      }
    }
    long cells = 0, flagged = 0;
    expect_blocks_equal_rows(lat, lb, bond_block_kernel(3), 1.0, cells, flagged);
    EXPECT_EQ(cells, lb.rows_in_blocks);
  }
}

// A column table that would pass the build's budget leaves no block (the
// rows compute every particle) and says so; the budget the table needs
// exactly is enough
TEST(BondBlocks, ColumnBudgetLeavesNoBlock)
{
  Lattice lat(2, 30, 20, 1, 3.015, 1.0e-3, false, 42);
  LatticeBlocks full;
  build_lattice_blocks(lat.view(), full);
  ASSERT_FALSE(full.blocks.empty());
  EXPECT_FALSE(full.over_budget);
  const double need = static_cast<double>(full.cols.size() * sizeof(double));
  LatticeRowsView v = lat.view();
  v.column_budget = need;
  LatticeBlocks fits;
  build_lattice_blocks(v, fits);
  EXPECT_FALSE(fits.over_budget);
  EXPECT_EQ(fits.rows_in_blocks, full.rows_in_blocks);
  EXPECT_EQ(fits.cols, full.cols);
  v.column_budget = need - sizeof(double);
  LatticeBlocks over;
  build_lattice_blocks(v, over);
  EXPECT_TRUE(over.over_budget);
  EXPECT_TRUE(over.blocks.empty());
  EXPECT_EQ(over.rows_in_blocks, 0);
  ASSERT_EQ(over.in_block.size(), static_cast<std::size_t>(lat.n));
  for (char c : over.in_block) EXPECT_EQ(c, 0);
}

// Blocks kept across a refresh of the lists only while every block cell
// reads what a build would give it: the unchanged rows pass; a stiffness,
// a length, a breaking stretch, a broken bond or a partner of a block cell
// changed each fail; a row left to the rows may change freely
namespace {
// (the plate of the keep checks: its broken entries' partners found, its
// blocks built)
void build_for_keep_checks(Lattice &lat, LatticeBlocks &lb)
{
  lat.find_broken = true;
  build_lattice_blocks(lat.view(), lb);
  ASSERT_FALSE(lb.blocks.empty());
}
}    // namespace

TEST(BondBlocks, StillValidUntilSomethingTheyReadChanges)
{
  Lattice lat(2, 30, 20, 1, 3.015, 1.0e-3, false, 43);
  LatticeBlocks lb;
  build_for_keep_checks(lat, lb);
  EXPECT_TRUE(lattice_blocks_still_valid(lat.view(), lb));
  int in = -1, out = -1;
  for (int i = 0; i < lat.n; i++) {
    if (lb.in_block[i] && in < 0 && i > lat.n / 2) in = i;
    if (!lb.in_block[i] && out < 0) out = i;
  }
  ASSERT_GE(in, 0);
  ASSERT_GE(out, 0);
  const int k = 3;
  {
    Lattice l2 = lat;
    l2.kb[in][k] *= 1.0 + 1e-15;
    l2.refresh();
    EXPECT_FALSE(lattice_blocks_still_valid(l2.view(), lb)) << "stiffness";
  }
  {
    Lattice l2 = lat;
    l2.r0[in][k] = std::nextafter(l2.r0[in][k], 1.0);
    l2.refresh();
    EXPECT_FALSE(lattice_blocks_still_valid(l2.view(), lb)) << "length";
  }
  {
    Lattice l2 = lat;
    l2.smin[in] *= 0.5;
    l2.refresh();
    EXPECT_FALSE(lattice_blocks_still_valid(l2.view(), lb)) << "breaking stretch";
  }
  {
    Lattice l2 = lat;
    l2.break_bond(in, k);
    l2.refresh();
    EXPECT_FALSE(lattice_blocks_still_valid(l2.view(), lb)) << "broken bond";
  }
  {
    Lattice l2 = lat;
    std::swap(l2.link[in][k], l2.link[in][k + 1]);
    l2.refresh();
    EXPECT_FALSE(lattice_blocks_still_valid(l2.view(), lb)) << "partners";
  }
  {
    Lattice l2 = lat;
    l2.kb[out][0] *= 2.0;
    l2.smin[out] *= 0.5;
    l2.refresh();
    EXPECT_TRUE(lattice_blocks_still_valid(l2.view(), lb)) << "a row outside the blocks";
  }
}

// The check that keeps the blocks while bonds break: a block cell whose
// particle broke a bond since the build is set apart (counted with its
// entries, left to the rows), not a reason to build again; anything else a
// kept cell reads that changed still is; on 2 threads the same answers
TEST(BondBlocks, CheckSetsApartTheCellsThatBrokeABond)
{
  Lattice lat(2, 30, 20, 1, 3.015, 1.0e-3, false, 43);
  LatticeBlocks lb;
  build_for_keep_checks(lat, lb);
  std::vector<int> in;
  for (int i = 0; i < lat.n && in.size() < 2; i++)
    if (lb.in_block[i] && i > lat.n / 3 && (in.empty() || i > in[0] + 40)) in.push_back(i);
  ASSERT_EQ(in.size(), 2u);
  for (int nthreads : {1, 2}) {
    const LatticeBlocksCheck same = check_lattice_blocks(lat.view(), lb, nthreads);
    EXPECT_TRUE(same.valid);
    EXPECT_EQ(same.cells_changed, 0);
    EXPECT_EQ(same.entries_changed, 0);
    Lattice l2 = lat;
    l2.break_bond(in[0], 3);
    l2.break_bond(in[0], 5);
    l2.break_bond(in[1], 2);
    l2.refresh();
    // (a bond has two ends: the partners' cells broke it too)
    const LatticeBlocksCheck broke = check_lattice_blocks(l2.view(), lb, nthreads);
    EXPECT_TRUE(broke.valid) << nthreads;
    long cells = 0, entries = 0;
    for (int i = 0; i < lat.n; i++)
      if (lb.in_block[i] && l2.nbroken[i] != lat.nbroken[i]) {
        cells++;
        entries += lat.npartner[i];
      }
    EXPECT_GE(cells, 2);
    EXPECT_EQ(broke.cells_changed, cells) << nthreads;
    EXPECT_EQ(broke.entries_changed, entries) << nthreads;
    EXPECT_FALSE(lattice_blocks_still_valid(l2.view(), lb));
    // (and a stiffness of a cell that broke nothing: built again)
    int other = -1;
    for (int i = lat.n / 2; i < lat.n && other < 0; i++)
      if (lb.in_block[i] && l2.nbroken[i] == lat.nbroken[i]) other = i;
    ASSERT_GE(other, 0);
    l2.kb[other][1] *= 1.0 + 1e-15;
    l2.refresh();
    EXPECT_FALSE(check_lattice_blocks(l2.view(), lb, nthreads).valid) << nthreads;
  }
}

// The offsets come from the atoms' own cells (integers) where every
// periodic reference box is a whole number of cells, z of a 2d body
// included; otherwise from each entry's reference vector: the same blocks
// and the rows' bits either way
TEST(BondBlocks, OffsetsFromCellsOrFromVectors)
{
  for (bool px : {false, true}) {
    Lattice lat(2, 30, 20, 1, 3.015, 1.0e-3, px, 44);
    LatticeBlocks by_cell, by_vector;
    build_lattice_blocks(lat.view(), by_cell);
    EXPECT_TRUE(by_cell.offsets_by_cell);
    LatticeRowsView v = lat.view();
    // (a periodic y box of 20.5 spacings: not whole, so the vectors)
    v.periodic[1] = 1;
    v.prd[1] = 20.5 * lat.dx;
    build_lattice_blocks(v, by_vector);
    EXPECT_FALSE(by_vector.offsets_by_cell);
    EXPECT_EQ(by_cell.rows_in_blocks, by_vector.rows_in_blocks);
    EXPECT_EQ(by_cell.in_block, by_vector.in_block);
    EXPECT_EQ(by_cell.offsets, by_vector.offsets);
    long cells = 0, flagged = 0;
    expect_blocks_equal_rows(lat, by_cell, bond_block_kernel(2), 1.0, cells, flagged);
    EXPECT_EQ(cells, by_cell.rows_in_blocks);
  }
}

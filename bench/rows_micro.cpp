// The bond rows alone (src/PERI_SHALE/peri_shale_bond_rows.cpp, no LAMMPS):
// a square (2d) or cubic (3d) lattice, horizon M spacings (families of
// every site within it, in the order of the reference vectors), stretched by 1e-4
// (no bond breaks), every row through bond_rows_force_* four rows a call,
// as the pair style's kernel calls them; then the same particles through
// the bond blocks (peri_shale_lattice_blocks.h: eight at a time from a grid
// copy of the positions, the copy included in the time), checked bitwise
// against the rows. Prints ns per entry: the median and the minimum of the
// repetitions (one repetition = every row once).
// usage: rows_micro DIM NX NY [NZ=1] [REPS=40] [M=4]
#include "peri_shale_bond_rows.h"
// (an older version's sources, bench/rows.sh SRC, may have no blocks)
#if __has_include("peri_shale_lattice_blocks.h")
#include "peri_shale_bond_blocks.h"
#include "peri_shale_lattice_blocks.h"
#define PERI_SHALE_HAVE_BLOCKS 1
#endif
// (and the lengths and stiffnesses may be per entry only, read from rows)
#if __has_include("peri_shale_entry_constants.h")
#include "peri_shale_bond_store.h"
#include "peri_shale_entry_constants.h"
#define PERI_SHALE_HAVE_ENTRY_CONSTANTS 1
#endif

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace PeriShale;

int main(int argc, char **argv)
{
  const int dim = argc > 1 ? std::atoi(argv[1]) : 2;
  const int nx = argc > 2 ? std::atoi(argv[2]) : 150;
  const int ny = argc > 3 ? std::atoi(argv[3]) : 300;
  const int nz = (dim == 3 && argc > 4) ? std::atoi(argv[4]) : 1;
  const int reps = argc > 5 ? std::atoi(argv[5]) : 40;
  const double m = argc > 6 ? std::atof(argv[6]) : 4.0;
  const int mi = static_cast<int>(m);
  const double stretch = 1.0e-4;
  const int n = nx * ny * nz;
  auto id = [&](int a, int b, int c) {
    return (a * ny + b) * nz + c;
  };

  std::vector<double> x(3 * n), x0(3 * n);
  for (int a = 0; a < nx; a++)
    for (int b = 0; b < ny; b++)
      for (int c = 0; c < nz; c++) {
        const int i = id(a, b, c);
        x0[3 * i] = a;
        x0[3 * i + 1] = b;
        x0[3 * i + 2] = (dim == 3) ? c : 0.0;
        for (int d = 0; d < 3; d++) x[3 * i + d] = x0[3 * i + d] * (1.0 + stretch);
      }
  // families in the order of the reference vectors (as the package keeps them)
  std::vector<std::vector<int>> fam(n);
  int stride = 0;
  long entries = 0;
  const int mz = (dim == 3) ? mi : 0;
  for (int a = 0; a < nx; a++)
    for (int b = 0; b < ny; b++)
      for (int c = 0; c < nz; c++) {
        auto &f = fam[id(a, b, c)];
        for (int p = -mi; p <= mi; p++)
          for (int q = -mi; q <= mi; q++)
            for (int s = -mz; s <= mz; s++) {
              if ((p == 0 && q == 0 && s == 0) || p * p + q * q + s * s > m * m) continue;
              const int aa = a + p, bb = b + q, cc = c + s;
              if (aa < 0 || bb < 0 || cc < 0 || aa >= nx || bb >= ny || cc >= nz) continue;
              f.push_back(id(aa, bb, cc));
            }
        stride = std::max<int>(stride, f.size());
        entries += f.size();
      }
  std::vector<int> jl(static_cast<std::size_t>(n) * stride, -1);
  std::vector<double> xi(jl.size(), 1.0), kb(jl.size(), 0.0);
  for (int i = 0; i < n; i++)
    for (std::size_t k = 0; k < fam[i].size(); k++) {
      const int j = fam[i][k];
      const std::size_t e = static_cast<std::size_t>(i) * stride + k;
      double d[3];
      for (int c = 0; c < 3; c++) d[c] = x0[3 * j + c] - x0[3 * i + c];
      jl[e] = j;
      xi[e] = bond_vector_length(d);
      kb[e] = (1.0 - xi[e] / (m + 0.5)) / xi[e];
    }

  std::vector<double> scratch(bond_rows_scratch(stride)), f(3 * n);
  std::vector<double> t(reps);
  long nexact = 0;
  for (int rep = 0; rep < reps; rep++) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i0 = 0; i0 < n; i0 += BOND_ROWS_PER_CALL) {
      BondRow rows[BOND_ROWS_PER_CALL];
      int exact[BOND_ROWS_PER_CALL];
      double out[3 * BOND_ROWS_PER_CALL];
      const int nb = std::min(BOND_ROWS_PER_CALL, n - i0);
      for (int b = 0; b < nb; b++) {
        const int i = i0 + b;
        const std::size_t e = static_cast<std::size_t>(i) * stride;
        rows[b] = {
            static_cast<int>(fam[i].size()), &jl[e], &xi[e], &kb[e], x.data(), i, 0.01, 1.0e9};
      }
      nexact += (dim == 2) ? bond_rows_force_2d(rows, nb, stride, out, scratch.data(), exact)
                           : bond_rows_force_3d(rows, nb, stride, out, scratch.data(), exact);
      for (int b = 0; b < nb; b++)
        for (int c = 0; c < 3; c++) f[3 * (i0 + b) + c] = out[3 * b + c];
    }
    t[rep] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  double sum = 0.0;
  for (int i = 0; i < 3 * n; i++) sum += f[i] * (i % 7);
  std::vector<double> s = t;
  std::sort(s.begin(), s.end());
  std::printf("rows %s, %dd, %d particles, %.1f entries per row: ns per entry median %.3f min "
              "%.3f (rows left to the exact loop %ld; checksum %.17g)\n",
              bond_row_isa(), dim, n, entries / static_cast<double>(n), s[reps / 2] * 1e9 / entries,
              s[0] * 1e9 / entries, nexact, sum);

#ifndef PERI_SHALE_HAVE_BLOCKS
  return 0;
}
#else
  // the blocks: along x, then along y for the rows x leaves out
  std::vector<int> npartner(n), nbroken(n, 0);
  std::vector<int *> plink(n);
  std::vector<double *> pr0(n), pkb(n);
  std::vector<double> smin(n, 0.01);
  for (int i = 0; i < n; i++) {
    const std::size_t e = static_cast<std::size_t>(i) * stride;
    npartner[i] = static_cast<int>(fam[i].size());
    plink[i] = &jl[e];
    pr0[i] = &xi[e];
    pkb[i] = &kb[e];
  }
  LatticeRowsView v;
  v.nlocal = v.nall = n;
  v.x0 = x0.data();
  v.npartner = npartner.data();
  v.link = plink.data();
#ifdef PERI_SHALE_HAVE_ENTRY_CONSTANTS
  // (the blocks read them as the bond fix holds them: shared pairs)
  BondStore store;
  const int fxi = store.add_entry_double("xi", BondStore::WIDENS | BondStore::OPTIONAL);
  const int fk = store.add_entry_double("k", BondStore::OPTIONAL);
  const int fc = store.add_entry_int("c", BondStore::WIDENS | BondStore::OPTIONAL);
  EntryConstants cst(store, fxi, fk, fc);
  store.rewidth(stride, n, 0);
  cst.reset(EntryConstants::FULL);
  for (int i = 0; i < n; i++)
    for (int k = 0; k < npartner[i]; k++) {
      cst.full_xi()[i][k] = pr0[i][k];
      cst.full_k()[i][k] = pkb[i][k];
    }
  cst.arrange(EntryConstants::SHARED, n, npartner.data());
  v.constants = &cst;
#else
  v.r0 = pr0.data();
  v.kbond = pkb.data();
#endif
  v.nbroken = nbroken.data();
  v.smin = smin.data();
  LatticeBlocks lb[2];
  // (the build, timed: both grids, 5 times, after one to warm the caches)
  std::vector<double> tb;
  for (int rep = 0; rep < 6; rep++) {
    const auto t0 = std::chrono::steady_clock::now();
    v.skip = nullptr;
    v.fast_axis = 0;
    build_lattice_blocks(v, lb[0]);
    v.skip = lb[0].in_block.data();
    v.fast_axis = 1;
    build_lattice_blocks(v, lb[1]);
    if (rep)
      tb.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(tb.begin(), tb.end());
  // (and the check that keeps them across a refresh that changed nothing;
  // older sources have none)
  std::vector<double> tv(5, 0.0);
  bool still = true;
#ifdef PERI_SHALE_HAVE_BLOCKS_STILL_VALID
  for (int rep = 0; rep < 5; rep++) {
    const auto t0 = std::chrono::steady_clock::now();
    v.skip = nullptr;
    still = still && lattice_blocks_still_valid(v, lb[0]) && lattice_blocks_still_valid(v, lb[1]);
    tv[rep] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  std::sort(tv.begin(), tv.end());
#endif
  const BondBlockKernel kernel = bond_block_kernel(dim);
  std::vector<double> fb(3 * n, 0.0);
  long in_blocks = 0, block_entries = 0;
  for (const auto &g : lb) {
    in_blocks += g.rows_in_blocks;
    block_entries += g.entries_in_blocks;
  }
  for (int rep = 0; rep < reps; rep++) {
    const auto t0 = std::chrono::steady_clock::now();
    for (auto &g : lb) {
      for (const auto &c : g.copy)
        for (int d = 0; d < 3; d++) g.grid[d][c.second] = x[3 * c.first + d];
      const double *grid[3] = {g.grid[0].data(), g.grid[1].data(), g.grid[2].data()};
      double out[3 * BLOCK_CELLS];
      for (std::size_t b = 0; b < g.blocks.size(); b++) {
        nexact += kernel(g.blocks[b], grid, 1.0e9, out, nullptr) != 0;
        for (int l = 0; l < BLOCK_CELLS; l++) {
          const int i = g.cell_atom[b * BLOCK_CELLS + l];
          if (i < 0) continue;
          for (int c = 0; c < 3; c++) fb[3 * i + c] = out[c * BLOCK_CELLS + l];
        }
      }
    }
    t[rep] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  long differ = 0;
  for (const auto &g : lb)
    for (int i : g.cell_atom)
      if (i >= 0)
        for (int c = 0; c < dim; c++) differ += (fb[3 * i + c] != f[3 * i + c]);
  s = t;
  std::sort(s.begin(), s.end());
  std::printf("blocks %s, %dd: %ld of %d particles: ns per entry median %.3f min %.3f (force "
              "components differing from the rows': %ld)\n",
              bond_block_isa(), dim, in_blocks, n, s[reps / 2] * 1e9 / block_entries,
              s[0] * 1e9 / block_entries, differ);
  std::printf("blocks build, %dd: %.2f ms (median of 5), %.1f ns per entry of the rows; the check "
              "that keeps them %.2f ms (%s)\n",
              dim, tb[2] * 1e3, tb[2] * 1e9 / entries, tv[2] * 1e3,
#ifdef PERI_SHALE_HAVE_BLOCKS_STILL_VALID
              still ? "kept" : "NOT KEPT"
#else
              "not in these sources"
#endif
  );
  return differ ? 1 : 0;
}
#endif

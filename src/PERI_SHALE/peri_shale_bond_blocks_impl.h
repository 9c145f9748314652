/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The bond blocks' kernel, as a template over the vector width (doubles per
   vector register), included by one translation unit per instruction set.
   Everything here has internal linkage and no standard header is included,
   so no function compiled for a wider instruction set can stand in for
   another unit's copy at link time.

   The arithmetic of peri_shale_bond_rows.cpp, lane by lane: dx = x_j - x_i,
   r2 = dx dx + dy dy [+ dz dz], r = sqrt(r2), q = K (r - xi) / r (0 when r
   = 0), the terms q dx ..., the sum of entry k into lane sum k mod 8 and
   the lane sums added in the rows' tree. Compiled like the rows
   (-ffp-contract=off -fno-math-errno -fno-trapping-math).
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_BOND_BLOCKS_IMPL_H
#define LMP_PERI_SHALE_BOND_BLOCKS_IMPL_H

#include "peri_shale_bond_blocks.h"

namespace PeriShale {
namespace {

  template <int VW> struct Vec {
    typedef double d __attribute__((vector_size(VW * sizeof(double))));
    typedef long long m __attribute__((vector_size(VW * sizeof(double))));
  };

  template <int VW> __attribute__((always_inline)) inline typename Vec<VW>::d load(const double *p)
  {
    typename Vec<VW>::d v;
    __builtin_memcpy(&v, p, sizeof(v));
    return v;
  }

  template <int VW>
  __attribute__((always_inline)) inline void store(double *p, typename Vec<VW>::d v)
  {
    __builtin_memcpy(p, &v, sizeof(v));
  }

  template <int VW>
  __attribute__((always_inline)) inline typename Vec<VW>::d vsqrt(typename Vec<VW>::d a)
  {
    typename Vec<VW>::d r;
    for (int l = 0; l < VW; l++) r[l] = __builtin_sqrt(a[l]);
    return r;
  }

  // MASK: the block has broken entries (b.live): the rows' `live` flag,
  // lane by lane. TALLY: also each cell's share of the global energy and
  // virial, as the rows' tally computes them (peri_shale_bond_rows.h), from
  // the grid of areas g[3], into tally[c * 8 + cell] (c: energy, xx, yy,
  // zz, xy, xz, yz), summed in one accumulator per component (to round-off
  // the rows' sums; the forces are untouched). UNIFORM: every particle of
  // the grid has the same area (g[4] set), so 1 + a_i / a_j is 2 and the
  // energy term needs no division (the same bits: a power of 2)
  template <int DIM, int VW, bool MASK, bool TALLY, bool UNIFORM = false>
  unsigned block_force(const BondBlock &b, const double *const *g, double reach, double *f,
                       double *tally)
  {
    typedef typename Vec<VW>::d vd;
    typedef typename Vec<VW>::m vm;
    constexpr int L = 8;    // the rows' lanes (BOND_LANES)
    static_assert(BLOCK_CELLS % VW == 0, "block cells: a multiple of the vector width");
    const double *gx = g[0], *gy = g[1], *gz = g[2];
    const vd zero = {}, one = zero + 1.0, vreach = zero + reach;
    unsigned suspect = 0;
    for (int h = 0; h < BLOCK_CELLS; h += VW) {
      const long ci = b.c0 + h;
      const vd xi0 = load<VW>(gx + ci), xi1 = load<VW>(gy + ci);
      const vd xi2 = (DIM == 3) ? load<VW>(gz + ci) : zero;
      const vd sm = load<VW>(b.smin + h);
      vd a0[L], a1[L], a2[L];
      for (int l = 0; l < L; l++) {
        a0[l] = zero;
        a1[l] = zero;
        a2[l] = zero;
      }
      vd te = zero, txx = zero, tyy = zero, tzz = zero, txy = zero, txz = zero, tyz = zero;
      const vd ai = TALLY ? load<VW>(g[3] + ci) : zero;
      vm sus = {};
      vm lane = {};
      for (int l = 0; l < VW; l++) lane[l] = h + l;
      for (int k0 = 0; k0 < b.npad; k0 += L) {
#pragma GCC unroll 8
        for (int l = 0; l < L; l++) {
          const int k = k0 + l;
          const long cj = ci + b.off[k];
          const vd dx = load<VW>(gx + cj) - xi0;
          const vd dy = load<VW>(gy + cj) - xi1;
          vd r2 = dx * dx + dy * dy;
          vd dz = zero;
          if (DIM == 3) {
            dz = load<VW>(gz + cj) - xi2;
            r2 = r2 + dz * dz;
          }
          const vd r = vsqrt<VW>(r2);
          const double *cc = b.cols + static_cast<long>(BLOCK_COLUMN) * b.col[k];
          const vd len = load<VW>(cc + h);
          const vd kb = load<VW>(cc + L + h);
          vm use = r > zero;
          if (MASK) {
            const vm live = ((lane * 0 + static_cast<long long>(b.live[k])) >> lane) & 1;
            const vm on = live != 0;
            sus |= on & ((r > len + sm * len) | (r > vreach));
            use &= on;
          } else {
            sus |= (r > len + sm * len) | (r > vreach);
          }
          const vd q = kb * (r - len) / (use ? r : one);
          const vd fk = use ? q : zero;
          const vd fx = fk * dx, fy = fk * dy, fz = fk * dz;
          a0[l] += fx;
          a1[l] += fy;
          if (DIM == 3) a2[l] += fz;
          if (TALLY) {
            // (computed for every entry, then selected: a padding or broken
            // entry's length may be anything, NaN after a restart)
            const vd ext = r - len;
            const vd eterm = UNIFORM
                ? (zero + 0.125) * kb * ext * ext * (zero + 2.0)
                : (zero + 0.125) * kb * ext * ext * (one + ai / load<VW>(g[3] + cj));
            te += use ? eterm : zero;
            // (the virial from the force's own products, times -a_i / 2
            // once per cell below: the rows' terms to round-off)
            txx += fx * dx;
            tyy += fy * dy;
            txy += fx * dy;
            if (DIM == 3) {
              tzz += fz * dz;
              txz += fx * dz;
              tyz += fy * dz;
            }
          }
        }
      }
      if (TALLY) {
        const vd vs = (zero - 0.5) * ai;
        store<VW>(tally + h, te);
        store<VW>(tally + L + h, vs * txx);
        store<VW>(tally + 2 * L + h, vs * tyy);
        store<VW>(tally + 3 * L + h, vs * tzz);
        store<VW>(tally + 4 * L + h, vs * txy);
        store<VW>(tally + 5 * L + h, vs * txz);
        store<VW>(tally + 6 * L + h, vs * tyz);
      }
      store<VW>(f + h, ((a0[0] + a0[1]) + (a0[2] + a0[3])) + ((a0[4] + a0[5]) + (a0[6] + a0[7])));
      store<VW>(f + L + h,
                ((a1[0] + a1[1]) + (a1[2] + a1[3])) + ((a1[4] + a1[5]) + (a1[6] + a1[7])));
      if (DIM == 3)
        store<VW>(f + 2 * L + h,
                  ((a2[0] + a2[1]) + (a2[2] + a2[3])) + ((a2[4] + a2[5]) + (a2[6] + a2[7])));
      else
        store<VW>(f + 2 * L + h, zero);
      for (int l = 0; l < VW; l++)
        if (sus[l]) suspect |= 1u << (h + l);
    }
    return suspect;
  }

  template <int DIM, int VW>
  unsigned block_force_any(const BondBlock &b, const double *const *g, double reach, double *f,
                           double *tally)
  {
    if (tally && g[4])
      return b.live ? block_force<DIM, VW, true, true, true>(b, g, reach, f, tally)
                    : block_force<DIM, VW, false, true, true>(b, g, reach, f, tally);
    if (tally)
      return b.live ? block_force<DIM, VW, true, true>(b, g, reach, f, tally)
                    : block_force<DIM, VW, false, true>(b, g, reach, f, tally);
    return b.live ? block_force<DIM, VW, true, false>(b, g, reach, f, nullptr)
                  : block_force<DIM, VW, false, false>(b, g, reach, f, nullptr);
  }

}    // namespace
}    // namespace PeriShale

// defines bond_block_force_2d_<SUFFIX> and _3d_<SUFFIX> with vector width VW
#define PERI_SHALE_BLOCK_VARIANTS(SUFFIX, VW)                                         \
  namespace PeriShale {                                                               \
    unsigned bond_block_force_2d_##SUFFIX(const BondBlock &b, const double *const *g, \
                                          double reach, double *f, double *tally)     \
    {                                                                                 \
      return block_force_any<2, VW>(b, g, reach, f, tally);                           \
    }                                                                                 \
    unsigned bond_block_force_3d_##SUFFIX(const BondBlock &b, const double *const *g, \
                                          double reach, double *f, double *tally)     \
    {                                                                                 \
      return block_force_any<3, VW>(b, g, reach, f, tally);                           \
    }                                                                                 \
  }

#endif

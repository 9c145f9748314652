/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   The state-based model's row sums (see peri_shale_state_rows.h).

   Compiled with the bond rows' flags (-ffp-contract=off, -fno-math-errno,
   -fno-trapping-math; CMakeLists.txt) and cloned for AVX-512 and AVX2 as
   they are; every clone computes the same bits.
------------------------------------------------------------------------- */

#include "peri_shale_state_rows.h"

#include "peri_shale_bond_rows.h"

#include <cmath>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__)
#define PERI_SHALE_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define PERI_SHALE_CLONES
#endif

namespace PeriShale {

namespace {
  constexpr int L = BOND_LANES;

  // the sum of n terms (n a multiple of the lanes): entry k in lane k mod L,
  // the lanes in the rows' fixed tree
  inline double lanes_sum(const double *t, int n)
  {
    double a[L] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    for (int k = 0; k < n; k += L)
      for (int l = 0; l < L; l++) a[l] += t[k + l];
    return bond_lane_sum(a);
  }
}    // namespace

int state_row_scratch(int n)
{
  return 3 * bond_lanes_padded(n) + L;
}

// (the loops' arrays as restrict parameters: GCC gathers only there)
namespace {
#if defined(__GNUC__)
#define PERI_SHALE_INLINE inline __attribute__((always_inline))
#else
#define PERI_SHALE_INLINE inline
#endif

  PERI_SHALE_INLINE void lengths(int n, int i, bool three, const int *__restrict jl,
                                 const double *__restrict x, double *__restrict len)
  {
    const double x0 = x[3 * i], x1 = x[3 * i + 1], x2 = x[3 * i + 2];
    for (int k = 0; k < n; k++) {
      const int j = jl[k];
      const int js = j & ~(j >> 31);    // (a broken entry reads atom 0, its length unused)
      const double dx = x[3 * js] - x0;
      const double dy = x[3 * js + 1] - x1;
      const double dz = three ? x[3 * js + 2] - x2 : 0.0;
      len[k] = std::sqrt(dx * dx + dy * dy + dz * dz);
    }
  }

  PERI_SHALE_INLINE void sum_terms(int n, const int *__restrict jl, const double *__restrict xi,
                                   const double *__restrict wa, const double *__restrict len,
                                   double *__restrict tp, double *__restrict tq,
                                   double *__restrict tr)
  {
    // (selects, not products with 0: a broken entry's reference length and
    // factor may be anything, even NaN after a restart, which does not
    // store them)
    for (int k = 0; k < n; k++) {
      const bool live = jl[k] >= 0;
      const double w = wa[k];
      const double e = len[k] - xi[k];
      const double p = w * e * e, q = w * xi[k] * e, r = w * xi[k] * xi[k];
      tp[k] = live ? p : 0.0;
      tq[k] = live ? q : 0.0;
      tr[k] = live ? r : 0.0;
    }
  }

  template <int DIM>
  PERI_SHALE_INLINE void
  force_terms(int n, int i, const int *__restrict jl, const double *__restrict xi,
              const double *__restrict wa, const double *__restrict x, const double *__restrict c,
              double *__restrict t0, double *__restrict t1, double *__restrict t2)
  {
    const double x0 = x[3 * i], x1 = x[3 * i + 1], x2 = x[3 * i + 2];
    const double ai = c[3 * i], bi = c[3 * i + 1];
    for (int k = 0; k < n; k++) {
      const int j = jl[k];
      const int js = j & ~(j >> 31);
      const double dx = x[3 * js] - x0;
      const double dy = x[3 * js + 1] - x1;
      double r2 = dx * dx + dy * dy;
      double dz = 0.0;
      if (DIM == 3) {
        dz = x[3 * js + 2] - x2;
        r2 = r2 + dz * dz;
      }
      const double r = std::sqrt(r2);
      const int use = (j >= 0) & (r > 0.0);
      const double e = r - xi[k];
      const double fm = ((bi + c[3 * js + 1]) * e + (ai + c[3 * js]) * xi[k]) * wa[k];
      // (a broken entry, or one of zero length, divides by 1 and is dropped)
      const double q = fm / (use ? r : 1.0);
      const double fk = use ? q : 0.0;
      t0[k] = fk * dx;
      t1[k] = fk * dy;
      if (DIM == 3) t2[k] = fk * dz;
    }
  }

  // the lengths, whether an intact entry may break or be lost, and the
  // sums' terms (the same arithmetic as lengths() and sum_terms()), in one
  // pass over the partners
  template <int DIM>
  PERI_SHALE_INLINE int states_terms(int n, int i, const int *__restrict jl,
                                     const double *__restrict xi, const double *__restrict wa,
                                     const double *__restrict x, double smin, double reach,
                                     double *__restrict len, double *__restrict tp,
                                     double *__restrict tq, double *__restrict tr)
  {
    const double x0 = x[3 * i], x1 = x[3 * i + 1], x2 = x[3 * i + 2];
    int suspect = 0;
    for (int k = 0; k < n; k++) {
      const int j = jl[k];
      const int js = j & ~(j >> 31);
      const double dx = x[3 * js] - x0;
      const double dy = x[3 * js + 1] - x1;
      const double dz = (DIM == 3) ? x[3 * js + 2] - x2 : 0.0;
      const double l = std::sqrt(dx * dx + dy * dy + dz * dz);
      len[k] = l;
      const int live = j >= 0;
      const double xk = xi[k], w = wa[k];
      suspect |= live & ((l > xk + smin * xk) | (l > reach));
      const double e = l - xk;
      const double p = w * e * e, q = w * xk * e, r = w * xk * xk;
      tp[k] = live ? p : 0.0;
      tq[k] = live ? q : 0.0;
      tr[k] = live ? r : 0.0;
    }
    return suspect;
  }
}    // namespace

PERI_SHALE_CLONES void state_row_lengths(const StateRow &row, int dimension, double *len)
{
  lengths(row.n, row.i, dimension == 3, row.j, row.x, len);
}

PERI_SHALE_CLONES void state_row_sums(const StateRow &row, const double *len, double *scratch,
                                      double *pqr)
{
  const int n = row.n, np = bond_lanes_padded(n);
  double *tp = scratch, *tq = scratch + np, *tr = scratch + 2 * np;
  sum_terms(n, row.j, row.xi, row.wa, len, tp, tq, tr);
  for (int k = n; k < np; k++) tp[k] = tq[k] = tr[k] = 0.0;
  pqr[0] = lanes_sum(tp, np);
  pqr[1] = lanes_sum(tq, np);
  pqr[2] = lanes_sum(tr, np);
}

PERI_SHALE_CLONES int state_row_states(const StateRow &row, int dimension, double smin,
                                       double reach, double *len, double *scratch, double *pqr)
{
  const int n = row.n, np = bond_lanes_padded(n);
  double *tp = scratch, *tq = scratch + np, *tr = scratch + 2 * np;
  const int suspect = (dimension == 3)
      ? states_terms<3>(n, row.i, row.j, row.xi, row.wa, row.x, smin, reach, len, tp, tq, tr)
      : states_terms<2>(n, row.i, row.j, row.xi, row.wa, row.x, smin, reach, len, tp, tq, tr);
  if (suspect) return 1;
  for (int k = n; k < np; k++) tp[k] = tq[k] = tr[k] = 0.0;
  pqr[0] = lanes_sum(tp, np);
  pqr[1] = lanes_sum(tq, np);
  pqr[2] = lanes_sum(tr, np);
  return 0;
}

PERI_SHALE_CLONES void state_row_force(const StateRow &row, int dimension, const double *coef,
                                       double *scratch, double *f)
{
  const int n = row.n, np = bond_lanes_padded(n);
  double *t0 = scratch, *t1 = scratch + np, *t2 = scratch + 2 * np;
  if (dimension == 3)
    force_terms<3>(n, row.i, row.j, row.xi, row.wa, row.x, coef, t0, t1, t2);
  else
    force_terms<2>(n, row.i, row.j, row.xi, row.wa, row.x, coef, t0, t1, t2);
  for (int k = n; k < np; k++) t0[k] = t1[k] = t2[k] = 0.0;
  f[0] = lanes_sum(t0, np);
  f[1] = lanes_sum(t1, np);
  f[2] = (dimension == 3) ? lanes_sum(t2, np) : 0.0;
}

}    // namespace PeriShale

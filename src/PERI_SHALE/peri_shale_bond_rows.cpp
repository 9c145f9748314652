/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   Compiled with -ffp-contract=off (no fused multiply-add, so every clone
   rounds as the baseline does), -fno-math-errno (so sqrt vectorises; its
   arguments are never negative) and -fno-trapping-math (so the loop's
   selects stay selects: no value changes, FP exceptions are not trapped in
   LAMMPS anyway). See CMakeLists.txt.
------------------------------------------------------------------------- */

#include "peri_shale_bond_rows.h"

#include <cmath>

// (the loops are inlined into each clone below, which compiles them for its
// own instruction set; an out-of-line copy would be the baseline's only,
// as the tally variant was at first: scalar code at 3.5 x a plain step)
#if defined(__GNUC__)
#define PERI_SHALE_INLINE inline __attribute__((always_inline))
#else
#define PERI_SHALE_INLINE inline
#endif

namespace PeriShale {

namespace {

  constexpr int L = BOND_LANES;

  inline int padded(int n)
  {
    return bond_lanes_padded(n);
  }

  inline double lane_sum(const double *a)
  {
    return bond_lane_sum(a);
  }

  // First pass, vectorisable: each entry's force terms (zero for a broken
  // entry and for the padding up to a multiple of the lanes), and whether
  // any intact entry may break or be lost. (restrict on parameters: GCC
  // needs it there to gather.) With TALLY also each entry's share of the
  // global energy and virial, as the exact loop tallies them for this end
  // of the bond: e = K (r - xi)^2 (1 + a_i / a_j) / 8 (a quarter of the
  // micro-potential c s^2 xi / 2 times a_i + a_j, with c = K xi / a_j) and
  // v_ab = -a_i q d_a d_b / 2, into t[3 .. 9] (energy, xx, yy, zz, xy, xz,
  // yz; the z ones 0 in 2d).
  // (SHARED: the lengths and stiffnesses from the pairs of the index ci,
  // gathered as the positions are; else from xi and kb)
  template <int DIM, int TALLY, bool UNI = false, bool SHARED = false>
  PERI_SHALE_INLINE int
  row_terms(int n, int self, const int *__restrict jl, const double *__restrict xi,
            const double *__restrict kb, const int *__restrict ci, const double *__restrict pairs,
            const double *__restrict x, double smin, double reach, double *__restrict t0,
            double *__restrict t1, double *__restrict t2, const double *__restrict vfrac,
            double inv_h, double ai, double *__restrict te, double *__restrict txx,
            double *__restrict tyy, double *__restrict tzz, double *__restrict txy,
            double *__restrict txz, double *__restrict tyz)
  {
    const double x0 = x[3 * self], x1 = x[3 * self + 1], x2 = x[3 * self + 2];
    int suspect = 0;
    for (int k = 0; k < n; k++) {
      const int j = jl[k];
      const int live = j >= 0;
      // (a broken entry, j = -1, reads atom 0 and is dropped below: index
      // arithmetic, which the compiler keeps a vector gather)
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
      const double len = SHARED ? pairs[2 * ci[k]] : xi[k];
      const double kk = SHARED ? pairs[2 * ci[k] + 1] : kb[k];
      suspect |= live & ((r > len + smin * len) | (r > reach));
      // (computed for every entry, so that the loop has no branch: a broken
      // entry, or one of zero length, divides by 1 and is dropped)
      const int use = live & (r > 0.0);
      const double q = kk * (r - len) / (use ? r : 1.0);
      const double fk = use ? q : 0.0;
      t0[k] = fk * dx;
      t1[k] = fk * dy;
      if (DIM == 3) t2[k] = fk * dz;
      if (TALLY) {
        // (read for every entry, as the positions: no branch in the loop)
        const double aj = vfrac[js] * inv_h;
        const double ext = r - len;
        // (computed for every entry, then selected: a select around the
        // division kept the loop scalar; a broken entry's reference length
        // may be NaN, after a restart or a migration, so it must be a
        // select, not a factor 0)
        // (UNI: every particle has one area, 1 + a_i / a_j is 2: the same
        // bits without the division)
        const double eterm = UNI ? 0.125 * kk * ext * ext * 2.0
                                 : 0.125 * kk * ext * ext * (1.0 + ai / aj);
        te[k] = use ? eterm : 0.0;
        const double vq = -0.5 * ai * fk;
        txx[k] = vq * dx * dx;
        tyy[k] = vq * dy * dy;
        tzz[k] = vq * dz * dz;
        txy[k] = vq * dx * dy;
        txz[k] = vq * dx * dz;
        tyz[k] = vq * dy * dz;
      }
    }
    for (int k = n; k < padded(n); k++) {
      t0[k] = 0.0;
      t1[k] = 0.0;
      if (DIM == 3) t2[k] = 0.0;
      if (TALLY) te[k] = txx[k] = tyy[k] = tzz[k] = txy[k] = txz[k] = tyz[k] = 0.0;
    }
    return suspect;
  }

  // Second pass: the lanes' sums, a vector add per block of entries.
  template <int NC> PERI_SHALE_INLINE void lane_sums(int n, const double *t, double *f)
  {
    const int np = padded(n);
    for (int c = 0; c < NC; c++) {
      double a[L] = {};
      const double *tc = t + static_cast<long>(c) * np;
      for (int k0 = 0; k0 < np; k0 += L)
        for (int l = 0; l < L; l++) a[l] += tc[k0 + l];
      f[c] = lane_sum(a);
    }
  }

  template <int DIM> PERI_SHALE_INLINE void row_sum(int n, const double *t, double *f)
  {
    lane_sums<DIM>(n, t, f);
    if (DIM == 2) f[2] = 0.0;
  }

  template <int DIM, int TALLY, bool UNI = false>
  PERI_SHALE_INLINE int rows_force(const BondRow *rows, int nrows, int stride, double *f,
                                   double *scratch, int *exact, const RowTallyInputs *tin,
                                   double *tally)
  {
    const long block = (TALLY ? 3L + TALLY_TERMS : 3L) * padded(stride);
    int nexact = 0;
    for (int r = 0; r < nrows; r++) {
      const BondRow &row = rows[r];
      double *s = scratch + r * block;
      const int np = padded(row.n);
      const double *vf = TALLY ? tin->vfrac : nullptr;
      const double ih = TALLY ? tin->inv_h : 0.0;
      const double ai = TALLY ? tin->vfrac[row.i] * tin->inv_h : 0.0;
      exact[r] = row.c
          ? row_terms<DIM, TALLY, UNI, true>(
                row.n, row.i, row.j, nullptr, nullptr, row.c, row.pairs, row.x, row.stretch_min,
                row.reach, s, s + np, s + 2 * np, vf, ih, ai, s + 3 * np, s + 4 * np, s + 5 * np,
                s + 6 * np, s + 7 * np, s + 8 * np, s + 9 * np)
          : row_terms<DIM, TALLY, UNI, false>(
                row.n, row.i, row.j, row.xi, row.k, nullptr, nullptr, row.x, row.stretch_min,
                row.reach, s, s + np, s + 2 * np, vf, ih, ai, s + 3 * np, s + 4 * np, s + 5 * np,
                s + 6 * np, s + 7 * np, s + 8 * np, s + 9 * np);
      if (exact[r]) {
        nexact++;
        continue;
      }
      row_sum<DIM>(row.n, s, f + 3 * r);
      if (TALLY) lane_sums<TALLY_TERMS>(row.n, s + 3 * np, tally + TALLY_TERMS * r);
    }
    return nexact;
  }

}    // namespace

std::size_t bond_rows_scratch(int stride)
{
  return (3 + TALLY_TERMS) * static_cast<std::size_t>(padded(stride)) * BOND_ROWS_PER_CALL;
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__)
#define PERI_SHALE_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define PERI_SHALE_CLONES
#endif

PERI_SHALE_CLONES int bond_rows_force_2d(const BondRow *rows, int nrows, int stride, double *f,
                                         double *scratch, int *exact)
{
  return rows_force<2, 0>(rows, nrows, stride, f, scratch, exact, nullptr, nullptr);
}

PERI_SHALE_CLONES int bond_rows_force_3d(const BondRow *rows, int nrows, int stride, double *f,
                                         double *scratch, int *exact)
{
  return rows_force<3, 0>(rows, nrows, stride, f, scratch, exact, nullptr, nullptr);
}

PERI_SHALE_CLONES int bond_rows_tally_2d(const BondRow *rows, int nrows, int stride, double *f,
                                         double *scratch, int *exact, const RowTallyInputs &in,
                                         double *tally)
{
  if (in.uniform)
    return rows_force<2, TALLY_TERMS, true>(rows, nrows, stride, f, scratch, exact, &in, tally);
  return rows_force<2, TALLY_TERMS>(rows, nrows, stride, f, scratch, exact, &in, tally);
}

PERI_SHALE_CLONES int bond_rows_tally_3d(const BondRow *rows, int nrows, int stride, double *f,
                                         double *scratch, int *exact, const RowTallyInputs &in,
                                         double *tally)
{
  if (in.uniform)
    return rows_force<3, TALLY_TERMS, true>(rows, nrows, stride, f, scratch, exact, &in, tally);
  return rows_force<3, TALLY_TERMS>(rows, nrows, stride, f, scratch, exact, &in, tally);
}

namespace {
  // one row through the dispatched batch function
  int one_row(const BondRow &row, int dimension, double *f, double *scratch)
  {
    double out[3];
    int exact = 0;
    if (dimension == 2)
      bond_rows_force_2d(&row, 1, row.n, out, scratch, &exact);
    else
      bond_rows_force_3d(&row, 1, row.n, out, scratch, &exact);
    if (exact) return 1;
    for (int c = 0; c < dimension; c++) f[c] += out[c];
    return 0;
  }
}    // namespace

int bond_row_force_2d(const BondRow &row, double *f, double *scratch)
{
  return one_row(row, 2, f, scratch);
}

int bond_row_force_3d(const BondRow &row, double *f, double *scratch)
{
  return one_row(row, 3, f, scratch);
}

void bond_row_lengths(const BondRow &row, int dimension, double *r)
{
  const double *x = row.x;
  const int i = row.i;
  for (int k = 0; k < row.n; k++) {
    const int j = row.j[k] < 0 ? i : row.j[k];
    const double dx = x[3 * j] - x[3 * i];
    const double dy = x[3 * j + 1] - x[3 * i + 1];
    double r2 = dx * dx + dy * dy;
    if (dimension == 3) {
      const double dz = x[3 * j + 2] - x[3 * i + 2];
      r2 = r2 + dz * dz;
    }
    r[k] = std::sqrt(r2);
  }
}

double bond_vector_length(const double *d)
{
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

const char *bond_row_isa()
{
  // (the clones' order of preference; __builtin_cpu_supports asks the CPU
  // as the dispatcher does)
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__ELF__)
  if (__builtin_cpu_supports("avx512f")) return "avx512f";
  if (__builtin_cpu_supports("avx2")) return "avx2";
#endif
  return "default";
}

int bond_row_force_lanes(const BondRow &row, int dimension, double *f)
{
  const double *x = row.x;
  const int i = row.i;
  double a[3][L] = {};
  for (int k = 0; k < row.n; k++) {
    const int j = row.j[k];
    if (j < 0) continue;
    const double dx = x[3 * j] - x[3 * i];
    const double dy = x[3 * j + 1] - x[3 * i + 1];
    double r2 = dx * dx + dy * dy;
    double dz = 0.0;
    if (dimension == 3) {
      dz = x[3 * j + 2] - x[3 * i + 2];
      r2 = r2 + dz * dz;
    }
    const double r = std::sqrt(r2);
    const double len = row.xi[k];
    if (r > len + row.stretch_min * len || r > row.reach) return 1;
    if (!(r > 0.0)) continue;
    const double q = row.k[k] * (r - len) / r;
    a[0][k % L] += q * dx;
    a[1][k % L] += q * dy;
    a[2][k % L] += q * dz;
  }
  for (int c = 0; c < dimension; c++) f[c] += lane_sum(a[c]);
  return 0;
}

int bond_row_force_reference(const BondRow &row, int dimension, double *f)
{
  const double *x = row.x;
  const int i = row.i;
  double f0 = 0.0, f1 = 0.0, f2 = 0.0;
  for (int k = 0; k < row.n; k++) {
    const int j = row.j[k];
    if (j < 0) continue;
    const double dx = x[3 * j] - x[3 * i];
    const double dy = x[3 * j + 1] - x[3 * i + 1];
    const double dz = (dimension == 3) ? x[3 * j + 2] - x[3 * i + 2] : 0.0;
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double len = row.xi[k];
    if (r > len + row.stretch_min * len || r > row.reach) return 1;
    const double fk = (r > 0.0) ? row.k[k] * (r - len) / r : 0.0;
    f0 += fk * dx;
    f1 += fk * dy;
    f2 += fk * dz;
  }
  f[0] += f0;
  f[1] += f1;
  if (dimension == 3) f[2] += f2;
  return 0;
}

}    // namespace PeriShale

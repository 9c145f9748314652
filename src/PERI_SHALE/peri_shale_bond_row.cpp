/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

// every variant must do the same IEEE operations: no contraction to FMA
#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif

#include "peri_shale_bond_row.h"

#include <cmath>
#include <cstring>
#include <initializer_list>

namespace PeriShale {

namespace {
  constexpr int LANES = 8;

#if defined(__GNUC__)
#define PERI_SHALE_INLINE inline __attribute__((always_inline))
#else
#define PERI_SHALE_INLINE inline
#endif

  PERI_SHALE_INLINE void entry(int k, int l, const int *jl, const double *r0, const double *kb,
                               const double *rb, const double *x, double x0, double y0, double z0,
                               int self, double *a0, double *a1, double *a2, int *st)
  {
    const int j = jl[k];
    const bool valid = j >= 0;
    const int jj = valid ? j : self;
    const double kk = valid ? kb[k] : 0.0;
    const double dx = x[3 * jj] - x0;
    const double dy = x[3 * jj + 1] - y0;
    const double dz = x[3 * jj + 2] - z0;
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double rs = (r > 0.0) ? r : 1.0;
    const double fk = kk * (r - r0[k]) / rs;
    a0[l] += fk * dx;
    a1[l] += fk * dy;
    a2[l] += fk * dz;
    st[l] |= (valid && r > rb[k]) ? 1 : 0;
  }

  PERI_SHALE_INLINE double tree(const double *a)
  {
    return ((a[0] + a[1]) + (a[2] + a[3])) + ((a[4] + a[5]) + (a[6] + a[7]));
  }

  PERI_SHALE_INLINE bool row_body(int n, const int *jl, const double *r0, const double *kb,
                                  const double *rb, const double *x, const double *xi, int self,
                                  double *f)
  {
    double a0[LANES], a1[LANES], a2[LANES];
    int st[LANES];
    for (int l = 0; l < LANES; l++) {
      a0[l] = a1[l] = a2[l] = 0.0;
      st[l] = 0;
    }
    const double x0 = xi[0], y0 = xi[1], z0 = xi[2];
    const int nblock = n - n % LANES;
    for (int k0 = 0; k0 < nblock; k0 += LANES)
      for (int l = 0; l < LANES; l++)
        entry(k0 + l, l, jl, r0, kb, rb, x, x0, y0, z0, self, a0, a1, a2, st);
    for (int k = nblock; k < n; k++)
      entry(k, k - nblock, jl, r0, kb, rb, x, x0, y0, z0, self, a0, a1, a2, st);
    f[0] = tree(a0);
    f[1] = tree(a1);
    f[2] = tree(a2);
    int any = 0;
    for (int l = 0; l < LANES; l++) any |= st[l];
    return any != 0;
  }
}    // namespace

bool bond_row_generic(int n, const int *j, const double *r0, const double *kb, const double *rb,
                      const double *x, const double *xi, int self, double *f)
{
  return row_body(n, j, r0, kb, rb, x, xi, self, f);
}

#if defined(__GNUC__) && defined(__x86_64__)
#define PERI_SHALE_X86_VARIANTS 1
}    // namespace PeriShale
#include <immintrin.h>
namespace PeriShale {

// The same operations as entry(), eight lanes at a time: lane l of a block
// is entry k0 + l. Lanes past the end of the row count as broken entries
// (they add +-0, which leaves a sum unchanged).

__attribute__((target("avx512f,avx512vl"))) bool
bond_row_avx512(int n, const int *jl, const double *r0, const double *kb, const double *rb,
                const double *x, const double *xi, int self, double *f)
{
  __m512d a0 = _mm512_setzero_pd(), a1 = _mm512_setzero_pd(), a2 = _mm512_setzero_pd();
  const __m512d x0 = _mm512_set1_pd(xi[0]), y0 = _mm512_set1_pd(xi[1]), z0 = _mm512_set1_pd(xi[2]);
  const __m512d zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
  const __m256i selfv = _mm256_set1_epi32(self), three = _mm256_set1_epi32(3);
  __mmask8 st = 0;
  for (int k0 = 0; k0 < n; k0 += 8) {
    const int rem = n - k0;
    const __mmask8 in = (rem >= 8) ? (__mmask8) 0xff : (__mmask8) ((1u << rem) - 1u);
    const __m256i j = _mm256_mask_loadu_epi32(_mm256_set1_epi32(-1), in, jl + k0);
    const __mmask8 valid = _mm256_cmpge_epi32_mask(j, _mm256_setzero_si256()) & in;
    const __m256i jj = _mm256_mask_blend_epi32(valid, selfv, j);
    const __m256i i3 = _mm256_mullo_epi32(jj, three);
    const __m512d kk = _mm512_maskz_loadu_pd(valid, kb + k0);
    const __m512d rr0 = _mm512_maskz_loadu_pd(in, r0 + k0);
    const __m512d rrb = _mm512_maskz_loadu_pd(in, rb + k0);
    const __m512d dx = _mm512_sub_pd(_mm512_i32gather_pd(i3, x, 8), x0);
    const __m512d dy = _mm512_sub_pd(_mm512_i32gather_pd(i3, x + 1, 8), y0);
    const __m512d dz = _mm512_sub_pd(_mm512_i32gather_pd(i3, x + 2, 8), z0);
    const __m512d r2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
                                     _mm512_mul_pd(dz, dz));
    const __m512d r = _mm512_sqrt_pd(r2);
    const __m512d rs = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(r, zero, _CMP_GT_OQ), one, r);
    const __m512d fk = _mm512_div_pd(_mm512_mul_pd(kk, _mm512_sub_pd(r, rr0)), rs);
    a0 = _mm512_add_pd(a0, _mm512_mul_pd(fk, dx));
    a1 = _mm512_add_pd(a1, _mm512_mul_pd(fk, dy));
    a2 = _mm512_add_pd(a2, _mm512_mul_pd(fk, dz));
    st |= _mm512_cmp_pd_mask(r, rrb, _CMP_GT_OQ) & valid;
  }
  double l0[8], l1[8], l2[8];
  _mm512_storeu_pd(l0, a0);
  _mm512_storeu_pd(l1, a1);
  _mm512_storeu_pd(l2, a2);
  f[0] = tree(l0);
  f[1] = tree(l1);
  f[2] = tree(l2);
  return st != 0;
}

namespace {
  // four lanes (base .. base + 3) of a block, AVX2
  __attribute__((target("avx2"))) inline void
  avx2_half(int k0, int base, int n, const int *jl, const double *r0, const double *kb,
            const double *rb, const double *x, __m256d x0, __m256d y0, __m256d z0, int self,
            __m256d &a0, __m256d &a1, __m256d &a2, int &st)
  {
    const __m128i lane = _mm_add_epi32(_mm_set1_epi32(k0 + base), _mm_setr_epi32(0, 1, 2, 3));
    const __m128i in = _mm_cmpgt_epi32(_mm_set1_epi32(n), lane);
    const __m128i j =
        _mm_blendv_epi8(_mm_set1_epi32(-1), _mm_maskload_epi32(jl + k0 + base, in), in);
    const __m128i valid = _mm_andnot_si128(_mm_cmpgt_epi32(_mm_setzero_si128(), j), in);
    const __m128i jj = _mm_blendv_epi8(_mm_set1_epi32(self), j, valid);
    const __m128i i3 = _mm_mullo_epi32(jj, _mm_set1_epi32(3));
    const __m256i in64 = _mm256_cvtepi32_epi64(in);
    const __m256i valid64 = _mm256_cvtepi32_epi64(valid);
    const __m256d kk = _mm256_maskload_pd(kb + k0 + base, valid64);
    const __m256d rr0 = _mm256_maskload_pd(r0 + k0 + base, in64);
    const __m256d rrb = _mm256_maskload_pd(rb + k0 + base, in64);
    const __m256d dx = _mm256_sub_pd(_mm256_i32gather_pd(x, i3, 8), x0);
    const __m256d dy = _mm256_sub_pd(_mm256_i32gather_pd(x + 1, i3, 8), y0);
    const __m256d dz = _mm256_sub_pd(_mm256_i32gather_pd(x + 2, i3, 8), z0);
    const __m256d r2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)),
                                     _mm256_mul_pd(dz, dz));
    const __m256d r = _mm256_sqrt_pd(r2);
    const __m256d rs =
        _mm256_blendv_pd(_mm256_set1_pd(1.0), r, _mm256_cmp_pd(r, _mm256_setzero_pd(), _CMP_GT_OQ));
    const __m256d fk = _mm256_div_pd(_mm256_mul_pd(kk, _mm256_sub_pd(r, rr0)), rs);
    a0 = _mm256_add_pd(a0, _mm256_mul_pd(fk, dx));
    a1 = _mm256_add_pd(a1, _mm256_mul_pd(fk, dy));
    a2 = _mm256_add_pd(a2, _mm256_mul_pd(fk, dz));
    const __m256d over =
        _mm256_and_pd(_mm256_cmp_pd(r, rrb, _CMP_GT_OQ), _mm256_castsi256_pd(valid64));
    st |= _mm256_movemask_pd(over);
  }
}    // namespace

__attribute__((target("avx2"))) bool bond_row_avx2(int n, const int *jl, const double *r0,
                                                   const double *kb, const double *rb,
                                                   const double *x, const double *xi, int self,
                                                   double *f)
{
  __m256d lo0 = _mm256_setzero_pd(), lo1 = _mm256_setzero_pd(), lo2 = _mm256_setzero_pd();
  __m256d hi0 = _mm256_setzero_pd(), hi1 = _mm256_setzero_pd(), hi2 = _mm256_setzero_pd();
  const __m256d x0 = _mm256_set1_pd(xi[0]), y0 = _mm256_set1_pd(xi[1]), z0 = _mm256_set1_pd(xi[2]);
  int st = 0;
  for (int k0 = 0; k0 < n; k0 += 8) {
    avx2_half(k0, 0, n, jl, r0, kb, rb, x, x0, y0, z0, self, lo0, lo1, lo2, st);
    if (k0 + 4 < n) avx2_half(k0, 4, n, jl, r0, kb, rb, x, x0, y0, z0, self, hi0, hi1, hi2, st);
  }
  double l0[8], l1[8], l2[8];
  _mm256_storeu_pd(l0, lo0);
  _mm256_storeu_pd(l0 + 4, hi0);
  _mm256_storeu_pd(l1, lo1);
  _mm256_storeu_pd(l1 + 4, hi1);
  _mm256_storeu_pd(l2, lo2);
  _mm256_storeu_pd(l2 + 4, hi2);
  f[0] = tree(l0);
  f[1] = tree(l1);
  f[2] = tree(l2);
  return st != 0;
}
#else
bool bond_row_avx2(int n, const int *j, const double *r0, const double *kb, const double *rb,
                   const double *x, const double *xi, int self, double *f)
{
  return row_body(n, j, r0, kb, rb, x, xi, self, f);
}
bool bond_row_avx512(int n, const int *j, const double *r0, const double *kb, const double *rb,
                     const double *x, const double *xi, int self, double *f)
{
  return row_body(n, j, r0, kb, rb, x, xi, self, f);
}
#endif

BondRowFn bond_row_by_name(const char *name)
{
  if (std::strcmp(name, "generic") == 0) return bond_row_generic;
#if defined(PERI_SHALE_X86_VARIANTS)
  __builtin_cpu_init();
  if (std::strcmp(name, "avx2") == 0)
    return __builtin_cpu_supports("avx2") ? bond_row_avx2 : nullptr;
  if (std::strcmp(name, "avx512") == 0)
    return (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl"))
        ? bond_row_avx512
        : nullptr;
#endif
  return nullptr;
}

BondRowFn bond_row_best(const char **name)
{
  for (const char *n : {"avx512", "avx2", "generic"})
    if (BondRowFn fn = bond_row_by_name(n)) {
      if (name) *name = n;
      return fn;
    }
  if (name) *name = "generic";
  return bond_row_generic;
}

}    // namespace PeriShale

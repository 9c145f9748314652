/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   Numerical helpers the package's reproducibility and time-step estimate
   rest on, as pure functions (no LAMMPS header): the Lanczos matrix's
   largest eigenvalue, order-independent fixed-point sums, a reproducible
   hash, weighted range splitting for threads, the rounding bound of
   LAMMPS's box-fraction conversions. Unit tested on their own
   (tests/unit/test_numerics.cpp).
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_NUMERICS_H
#define LMP_PERI_SHALE_NUMERICS_H

#include <cstdint>
#include <vector>

namespace PeriShale {

// Largest eigenvalue of the symmetric tridiagonal matrix with diagonal
// alpha[0..n-1] and off-diagonal beta[0..n-2] (the Lanczos matrix), by
// Eigen's tridiagonal QR. 0 for an empty matrix.
double tridiagonal_max_eigenvalue(const std::vector<double> &alpha,
                                  const std::vector<double> &beta);

// Fixed-point accumulation of doubles: each term is rounded once to a
// multiple of 2^-shift and summed as a 64-bit integer, so the sum is the
// same whatever the order of the terms and however they are split between
// ranks (integer addition is associative), unlike a floating-point sum.
// fixed_point_shift(max |term|, number of terms) picks the finest scale
// that cannot overflow; with it the sum is exact to n 2^-shift.
int fixed_point_shift(double max_abs_term, double nterms);
long long to_fixed_point(double term, int shift);
double from_fixed_point(long long sum, int shift);

// The splitmix64 mix of 64 bits (Steele, Lea and Flood's finalizer): the
// package's one hash of keys (random numbers, hash tables)
std::uint64_t splitmix64(std::uint64_t x);

// A reproducible pseudo-random number in [-1, 1) from 64 bits of input
// (splitmix64): the same on every rank and every machine.
double hash_uniform(unsigned long long key);

// Split items 0..n-1 into nparts contiguous ranges of about equal weight,
// item i weighing w[i] + 1 (the +1 for per-item work): returns the nparts + 1
// range starts (first = 0, last = n). Every range's weight differs from the
// mean by at most the largest item weight. Used to give threads equal bond work.
std::vector<int> balanced_ranges(const int *w, int n, int nparts);
// The first of part t's items when n items are cut into nparts contiguous
// parts of as equal sizes as can be (part t: [share_begin(n, t, nparts),
// share_begin(n, t + 1, nparts)); the OpenMP threads' fixed ranges)
inline int share_begin(int n, int t, int nparts)
{
  return static_cast<int>(static_cast<long long>(n) * t / nparts);
}

// The largest change of a coordinate that LAMMPS's conversion of positions
// to box fractions and back (balance and fix balance, shift style) can
// make, for a coordinate near `scale` = |box lo| + |box hi| + |coordinate|
// (a few rounding errors of that size; 64 ulps, far below any real move).
double position_rounding(double scale);

// Gauss-Legendre nodes t and weights w of n points on (a, b): exact for
// polynomials of degree 2n - 1 (the lattice calibration's and the linear
// peridynamic solid's quadratures)
void gauss_legendre(int n, double a, double b, std::vector<double> &t, std::vector<double> &w);

}    // namespace PeriShale

#endif

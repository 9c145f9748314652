/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   Sums over all ranks of per-particle terms that are the same bits on any
   number of ranks and in any order: each term rounded once to a fixed
   point (peri_shale_numerics.h) at the finest scale its largest term and
   their number allow, the integers summed exactly.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_MPI_SUMS_H
#define LMP_PERI_SHALE_MPI_SUMS_H

#include "peri_shale_numerics.h"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace PeriShale {

template <int N>
std::array<double, N> reproducible_sums(const std::vector<std::array<double, N>> &terms,
                                        MPI_Comm world)
{
  double tmax[N] = {0.0}, allmax[N];
  for (const auto &t : terms)
    for (int q = 0; q < N; q++) tmax[q] = std::max(tmax[q], std::fabs(t[q]));
  double n = static_cast<double>(terms.size()), nall = 0.0;
  MPI_Allreduce(tmax, allmax, N, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&n, &nall, 1, MPI_DOUBLE, MPI_SUM, world);
  long long sum[N] = {0}, total[N];
  int shift[N];
  for (int q = 0; q < N; q++) shift[q] = fixed_point_shift(allmax[q], nall + 1.0);
  for (const auto &t : terms)
    for (int q = 0; q < N; q++) sum[q] += to_fixed_point(t[q], shift[q]);
  MPI_Allreduce(sum, total, N, MPI_LONG_LONG, MPI_SUM, world);
  std::array<double, N> out;
  for (int q = 0; q < N; q++) out[q] = from_fixed_point(total[q], shift[q]);
  return out;
}

}    // namespace PeriShale

#endif

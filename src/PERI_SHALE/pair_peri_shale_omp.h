/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(peri/shale/omp,PairPeriShaleOMP);
// clang-format on
#else

#ifndef LMP_PAIR_PERI_SHALE_OMP_H
#define LMP_PAIR_PERI_SHALE_OMP_H

#include "pair_peri_shale.h"
#include "thr_omp.h"

#include <vector>

namespace LAMMPS_NS {

// pair_style peri/shale with OpenMP threads (OPENMP package conventions:
// per-thread force arrays, reduced by ThrOMP). Same bonds, same breaking.
class PairPeriShaleOMP : public PairPeriShale, public ThrOMP {
 public:
  PairPeriShaleOMP(class LAMMPS *);
  void compute(int, int) override;
  double memory_usage() override;

 private:
  // first particle of each thread's share of the bond loop, chosen so that
  // the threads compute about the same number of bonds (a particle computes
  // only some of its bonds, and how many depends on where it sits);
  // recomputed whenever the bond fix refreshes its lists
  std::vector<int> thr_first;
  std::vector<int> thr_weight;    // per particle: its weight in the split
  bigint thr_refresh = -1;
  void split_bonds(int nthreads);
  void compute_state_thr(int eflag, int vflag);
  template <class Body>
  void thread_region(int eflag, int vflag, double &dissipated, bigint &lost, const Body &body);
};

}    // namespace LAMMPS_NS

#endif
#endif

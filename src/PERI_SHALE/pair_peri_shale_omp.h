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
  // recomputed whenever the bond fix refreshes its lists, and with bond
  // blocks on also every RESPLIT_STEPS steps while bonds break or rows take
  // the exact loop (a particle whose bond broke leaves its block for the
  // rows, a block particle with a bond past its breaking stretch takes the
  // exact loop: near a crack tip, in one thread's share unless weighed)
  std::vector<int> thr_first;
  std::vector<int> thr_weight;    // per particle: its weight in the split
  std::vector<char> thr_exact;    // per particle: its row took the exact loop
  bigint thr_refresh = -1;
  bigint thr_split_step = -1;       // the step of the last split
  bool thr_rows_changed = false;    // a bond broke since the last split
  static constexpr int RESPLIT_STEPS = 16;
  // an exact row's cost against a vectorised row's of as many entries
  // (S3 on 2 threads: 0.30 against 0.13 us per row of 47 entries, the
  // latter with the scan over the block particles)
  static constexpr int EXACT_WEIGHT = 3;
  void split_bonds(int nthreads);
  bool thr_exact_any() const;
  void compute_state_thr(int eflag, int vflag);
  template <class Body>
  void thread_region(int eflag, int vflag, double &dissipated, bigint &lost, const Body &body);
};

}    // namespace LAMMPS_NS

#endif
#endif

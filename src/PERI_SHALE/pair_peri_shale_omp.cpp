/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   pair_style peri/shale/omp: the bond and contact loops of peri/shale run
   on OpenMP threads (OPENMP package). Each thread writes the forces of its
   own particles only, so the result is bitwise that of the serial style.
------------------------------------------------------------------------- */

#include "pair_peri_shale_omp.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_peri_shale_kernel.h"
#include "pair_peri_shale_state_kernel.h"
#include "peri_shale_numerics.h"
#include "suffix.h"
#include "update.h"

#include "omp_compat.h"

#include <algorithm>
#include <cstring>
#include <type_traits>
#if defined(_OPENMP)
#include <omp.h>
#endif

using namespace LAMMPS_NS;

/* ---------------------------------------------------------------------- */

PairPeriShaleOMP::PairPeriShaleOMP(LAMMPS *lmp) : PairPeriShale(lmp), ThrOMP(lmp, THR_PAIR)
{
  suffix_flag |= Suffix::OMP;
  respa_enable = 0;
}

/* ---------------------------------------------------------------------- */

void PairPeriShaleOMP::compute(int eflag, int vflag)
{
  if (bmodel.state_based()) {
    compute_state_thr(eflag, vflag);
    return;
  }
  bonds->require_local_links();
  ev_init(eflag, vflag);
  double dissipated = 0.0;
  bigint lost = 0;
  if (cfg.contact) contact.update(list, bonds, bmodel, cfg.contact_dx);
  blocks_step(evflag);
  split_bonds(comm->nthreads);
  PairPeriShaleLoops run = loops();
  if (blocks.on()) run.exact_seen = thr_exact.data();
  thread_region(eflag, vflag, dissipated, lost,
                [&run](auto ev, int ifrom, int ito, int cfrom, int cto, double **f, auto &tally,
                       double &d, bigint &l) {
                  run.run<decltype(ev)::value>(ifrom, ito, cfrom, cto, f, tally, d, l);
                });
  // (only the bond loop breaks bonds: then the rows' split may be stale)
  if (dissipated != 0.0 || lost) thr_rows_changed = true;
  bonds->add_dissipated(dissipated);
  if (lost) bonds->add_lost(lost);
  if (update->whichflag == 2) check_minimize_losses(lost);
}

/* ----------------------------------------------------------------------
   the state-based model on threads: the states in one parallel region,
   the ghosts' coefficients (MPI, outside it), the forces in another; each
   thread its own particles, so the bits are the serial style's
------------------------------------------------------------------------- */

void PairPeriShaleOMP::compute_state_thr(int eflag, int vflag)
{
  bonds->require_local_links();
  ev_init(eflag, vflag);
  const bool twod = domain->dimension == 2;
  double dissipated = 0.0;
  bigint lost = 0;
  if (cfg.contact) contact.update(list, bonds, bmodel, cfg.contact_dx);
  split_bonds(comm->nthreads);
  const PairPeriShaleLoops run = loops();
  const PairPeriShaleStateLoops state = state_loops(run);
#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(state, twod) reduction(+ : dissipated, lost)
#endif
  {
    int tid = 0;
#if defined(_OPENMP)
    tid = omp_get_thread_num();
#endif
    if (twod)
      state.states<1>(thr_first[tid], thr_first[tid + 1], dissipated, lost);
    else
      state.states<0>(thr_first[tid], thr_first[tid + 1], dissipated, lost);
  }
  bonds->forward_comm_vector3(state_coef);
  thread_region(eflag, vflag, dissipated, lost,
                [&run, &state, twod](auto ev, int ifrom, int ito, int cfrom, int cto, double **f,
                                     auto &tally, double &, bigint &) {
                  constexpr int EV = decltype(ev)::value;
                  if (twod)
                    state.forces<EV, 1>(ifrom, ito, f, tally);
                  else
                    state.forces<EV, 0>(ifrom, ito, f, tally);
                  if (cto > cfrom) run.contact_loop<EV>(cfrom, cto, f, tally);
                });
  bonds->add_dissipated(dissipated);
  if (lost) bonds->add_lost(lost);
  if (update->whichflag == 2) check_minimize_losses(lost);
}

/* ----------------------------------------------------------------------
   one parallel region of the bond (and contact) loops: each thread its
   particles [thr_first[t], thr_first[t+1]), its share of the contact
   entries, its force array and tallies; body(EVFLAG, ifrom, ito, cfrom,
   cto, f, tally, dissipated, lost) with EVFLAG a std::integral_constant
   and the tally the global sums, LAMMPS's per-thread tally or none
------------------------------------------------------------------------- */

template <class Body>
void PairPeriShaleOMP::thread_region(int eflag, int vflag, double &dissipated, bigint &lost,
                                     const Body &body)
{
  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int nlocal = atom->nlocal;
  const int inum = cfg.contact ? list->inum : 0;
  double dsum = 0.0;
  bigint lsum = 0;
#if defined(_OPENMP)
#pragma omp parallel reduction(+ : dsum, lsum)
#endif
  {
    int ifrom, ito, tid;
    loop_setup_thr(ifrom, ito, tid, nlocal, nthreads);
    ifrom = thr_first[tid];
    ito = thr_first[tid + 1];
    ThrData *thr = fix->get_thr(tid);
    thr->timer(Timer::START);
    ev_setup_thr(eflag, vflag, nall, eatom, vatom, nullptr, thr);
    auto tally = [this, thr](int i, double evdwl, double fpair, double delx, double dely,
                             double delz) {
      ev_tally_full_thr(this, i, evdwl, 0.0, fpair, delx, dely, delz, thr);
    };
    double **f = thr->get_f();
    int cfrom = 0, cto = 0;
    if (cfg.contact) loop_setup_thr(cfrom, cto, tid, inum, nthreads);
    if (evflag && global_tally_only()) {
      PairPeriShaleGlobalTally sums;
      body(std::integral_constant<int, 1>(), ifrom, ito, cfrom, cto, f, sums, dsum, lsum);
      e_tally_thr(this, 0, 0, nlocal, 1, sums.e, 0.0, thr);
      v_tally_thr(this, 0, 0, nlocal, 1, sums.v, thr);
    } else if (evflag) {
      body(std::integral_constant<int, 1>(), ifrom, ito, cfrom, cto, f, tally, dsum, lsum);
    } else {
      body(std::integral_constant<int, 0>(), ifrom, ito, cfrom, cto, f, tally, dsum, lsum);
    }
    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }
  dissipated += dsum;
  lost += lsum;
}

/* ----------------------------------------------------------------------
   thread t computes the bonds of particles [thr_first[t], thr_first[t+1]):
   equal shares of sum_i (npartner[i] + 1), the +1 for the per-particle work
   (any split gives the same bits: each particle sums its own bonds)
------------------------------------------------------------------------- */

void PairPeriShaleOMP::split_bonds(int nthreads)
{
  const int nlocal = atom->nlocal;
  // (with bond blocks on this step the rows left to the threads are the
  // others: a block particle weighs 1, its share of the blocks is split
  // apart; the split is redone when the blocks were rebuilt)
  const bigint stamp = blocks.on() ? blocks.build_stamp() : -2 - bonds->refresh_count();
  const bigint now = update->ntimestep;
  const bool same = thr_refresh == stamp && static_cast<int>(thr_first.size()) == nthreads + 1 &&
      thr_first[nthreads] == nlocal && static_cast<int>(thr_exact.size()) == nlocal;
  if (same &&
      !(blocks.on() && now - thr_split_step >= RESPLIT_STEPS &&
        (thr_rows_changed || thr_exact_any())))
    return;
  thr_refresh = stamp;
  thr_split_step = now;
  thr_rows_changed = false;
  const int *npartner = bonds->npartner_of();
  if (!blocks.on()) {
    thr_exact.assign(nlocal, 0);
    thr_first = PeriShale::balanced_ranges(npartner, nlocal, nthreads);
    return;
  }
  // (a new build or list: no row has been seen yet)
  if (!same) thr_exact.assign(nlocal, 0);
  const int *nbroken = bonds->nbroken_of();
  const int *in_block = blocks.nbroken_at_build();
  thr_weight.resize(nlocal);
  for (int i = 0; i < nlocal; i++) {
    const int rows = (in_block[i] == nbroken[i]) ? 0 : npartner[i];
    thr_weight[i] = thr_exact[i] ? EXACT_WEIGHT * npartner[i] : rows;
  }
  std::fill(thr_exact.begin(), thr_exact.end(), 0);
  thr_first = PeriShale::balanced_ranges(thr_weight.data(), nlocal, nthreads);
}

/* ---------------------------------------------------------------------- */

bool PairPeriShaleOMP::thr_exact_any() const
{
  // (asked at every step once a split is RESPLIT_STEPS old: memchr's
  // vector scan, some microseconds for S3's 45 000 particles)
  return !thr_exact.empty() && memchr(thr_exact.data(), 1, thr_exact.size()) != nullptr;
}

/* ---------------------------------------------------------------------- */

double PairPeriShaleOMP::memory_usage()
{
  return PairPeriShale::memory_usage() + memory_usage_thr();
}

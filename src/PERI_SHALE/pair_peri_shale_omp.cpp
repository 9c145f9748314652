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
  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int nlocal = atom->nlocal;
  const int inum = cfg.contact ? list->inum : 0;
  double dissipated = 0.0;
  bigint lost = 0;
  if (cfg.contact) contact.update(list, bonds, bmodel, cfg.contact_dx);
  blocks_step(evflag);
  split_bonds(nthreads);
  const PairPeriShaleLoops run = loops();

#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag, run) reduction(+ : dissipated, lost)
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
      run.run<1>(ifrom, ito, cfrom, cto, f, sums, dissipated, lost);
      e_tally_thr(this, 0, 0, nlocal, 1, sums.e, 0.0, thr);
      v_tally_thr(this, 0, 0, nlocal, 1, sums.v, thr);
    } else if (evflag) {
      run.run<1>(ifrom, ito, cfrom, cto, f, tally, dissipated, lost);
    } else {
      run.run<0>(ifrom, ito, cfrom, cto, f, tally, dissipated, lost);
    }
    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }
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
  const int nall = atom->nlocal + atom->nghost;
  const int nthreads = comm->nthreads;
  const int nlocal = atom->nlocal;
  const int inum = cfg.contact ? list->inum : 0;
  const bool twod = domain->dimension == 2;
  double dissipated = 0.0;
  bigint lost = 0;
  if (cfg.contact) contact.update(list, bonds, bmodel, cfg.contact_dx);
  split_bonds(nthreads);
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
#if defined(_OPENMP)
#pragma omp parallel LMP_DEFAULT_NONE LMP_SHARED(eflag, vflag, run, state, twod)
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
    auto forces = [&](auto &t) {
      if (twod)
        state.forces<1, 1>(ifrom, ito, f, t);
      else
        state.forces<1, 0>(ifrom, ito, f, t);
      if (cto > cfrom) run.contact_loop<1>(cfrom, cto, f, t);
    };
    if (evflag && global_tally_only()) {
      PairPeriShaleGlobalTally sums;
      forces(sums);
      e_tally_thr(this, 0, 0, nlocal, 1, sums.e, 0.0, thr);
      v_tally_thr(this, 0, 0, nlocal, 1, sums.v, thr);
    } else if (evflag) {
      forces(tally);
    } else {
      if (twod)
        state.forces<0, 1>(ifrom, ito, f, tally);
      else
        state.forces<0, 0>(ifrom, ito, f, tally);
      if (cto > cfrom) run.contact_loop<0>(cfrom, cto, f, tally);
    }
    thr->timer(Timer::PAIR);
    reduce_thr(this, eflag, vflag, thr);
  }
  bonds->add_dissipated(dissipated);
  if (lost) bonds->add_lost(lost);
  if (update->whichflag == 2) check_minimize_losses(lost);
}

/* ----------------------------------------------------------------------
   thread t computes the bonds of particles [thr_first[t], thr_first[t+1]):
   equal shares of sum_i (npartner[i] + 1), the +1 for the per-particle work
------------------------------------------------------------------------- */

void PairPeriShaleOMP::split_bonds(int nthreads)
{
  const int nlocal = atom->nlocal;
  // (with bond blocks on this step the rows left to the threads are the
  // others: a block particle weighs 1, its share of the blocks is split
  // apart; the split is redone when the blocks were rebuilt)
  const bigint stamp = blocks.on() ? blocks.build_stamp() : -2 - bonds->refresh_count();
  if (thr_refresh == stamp && static_cast<int>(thr_first.size()) == nthreads + 1 &&
      thr_first[nthreads] == nlocal)
    return;
  thr_refresh = stamp;
  const int *npartner = bonds->npartner_of();
  if (!blocks.on()) {
    thr_first = PeriShale::balanced_ranges(npartner, nlocal, nthreads);
    return;
  }
  const int *nbroken = bonds->nbroken_of();
  const int *in_block = blocks.nbroken_at_build();
  thr_weight.resize(nlocal);
  for (int i = 0; i < nlocal; i++) thr_weight[i] = (in_block[i] == nbroken[i]) ? 0 : npartner[i];
  thr_first = PeriShale::balanced_ranges(thr_weight.data(), nlocal, nthreads);
}

/* ---------------------------------------------------------------------- */

double PairPeriShaleOMP::memory_usage()
{
  return PairPeriShale::memory_usage() + memory_usage_thr();
}

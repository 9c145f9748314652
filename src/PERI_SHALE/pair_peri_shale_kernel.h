/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The bond and contact loops of pair peri/shale, as templates shared by
   the serial style and the OpenMP style (which passes per-thread force
   arrays and tally functions).

   Every bond is stored at both of its particles, and each particle
   computes all of its bonds for itself, in the canonical order of its
   entries (by reference vector, see fix PERI_SHALE_BONDS), and adds the sum
   to its own force only. The force on a particle is then the same sum of
   the same terms whatever the order of atoms on a rank, the domain
   decomposition, the thread split or the way a run was cut into pieces, so
   the trajectory is bitwise the same in all of them (non-periodic
   directions; see the pair style's doc page). Both ends of a bond use the
   same arithmetic (x_j - x_i is the exact negative of x_i - x_j), so they
   always agree on whether it breaks, and each breaks its own copy; no
   reverse communication is needed and threads never write another
   particle's data.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_PERI_SHALE_KERNEL_H
#define LMP_PAIR_PERI_SHALE_KERNEL_H

#include "fix_peri_shale_bonds.h"
#include "lmptype.h"
#include "pair_peri_shale_blocks.h"
#include "pair_peri_shale_contact.h"
#include "peri_shale_bond_model.h"
#include "peri_shale_bond_rows.h"
#include "peri_shale_row_constants.h"
#include "peri_shale_softening.h"

#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#if defined(_OPENMP)
#include <omp.h>
#endif

namespace LAMMPS_NS {

// The tally of the global energy and virial only (what thermo asks for):
// the loops add into these sums, which the pair adds to its totals once;
// each end of a pair tallies its half, as Pair::ev_tally_full does.
struct PairPeriShaleGlobalTally {
  double e = 0.0;
  double v[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  void operator()(int, double evdwl, double fpair, double delx, double dely, double delz)
  {
    const double w = 0.5;
    e += w * evdwl;
    const double wf = w * fpair;
    v[0] += delx * delx * wf;
    v[1] += dely * dely * wf;
    v[2] += delz * delz * wf;
    v[3] += delx * dely * wf;
    v[4] += delx * delz * wf;
    v[5] += dely * delz * wf;
  }
  // a row's tally from the vectorised rows (PeriShale::TALLY_TERMS numbers)
  void add_row(const double *t)
  {
    e += t[0];
    for (int k = 0; k < 6; k++) v[k] += t[1 + k];
  }
};

// What the loops read, set up by the pair style for each force call; the
// loops write forces (row i only), break bonds (through the bond fix) and
// call tally(i, evdwl, fpair, delx, dely, delz) for particle i's half of
// each pair when EVFLAG.
struct PairPeriShaleLoops {
  const double *x = nullptr;    // positions, 3 per atom (one contiguous block)
  double *const *xrows = nullptr;
  const int *type = nullptr;
  const double *vfrac = nullptr;
  FixPeriShaleBonds *bonds = nullptr;
  PairPeriShaleBlocks *blocks = nullptr;
  const PeriShale::BondModel *model = nullptr;
  // contact (nullptr when off): the candidates, the neighbor list's
  // particles, the stiffness scale and the lattice spacing
  const PairPeriShaleContact *contact = nullptr;
  const int *ilist = nullptr;
  double contact_scale = 0.0, contact_dx = 0.0;
  double inv_h = 1.0;     // 1 / 2d thickness
  double reach = 0.0;     // an intact bond longer than this is lost
  bool freeze = false;    // minimize: bonds do not break
  // steps that tally only the global energy and virial: the vectorised
  // rows tally them (false: every row through the exact loop)
  bool tally_rows = true;
  bool eflag = false;    // energies asked for
  // every local and ghost particle has one volume (set on steps that tally)
  bool uniform_volume = false;
  int dimension = 3;
  // the log of broken bonds is on (the bond fix keeps it); the time now
  bool log_breaks = false;
  double time = 0.0;
  const int *mask = nullptr;
  // per owned particle, set to 1 when its row took the exact loop on a
  // step without tally (nullptr: not recorded; the OpenMP style weighs
  // such rows in its split of the particles among its threads)
  char *exact_seen = nullptr;

  // the bond loop over particles [ifrom, ito) (its 2d or 3d variant),
  // then contact over list entries [cfrom, cto), after a barrier when
  // called by threads (the contact loop reads the bond states every
  // thread's bond loop leaves)
  template <int EVFLAG, class Tally>
  void run(int ifrom, int ito, int cfrom, int cto, double **f, Tally &tally, double &dissipated,
           bigint &lost) const;
  template <int EVFLAG, int TWOD, class Tally>
  void bond_loop(int ifrom, int ito, double **f, Tally &tally, double &dissipated,
                 bigint &lost) const;
  template <int EVFLAG, class Tally>
  void contact_loop(int iifrom, int iito, double **f, Tally &tally) const;
  // one row through the exact loop: bonds break and are lost here, the one
  // place they do; its force from the row force of the entries left
  // (scratch: the row force's scratch, then 3 x stride: the row's lengths and its shared constants)
  template <int EVFLAG, int TWOD, class Tally>
  void exact_row(int i, double **f, Tally &tally, double &dissipated, bigint &lost,
                 double *scratch) const;
  // a bond of particle i to j broke (lost: stretched beyond the reach):
  // logged by its end of the smaller ID
  void log_break(int i, int j, double r, double xi, int lost) const
  {
    const tagint *ids = bonds->list_ids();
    if (ids[i] > ids[j]) return;
    FixPeriShaleBonds::BrokenBond b;
    b.id1 = ids[i];
    b.id2 = ids[j];
    b.time = time;
    for (int d = 0; d < 3; d++) b.x[d] = 0.5 * (x[3 * i + d] + x[3 * j + d]);
    b.stretch = (r - xi) / xi;
    b.lost = lost;
    b.mask1 = mask[i];
    bonds->log_break(b);
  }
};

template <int EVFLAG, int TWOD, class Tally>
void PairPeriShaleLoops::exact_row(int i, double **f, Tally &tally, double &dissipated,
                                   bigint &lost, double *scratch) const
{
  const double *const xx = x;
  const PeriShale::BondModel &bmodel = *model;
  const tagint *ids = bonds->list_ids();
  const int *nofail = bonds->nofail_flags();
  double *const *gfac = bonds->bond_factor();
  double *const *sbreak = bonds->bond_breaking_stretch();
  constexpr int DIMS = TWOD ? 2 : 3;
  constexpr double NEVER = std::numeric_limits<double>::infinity();
  const int stride = bonds->max_partner();
  double *const rlen = scratch + PeriShale::bond_rows_scratch(stride);
  int *ij = bonds->partner_index()[i];
  double *const *kap = bonds->peak_stretch();
  const int jnum = bonds->npartner_of()[i];
  // the row's lengths and stiffnesses (shared pairs: copied after rlen; the
  // softening law, which changes them, has them per entry)
  const PeriShale::EntryConstants &cst = bonds->constants();
  const double *ir0 = nullptr, *irk = nullptr;
  cst.row(i, jnum, rlen + stride, rlen + 2 * stride, &ir0, &irk);
  double *ik = const_cast<double *>(irk);
  const int it = type[i];
  const double *sb = sbreak ? sbreak[i] : nullptr;
  const double *sc_i = bmodel.breaking_stretches(it);
  const double *gb = gfac ? gfac[i] : nullptr;
  const int inofail = nofail[i];
  const double xi0 = xx[3 * i], xi1 = xx[3 * i + 1], xi2 = xx[3 * i + 2];
  bool changed = false;
  // every decision from the lengths the row force itself uses
  PeriShale::BondRow row{jnum, ij, ir0, ik, xx, i, NEVER, NEVER};
  PeriShale::bond_row_lengths(row, DIMS, rlen);

  for (int k = 0; k < jnum; k++) {
    const int j = ij[k];
    if (j < 0) continue;    // broken or lost
    const double r = rlen[k];
    const double xi = ir0[k];

    if (r > reach) {
      // stretched beyond the reach that every decomposition guarantees
      // (a bond of a no-fail zone, or of a material that never breaks):
      // lost, so that no run sees a partner that another one cannot
      if (log_breaks) log_break(i, j, r, xi, 1);
      ij[k] = -static_cast<int>(ids[j]);
      changed = true;
      lost++;
      continue;
    }
    const int jt = type[j];
    if (kap && bmodel.softens(it, jt)) {
      // the softening law: damage grows where the stretch passes the
      // largest one so far (beyond the onset); the entry's stiffness
      // follows, the energy the growth dissipates is counted, and at s1
      // the bond breaks (both ends compute the same stretch and damage)
      // (with per-entry factors, Weibull heterogeneity: the entry's own
      // onset, and its end that keeps s0 s1 = sc^2)
      const double s = (r - xi) / xi;
      const double s0 = sb ? sb[k] : bmodel.softening_onset(it, jt);
      const double s1 = sb ? bmodel.entry_softening_end(it, jt, s0) : bmodel.softening_end(it, jt);
      const double g = gb ? gb[k] : 1.0;
      double &kk = kap[i][k];
      if (s > s0 && s > kk && !(inofail | nofail[j]) && !freeze) {
        const double ai = vfrac[i] * inv_h, aj = vfrac[j] * inv_h;
        const double c = bmodel.micro_modulus(it, jt, xi, g);
        const double before = PeriShale::softening_dissipation(c, xi, s0, s1, kk);
        if (s >= s1) {
          dissipated +=
              0.5 * (PeriShale::softening_dissipation(c, xi, s0, s1, s1) - before) * ai * aj;
          if (log_breaks) log_break(i, j, r, xi, 0);
          ij[k] = -static_cast<int>(ids[j]);
          changed = true;
          continue;
        }
        kk = s;
        dissipated += 0.5 * (PeriShale::softening_dissipation(c, xi, s0, s1, s) - before) * ai * aj;
        ik[k] = PeriShale::softened_stiffness(bmodel, it, jt, xi, aj, g, s0, s1, s);
      }
    } else {
      const double sck = sb ? sb[k] : sc_i[jt];
      if (PeriShale::BondModel::breaks(r, xi, sck) && !(inofail | nofail[j]) && !freeze) {
        // both parallel halves of the bond break together; the other end
        // computes the same numbers and breaks its copy in the same step
        const double ai = vfrac[i] * inv_h, aj = vfrac[j] * inv_h;
        const double w = bmodel.energy(it, jt, r, xi, gb ? gb[k] : 1.0);
        dissipated += 0.5 * w * ai * aj;
        if (log_breaks) log_break(i, j, r, xi, 0);
        ij[k] = -static_cast<int>(ids[j]);
        changed = true;
        continue;
      }
    }

    if (EVFLAG) {
      // energy as density (like the kinetic energy under atom_style peri);
      // virial from the physical pair force (per unit thickness in 2d);
      // this end's half of each
      const double delx = xx[3 * j] - xi0;
      const double dely = xx[3 * j + 1] - xi1;
      const double delz = TWOD ? 0.0 : xx[3 * j + 2] - xi2;
      const double fk = (r > 0.0) ? ik[k] * (r - xi) / r : 0.0;
      const double ai = vfrac[i] * inv_h, aj = vfrac[j] * inv_h;
      // (a softened bond's energy is its secant's)
      double soft = 1.0;
      if (kap && kap[i][k] > 0.0) {
        const double s0 = sb ? sb[k] : bmodel.softening_onset(it, jt);
        const double s1 = sb ? bmodel.entry_softening_end(it, jt, s0)
                             : bmodel.softening_end(it, jt);
        soft = PeriShale::softening_factor(s0, s1, kap[i][k]);
      }
      const double evdwl =
          eflag ? 0.5 * bmodel.energy(it, jt, r, xi, gb ? gb[k] : 1.0) * soft * (ai + aj) : 0.0;
      tally(i, evdwl, -fk * ai, -delx, -dely, -delz);
    }
  }
  // the force of the entries left intact, by the row force (the same
  // function, hence the same bits, as on steps where no bond breaks)
  double out[3];
  int never = 0;
  if (TWOD)
    PeriShale::bond_rows_force_2d(&row, 1, stride, out, scratch, &never);
  else
    PeriShale::bond_rows_force_3d(&row, 1, stride, out, scratch, &never);
  f[i][0] += out[0];
  f[i][1] += out[1];
  f[i][2] += out[2];
  if (changed) bonds->recount_row(i);
}

template <int EVFLAG, int TWOD, class Tally>
void PairPeriShaleLoops::bond_loop(int ifrom, int ito, double **f, Tally &tally, double &dissipated,
                                   bigint &lost) const
{
  const double *const xx = x;
  const PeriShale::BondModel &bmodel = *model;
  const int *npartner = bonds->npartner_of();
  const PeriShale::EntryConstants &cst = bonds->constants();
  int *const *jlocal = bonds->partner_index();
  // (bonds do not break while minimize searches for an equilibrium: its
  // trial configurations are not a history)
  // anisotropic plies: per-row smallest breaking stretch
  const double *srow = bonds->row_min_stretch();
  const int stride = bonds->max_partner();
  // (the exact row's lengths, and its row's lengths and stiffnesses where
  // they are shared pairs)
  std::vector<double> scratch(PeriShale::bond_rows_scratch(stride) + 3 * stride);

  // rows where no bond can break or be lost go through the vectorised row
  // force, a few rows per call; the others, and energy and virial steps,
  // through the exact loop, which decides from the same lengths and takes
  // its force from the same function. A row's exact loop changes only that
  // row, so the order of rows does not matter.
  // (a step that tallies only the global energy and virial: the vectorised
  // rows tally it too, the same forces; per-atom tallies take the exact
  // loop)
  constexpr bool GLOBAL = std::is_same<Tally, PairPeriShaleGlobalTally>::value;
  const bool row_tally = EVFLAG && GLOBAL && tally_rows;
  if ((EVFLAG && !row_tally) || freeze) {
    for (int i = ifrom; i < ito; i++)
      exact_row<EVFLAG, TWOD>(i, f, tally, dissipated, lost, scratch.data());
    return;
  }
  // particles on a lattice: eight at a time by the bond blocks (when
  // compute() prepared them for this step; their blocks split among the
  // threads, then a barrier: a thread's rows below read the flags any
  // thread's blocks set); they skip the rows unless a bond of theirs broke
  // since the blocks were built
  if (blocks->on()) {
    int part = 0, nparts = 1;
#if defined(_OPENMP)
    part = omp_get_thread_num();
    nparts = omp_get_num_threads();
#endif
    double tsum[PeriShale::TALLY_TERMS] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    blocks->force(bonds, reach, f, part, nparts, row_tally ? tsum : nullptr);
    if constexpr (GLOBAL)
      if (row_tally) tally.add_row(tsum);
        // (outside a parallel region this barrier binds to a team of one)
#if defined(_OPENMP)
#pragma omp barrier
#endif
  }
  // (per owned particle: its broken entries when its block was built, -1
  // when in no block)
  const int *in_block = blocks->on() ? blocks->nbroken_at_build() : nullptr;
  const int *nbroken = bonds->nbroken_of();
  constexpr int W = PeriShale::BOND_ROWS_PER_CALL;
  // (shared pairs: the rows read them through their indices)
  const double *pairs = cst.pairs();
  double *const *xfull = cst.full_xi();
  double *const *kfull = cst.full_k();
  PeriShale::RowTallyInputs tin;
  tin.vfrac = vfrac;
  tin.inv_h = inv_h;
  tin.uniform = uniform_volume;
  double tl[PeriShale::TALLY_TERMS * W];
  PeriShale::BondRow batch[W];
  int rows[W];
  double out[3 * W];
  int exact[W];
  // (exact rows in increasing local index, as without blocks: the energy
  // they dissipate is summed in that order)
  char *flagged = in_block ? blocks->exact_flags() : nullptr;
  int i = ifrom;
  while (i < ito) {
    int nb = 0;
    for (; i < ito && nb < W; i++) {
      if (in_block && in_block[i] == nbroken[i]) {
        if (!flagged[i]) continue;
        if (nb) break;    // the rows before it first
        flagged[i] = 0;
        if (exact_seen) exact_seen[i] = 1;
        exact_row<EVFLAG, TWOD>(i, f, tally, dissipated, lost, scratch.data());
        continue;
      }
      rows[nb] = i;
      batch[nb++] = {npartner[i],
                     jlocal[i],
                     pairs ? nullptr : xfull[i],
                     pairs ? nullptr : kfull[i],
                     xx,
                     i,
                     srow ? srow[i] : bmodel.min_breaking_stretch(type[i]),
                     reach,
                     cst.index_row(i),
                     pairs};
    }
    if (!nb) continue;
    int nexact;
    if (row_tally) {
      nexact = TWOD
          ? PeriShale::bond_rows_tally_2d(batch, nb, stride, out, scratch.data(), exact, tin, tl)
          : PeriShale::bond_rows_tally_3d(batch, nb, stride, out, scratch.data(), exact, tin, tl);
      if constexpr (GLOBAL)
        for (int b = 0; b < nb; b++)
          if (!exact[b]) tally.add_row(tl + PeriShale::TALLY_TERMS * b);
    } else {
      nexact = TWOD ? PeriShale::bond_rows_force_2d(batch, nb, stride, out, scratch.data(), exact)
                    : PeriShale::bond_rows_force_3d(batch, nb, stride, out, scratch.data(), exact);
    }
    for (int b = 0; b < nb; b++)
      if (!exact[b]) {
        f[rows[b]][0] += out[3 * b];
        f[rows[b]][1] += out[3 * b + 1];
        f[rows[b]][2] += out[3 * b + 2];
      }
    if (nexact)
      for (int b = 0; b < nb; b++)
        if (exact[b]) {
          if (exact_seen) exact_seen[rows[b]] = 1;
          exact_row<EVFLAG, TWOD>(rows[b], f, tally, dissipated, lost, scratch.data());
        }
  }
}

/* ----------------------------------------------------------------------
   short-range contact (only with "contact yes"): a repulsion between two
   particles without an intact bond between them (broken, cut by a
   pre-crack, or never bonded) closer than d = min(0.9 |x0_i - x0_j|,
   1.35 dx), as the PERI package's short-range force, so crack faces closing
   under compression do not pass through each other. Stiffness:
   contact_scale x the pair's peak modulus.
------------------------------------------------------------------------- */

template <int EVFLAG, class Tally>
void PairPeriShaleLoops::contact_loop(int iifrom, int iito, double **f, Tally &tally) const
{
  double *const *x = xrows;
  const PeriShale::BondModel &bmodel = *model;
  const double delta = bmodel.horizon();
  const double dmax = 1.35 * contact_dx;
  const int *first = contact->first.data();
  const int *cj = contact->j.data();
  const double *cd = contact->d.data();
  const int *ck = contact->k.data();
  int *const *jlocal = bonds->partner_index();

  const int *nbroken = bonds->nbroken_of();
  const int *free_first = contact->free_first.data();
  const int *cfree = contact->free.data();
  const int *nbroken_then = contact->nbroken.data();

  // each particle sums its own contacts, in the canonical order of its
  // candidates, and adds the sum to its force once
  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    const double ai = vfrac[i] * inv_h;
    double fi0 = 0.0, fi1 = 0.0, fi2 = 0.0;
    auto touch = [&](const int m) {
      const int j = cj[m];
      const int jtype = type[j];
      const double delx = x[i][0] - x[j][0];
      const double dely = x[i][1] - x[j][1];
      const double delz = x[i][2] - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      if (rsq >= dmax * dmax) return;
      const double dij = cd[m];
      const double r = sqrt(rsq);
      if (r >= dij || r <= 0.0) return;
      const double k = contact_scale * bmodel.peak_modulus(itype, jtype) / delta;
      const double fpair = k * (dij - r) / r;    // repulsive, per partner area
      const double aj = vfrac[j] * inv_h;
      fi0 += delx * fpair * aj;
      fi1 += dely * fpair * aj;
      fi2 += delz * fpair * aj;
      if (EVFLAG) {
        const double evdwl = eflag ? 0.25 * k * (dij - r) * (dij - r) * (ai + aj) : 0.0;
        tally(i, evdwl, fpair * ai * aj, delx, dely, delz);
      }
    };
    if (nbroken[i] == nbroken_then[ii]) {
      // no bond of i broke since the rebuild: its candidates that can touch
      // are those without a bond then (the same ones, in the same order, as
      // the full loop below visits)
      for (int q = free_first[ii]; q < free_first[ii + 1]; q++) touch(cfree[q]);
    } else {
      for (int m = first[ii]; m < first[ii + 1]; m++) {
        // only particles without an intact bond between them touch (the
        // bond loop, which ran before, has the bond states of this step)
        if (ck[m] >= 0 && jlocal[i][ck[m]] >= 0) continue;
        touch(m);
      }
    }
    f[i][0] += fi0;
    f[i][1] += fi1;
    f[i][2] += fi2;
  }
}

template <int EVFLAG, class Tally>
void PairPeriShaleLoops::run(int ifrom, int ito, int cfrom, int cto, double **f, Tally &tally,
                             double &dissipated, bigint &lost) const
{
  if (dimension == 2)
    bond_loop<EVFLAG, 1>(ifrom, ito, f, tally, dissipated, lost);
  else
    bond_loop<EVFLAG, 0>(ifrom, ito, f, tally, dissipated, lost);
  if (!contact) return;
    // (outside a parallel region this barrier binds to a team of one)
#if defined(_OPENMP)
#pragma omp barrier
#endif
  contact_loop<EVFLAG>(cfrom, cto, f, tally);
}

}    // namespace LAMMPS_NS

#endif

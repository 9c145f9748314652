/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The bond and contact loops of pair peri/shale, as templates shared by
   the serial style and the OpenMP style (which passes per-thread force
   arrays and tally functions).

   Every bond is stored at both of its particles. A bond whose two particles
   are both local is computed once (by the particle with the smaller tag) and
   acts on both; a bond to a ghost is computed on each rank that owns one end,
   for its own particle only. Both computations use the same arithmetic
   (x_j - x_i is the exact negative of x_i - x_j), so both ends of a bond
   always agree on whether it breaks, in serial and in parallel, with newton
   on or off, and no reverse communication is needed. The bond fix sorts
   each particle's entries at re-neighboring so that the bonds it computes
   come first, and the loop visits only those.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_PERI_SHALE_KERNEL_H
#define LMP_PAIR_PERI_SHALE_KERNEL_H

#include "atom.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "neigh_list.h"
#include "pair_peri_shale.h"

#include <cmath>

namespace LAMMPS_NS {

template <int EVFLAG, class Tally>
void PairPeriShale::bond_kernel(int ifrom, int ito, double **f, Tally &tally, double &dissipated,
                                bigint &lost)
{
  double **x = atom->x;
  const int *type = atom->type;
  const tagint *tag = atom->tag;
  const double *vfrac = atom->vfrac;
  const int nlocal = atom->nlocal;

  const int *nown = bonds->nown_of();
  tagint *const *partner = bonds->partner_tags();
  double *const *r0 = bonds->reference_length();
  int *const *jlocal = bonds->partner_index();
  const int *nofail = bonds->nofail_flags();
  const double inv_h = inv_thickness();
  const double inv_delta = 1.0 / delta;

  // only the bonds particle i computes: its first nown[i] entries (intact,
  // to a ghost or to a local particle with a larger tag, as sorted by the
  // bond fix at re-neighboring; entries broken since then are skipped)
  for (int i = ifrom; i < ito; i++) {
    const int itype = type[i];
    const double ai = vfrac[i] * inv_h;
    const tagint itag = tag[i];
    tagint *ipartner = partner[i];
    const int *ij = jlocal[i];
    const double *ir0 = r0[i];
    const int jnum = nown[i];
    const double xi0 = x[i][0], xi1 = x[i][1], xi2 = x[i][2];
    const double *cpeak_i = cpeak[itype];
    const double *scrit_i = scrit[itype];
    double fi0 = 0.0, fi1 = 0.0, fi2 = 0.0;

    for (int k = 0; k < jnum; k++) {
      tagint jtag;
      // (another thread may break this copy of a bond it owns: atomic)
#if defined(_OPENMP)
#pragma omp atomic read
#endif
      jtag = ipartner[k];
      if (jtag <= 0) continue;    // broken
      const int j = ij[k];
      if (j < 0) {
        // partner no longer within reach of this rank: the bond is lost
        ipartner[k] = -jtag;
        bonds->count_lost(i);
        lost++;
        continue;
      }
      const bool jlocal_atom = j < nlocal;

      const double delx = x[j][0] - xi0;
      const double dely = x[j][1] - xi1;
      const double delz = x[j][2] - xi2;
      const double r = sqrt(delx * delx + dely * dely + delz * delz);
      const double xi = ir0[k];
      const double dr = r - xi;    // stretch s = dr / xi, divided only where needed
      const int jtype = type[j];
      const double aj = vfrac[j] * inv_h;
      const double c = cpeak_i[jtype] * (1.0 - xi * inv_delta);

      if (dr > scrit_i[jtype] * xi && !(nofail[i] | nofail[j])) {
        // both parallel halves of the bond break together, at both ends
        const double w = PeriShale::bond_energy(c, PeriShale::bond_stretch(r, xi), xi);
        dissipated += (jlocal_atom ? 1.0 : 0.5) * w * ai * aj;
        ipartner[k] = -jtag;
        bonds->count_break(i, vfrac[j]);
        if (jlocal_atom) bonds->break_reverse_copy(j, itag, vfrac[i]);
        continue;
      }

      // force density per partner area: c s / r
      const double fbond = (r > 0.0) ? c * dr / (xi * r) : 0.0;
      fi0 += fbond * delx * aj;
      fi1 += fbond * dely * aj;
      fi2 += fbond * delz * aj;
      if (jlocal_atom) {
        f[j][0] -= fbond * delx * ai;
        f[j][1] -= fbond * dely * ai;
        f[j][2] -= fbond * delz * ai;
      }

      if (EVFLAG) {
        // energy as density (like the kinetic energy under atom_style peri);
        // virial from the physical pair force (per unit thickness in 2d)
        const double evdwl = eflag_either ? 0.5 * PeriShale::bond_energy(c, dr / xi, xi) * (ai + aj)
                                          : 0.0;
        tally(i, j, nlocal, 0, evdwl, -fbond * ai * aj, -delx, -dely, -delz);
      }
    }
    f[i][0] += fi0;
    f[i][1] += fi1;
    f[i][2] += fi2;
  }
}

/* ----------------------------------------------------------------------
   short-range contact (only with "contact yes"): a repulsion between any
   two particles closer than d = min(0.9 |x0_i - x0_j|, 1.35 dx), as in the
   PERI package, so crack faces closing under compression do not pass
   through each other. Stiffness: contact_scale x the pair's peak modulus.
------------------------------------------------------------------------- */

template <int EVFLAG, class Tally>
void PairPeriShale::contact_kernel(int iifrom, int iito, double **f, Tally &tally)
{
  double **x = atom->x;
  const int *type = atom->type;
  const double *vfrac = atom->vfrac;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const double inv_h = inv_thickness();
  const double dmax = 1.35 * contact_dx;
  const int *first = contact_first.data();
  const int *cj = contact_j.data();
  const double *cd = contact_d.data();

  for (int ii = iifrom; ii < iito; ii++) {
    const int i = list->ilist[ii];
    const int itype = type[i];
    for (int m = first[ii]; m < first[ii + 1]; m++) {
      const int j = cj[m];
      const int jtype = type[j];
      const double delx = x[i][0] - x[j][0];
      const double dely = x[i][1] - x[j][1];
      const double delz = x[i][2] - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      if (rsq >= dmax * dmax) continue;
      const double dij = cd[m];
      const double r = sqrt(rsq);
      if (r >= dij || r <= 0.0) continue;
      const double k = contact_scale * cpeak[itype][jtype] / delta;
      const double fpair = k * (dij - r) / r;    // repulsive, per partner area
      const double ai = vfrac[i] * inv_h, aj = vfrac[j] * inv_h;
      f[i][0] += delx * fpair * aj;
      f[i][1] += dely * fpair * aj;
      f[i][2] += delz * fpair * aj;
      if (newton_pair || j < nlocal) {
        f[j][0] -= delx * fpair * ai;
        f[j][1] -= dely * fpair * ai;
        f[j][2] -= delz * fpair * ai;
      }
      if (EVFLAG) {
        const double evdwl = eflag_either ? 0.25 * k * (dij - r) * (dij - r) * (ai + aj) : 0.0;
        tally(i, j, nlocal, newton_pair, evdwl, fpair * ai * aj, delx, dely, delz);
      }
    }
  }
}

}    // namespace LAMMPS_NS

#endif

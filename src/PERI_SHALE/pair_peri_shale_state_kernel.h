/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The state-based loops of pair peri/shale (every bonded material with a
   Poisson ratio: the linear peridynamic solid of peri_shale_lps.h), as
   templates shared by the serial style and the OpenMP style. Two passes
   per force call, each over a particle's entries in their canonical order:

     states  break the bonds stretched beyond their critical stretch (both
             ends compute the same length, as in the bond-based loops),
             then the particle's dilatation theta from its intact bonds and
             its two coefficients a = beta theta / m, b = d (d + 2) mu / m
             (the energy its broken bonds released is counted);
     forces  after the coefficients of the ghosts came from their owners
             (forward communication): the pair force density of each intact
             bond, ((b_i + b_j) w e + (a_i + a_j) w xi) A_j along it, the
             sum of the two ends' force states (t = b w e + a w xi).

   Each particle writes its own entries and its own force only, so the
   result is bitwise the same on any rank count, thread count and after a
   restart (the ghosts' coefficients are their owners' bits, and b_i + b_j
   is b_j + b_i). The row sums are the vectorised ones of
   peri_shale_state_rows.h; the breaking decisions and the tallies scalar.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_PERI_SHALE_STATE_KERNEL_H
#define LMP_PAIR_PERI_SHALE_STATE_KERNEL_H

#include "pair_peri_shale_kernel.h"
#include "peri_shale_lps.h"
#include "peri_shale_state_rows.h"

#include <cmath>
#include <vector>

namespace LAMMPS_NS {

// per local and ghost particle, 3 numbers: a, b (above) and theta
struct PairPeriShaleStateLoops {
  const PairPeriShaleLoops &l;
  const double *wvol;    // weighted volume of each local particle
  double *coef;          // 3 per local and ghost particle

  // the states of particles [ifrom, ito): bonds break, coefficients set
  template <int TWOD> void states(int ifrom, int ito, double &dissipated, bigint &lost) const;
  // the forces of particles [ifrom, ito) (after the ghosts' coefficients
  // came); EVFLAG: energy density and virial through tally
  template <int EVFLAG, int TWOD, class Tally>
  void forces(int ifrom, int ito, double **f, Tally &tally) const;
  // row i as the state rows read it (peri_shale_state_rows.h)
  PeriShale::StateRow row(int i) const
  {
    FixPeriShaleBonds *b = l.bonds;
    return {b->npartner_of()[i],
            b->partner_index()[i],
            b->reference_length()[i],
            b->bond_stiffness()[i],
            l.x,
            i};
  }
};

template <int TWOD>
void PairPeriShaleStateLoops::states(int ifrom, int ito, double &dissipated, bigint &lost) const
{
  const double *const xx = l.x;
  const PeriShale::BondModel &bmodel = *l.model;
  FixPeriShaleBonds *bonds = l.bonds;
  const tagint *ids = bonds->list_ids();
  const int *nofail = bonds->nofail_flags();
  const int stride = bonds->max_partner();
  std::vector<double> len(stride + PeriShale::BOND_LANES),
      scratch(PeriShale::state_row_scratch(stride));
  const double d = TWOD ? 2.0 : 3.0;
  for (int i = ifrom; i < ito; i++) {
    const int it = l.type[i];
    const PeriShale::LpsModuli &km = bmodel.lps_moduli_of(it);
    const double *sc_i = bmodel.breaking_stretches(it);
    const double smin = bmodel.min_breaking_stretch(it);
    const double m = wvol[i];
    const PeriShale::StateRow r = row(i);
    int *ij = bonds->partner_index()[i];
    // the lengths and sums in one pass where no entry may break (the row's
    // smallest breaking stretch), else the decisions first
    double pqr[3];
    double pb = 0.0, qb = 0.0, rb = 0.0;
    bool changed = false, broke = false;
    const int inofail = nofail[i];
    const int suspect = PeriShale::state_row_states(r, TWOD ? 2 : 3, smin, l.reach, len.data(),
                                                    scratch.data(), pqr);
    for (int k = 0; suspect && k < r.n; k++) {
      const int j = ij[k];
      if (j < 0) continue;
      const double xi = r.xi[k], lk = len[k];
      if (!(lk > l.reach) && !PeriShale::BondModel::breaks(lk, xi, smin)) continue;
      if (lk > l.reach) {
        // (beyond the reach every decomposition sees: lost, as bond-based)
        if (l.log_breaks) l.log_break(i, j, lk, xi, 1);
        ij[k] = -static_cast<int>(ids[j]);
        changed = true;
        lost++;
        continue;
      }
      if (PeriShale::BondModel::breaks(lk, xi, sc_i[l.type[j]]) && !(inofail | nofail[j]) &&
          !l.freeze) {
        const double e = lk - xi, wa = r.wa[k];
        pb += wa * e * e;
        qb += wa * xi * e;
        rb += wa * xi * xi;
        if (l.log_breaks) l.log_break(i, j, lk, xi, 0);
        ij[k] = -static_cast<int>(ids[j]);
        changed = broke = true;
      }
    }
    if (suspect) PeriShale::state_row_sums(r, len.data(), scratch.data(), pqr);
    const double theta = (m > 0.0) ? d * pqr[1] / m : 0.0;
    coef[3 * i] = (m > 0.0) ? PeriShale::lps_dilatation_coefficient(km) * theta / m : 0.0;
    coef[3 * i + 1] = (m > 0.0) ? d * (d + 2.0) * km.shear / m : 0.0;
    coef[3 * i + 2] = theta;
    if (broke) {
      // the particle's strain energy with its broken bonds and without
      const double before =
          PeriShale::lps_energy_density_of_sums(km, m, pqr[0] + pb, pqr[1] + qb, pqr[2] + rb);
      const double after = PeriShale::lps_energy_density_of_sums(km, m, pqr[0], pqr[1], pqr[2]);
      dissipated += (before - after) * l.vfrac[i] * l.inv_h;
    }
    if (changed) bonds->recount_row(i);
    (void) xx;
  }
}

template <int EVFLAG, int TWOD, class Tally>
void PairPeriShaleStateLoops::forces(int ifrom, int ito, double **f, Tally &tally) const
{
  const double *const xx = l.x;
  const PeriShale::BondModel &bmodel = *l.model;
  const int stride = l.bonds->max_partner();
  std::vector<double> scratch(PeriShale::state_row_scratch(stride)),
      len(EVFLAG ? stride + PeriShale::BOND_LANES : 0);
  for (int i = ifrom; i < ito; i++) {
    const PeriShale::StateRow r = row(i);
    double out[3];
    PeriShale::state_row_force(r, TWOD ? 2 : 3, coef, scratch.data(), out);
    f[i][0] += out[0];
    f[i][1] += out[1];
    f[i][2] += out[2];
    if (!EVFLAG) continue;
    // the tallies: each bond's virial (this end's half), the particle's
    // energy density whole (the tally halves it)
    const double ai = coef[3 * i], bi = coef[3 * i + 1];
    const double vi = l.vfrac[i] * l.inv_h;
    const double xi0 = xx[3 * i], xi1 = xx[3 * i + 1], xi2 = xx[3 * i + 2];
    for (int k = 0; k < r.n; k++) {
      const int j = r.j[k];
      if (j < 0) continue;
      const double dx = xx[3 * j] - xi0, dy = xx[3 * j + 1] - xi1;
      const double dz = TWOD ? 0.0 : xx[3 * j + 2] - xi2;
      const double rr = sqrt(dx * dx + dy * dy + dz * dz);
      if (!(rr > 0.0)) continue;
      const double e = rr - r.xi[k];
      const double fk = ((bi + coef[3 * j + 1]) * e + (ai + coef[3 * j]) * r.xi[k]) * r.wa[k] / rr;
      tally(i, 0.0, -fk * vi, -dx, -dy, -dz);
    }
    if (l.eflag) {
      const double m = wvol[i];
      double pqr[3];
      PeriShale::state_row_lengths(r, TWOD ? 2 : 3, len.data());
      PeriShale::state_row_sums(r, len.data(), scratch.data(), pqr);
      const double w = (m > 0.0) ? PeriShale::lps_energy_density_of_sums(
                                       bmodel.lps_moduli_of(l.type[i]), m, pqr[0], pqr[1], pqr[2])
                                 : 0.0;
      tally(i, 2.0 * w, 0.0, 0.0, 0.0, 0.0);
    }
  }
}

}    // namespace LAMMPS_NS

#endif

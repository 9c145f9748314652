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
   is b_j + b_i). No rows, no blocks: every entry in the exact loop.
------------------------------------------------------------------------- */

#ifndef LMP_PAIR_PERI_SHALE_STATE_KERNEL_H
#define LMP_PAIR_PERI_SHALE_STATE_KERNEL_H

#include "pair_peri_shale_kernel.h"
#include "peri_shale_lps.h"

#include <cmath>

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
};

template <int TWOD>
void PairPeriShaleStateLoops::states(int ifrom, int ito, double &dissipated, bigint &lost) const
{
  const double *const xx = l.x;
  const PeriShale::BondModel &bmodel = *l.model;
  FixPeriShaleBonds *bonds = l.bonds;
  const tagint *ids = bonds->list_ids();
  const int *nofail = bonds->nofail_flags();
  const int *npartner = bonds->npartner_of();
  int *const *jlocal = bonds->partner_index();
  double *const *r0 = bonds->reference_length();
  const double delta = bmodel.horizon();
  const double d = TWOD ? 2.0 : 3.0;
  for (int i = ifrom; i < ito; i++) {
    const int it = l.type[i];
    const PeriShale::LpsModuli &km = bmodel.lps_moduli_of(it);
    const double *sc_i = bmodel.breaking_stretches(it);
    const double m = wvol[i];
    int *ij = jlocal[i];
    const double *ir0 = r0[i];
    const int inofail = nofail[i];
    const double xi0 = xx[3 * i], xi1 = xx[3 * i + 1], xi2 = xx[3 * i + 2];
    // the family sums of the intact bonds and of those that break now
    double p = 0.0, q = 0.0, r = 0.0, pb = 0.0, qb = 0.0, rb = 0.0;
    bool changed = false, broke = false;
    for (int k = 0; k < npartner[i]; k++) {
      const int j = ij[k];
      if (j < 0) continue;
      const double dx = xx[3 * j] - xi0, dy = xx[3 * j + 1] - xi1;
      const double dz = TWOD ? 0.0 : xx[3 * j + 2] - xi2;
      const double len = sqrt(dx * dx + dy * dy + dz * dz);
      const double xi = ir0[k];
      if (len > l.reach) {
        // (beyond the reach every decomposition sees: lost, as bond-based)
        if (l.log_breaks) l.log_break(i, j, len, xi, 1);
        ij[k] = -static_cast<int>(ids[j]);
        changed = true;
        lost++;
        continue;
      }
      const double e = len - xi;
      const double wa = PeriShale::lps_influence(xi, delta) * l.vfrac[j] * l.inv_h;
      if (PeriShale::BondModel::breaks(len, xi, sc_i[l.type[j]]) && !(inofail | nofail[j]) &&
          !l.freeze) {
        pb += wa * e * e;
        qb += wa * xi * e;
        rb += wa * xi * xi;
        if (l.log_breaks) l.log_break(i, j, len, xi, 0);
        ij[k] = -static_cast<int>(ids[j]);
        changed = broke = true;
        continue;
      }
      p += wa * e * e;
      q += wa * xi * e;
      r += wa * xi * xi;
    }
    const double theta = (m > 0.0) ? d * q / m : 0.0;
    coef[3 * i] = (m > 0.0) ? PeriShale::lps_dilatation_coefficient(km) * theta / m : 0.0;
    coef[3 * i + 1] = (m > 0.0) ? d * (d + 2.0) * km.shear / m : 0.0;
    coef[3 * i + 2] = theta;
    if (broke) {
      // the particle's strain energy with its broken bonds and without
      const double before = PeriShale::lps_energy_density_of_sums(km, m, p + pb, q + qb, r + rb);
      const double after = PeriShale::lps_energy_density_of_sums(km, m, p, q, r);
      dissipated += (before - after) * l.vfrac[i] * l.inv_h;
    }
    if (changed) bonds->recount_row(i);
  }
}

template <int EVFLAG, int TWOD, class Tally>
void PairPeriShaleStateLoops::forces(int ifrom, int ito, double **f, Tally &tally) const
{
  const double *const xx = l.x;
  const PeriShale::BondModel &bmodel = *l.model;
  FixPeriShaleBonds *bonds = l.bonds;
  const int *npartner = bonds->npartner_of();
  int *const *jlocal = bonds->partner_index();
  double *const *r0 = bonds->reference_length();
  const double delta = bmodel.horizon();
  for (int i = ifrom; i < ito; i++) {
    const int *ij = jlocal[i];
    const double *ir0 = r0[i];
    const double ai = coef[3 * i], bi = coef[3 * i + 1];
    const double vi = l.vfrac[i] * l.inv_h;
    const double xi0 = xx[3 * i], xi1 = xx[3 * i + 1], xi2 = xx[3 * i + 2];
    double f0 = 0.0, f1 = 0.0, f2 = 0.0, p = 0.0, q = 0.0, r = 0.0;
    for (int k = 0; k < npartner[i]; k++) {
      const int j = ij[k];
      if (j < 0) continue;
      const double dx = xx[3 * j] - xi0, dy = xx[3 * j + 1] - xi1;
      const double dz = TWOD ? 0.0 : xx[3 * j + 2] - xi2;
      const double len = sqrt(dx * dx + dy * dy + dz * dz);
      const double xi = ir0[k];
      const double e = len - xi;
      const double wa = PeriShale::lps_influence(xi, delta) * l.vfrac[j] * l.inv_h;
      const double fmag = (bi + coef[3 * j + 1]) * e * wa + (ai + coef[3 * j]) * xi * wa;
      const double fk = (len > 0.0) ? fmag / len : 0.0;
      f0 += fk * dx;
      f1 += fk * dy;
      f2 += fk * dz;
      if (EVFLAG) {
        p += wa * e * e;
        q += wa * xi * e;
        r += wa * xi * xi;
        tally(i, 0.0, -fk * vi, -dx, -dy, -dz);
      }
    }
    f[i][0] += f0;
    f[i][1] += f1;
    f[i][2] += f2;
    if (EVFLAG && l.eflag) {
      // the particle's energy density, tallied whole (the tally halves it)
      const double m = wvol[i];
      const double w = (m > 0.0)
          ? PeriShale::lps_energy_density_of_sums(bmodel.lps_moduli_of(l.type[i]), m, p, q, r)
          : 0.0;
      tally(i, 2.0 * w, 0.0, 0.0, 0.0, 0.0);
    }
  }
}

}    // namespace LAMMPS_NS

#endif

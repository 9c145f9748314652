/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The state-based model's row sums (peri_shale_lps.h), vectorised as the
   bond rows are: each entry's terms first, in a loop without branches,
   then summed in BOND_LANES lanes (entry k in lane k mod 8) and the lanes
   in a fixed tree, so the bits do not depend on the instruction set the
   dispatcher picks (every clone rounds as the baseline: no fused
   multiply-add). No LAMMPS header.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_STATE_ROWS_H
#define LMP_PERI_SHALE_STATE_ROWS_H

namespace PeriShale {

// One row of a particle's entries for the state-based model.
struct StateRow {
  int n;               // number of entries
  const int *j;        // local index of each partner, < 0 when broken or lost
  const double *xi;    // reference lengths
  const double *wa;    // the influence times the partner's area or volume, w(xi) A_j
  const double *x;     // positions, 3 per atom (LAMMPS's x[0])
  int i;               // the particle itself
};

// scratch doubles the functions below need for a row of up to n entries
int state_row_scratch(int n);

// The length of every entry (any value for broken ones) into len.
void state_row_lengths(const StateRow &row, int dimension, double *len);

// The family sums of the intact entries from their lengths: pqr[0] = P =
// sum w e^2 A, pqr[1] = Q = sum w xi e A, pqr[2] = R = sum w xi^2 A (e =
// len - xi).
void state_row_sums(const StateRow &row, const double *len, double *scratch, double *pqr);

// The lengths and, when no intact entry may break or be lost (none longer
// than xi (1 + smin) or than reach), the sums of state_row_sums; returns 1
// (sums not computed) when one may: the caller decides, then sums.
int state_row_states(const StateRow &row, int dimension, double smin, double reach, double *len,
                     double *scratch, double *pqr);

// The force density of the row's intact entries on particle i: the sum of
// ((b_i + b_j) e + (a_i + a_j) xi) w A_j / r times the bond vector, with a
// and b of every particle in coef (3 per atom: a, b, theta).
void state_row_force(const StateRow &row, int dimension, const double *coef, double *scratch,
                     double *f);

}    // namespace PeriShale

#endif

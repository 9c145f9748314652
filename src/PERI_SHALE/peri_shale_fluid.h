/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   Fluid pressure in cracks (fix peri/shale/fluid), as pure functions.

   The crack volume is a sum over the wetted broken bonds, each counted
   once,
       V = sum_(ij) beta_ij a_i a_j (|y_j - y_i| - |xi_ij|),
   (a = particle volume, per unit thickness in 2d), and the pressure p does
   the work p dV: the force on particle i is p dV/dy_i, i.e. the force
   density
       f_i = p sum_j beta_ij a_j e_ij,   e_ij = (y_i - y_j) / |y_i - y_j|,
   equal and opposite on the two ends of each bond. beta makes V the
   volume between the faces: a flat crack opened by w has V = w per unit
   of crack area. Counting the bonds that cross a unit area of a plane
   with normal n (a lattice plane: a bond xi crosses xi.n / dx of the
   rows of particles) gives beta = 1 / sum_(j, xi.n > 0) a_j (xi.n)^2/|xi|,
   and since the family is symmetric (square, cubic lattices and the
   continuum alike) sum_j a_j xi xi^T / |xi| is isotropic, so
       beta_i = 2 d / S_i,   S_i = sum_j a_j |xi_ij|
   over the particle's reference family, whatever the crack's direction
   (continuum: beta = 6 / (pi delta^3) in 2d, 6 / (pi delta^4) in 3d).
   A bond uses beta_ij = 4 d / (S_i + S_j), symmetric.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_FLUID_H
#define LMP_PERI_SHALE_FLUID_H

namespace PeriShale {

// beta of a wetted bond from its two ends' sums S = sum_j a_j |xi| (d: 2 or 3)
inline double fluid_bond_weight(int dim, double si, double sj)
{
  return 4.0 * dim / (si + sj);
}

// the crack-face area of a flat crack per unit of sum_(ij) beta a_i a_j |xi|
// over its broken bonds (continuum family: 2d pi / (3 delta), a length per
// unit thickness; 3d 5 / (6 delta))
double fluid_area_factor(int dim, double delta);

// volume control: the pressure that makes the crack volume after the next
// step equal to `target`, from the volume now, its drift under the other
// forces over the step (dV/dy . the step's displacement without the
// pressure) and its response to the pressure (dV/dp over the step: dt^2
// sum_i a_i |g_i|^2 / rho_i); never negative (the fluid holds no tension:
// where the crack opens faster than fluid comes in, it lags)
double fluid_volume_pressure(double target, double volume, double drift, double response);

// closed forms (E' = E in plane stress, E / (1 - nu^2) in plane strain):
// Sneddon's straight crack of length 2a under uniform pressure p in an
// infinite plate, volume per unit thickness 2 pi p a^2 / E'
double sneddon_crack_volume(double p, double a, double eprime);
// the same crack in a row of collinear cracks of period 2b (infinite
// height), from K = p sqrt(2b tan(pi a / 2b)) (Koiter 1959; Tada, Paris and
// Irwin 2000) and dV/da = 4 K^2 / (E' p):
// V = -16 p b^2 ln cos(pi a / 2b) / (pi E')
double periodic_crack_volume(double p, double a, double b, double eprime);
// the pressure at which the crack grows (K_I = p sqrt(pi a) = K_IC)
double critical_pressure(double kic, double a);
// toughness-dominated KGD growth under volume control: half-length and
// pressure for an injected volume V (per unit thickness)
double kgd_half_length(double volume, double eprime, double kic);
double kgd_pressure(double volume, double eprime, double kic);

}    // namespace PeriShale

#endif

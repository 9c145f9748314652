/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   Adaptive dynamic relaxation (Underwood 1983, in Computational Methods
   for Transient Analysis; for peridynamics Kilic and Madenci, Theor. Appl.
   Fract. Mech. 53 (2010) 194-204): the static equilibrium of a load step
   as the steady state of a fictitious, critically damped dynamics, with a
   fictitious density that makes the time step stable and a damping
   coefficient found at every step from the body's current lowest
   frequency (Rayleigh's quotient of the local diagonal stiffness). Pure
   functions; the fix (fix_peri_shale_adr) sums the quotient over all
   particles. No LAMMPS header.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_ADR_H
#define LMP_PERI_SHALE_ADR_H

#include <cmath>

namespace PeriShale {

// The fictitious density of a particle of density rho that makes dt stable
// with margin `safety` (>= 1) against the reference stable time step
// dt_ref (Silling and Askari's, the smallest of the body): rho safety
// (dt / dt_ref)^2, so that dt^2 <= 2 Lambda / S_i for every particle.
inline double adr_density(double rho, double dt, double dt_ref, double safety)
{
  return rho * safety * (dt / dt_ref) * (dt / dt_ref);
}

// One component's terms of Rayleigh's quotient u K u / u u with the local
// diagonal stiffness K = -(a_now - a_before) / (dt v_half) (a = force /
// fictitious density): its numerator term (0 where v_half is 0).
inline double adr_quotient_term(double u, double a_now, double a_before, double dt, double v_half)
{
  if (v_half == 0.0) return 0.0;
  return -u * u * (a_now - a_before) / (dt * v_half);
}

// The damping coefficient c = 2 sqrt(num / den) (1/s; 0 when the quotient
// is not positive), at most 2 / dt (the velocity update's factor 2 - c dt
// stays >= 0: critical damping at the highest frequency the step resolves).
inline double adr_damping(double num, double den, double dt)
{
  if (!(num > 0.0) || !(den > 0.0)) return 0.0;
  return std::fmin(2.0 * std::sqrt(num / den), 2.0 / dt);
}

// The half-step velocity after a step: ((2 - c dt) v + 2 dt a) / (2 + c dt),
// with a = force / fictitious density (Kilic and Madenci, Eq. 31).
inline double adr_velocity(double v_half, double a, double c, double dt)
{
  return ((2.0 - c * dt) * v_half + 2.0 * dt * a) / (2.0 + c * dt);
}

}    // namespace PeriShale

#endif

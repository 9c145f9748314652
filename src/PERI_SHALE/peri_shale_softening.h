/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The bilinear softening bond law, as small pure functions: a bond is
   linear elastic up to the stretch s0 of the tensile strength, then its
   force falls linearly to zero at the stretch s1 where the work done on it
   makes up the fracture energy (the bilinear micro-potential of the
   quasi-brittle peridynamic literature: Gerstle, Sau and Silling 2007,
   Nucl. Eng. Des. 237; Niazi, Chen and Bobaru 2021, Theor. Appl. Fract.
   Mech. 112, 102855). Damage is a history variable: kappa, the largest
   stretch the bond has reached beyond s0; a bond that unloads goes back to
   the origin along its secant (stiffness (1 - d) c), keeps its damage and
   softens again only beyond kappa. The calibration (derived on the pair
   style's doc page):
     * s0 s1 = sc^2, where sc is the paper's brittle critical stretch for
       the same G0 (the energy dissipated per bond is c xi s0 s1 / 2 against
       c xi sc^2 / 2), so the fracture energy is G0 as in the brittle law;
     * s0 from the strength: the peak of the homogeneous uniaxial-stress
       response of the bond family (lateral stress free) is the strength.
   No LAMMPS header.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_SOFTENING_H
#define LMP_PERI_SHALE_SOFTENING_H

#include "peri_shale_physics.h"

namespace PeriShale {

// The factor 1 - d of a bond's stiffness after it reached the stretch kappa
// (1 for kappa <= s0; 0 for kappa >= s1): on the softening branch the force
// c (1 - d) kappa equals c s0 (s1 - kappa) / (s1 - s0).
inline double softening_factor(double s0, double s1, double kappa)
{
  if (!(kappa > s0)) return 1.0;
  if (!(kappa < s1)) return 0.0;
  return s0 * (s1 - kappa) / (kappa * (s1 - s0));
}

// The energy a bond of micro-modulus c and reference length xi has
// dissipated once it reached kappa (J/m^4 in 2d, J/m^6 in 3d, as the
// micro-potential): the work along the envelope less the energy its secant
// stores, c xi s0 s1 (kappa - s0) / (2 (s1 - s0)); c xi s0 s1 / 2 (the
// whole) at s1.
double softening_dissipation(double c, double xi, double s0, double s1, double kappa);

// The homogeneous response to a uniaxial stress along x (the other normal
// stresses zero) of a body whose every bond follows the law, loaded
// monotonically to the axial strain eps: the axial stress (Pa), for the
// conical micro-modulus of peak c0 and horizon delta. (Before the peak no
// bond unloads, so kappa is the current stretch; the unit test checks this
// against a history-tracking load path.)
double uniaxial_stress(Model model, double c0, double delta, double s0, double s1, double eps);

// The largest stress of that response (Pa); with s1 = s0 (the brittle law)
// it is E2 s0, E2 = the family's uniaxial-stress modulus.
double peak_uniaxial_stress(Model model, double c0, double delta, double s0, double s1);

// The family's uniaxial-stress modulus (Pa): E in plane stress and 3d,
// E / (1 - nu^2) = 16 E / 15 in plane strain (the bond lattice's in-plane
// Poisson ratio is 1/3 whatever the calibration).
double uniaxial_modulus(Model model, double c0, double delta);

// The softening law of a bond of peak micro-modulus c0 and brittle critical
// stretch sc that is to carry the tensile strength `strength` (Pa): s0 and
// s1 = sc^2 / s0, with the peak uniaxial stress equal to the strength (to
// 1e-9 relative). The strength must lie in (0, uniaxial_modulus sc]: the
// brittle bond of the same G0 is the strongest one (s0 = s1 = sc); throws
// std::invalid_argument naming the bound otherwise.
struct SofteningLaw {
  double s0 = 0.0, s1 = 0.0;
};
SofteningLaw softening_law(Model model, double c0, double delta, double sc, double strength);
// (the same, found again: softening_law() keeps what it found)
SofteningLaw find_softening_law(Model model, double c0, double delta, double sc, double strength);

// The largest strength a softening bond of that c0 and sc can carry (Pa):
// uniaxial_modulus * sc.
double max_softening_strength(Model model, double c0, double delta, double sc);

}    // namespace PeriShale

#endif

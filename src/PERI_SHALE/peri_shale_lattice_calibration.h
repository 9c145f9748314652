/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The calibration against the discrete family (pair_style peri/shale ...
   calibrate lattice). The paper's constants are calibrated against
   integrals over the horizon; a bulk particle of a square (2d) or simple
   cubic (3d) lattice sums its bonds instead, and that sum misses the
   integral by a few per cent in a way that jumps with m = delta/dx (and
   is anisotropic: the lattice's four-fold symmetry). This corrects each
   bond by two factors of its direction n:

     stiffness  c_b -> c_b L(n),  L(n) = 1 + sum_J x_J m_J(n)

   over the degree-4 monomials m_J of n (5 in 2d, 15 in 3d; on the unit
   circle or sphere they span the harmonics of degree 0, 2 and 4, which is
   exactly what a fully symmetric fourth-order tensor sees), chosen so that
   the lattice's stiffness tensor C_ijkl = 1/2 sum_b c_b L_b xi_b a n_i n_j
   n_k n_l equals the continuum's, component by component (a linear system
   in x, solved by Eigen's complete orthogonal decomposition: the smallest
   correction where the lattice's directions cannot tell some harmonics
   apart, with the residual reported);

     energy  w_break,b -> w_break,b mu(n),  mu(n) = sum_l mu_l n_l^2

   chosen so that breaking every bond across a straight cut normal to each
   lattice axis costs the continuum's fracture energy G(axis). The bond's
   critical stretch takes sqrt(mu / L) (so that L leaves its energy alone).
   The continuum targets are the integrals of the model's own direction
   factors (g for the stiffness, h = g q^2 for the energy) over the circle
   or sphere by Gauss-Legendre and trapezoidal quadrature, exact for these
   polynomials. Derived on the pair style's doc page. No LAMMPS header.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_LATTICE_CALIBRATION_H
#define LMP_PERI_SHALE_LATTICE_CALIBRATION_H

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace PeriShale {

// The lattice the calibration is for: its spacing dx (m) and a partner's
// area (2d, m^2) or volume (3d, m^3); dx = 0: the continuum calibration.
struct LatticeSpec {
  double dx = 0.0;
  double cell = 0.0;
  bool on() const { return dx > 0.0; }
};

// The partners of a bulk particle of the square (dim 2) or simple cubic
// (dim 3) lattice of spacing dx: every offset within the horizon by the
// family builder's rule (|xi| <= delta (1 + 1e-10)), in a fixed order.
std::vector<std::array<double, 3>> lattice_family(int dim, double dx, double delta);

// A direction function of the bond model: its value for the unit vector n
using DirectionFunction = std::function<double(const double *n)>;

struct LatticeCorrection {
  int dim = 0;                                  // 0: none (both factors 1)
  std::array<double, 15> x{};                   // L's coefficients (5 used in 2d)
  std::array<double, 3> mu{{1.0, 1.0, 1.0}};    // mu's (2 used in 2d)
  // the continuum's tensor (its monomial moments, Pa/c0 units), the
  // lattice's before and after, and the cut energies along each axis
  std::array<double, 15> target{}, before{}, after{};
  std::array<double, 3> g_target{}, g_before{}, g_after{};
  int partners = 0;    // the bulk family's size
  // the largest |after - target| over the components, relative to C11
  // (the moment of n_1^4): what the lattice cannot reach
  double residual = 0.0;
  double min_factor = 1.0;    // the smallest L or mu over the family's bonds
};

// The correction for a bond family with stiffness direction factor g(n)
// and critical-energy direction factor h(n) (1 and 1 for an isotropic
// material) on the lattice `spec`, horizon delta (dim 2 or 3). Throws
// std::invalid_argument when the lattice has no partner, or a factor
// would not be positive on some bond.
LatticeCorrection lattice_correction(int dim, double delta, const LatticeSpec &spec,
                                     const DirectionFunction &g, const DirectionFunction &h);

// L(n) and mu(n) for the unit vector n (1 for a correction of dim 0)
double lattice_stiffness_factor(const LatticeCorrection &c, const double *n);
double lattice_energy_factor(const LatticeCorrection &c, const double *n);

// The components of the fully symmetric tensor that the lattice cannot
// hold (|after - target| above `tol` times C11), as "C1112 asked A GPa,
// nearest B GPa" items joined by "; " (empty when all are reached); the
// moments times `scale` are the tensor in Pa (scale = c0/2 of the type)
std::string unreached_components(const LatticeCorrection &c, double scale, double tol);

// The degree-4 monomials of n in the correction's order: 5 in 2d (n1^a
// n2^(4-a), a = 4..0), 15 in 3d (n1^a n2^b n3^c, a + b + c = 4, a then b
// descending); returns how many
int degree4_monomials(int dim, const double *n, double *m);

}    // namespace PeriShale

#endif

/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   Strain from the peridynamic shape tensor and the classical stress of
   that strain, as pure functions (Eigen fixed-size matrices, no LAMMPS).
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_STRAIN_H
#define LMP_PERI_SHALE_STRAIN_H

#include "peri_shale_physics.h"

#include <Eigen/Core>

namespace PeriShale {

// Accumulates the shape tensor K = sum w xi (x) xi and the deformed
// tensor N = sum w y (x) xi over the bonds of one particle (xi reference,
// y current bond vector, w = influence x partner volume); the deformation
// gradient is F = N K^-1.
class ShapeTensor {
 public:
  explicit ShapeTensor(int dimension);
  void add_bond(const Eigen::Vector3d &xi, const Eigen::Vector3d &y, double weight);
  // false if K is singular (too few independent intact bonds); F is then I
  bool deformation_gradient(Eigen::Matrix3d &F) const;

 private:
  int dim;
  Eigen::Matrix3d K, N;
};

// Small strain sym(F) - I.
Eigen::Matrix3d small_strain(const Eigen::Matrix3d &F);

// Linear-elastic stress of a strain for a dimension model (nu from the
// model): plane stress (sigma_zz = 0), plane strain (eps_zz = 0), 3d.
Eigen::Matrix3d hooke_stress(Model model, double youngs_modulus, const Eigen::Matrix3d &eps);

// von Mises equivalent stress (sigma_zz included).
double von_mises(const Eigen::Matrix3d &sigma);

}    // namespace PeriShale

#endif

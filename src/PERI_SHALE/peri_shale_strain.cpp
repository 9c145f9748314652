/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "peri_shale_strain.h"

#include <Eigen/LU>
#include <cmath>

namespace PeriShale {

ShapeTensor::ShapeTensor(int dimension) :
    dim(dimension), K(Eigen::Matrix3d::Zero()), N(Eigen::Matrix3d::Zero())
{
}

void ShapeTensor::add_bond(const Eigen::Vector3d &xi, const Eigen::Vector3d &y, double weight)
{
  K.noalias() += weight * xi * xi.transpose();
  N.noalias() += weight * y * xi.transpose();
}

bool ShapeTensor::deformation_gradient(Eigen::Matrix3d &F) const
{
  F.setIdentity();
  const double scale = K.trace();
  if (!(scale > 0.0)) return false;
  if (dim == 2) {
    const Eigen::Matrix2d k2 = K.topLeftCorner<2, 2>();
    if (std::fabs(k2.determinant()) <= 1e-10 * scale * scale) return false;
    F.topLeftCorner<2, 2>() = N.topLeftCorner<2, 2>() * k2.inverse();
    return true;
  }
  if (std::fabs(K.determinant()) <= 1e-10 * scale * scale * scale) return false;
  F = N * K.inverse();
  return true;
}

Eigen::Matrix3d small_strain(const Eigen::Matrix3d &F)
{
  return 0.5 * (F + F.transpose()) - Eigen::Matrix3d::Identity();
}

Eigen::Matrix3d hooke_stress(Model model, double youngs_modulus, const Eigen::Matrix3d &eps)
{
  const double nu = poisson_ratio(model);
  const double mu = youngs_modulus / (2.0 * (1.0 + nu));
  Eigen::Matrix3d e = eps;
  double lambda = youngs_modulus * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
  if (model == Model::PLANE_STRESS) {
    // in-plane: sigma = 2 mu eps + lambda* tr(eps) I with lambda* = 2 mu lambda / (lambda + 2 mu)
    e(2, 2) = e(0, 2) = e(2, 0) = e(1, 2) = e(2, 1) = 0.0;
    lambda = 2.0 * mu * lambda / (lambda + 2.0 * mu);
    Eigen::Matrix3d s = 2.0 * mu * e;
    s(0, 0) += lambda * (e(0, 0) + e(1, 1));
    s(1, 1) += lambda * (e(0, 0) + e(1, 1));
    return s;
  }
  if (model == Model::PLANE_STRAIN) e(2, 2) = e(0, 2) = e(2, 0) = e(1, 2) = e(2, 1) = 0.0;
  return 2.0 * mu * e + lambda * e.trace() * Eigen::Matrix3d::Identity();
}

double von_mises(const Eigen::Matrix3d &s)
{
  const double a = s(0, 0) - s(1, 1), b = s(1, 1) - s(2, 2), c = s(2, 2) - s(0, 0);
  return std::sqrt(0.5 * (a * a + b * b + c * c) +
                   3.0 * (s(0, 1) * s(0, 1) + s(1, 2) * s(1, 2) + s(0, 2) * s(0, 2)));
}

}    // namespace PeriShale

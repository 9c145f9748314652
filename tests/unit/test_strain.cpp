// Unit tests of the shape-tensor strain and the classical stress (no LAMMPS).
#include "peri_shale_strain.h"

#include "gtest/gtest.h"

using Eigen::Matrix3d;
using Eigen::Vector3d;
using namespace PeriShale;

// An affine deformation y = F xi is recovered exactly from any family that
// spans the plane (here the m = 3 square-lattice family).
TEST(Strain, AffineDeformationIsExact)
{
  Matrix3d Fin = Matrix3d::Identity();
  Fin(0, 0) = 1.002;
  Fin(0, 1) = 0.0007;
  Fin(1, 0) = -0.0003;
  Fin(1, 1) = 0.999;
  ShapeTensor shape(2);
  for (int a = -3; a <= 3; a++)
    for (int b = -3; b <= 3; b++) {
      const Vector3d xi(a * 1e-3, b * 1e-3, 0.0);
      if (xi.norm() == 0.0 || xi.norm() > 3e-3) continue;
      shape.add_bond(xi, Fin * xi, 1.0 - xi.norm() / 3e-3);
    }
  Matrix3d F;
  ASSERT_TRUE(shape.deformation_gradient(F));
  EXPECT_LT((F - Fin).norm(), 1e-12);
  const Matrix3d eps = small_strain(F);
  EXPECT_NEAR(eps(0, 1), 0.5 * (0.0007 - 0.0003), 1e-12);
}

TEST(Strain, SingularFamily)
{
  ShapeTensor shape(2);
  shape.add_bond({1, 0, 0}, {1.001, 0, 0}, 1.0);    // all bonds along x
  shape.add_bond({-1, 0, 0}, {-1.001, 0, 0}, 1.0);
  Matrix3d F;
  EXPECT_FALSE(shape.deformation_gradient(F));
  EXPECT_EQ(F, Matrix3d::Identity());
}

// Hooke's law in the three models against hand-written closed forms.
TEST(Strain, HookeStress)
{
  const double E = 10e9;
  Matrix3d eps = Matrix3d::Zero();
  eps(0, 0) = 1e-3;
  // plane stress (nu = 1/3): sigma_xx = E/(1-nu^2) e, sigma_yy = nu E/(1-nu^2) e
  Matrix3d s = hooke_stress(Model::PLANE_STRESS, E, eps);
  EXPECT_NEAR(s(0, 0), E / (1 - 1.0 / 9) * 1e-3, 1e-3);
  EXPECT_NEAR(s(1, 1), E / 3 / (1 - 1.0 / 9) * 1e-3, 1e-3);
  EXPECT_EQ(s(2, 2), 0.0);
  // plane strain (nu = 1/4): sigma_xx = E (1-nu)/((1+nu)(1-2nu)) e, sigma_zz = nu (sxx + syy)
  s = hooke_stress(Model::PLANE_STRAIN, E, eps);
  EXPECT_NEAR(s(0, 0), E * 0.75 / (1.25 * 0.5) * 1e-3, 1e-3);
  EXPECT_NEAR(s(2, 2), 0.25 * (s(0, 0) + s(1, 1)), 1e-3);
  // uniaxial stress in 3d: eps = diag(e, -nu e, -nu e) gives sigma = diag(E e, 0, 0)
  eps(1, 1) = eps(2, 2) = -0.25e-3;
  s = hooke_stress(Model::THREE_D, E, eps);
  EXPECT_NEAR(s(0, 0), E * 1e-3, 1e-3);
  EXPECT_NEAR(s(1, 1), 0.0, 1e-3);
  EXPECT_NEAR(von_mises(s), E * 1e-3, 1e-3);
  // pure shear: sigma_xy = 2 mu eps_xy
  eps.setZero();
  eps(0, 1) = eps(1, 0) = 1e-4;
  s = hooke_stress(Model::PLANE_STRESS, E, eps);
  EXPECT_NEAR(s(0, 1), E / (1 + 1.0 / 3) * 1e-4, 1e-3);
}

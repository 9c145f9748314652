// The fluid fix's pure functions: the bond weight against the continuum
// integrals, the closed forms against each other (the periodic row of
// cracks tends to Sneddon's single crack, KGD's a(V) and p(V) satisfy both
// of its relations), and the volume-control pressure.

#include "peri_shale_fluid.h"

#include "gtest/gtest.h"

#include <cmath>

using namespace PeriShale;

// beta = 2d / S with S = integral of |xi| over the family: 2d, the disc
// (2 pi delta^3 / 3): 6 / (pi delta^3); 3d, the ball (pi delta^4): 6 / (pi delta^4);
// and beta from the half-family integral of (xi.n)^2/|xi| directly
TEST(FluidFormulas, BondWeightIsTheContinuumCalibration)
{
  const double delta = 2.0e-3;
  const double s2 = 2.0 * M_PI * std::pow(delta, 3) / 3.0;
  EXPECT_NEAR(fluid_bond_weight(2, s2, s2) * M_PI * std::pow(delta, 3) / 6.0, 1.0, 1e-14);
  const double s3 = M_PI * std::pow(delta, 4);
  EXPECT_NEAR(fluid_bond_weight(3, s3, s3) * M_PI * std::pow(delta, 4) / 6.0, 1.0, 1e-14);
  // the half-disc integral of (xi.n)^2/|xi| by a midpoint rule in polar coordinates
  double half = 0.0;
  const int n = 2000;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < n; k++) {
      const double r = (i + 0.5) * delta / n, th = -M_PI / 2 + (k + 0.5) * M_PI / n;
      half += r * std::cos(th) * std::cos(th) * r * (delta / n) * (M_PI / n);
    }
  EXPECT_NEAR(fluid_bond_weight(2, s2, s2) * half, 1.0, 1e-6);
}

TEST(FluidFormulas, PeriodicCracksTendToSneddonsCrack)
{
  const double p = 1e6, a = 0.01, e = 9e9;
  EXPECT_NEAR(periodic_crack_volume(p, a, 1e3 * a, e) / sneddon_crack_volume(p, a, e), 1.0, 1e-6);
  // closer cracks open more
  EXPECT_GT(periodic_crack_volume(p, a, 2 * a, e), 1.1 * sneddon_crack_volume(p, a, e));
}

TEST(FluidFormulas, KgdSatisfiesVolumeAndGrowth)
{
  const double e = 9.152e9, k = 0.99e6;
  for (double v : {1e-8, 1e-7, 1e-6}) {
    const double a = kgd_half_length(v, e, k), p = kgd_pressure(v, e, k);
    EXPECT_NEAR(sneddon_crack_volume(p, a, e) / v, 1.0, 1e-12);
    EXPECT_NEAR(p * std::sqrt(M_PI * a) / k, 1.0, 1e-12);
    EXPECT_NEAR(critical_pressure(k, a), p, 1e-9 * p);
  }
  // the pressure falls as the crack grows
  EXPECT_LT(kgd_pressure(1e-6, e, k), kgd_pressure(1e-7, e, k));
}

TEST(FluidFormulas, VolumePressureNeverPulls)
{
  EXPECT_DOUBLE_EQ(fluid_volume_pressure(3.0, 1.0, 0.5, 0.25), 6.0);
  EXPECT_EQ(fluid_volume_pressure(1.0, 1.0, 0.5, 0.25), 0.0);    // the crack opens faster
  EXPECT_EQ(fluid_volume_pressure(1.0, 0.0, 0.0, 0.0), 0.0);     // nothing responds
}

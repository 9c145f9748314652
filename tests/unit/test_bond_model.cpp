// The bond model: calibration of every type pair (one material, the
// two-parallel-bond inter-layer rule, bedding planes, plies, NULL types)
// against the closed forms of peri_shale_physics.h, and the per-entry
// answers (micro-modulus, stiffness, factors, breaking stretch, energy)
// against the expressions they replace, bit for bit.

#include "peri_shale_bond_model.h"

#include "gtest/gtest.h"

#include <cmath>
#include <vector>

using PeriShale::BondMaterial;
using PeriShale::BondModel;
using PeriShale::InterlayerRule;
using PeriShale::Model;

namespace {
constexpr double DELTA = 1.2e-3;
// two rocks of the paper's S3 (E in Pa, G0 in J/m^2)
const BondMaterial ROCK1{23.4e9, 31.0};
const BondMaterial ROCK2{9.1e9, 12.0};

BondModel three_types(InterlayerRule rule = InterlayerRule::MIN, Model model = Model::PLANE_STRESS)
{
  // types 1 and 2 rock, type 3 NULL
  BondModel m;
  m.resize(3);
  m.calibrate(model, DELTA, rule, {0, 1, 1, 0}, {{0, 0}, ROCK1, ROCK2, {0, 0}});
  return m;
}
}    // namespace

TEST(BondModel, OneMaterialIsThePapersCalibration)
{
  for (Model model : {Model::PLANE_STRESS, Model::PLANE_STRAIN, Model::THREE_D}) {
    const BondModel m = three_types(InterlayerRule::MIN, model);
    const double c0 = PeriShale::conical_c0(model, ROCK1.youngs_modulus, DELTA);
    const double s0 = PeriShale::critical_stretch(model, ROCK1.youngs_modulus, ROCK1.g0, DELTA);
    EXPECT_EQ(m.peak_modulus(1, 1), c0);
    EXPECT_EQ(m.breaking_stretch(1, 1), s0);
    // the energy of a cut through the bonds at their breaking stretch is G0
    EXPECT_NEAR(PeriShale::fracture_energy_of_bonds(model, c0, s0, DELTA) / ROCK1.g0, 1.0, 1e-14);
  }
}

TEST(BondModel, InterlayerBondIsTwoParallelHalvesAndSymmetric)
{
  for (InterlayerRule rule : {InterlayerRule::MIN, InterlayerRule::ENERGY, InterlayerRule::MAX}) {
    const BondModel m = three_types(rule);
    const double c1 = PeriShale::conical_c0(Model::PLANE_STRESS, ROCK1.youngs_modulus, DELTA);
    const double c2 = PeriShale::conical_c0(Model::PLANE_STRESS, ROCK2.youngs_modulus, DELTA);
    EXPECT_EQ(m.peak_modulus(1, 2), 0.5 * c1 + 0.5 * c2);
    EXPECT_EQ(m.peak_modulus(1, 2), m.peak_modulus(2, 1));
    EXPECT_EQ(m.breaking_stretch(1, 2), m.breaking_stretch(2, 1));
    const double s1 = m.breaking_stretch(1, 1), s2 = m.breaking_stretch(2, 2);
    EXPECT_EQ(m.half_stretch_i(1, 2), s1);
    EXPECT_EQ(m.half_stretch_j(1, 2), s2);
    const double e1 = ROCK1.youngs_modulus, e2 = ROCK2.youngs_modulus;
    const double want = rule == InterlayerRule::MIN ? std::fmin(s1, s2)
        : rule == InterlayerRule::MAX               ? std::fmax(s1, s2)
                                      : std::sqrt((e1 * s1 * s1 + e2 * s2 * s2) / (e1 + e2));
    EXPECT_EQ(m.breaking_stretch(1, 2), want);
    EXPECT_EQ(m.min_breaking_stretch(1), std::fmin(s1, m.breaking_stretch(1, 2)));
  }
}

TEST(BondModel, NullTypeFormsNoBonds)
{
  const BondModel m = three_types();
  EXPECT_FALSE(m.forms_bonds(3));
  EXPECT_TRUE(m.forms_bonds(1));
  EXPECT_EQ(m.peak_modulus(1, 3), 0.0);
  EXPECT_EQ(m.breaking_stretch(3, 3), 0.0);
  EXPECT_EQ(m.min_breaking_stretch(3), 0.0);
}

TEST(BondModel, InterfaceHasItsOwnFractureEnergyAndModulus)
{
  BondModel m;
  m.resize(2);
  m.set_interface(1, 2, 5.0, 0.0);
  m.calibrate(Model::PLANE_STRESS, DELTA, InterlayerRule::MIN, {0, 1, 1}, {{0, 0}, ROCK1, ROCK2});
  const double cmean =
      0.5 * PeriShale::conical_c0(Model::PLANE_STRESS, ROCK1.youngs_modulus, DELTA) +
      0.5 * PeriShale::conical_c0(Model::PLANE_STRESS, ROCK2.youngs_modulus, DELTA);
  EXPECT_EQ(m.peak_modulus(2, 1), cmean);
  EXPECT_NEAR(PeriShale::fracture_energy_of_bonds(Model::PLANE_STRESS, m.peak_modulus(1, 2),
                                                  m.breaking_stretch(1, 2), DELTA) /
                  5.0,
              1.0, 1e-14);
  // with its own E: the c0 of that modulus
  m.set_interface(2, 1, 5.0, 4.0e9);
  m.calibrate(Model::PLANE_STRESS, DELTA, InterlayerRule::MIN, {0, 1, 1}, {{0, 0}, ROCK1, ROCK2});
  EXPECT_EQ(m.peak_modulus(1, 2), PeriShale::conical_c0(Model::PLANE_STRESS, 4.0e9, DELTA));
  EXPECT_EQ(m.interface_modulus(1, 2), 4.0e9);
  EXPECT_TRUE(m.is_interface(2, 1));
  // an interface has no direction factors, even between plies
  PeriShale::BeddingInput in;
  in.angle_deg = 30.0;
  in.e_normal = 10.0e9;
  m.set_ply(1, in);
  m.calibrate(Model::PLANE_STRESS, DELTA, InterlayerRule::MIN, {0, 1, 1}, {{0, 0}, ROCK1, ROCK2});
  const double d[3] = {0.3e-3, 0.1e-3, 0.0};
  EXPECT_EQ(m.factors(1, 2, d).g, 1.0);
  EXPECT_EQ(m.factors(1, 2, d).q, 1.0);
  EXPECT_NE(m.factors(1, 1, d).g, 1.0);
}

TEST(BondModel, PlyFactorsAndTheMeanBetweenTwoPlies)
{
  BondModel m;
  m.resize(3);
  PeriShale::BeddingInput a, b;
  a.angle_deg = 0.0;
  a.e_normal = 10.0e9;
  b.angle_deg = 90.0;
  b.e_normal = 5.0e9;
  m.set_ply(1, a);
  m.set_ply(2, b);
  m.calibrate(Model::PLANE_STRESS, DELTA, InterlayerRule::MIN, {0, 1, 1, 1},
              {{0, 0}, ROCK1, ROCK2, ROCK1});
  EXPECT_TRUE(m.any_ply());
  EXPECT_TRUE(m.has_ply(1));
  EXPECT_FALSE(m.has_ply(3));
  const double d[3] = {0.2e-3, 0.5e-3, 0.0};
  const auto f1 = PeriShale::bedding_factors(m.ply(1), d);
  const auto f2 = PeriShale::bedding_factors(m.ply(2), d);
  EXPECT_EQ(m.factors(1, 1, d).g, f1.g);
  EXPECT_EQ(m.factors(1, 1, d).q, f1.q);
  EXPECT_EQ(m.factors(1, 2, d).g, 0.5 * (f1.g + f2.g));
  EXPECT_EQ(m.factors(2, 1, d).q, 0.5 * (f2.q + f1.q));
  // a ply and an isotropic type: the mean with 1
  EXPECT_EQ(m.factors(1, 3, d).g, 0.5 * (f1.g + 1.0));
  EXPECT_EQ(m.factors(3, 3, d).g, 1.0);
  // the ply's equivalent isotropic material carries the pair constants
  EXPECT_EQ(m.peak_modulus(1, 1),
            PeriShale::conical_c0(Model::PLANE_STRESS, m.ply(1).e_equiv, DELTA));
  EXPECT_EQ(m.entry_breaking_stretch(1, 1, f1.q), m.breaking_stretch(1, 1) * f1.q);
}

TEST(BondModel, UnreachablePlyNamesTheType)
{
  BondModel m;
  m.resize(2);
  PeriShale::BeddingInput in;
  in.g0_along = 3.0 * ROCK2.g0;    // the model's ratio lies strictly between 1/2 and 2
  m.set_ply(2, in);
  try {
    m.calibrate(Model::PLANE_STRESS, DELTA, InterlayerRule::MIN, {0, 1, 1}, {{0, 0}, ROCK1, ROCK2});
    FAIL() << "no error";
  } catch (PeriShale::PlyError &e) {
    EXPECT_EQ(e.itype, 2);
    EXPECT_NE(std::string(e.what()).find("G0"), std::string::npos) << e.what();
  }
}

TEST(BondModel, EntryAnswersAreTheOneDefinition)
{
  const BondModel m = three_types();
  const double c0 = m.peak_modulus(1, 2);
  for (double xi : {0.1e-3, 0.4e-3, 0.77e-3, 1.19e-3}) {
    const double g = 1.0 + xi * 100.0;
    // the expressions the bond fix, the pair and the time step wrote inline
    EXPECT_EQ(m.micro_modulus(1, 2, xi), c0 * (1.0 - xi / DELTA));
    EXPECT_EQ(m.micro_modulus(1, 2, xi, g), (c0 * g) * (1.0 - xi / DELTA));
    const double a = 0.33e-3 * 0.33e-3;
    EXPECT_EQ(m.entry_stiffness(1, 2, xi, a), c0 * (1.0 - xi / DELTA) * a / xi);
    const double r = xi * 1.001;
    EXPECT_EQ(m.energy(1, 2, r, xi, g),
              0.5 * ((c0 * g) * (1.0 - xi / DELTA)) * ((r - xi) / xi) * ((r - xi) / xi) * xi);
    EXPECT_EQ(PeriShale::conical_kernel(c0, xi, DELTA), m.micro_modulus(1, 2, xi));
  }
  EXPECT_EQ(PeriShale::conical_kernel(c0, DELTA, DELTA), 0.0);
}

TEST(BondModel, TimestepConstantsFollowThePlies)
{
  BondModel m;
  m.resize(1);
  PeriShale::BeddingInput in;
  in.e_normal = 10.0e9;
  m.set_ply(1, in);
  m.calibrate(Model::PLANE_STRESS, DELTA, InterlayerRule::MIN, {0, 1}, {{0, 0}, ROCK1});
  const auto before = m.timestep_constants(2.0);
  EXPECT_EQ(before.size(), 1u + 2u + 4u);
  in.angle_deg = 40.0;
  m.set_ply(1, in);
  m.calibrate(Model::PLANE_STRESS, DELTA, InterlayerRule::MIN, {0, 1}, {{0, 0}, ROCK1});
  EXPECT_NE(m.timestep_constants(2.0), before);
}

TEST(BondModel, InputsRoundTripThroughItsRestartRecord)
{
  BondModel m;
  m.resize(3);
  m.set_interface(1, 2, 5.0, 4.0e9);
  m.set_interface(2, 3, 7.5, 0.0);
  PeriShale::BeddingInput in;
  in.angle_deg = 37.0;
  in.e_normal = 9.1e9;
  in.g0_along = 20.0;
  in.nu12 = 0.3;
  m.set_ply(3, in);
  PeriShale::Record r;
  m.put_inputs(r);
  const auto bytes = r.bytes();
  BondModel q;
  q.resize(3);
  q.take_inputs(PeriShale::Record::parse(bytes.data(), bytes.size()));
  for (int i = 1; i <= 3; i++) {
    EXPECT_EQ(q.ply_given(i), m.ply_given(i));
    for (int j = 1; j <= 3; j++) {
      EXPECT_EQ(q.interface_fracture_energy(i, j), m.interface_fracture_energy(i, j));
      EXPECT_EQ(q.interface_modulus(i, j), m.interface_modulus(i, j));
    }
  }
  EXPECT_EQ(q.ply_input(3).angle_deg, 37.0);
  EXPECT_EQ(q.ply_input(3).nu12, 0.3);
  // a record of another number of types is refused
  BondModel two;
  two.resize(2);
  EXPECT_THROW(two.take_inputs(r), std::invalid_argument);
}

// the state-based model in the bond model: every bonded material with nu,
// each pair's breaking stretch by the rule (energy: weighed by the cut
// integrals), an interface's from its G0 and the mean cut integral; the
// bond-based ideas refused with the type named
TEST(BondModel, StateBasedCalibration)
{
  using namespace PeriShale;
  const double delta = 2e-3;
  BondModel b;
  b.resize(3);
  BondMaterial m1{20e9, 60.0}, m2{8e9, 30.0};
  m1.lps = m2.lps = true;
  m1.poisson = 0.2;
  m2.poisson = 0.3;
  const std::vector<char> forms = {0, 1, 1, 1};
  b.calibrate(Model::THREE_D, delta, InterlayerRule::ENERGY, forms,
              {BondMaterial{0, 0}, m1, m2, m1});
  ASSERT_TRUE(b.state_based());
  const LpsModuli k1 = lps_moduli(Model::THREE_D, 20e9, 0.2),
                  k2 = lps_moduli(Model::THREE_D, 8e9, 0.3);
  const double s1 = lps_critical_stretch(k1, 60.0, delta),
               s2 = lps_critical_stretch(k2, 30.0, delta);
  const double i1 = lps_cut_integral(k1, delta), i2 = lps_cut_integral(k2, delta);
  EXPECT_DOUBLE_EQ(b.breaking_stretch(1, 1), s1);
  EXPECT_DOUBLE_EQ(b.breaking_stretch(1, 3), s1);
  EXPECT_NEAR(b.breaking_stretch(1, 2), std::sqrt((i1 * s1 * s1 + i2 * s2 * s2) / (i1 + i2)),
              1e-15);
  EXPECT_EQ(b.breaking_stretch(1, 2), b.breaking_stretch(2, 1));
  EXPECT_NEAR(b.peak_modulus(1, 2), 15.0 * (k1.shear + k2.shear) / lps_weighted_volume(3, delta),
              1e-6 * b.peak_modulus(1, 2));
  // an interface: G0 = s^2 (I1 + I2) / 2
  b.set_interface(1, 2, 10.0, 0.0);
  b.calibrate(Model::THREE_D, delta, InterlayerRule::MIN, forms, {BondMaterial{0, 0}, m1, m2, m1});
  EXPECT_NEAR(b.breaking_stretch(1, 2), std::sqrt(2.0 * 10.0 / (i1 + i2)), 1e-15);
  // refused: a material without nu, an interface modulus, a strength
  BondMaterial plain{8e9, 30.0};
  try {
    b.calibrate(Model::THREE_D, delta, InterlayerRule::MIN, forms,
                {BondMaterial{0, 0}, m1, plain, m1});
    FAIL() << "no error for a material without nu";
  } catch (StateBasedError &e) {
    EXPECT_EQ(e.itype, 2);
  }
  b.set_interface(1, 2, 10.0, 5e9);
  EXPECT_THROW(b.calibrate(Model::THREE_D, delta, InterlayerRule::MIN, forms,
                           {BondMaterial{0, 0}, m1, m2, m1}),
               StateBasedError);
  b.set_interface(1, 2, 0.0, 0.0);
  BondMaterial strong = m2;
  strong.strength = 5e6;
  EXPECT_THROW(b.calibrate(Model::THREE_D, delta, InterlayerRule::MIN, forms,
                           {BondMaterial{0, 0}, m1, strong, m1}),
               StateBasedError);
  // without nu anywhere: the bond-based model
  b.calibrate(Model::THREE_D, delta, InterlayerRule::MIN, forms,
              {BondMaterial{0, 0}, BondMaterial{20e9, 60.0}, plain, plain});
  EXPECT_FALSE(b.state_based());
}

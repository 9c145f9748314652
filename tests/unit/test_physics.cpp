// Unit tests of the pure physics of PERI_SHALE (no LAMMPS involved).
//
// Each expected value is a closed form of the calibration (physics spec,
// section 2), re-derived here independently of the implementation: the
// strain-energy match under isotropic stretch fixes c0, the work to cut a
// body along a line or plane fixes s0.

#include "peri_shale_material.h"
#include "peri_shale_physics.h"

#include "gtest/gtest.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

using namespace PeriShale;

namespace {
constexpr double PI = 3.14159265358979323846;
constexpr double E = 8.58e9;    // Longmaxi shale
constexpr double KIC = 0.99e6;
constexpr double DELTA = 2.0e-3;
constexpr double REL = 1.0e-13;    // a few ulp: same formula, different grouping

// numerical integral of f over [0, delta] (composite Simpson, 2000 panels)
template <class F> double integrate(F f, double a, double b)
{
  const int n = 2000;
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int k = 1; k < n; k++) s += f(a + k * h) * ((k % 2) ? 4.0 : 2.0);
  return s * h / 3.0;
}
}    // namespace

TEST(Physics, PoissonRatios)
{
  EXPECT_DOUBLE_EQ(poisson_ratio(Model::PLANE_STRESS), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(poisson_ratio(Model::PLANE_STRAIN), 0.25);
  EXPECT_DOUBLE_EQ(poisson_ratio(Model::THREE_D), 0.25);
}

TEST(Physics, ConicalC0ClosedForms)
{
  const double d3 = DELTA * DELTA * DELTA;
  EXPECT_NEAR(conical_c0(Model::PLANE_STRESS, E, DELTA), 36.0 * E / (PI * d3),
              REL * 36.0 * E / (PI * d3));
  EXPECT_NEAR(conical_c0(Model::PLANE_STRAIN, E, DELTA), 192.0 * E / (5.0 * PI * d3),
              REL * 192.0 * E / (5.0 * PI * d3));
  EXPECT_NEAR(conical_c0(Model::THREE_D, E, DELTA), 60.0 * E / (PI * d3 * DELTA),
              REL * 60.0 * E / (PI * d3 * DELTA));
}

TEST(Physics, CriticalStretchClosedForms)
{
  const double g0 = KIC * KIC / E;
  EXPECT_NEAR(critical_stretch(Model::PLANE_STRESS, E, g0, DELTA),
              std::sqrt(5.0 * PI * g0 / (9.0 * E * DELTA)), 1e-12);
  EXPECT_NEAR(critical_stretch(Model::PLANE_STRAIN, E, g0, DELTA),
              std::sqrt(25.0 * PI * g0 / (48.0 * E * DELTA)), 1e-12);
  EXPECT_NEAR(critical_stretch(Model::THREE_D, E, g0, DELTA), std::sqrt(g0 / (E * DELTA)), 1e-12);
}

// Strain energy density under isotropic stretch, by numerical integration of
// the micro-potential over the horizon, equals the classical value.
TEST(Physics, EnergyCalibrationByQuadrature)
{
  const double s = 1.0e-3;
  for (Model m : {Model::PLANE_STRESS, Model::PLANE_STRAIN, Model::THREE_D}) {
    const double c0 = conical_c0(m, E, DELTA);
    double w;
    if (m == Model::THREE_D)
      w = 0.5 *
          integrate(
              [&](double xi) {
                return 0.5 * c0 * (1 - xi / DELTA) * s * s * xi * 4 * PI * xi * xi;
              },
              0.0, DELTA);
    else
      w = 0.5 *
          integrate(
              [&](double xi) {
                return 0.5 * c0 * (1 - xi / DELTA) * s * s * xi * 2 * PI * xi;
              },
              0.0, DELTA);
    const double classical = classical_isotropic_energy_density(m, E, s);
    EXPECT_NEAR(w / classical, 1.0, 1e-10) << model_name(m);
    EXPECT_NEAR(pd_isotropic_energy_density(m, c0, DELTA, s) / classical, 1.0, 1e-13);
  }
  // classical values written out: E s^2/(1-nu), E s^2/((1+nu)(1-2nu)), 9 kappa s^2 / 2
  EXPECT_NEAR(classical_isotropic_energy_density(Model::PLANE_STRESS, E, s), 1.5 * E * s * s, 1e-3);
  EXPECT_NEAR(classical_isotropic_energy_density(Model::PLANE_STRAIN, E, s), 1.6 * E * s * s, 1e-3);
  EXPECT_NEAR(classical_isotropic_energy_density(Model::THREE_D, E, s), 3.0 * E * s * s, 1e-3);
}

// Work to break every bond crossing a line (2D) or plane (3D), by numerical
// integration over the bonds that cross it, equals G0.
TEST(Physics, FractureEnergyCalibrationByQuadrature)
{
  const double g0 = 114.2;
  for (Model m : {Model::PLANE_STRESS, Model::PLANE_STRAIN, Model::THREE_D}) {
    const double c0 = conical_c0(m, E, DELTA);
    const double s0 = critical_stretch(m, E, g0, DELTA);
    // bonds of length xi from a point at distance z below the cut: the set
    // crossing it has measure 2 xi acos(z/xi) (2D) per unit xi; integrated
    // over z in [0, xi] this is 2 xi^2 (2D) and pi xi^3 (3D).
    double g;
    if (m == Model::THREE_D)
      g = integrate(
          [&](double xi) {
            return PI * xi * xi * xi * 0.5 * c0 * (1 - xi / DELTA) * s0 * s0 * xi;
          },
          0.0, DELTA);
    else
      g = integrate(
          [&](double xi) {
            return 2.0 * xi * xi * 0.5 * c0 * (1 - xi / DELTA) * s0 * s0 * xi;
          },
          0.0, DELTA);
    EXPECT_NEAR(g / g0, 1.0, 1e-10) << model_name(m);
    EXPECT_NEAR(fracture_energy_of_bonds(m, c0, s0, DELTA) / g0, 1.0, 1e-13);
  }
}

// The critical stretch of a plane (bedding interface) inverts the bond
// fracture energy for any c0, and is the material's s0 for its own c0.
TEST(Physics, PlaneCriticalStretch)
{
  for (Model m : {Model::PLANE_STRESS, Model::PLANE_STRAIN, Model::THREE_D}) {
    const double delta = 2e-3;
    for (double c0 : {1e15, 3.7e18, 2e21}) {
      const double s = PeriShale::plane_critical_stretch(m, c0, 12.5, delta);
      EXPECT_NEAR(PeriShale::fracture_energy_of_bonds(m, c0, s, delta) / 12.5, 1.0, 1e-14);
    }
    const double c0 = PeriShale::conical_c0(m, 8.58e9, delta);
    EXPECT_NEAR(PeriShale::plane_critical_stretch(m, c0, 114.2, delta) /
                    PeriShale::critical_stretch(m, 8.58e9, 114.2, delta),
                1.0, 1e-14);
  }
}

// The directional stable time step: sqrt(2) (2d) or sqrt(3) (3d) times
// Silling and Askari's for isotropic families, the same for bonds along one
// direction, and never below it.
TEST(Physics, DirectionalStableTimeStep)
{
  const double rho = 2550.0, a = 3.0e16;
  const double iso2[6] = {a, a, 0.0, 0.0, 0.0, 0.0};
  const double iso3[6] = {a, a, a, 0.0, 0.0, 0.0};
  const double line[6] = {0.25 * a,
                          0.25 * a,
                          0.5 * a,
                          0.25 * a,
                          0.25 * a * std::sqrt(2.0),
                          0.25 * a * std::sqrt(2.0)};    // e = (1/2, 1/2, 1/sqrt2)
  EXPECT_NEAR(stable_time_step_directional(rho, iso2) / stable_time_step(rho, 2 * a),
              std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(stable_time_step_directional(rho, iso3) / stable_time_step(rho, 3 * a),
              std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(stable_time_step_directional(rho, line) / stable_time_step(rho, a), 1.0, 1e-12);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int rep = 0; rep < 100; rep++) {
    double t[6] = {0, 0, 0, 0, 0, 0}, tr = 0.0;
    for (int b = 0; b < 10; b++) {
      double e[3] = {u(rng), u(rng), u(rng)};
      const double n = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
      const double k = a * (1.0 + u(rng));
      for (double &c : e) c /= n;
      t[0] += k * e[0] * e[0];
      t[1] += k * e[1] * e[1];
      t[2] += k * e[2] * e[2];
      t[3] += k * e[0] * e[1];
      t[4] += k * e[0] * e[2];
      t[5] += k * e[1] * e[2];
      tr += k;
    }
    EXPECT_GE(stable_time_step_directional(rho, t), stable_time_step(rho, tr) * (1 - 1e-12));
  }
}

TEST(Physics, ToughnessConversion)
{
  // paper Table 1: Longmaxi shale G0 = 114.2 J/m^2 in plane stress
  EXPECT_NEAR(fracture_energy_from_toughness(Model::PLANE_STRESS, E, KIC), 114.2307, 1e-3);
  EXPECT_NEAR(fracture_energy_from_toughness(Model::PLANE_STRAIN, E, KIC),
              114.2307 * (1 - 1.0 / 16), 1e-3);
  // paper Table 3: the two plies, 24.0 and 57.2 J/m^2
  EXPECT_NEAR(fracture_energy_from_toughness(Model::PLANE_STRESS, 40.84e9, KIC), 24.0, 0.01);
  EXPECT_NEAR(fracture_energy_from_toughness(Model::PLANE_STRESS, 17.12e9, KIC), 57.25, 0.01);
}

TEST(Physics, InnerLayerBondIsTheSingleMaterialBond)
{
  const BondMaterial a{E, 114.2};
  for (auto rule : {InterlayerRule::MIN, InterlayerRule::ENERGY, InterlayerRule::MAX}) {
    const auto b = bond_constants(Model::PLANE_STRESS, a, a, DELTA, rule);
    EXPECT_EQ(b.c0, conical_c0(Model::PLANE_STRESS, E, DELTA));    // bitwise
    EXPECT_EQ(b.sc, critical_stretch(Model::PLANE_STRESS, E, 114.2, DELTA));
  }
}

TEST(Physics, InterlayerBondTwoParallelHalves)
{
  const BondMaterial p1{40.84e9, 24.0}, p2{17.12e9, 57.25};
  for (Model m : {Model::PLANE_STRESS, Model::PLANE_STRAIN, Model::THREE_D}) {
    const double c1 = conical_c0(m, p1.youngs_modulus, DELTA);
    const double c2 = conical_c0(m, p2.youngs_modulus, DELTA);
    const double s1 = critical_stretch(m, p1.youngs_modulus, p1.g0, DELTA);
    const double s2 = critical_stretch(m, p2.youngs_modulus, p2.g0, DELTA);
    const auto bmin = bond_constants(m, p1, p2, DELTA, InterlayerRule::MIN);
    // mean micro-modulus, halves of each material's c0
    EXPECT_NEAR(bmin.c0, 0.5 * (c1 + c2), 1e-12 * c1);
    EXPECT_NEAR(bmin.c0_i, 0.5 * c1, 1e-12 * c1);
    EXPECT_NEAR(bmin.c0_j, 0.5 * c2, 1e-12 * c1);
    EXPECT_EQ(bmin.sc, std::min(s1, s2));
    EXPECT_EQ(bond_constants(m, p1, p2, DELTA, InterlayerRule::MAX).sc, std::max(s1, s2));
    const auto be = bond_constants(m, p1, p2, DELTA, InterlayerRule::ENERGY);
    // energy rule: pair energy at sc = sum of the halves' critical energies
    EXPECT_NEAR((bmin.c0_i + bmin.c0_j) * be.sc * be.sc, bmin.c0_i * s1 * s1 + bmin.c0_j * s2 * s2,
                1e-12 * bmin.c0 * s1 * s1);
    // ... i.e. the interface fracture energy is the mean of G0_1 and G0_2
    EXPECT_NEAR(fracture_energy_of_bonds(m, be.c0, be.sc, DELTA), 0.5 * (p1.g0 + p2.g0), 1e-9);
    EXPECT_LT(bmin.sc, be.sc);
    EXPECT_LT(be.sc, std::max(s1, s2));
    // symmetric to the last bit
    for (auto rule : {InterlayerRule::MIN, InterlayerRule::ENERGY, InterlayerRule::MAX}) {
      const auto ab = bond_constants(m, p1, p2, DELTA, rule),
                 ba = bond_constants(m, p2, p1, DELTA, rule);
      EXPECT_EQ(ab.c0, ba.c0);
      EXPECT_EQ(ab.sc, ba.sc);
    }
  }
}

// velocity Verlet on one oscillator is stable below 2 / omega
TEST(Physics, VelocityVerletLimit)
{
  EXPECT_DOUBLE_EQ(velocity_verlet_limit(4.0e14), 1.0e-7);
  EXPECT_EQ(velocity_verlet_limit(0.0), HUGE_VAL);
}

TEST(Physics, StableTimeStep)
{
  EXPECT_DOUBLE_EQ(stable_time_step(2550.0, 2.0 * 2550.0 / 1e-14), 1e-7);
  EXPECT_TRUE(std::isinf(stable_time_step(2550.0, 0.0)));
}

TEST(Physics, Keywords)
{
  Model m;
  InterlayerRule r;
  EXPECT_TRUE(parse_model("plane_stress", m));
  EXPECT_EQ(m, Model::PLANE_STRESS);
  EXPECT_TRUE(parse_model("plane_strain", m));
  EXPECT_EQ(m, Model::PLANE_STRAIN);
  EXPECT_TRUE(parse_model("3d", m));
  EXPECT_EQ(m, Model::THREE_D);
  EXPECT_FALSE(parse_model("2d", m));
  EXPECT_TRUE(parse_interlayer_rule("energy", r));
  EXPECT_EQ(r, InterlayerRule::ENERGY);
  EXPECT_FALSE(parse_interlayer_rule("average", r));
}

// ---------------------------------------------------------------- materials

TEST(Material, ParseLine)
{
  const auto m = parse_material_line("longmaxi 8.58e9 KIC 0.99e6 2550");
  EXPECT_EQ(m.name, "longmaxi");
  EXPECT_EQ(m.youngs_modulus, 8.58e9);
  EXPECT_EQ(m.fracture, FractureInput::KIC);
  EXPECT_EQ(m.density, 2550.0);
  EXPECT_NEAR(m.g0(Model::PLANE_STRESS), 114.2307, 1e-3);
  const auto s = parse_material_line("sandstone 28.12e9 G0 30");
  EXPECT_EQ(s.g0(Model::THREE_D), 30.0);
  EXPECT_EQ(s.density, 0.0);
}

TEST(Material, MalformedLines)
{
  const char *bad[] = {
      "longmaxi",                             // too few words
      "longmaxi 8.58e9 KIC",                  // missing value
      "longmaxi 8.58e9 KIC 0.99e6 2550 x",    // too many words
      "longmaxi 8.58x9 KIC 0.99e6",           // not a number
      "longmaxi -8.58e9 KIC 0.99e6",          // negative E
      "longmaxi 0 KIC 0.99e6",                // zero E
      "longmaxi 8.58e9 K 0.99e6",             // unknown fracture key
      "longmaxi 8.58e9 G0 -1",                // negative G0
      "longmaxi 8.58e9 KIC 0",                // zero KIC
      "longmaxi 8.58e9 G0 30 -2550",          // negative density
      "longmaxi nan G0 30",                   // not finite
      "longmaxi 1e999 G0 30",                 // overflow
  };
  for (const char *line : bad)
    EXPECT_THROW(parse_material_line(line), std::invalid_argument) << line;
}

TEST(Material, ErrorNamesTheWord)
{
  try {
    parse_material_line("longmaxi 8.58e9 KIC 0.99eX");
    FAIL();
  } catch (std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("0.99eX"), std::string::npos);
  }
}

TEST(Material, Keywords)
{
  auto m = parse_material_keywords({"E", "1e9", "G0", "10", "density", "2000"});
  EXPECT_EQ(m.youngs_modulus, 1e9);
  EXPECT_EQ(m.g0(Model::PLANE_STRESS), 10.0);
  EXPECT_THROW(parse_material_keywords({"E", "1e9"}), std::invalid_argument);
  EXPECT_THROW(parse_material_keywords({"G0", "10"}), std::invalid_argument);
  EXPECT_THROW(parse_material_keywords({"E", "1e9", "G0", "10", "KIC", "1"}),
               std::invalid_argument);
  EXPECT_THROW(parse_material_keywords({"E", "1e9", "G0"}), std::invalid_argument);
  EXPECT_THROW(parse_material_keywords({"E", "1e9", "G0", "10", "poisson", "0.3"}),
               std::invalid_argument);
  EXPECT_THROW(parse_material_keywords({"E", "-1e9", "G0", "10"}), std::invalid_argument);
}

// Randomised corruption of material lines (fixed seed, bounded count): the
// parser returns a valid material or throws std::invalid_argument; nothing
// else (no other exception, no crash, no non-finite or non-positive value).
TEST(Material, RandomisedCorruption)
{
  const std::string good[] = {"longmaxi 8.58e9 KIC 0.99e6 2550", "sandstone 28.12e9 G0 30.0 2620",
                              "glass 72.0e9 G0 3.8"};
  const std::string alphabet = "0123456789.eE+-xKICG \t#nainf";
  unsigned long long state = 20261212ULL;
  auto next = [&state]() {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<unsigned>(state >> 33);
  };
  int accepted = 0, rejected = 0;
  for (int n = 0; n < 100000; n++) {
    std::string line = good[next() % 3];
    const int edits = 1 + next() % 4;
    for (int e = 0; e < edits; e++) {
      const std::size_t pos = line.empty() ? 0 : next() % line.size();
      switch (next() % 3) {
        case 0:
          if (!line.empty()) line[pos] = alphabet[next() % alphabet.size()];
          break;
        case 1:
          if (!line.empty()) line.erase(pos, 1);
          break;
        default:
          line.insert(pos, 1, alphabet[next() % alphabet.size()]);
      }
    }
    try {
      const auto m = parse_material_line(line);
      ASSERT_TRUE(std::isfinite(m.youngs_modulus) && m.youngs_modulus > 0.0) << line;
      ASSERT_TRUE(std::isfinite(m.fracture_value) && m.fracture_value > 0.0) << line;
      ASSERT_TRUE(std::isfinite(m.density) && m.density >= 0.0) << line;
      accepted++;
    } catch (std::invalid_argument &) {
      rejected++;
    }
  }
  EXPECT_GT(accepted, 1000);    // many corruptions are still valid lines
  EXPECT_GT(rejected, 10000);
}

// The material record (broadcast and restart files): every field round-trips.
TEST(Physics, MaterialRecordRoundTrip)
{
  for (auto fracture : {FractureInput::G0, FractureInput::KIC}) {
    Material m;
    m.name = "ply";
    m.youngs_modulus = 40.84e9;
    m.fracture = fracture;
    m.fracture_value = 0.99e6;
    m.density = 2486.0;
    double v[MATERIAL_RECORD];
    material_to_record(m, v);
    Material back;
    material_from_record(back, v);
    EXPECT_EQ(back.youngs_modulus, m.youngs_modulus);
    EXPECT_EQ(back.fracture, m.fracture);
    EXPECT_EQ(back.fracture_value, m.fracture_value);
    EXPECT_EQ(back.density, m.density);
  }
}

// nu on a material line or in pair_coeff's keywords: the state-based model's
// Poisson ratio, given or not (the bond-based model); in (-1, 0.5); a
// toughness converts with it in plane strain and 3d
TEST(Material, PoissonRatio)
{
  const auto m = parse_material_line("glass_nu 72e9 G0 3.8 2440 nu 0.22");
  EXPECT_TRUE(m.poisson_given);
  EXPECT_DOUBLE_EQ(m.poisson, 0.22);
  EXPECT_DOUBLE_EQ(m.density, 2440.0);
  EXPECT_FALSE(parse_material_line("glass 72e9 G0 3.8 2440").poisson_given);
  const auto k = parse_material_keywords({"E", "8.58e9", "KIC", "0.99e6", "nu", "0.2"});
  EXPECT_TRUE(k.poisson_given);
  EXPECT_NEAR(k.g0(Model::THREE_D), 0.99e6 * 0.99e6 / 8.58e9 * (1.0 - 0.04), 1e-9);
  EXPECT_NEAR(k.g0(Model::PLANE_STRESS), 0.99e6 * 0.99e6 / 8.58e9, 1e-9);
  for (const char *bad :
       {"x 1e9 G0 1 nu 0.5", "x 1e9 G0 1 nu -1", "x 1e9 G0 1 nu a", "x 1e9 G0 1 nu"})
    EXPECT_THROW(parse_material_line(bad), std::invalid_argument) << bad;
  try {
    parse_material_line("rock 1e9 G0 1 nu 0.7");
    FAIL();
  } catch (std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("0.7"), std::string::npos) << e.what();
  }
}

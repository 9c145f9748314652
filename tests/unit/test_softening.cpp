// The bilinear softening law: its per-bond functions against their
// definitions, the homogeneous uniaxial response against a load path that
// tracks every direction's history, the calibration (peak stress = the
// strength, s0 s1 = sc^2 so G0 is kept), the bond model's tables, the
// material-file words and the optional per-entry field of the bond store.

#include "peri_shale_bond_model.h"
#include "peri_shale_bond_store.h"
#include "peri_shale_material.h"
#include "peri_shale_softening.h"

#include "gtest/gtest.h"

#include <cmath>
#include <vector>

using namespace PeriShale;

TEST(Softening, FactorFollowsTheEnvelopeAndEnds)
{
  const double s0 = 1e-4, s1 = 5e-4;
  EXPECT_EQ(softening_factor(s0, s1, 0.0), 1.0);
  EXPECT_EQ(softening_factor(s0, s1, s0), 1.0);
  EXPECT_EQ(softening_factor(s0, s1, s1), 0.0);
  EXPECT_EQ(softening_factor(s0, s1, 2 * s1), 0.0);
  for (double k : {1.5e-4, 2e-4, 3.7e-4, 4.9e-4})
    EXPECT_NEAR(softening_factor(s0, s1, k) * k, s0 * (s1 - k) / (s1 - s0), 1e-18);
}

// the dissipated energy is the work along the envelope less what the
// secant stores; at s1 it is the whole c xi s0 s1 / 2, the brittle bond's
// c xi sc^2 / 2 when sc^2 = s0 s1
TEST(Softening, DissipationIsWorkLessStoredEnergy)
{
  const double c = 3.0e15, xi = 1.3e-3, s0 = 1e-4, s1 = 6e-4;
  for (double kappa : {1.2e-4, 3e-4, 5.5e-4}) {
    const int n = 200000;
    double work = 0.0;
    for (int q = 0; q < n; q++) {
      const double s = (q + 0.5) * kappa / n;
      const double f = (s <= s0) ? c * s : c * s0 * (s1 - s) / (s1 - s0);
      work += f * xi * kappa / n;
    }
    const double stored = 0.5 * c * softening_factor(s0, s1, kappa) * kappa * kappa * xi;
    EXPECT_NEAR(softening_dissipation(c, xi, s0, s1, kappa) / (work - stored), 1.0, 1e-6);
  }
  EXPECT_DOUBLE_EQ(softening_dissipation(c, xi, s0, s1, s1), 0.5 * c * xi * s0 * s1);
  EXPECT_EQ(softening_dissipation(c, xi, s0, s1, 0.5 * s0), 0.0);
}

TEST(Softening, UniaxialModulusIsTheCalibratedOne)
{
  const double e = 20e9, delta = 2e-3;
  EXPECT_NEAR(
      uniaxial_modulus(Model::PLANE_STRESS, conical_c0(Model::PLANE_STRESS, e, delta), delta) / e,
      1.0, 1e-5);
  // plane strain: the in-plane uniaxial-stress modulus E / (1 - nu^2), nu = 1/4
  EXPECT_NEAR(
      uniaxial_modulus(Model::PLANE_STRAIN, conical_c0(Model::PLANE_STRAIN, e, delta), delta) / e,
      16.0 / 15.0, 1e-5);
  EXPECT_NEAR(uniaxial_modulus(Model::THREE_D, conical_c0(Model::THREE_D, e, delta), delta) / e,
              1.0, 1e-5);
}

namespace {
// the axial stress of a 2d family loaded along x in strain steps, each
// direction keeping its own largest stretch (secant unloading), the
// lateral strain found so that the lateral stress vanishes: the peak
double peak_with_history_2d(double c0, double delta, double s0, double s1)
{
  const int ndir = 720, nstep = 1500;
  std::vector<double> kappa(ndir, 0.0), c2(ndir);
  for (int k = 0; k < ndir; k++) c2[k] = std::pow(std::cos((k + 0.5) * 0.5 * M_PI / ndir), 2);
  auto force = [&](int k, double s, double kap) {
    const double kk = std::max(kap, s);
    const double f = (kk > s0) ? softening_factor(s0, s1, kk) : 1.0;
    return f * s;
  };
  double best = 0.0;
  const double w = (c0 * delta * delta * delta / 24.0) * 4.0 * (0.5 * M_PI) / ndir;
  for (int step = 1; step <= nstep; step++) {
    const double ex = s1 * step / nstep;
    double lo = -ex, hi = 0.0;
    for (int it = 0; it < 50; it++) {
      const double ey = 0.5 * (lo + hi);
      double syy = 0.0;
      for (int k = 0; k < ndir; k++)
        syy += force(k, ex * c2[k] + ey * (1 - c2[k]), kappa[k]) * (1 - c2[k]);
      (syy > 0.0 ? hi : lo) = ey;
    }
    const double ey = 0.5 * (lo + hi);
    double sxx = 0.0;
    for (int k = 0; k < ndir; k++) {
      const double s = ex * c2[k] + ey * (1 - c2[k]);
      sxx += force(k, s, kappa[k]) * c2[k];
      if (s > s0) kappa[k] = std::max(kappa[k], s);
    }
    best = std::max(best, w * sxx);
  }
  return best;
}
}    // namespace

// before the peak no direction unloads: the monotonic response (kappa =
// the stretch now) and the history-tracking load path have the same peak
TEST(Softening, PeakNeedsNoHistory)
{
  const double e = 10e9, delta = 1e-3;
  const double c0 = conical_c0(Model::PLANE_STRESS, e, delta);
  for (double x : {1.5, 3.0}) {
    const double sc = 1e-3, s0 = sc / x, s1 = sc * x;
    EXPECT_NEAR(peak_uniaxial_stress(Model::PLANE_STRESS, c0, delta, s0, s1) /
                    peak_with_history_2d(c0, delta, s0, s1),
                1.0, 2e-3);
  }
}

TEST(Softening, CalibrationGivesTheStrengthAndKeepsG0)
{
  const double e = 8.58e9, g0 = 100.0, delta = 1.5e-3;
  for (Model m : {Model::PLANE_STRESS, Model::PLANE_STRAIN, Model::THREE_D}) {
    const double c0 = conical_c0(m, e, delta);
    const double sc = critical_stretch(m, e, g0, delta);
    const double smax = max_softening_strength(m, c0, delta, sc);
    // the brittle law's peak is E2 sc
    EXPECT_NEAR(peak_uniaxial_stress(m, c0, delta, sc, sc) / smax, 1.0, 1e-12);
    for (double frac : {0.9, 0.5, 0.2}) {
      const SofteningLaw law = softening_law(m, c0, delta, sc, frac * smax);
      EXPECT_LT(law.s0, sc);
      EXPECT_GT(law.s1, sc);
      EXPECT_NEAR(law.s0 * law.s1 / (sc * sc), 1.0, 1e-12);
      EXPECT_NEAR(fracture_energy_of_bonds(m, c0, std::sqrt(law.s0 * law.s1), delta) / g0, 1.0,
                  1e-12);
      EXPECT_NEAR(peak_uniaxial_stress(m, c0, delta, law.s0, law.s1) / (frac * smax), 1.0, 1e-8);
    }
    EXPECT_THROW(softening_law(m, c0, delta, sc, 1.01 * smax), std::invalid_argument);
    EXPECT_THROW(softening_law(m, c0, delta, sc, 0.0), std::invalid_argument);
    EXPECT_THROW(softening_law(m, c0, delta, sc, -1.0), std::invalid_argument);
  }
}

TEST(Softening, BondModelTables)
{
  const double delta = 2e-3;
  const Model m = Model::PLANE_STRESS;
  BondModel model;
  model.resize(3);
  const std::vector<char> forms = {0, 1, 1, 1};
  // brittle everywhere: no softening, the tables are the paper's
  std::vector<BondMaterial> mats = {{0, 0}, {10e9, 50.0}, {20e9, 30.0}, {10e9, 50.0}};
  for (InterlayerRule rule : {InterlayerRule::MIN, InterlayerRule::ENERGY, InterlayerRule::MAX}) {
    model.calibrate(m, delta, rule, forms, mats);
    EXPECT_FALSE(model.any_softening());
  }
  model.calibrate(m, delta, InterlayerRule::MIN, forms, mats);
  for (int i = 1; i <= 3; i++) {
    EXPECT_EQ(model.min_breaking_stretch(i),
              std::min({model.breaking_stretch(i, 1), model.breaking_stretch(i, 2),
                        model.breaking_stretch(i, 3)}));
    for (int j = 1; j <= 3; j++) {
      EXPECT_FALSE(model.softens(i, j));
      EXPECT_EQ(model.softening_onset(i, j), model.breaking_stretch(i, j));
    }
  }
  // type 1 softens; type 2 is brittle; 3 is type 1's material without it
  const double sc1 = model.breaking_stretch(1, 1);
  const double smax1 = max_softening_strength(m, model.peak_modulus(1, 1), delta, sc1);
  mats[1].strength = 0.4 * smax1;
  model.calibrate(m, delta, InterlayerRule::MIN, forms, mats);
  EXPECT_TRUE(model.any_softening());
  EXPECT_TRUE(model.softens(1, 1));
  EXPECT_FALSE(model.softens(2, 2));
  EXPECT_NEAR(model.softening_onset(1, 1) * model.softening_end(1, 1) / (sc1 * sc1), 1.0, 1e-14);
  EXPECT_NEAR(peak_uniaxial_stress(m, model.peak_modulus(1, 1), delta, model.softening_onset(1, 1),
                                   model.softening_end(1, 1)) /
                  mats[1].strength,
              1.0, 1e-8);
  // an inter-layer bond softens from the smaller onset, with the rule's G0
  for (int j : {2, 3}) {
    EXPECT_TRUE(model.softens(1, j));
    EXPECT_EQ(model.softening_onset(1, j), model.softening_onset(1, 1));
    EXPECT_NEAR(model.softening_onset(1, j) * model.softening_end(1, j) /
                    std::pow(model.breaking_stretch(1, j), 2),
                1.0, 1e-14);
    EXPECT_EQ(model.softening_onset(j, 1), model.softening_onset(1, j));
  }
  EXPECT_EQ(model.min_breaking_stretch(1), model.softening_onset(1, 1));
  // an interface with a strength of its own
  model.set_interface(2, 3, 5.0, 0.0, 1.0e5);
  model.calibrate(m, delta, InterlayerRule::MIN, forms, mats);
  EXPECT_TRUE(model.softens(2, 3));
  EXPECT_NEAR(peak_uniaxial_stress(m, model.peak_modulus(2, 3), delta, model.softening_onset(2, 3),
                                   model.softening_end(2, 3)) /
                  1.0e5,
              1.0, 1e-8);
  // too strong for the interface's G0
  model.set_interface(2, 3, 5.0, 0.0, 1.0e9);
  try {
    model.calibrate(m, delta, InterlayerRule::MIN, forms, mats);
    FAIL() << "no error for a strength above what the bond can carry";
  } catch (StrengthError &e) {
    EXPECT_EQ(e.itype, 2);
    EXPECT_EQ(e.jtype, 3);
    EXPECT_NE(std::string(e.what()).find("above what a bond"), std::string::npos);
  }
  // a ply cannot soften
  model.set_interface(2, 3, 0.0, 0.0, 0.0);
  BeddingInput ply;
  model.set_ply(1, ply);
  try {
    model.calibrate(m, delta, InterlayerRule::MIN, forms, mats);
    FAIL() << "no error for a softening ply";
  } catch (StrengthError &e) {
    EXPECT_EQ(e.itype, 1);
    EXPECT_NE(std::string(e.what()).find("isotropic"), std::string::npos);
  }
}

TEST(Softening, RestartRecordKeepsInterfaceStrength)
{
  BondModel a, b;
  a.resize(2);
  b.resize(2);
  a.set_interface(1, 2, 5.0, 0.0, 2.5e6);
  Record r;
  a.put_inputs(r);
  b.take_inputs(r);
  EXPECT_EQ(b.interface_strength(2, 1), 2.5e6);
  // a brittle model's record has no such section (the record it always had)
  BondModel c;
  c.resize(2);
  c.set_interface(1, 2, 5.0, 0.0);
  Record rc;
  c.put_inputs(rc);
  EXPECT_FALSE(rc.has("interface_strength"));
}

TEST(Softening, MaterialWords)
{
  Material m = parse_material_line("rock 10e9 G0 50 2500 strength 4e6");
  EXPECT_EQ(m.strength, 4e6);
  EXPECT_EQ(m.density, 2500.0);
  m = parse_material_line("rock 10e9 KIC 1e6 strength 4e6");
  EXPECT_EQ(m.strength, 4e6);
  EXPECT_EQ(m.density, 0.0);
  EXPECT_EQ(parse_material_line("rock 10e9 G0 50").strength, 0.0);
  EXPECT_THROW(parse_material_line("rock 10e9 G0 50 strength -3"), std::invalid_argument);
  EXPECT_THROW(parse_material_line("rock 10e9 G0 50 strength 0"), std::invalid_argument);
  EXPECT_THROW(parse_material_line("rock 10e9 G0 50 strength"), std::invalid_argument);
  m = parse_material_keywords({"E", "10e9", "G0", "50", "strength", "3e6"});
  EXPECT_EQ(m.strength, 3e6);
  try {
    parse_material_keywords({"E", "10e9", "G0", "50", "strength", "-3e6"});
    FAIL();
  } catch (std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("strength must be > 0"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("-3e6"), std::string::npos);
  }
}

TEST(Softening, OptionalStoreFieldCostsNothingUntilEnabled)
{
  BondStore store;
  const int flags = BondStore::TRAVELS | BondStore::RESTART | BondStore::WIDENS;
  const int h = store.add_entry_double("peak_stretch", flags | BondStore::OPTIONAL);
  const int n = store.add_row_int("entries", 0, 0);
  store.rewidth(4, 3, 0);
  EXPECT_EQ(store.entry_double(h), nullptr);
  EXPECT_FALSE(store.enabled(h));
  EXPECT_EQ(store.entry_record_size(BondStore::TRAVELS), 0);
  const double before = store.memory_usage();
  store.enable(h);
  EXPECT_GT(store.memory_usage(), before);
  ASSERT_NE(store.entry_double(h), nullptr);
  for (int i = 0; i < 3; i++)
    for (int k = 0; k < 4; k++) EXPECT_EQ(store.entry_double(h)[i][k], 0.0);
  store.row_int(n)[1] = 3;
  for (int k = 0; k < 3; k++) store.entry_double(h)[1][k] = 0.1 * (k + 1);
  double buf[8];
  EXPECT_EQ(store.pack_entry_fields(1, BondStore::RESTART, 3, buf), 3);
  EXPECT_EQ(store.unpack_entry_fields(2, BondStore::RESTART, 3, buf), 3);
  for (int k = 0; k < 3; k++) EXPECT_EQ(store.entry_double(h)[2][k], 0.1 * (k + 1));
  // widening keeps it
  store.rewidth(6, 3, 3);
  EXPECT_EQ(store.entry_double(h)[2][1], 0.2);
  ASSERT_EQ(store.entry_record_names(BondStore::RESTART).size(), 1u);
  EXPECT_EQ(store.entry_record_names(BondStore::RESTART)[0], "peak_stretch[entry]");
}

// ---- Weibull heterogeneity ----

#include "peri_shale_weibull.h"

// the drawn factors follow the Weibull distribution of mean 1: the
// Kolmogorov-Smirnov statistic of 20000 draws below its 1 % critical value
// 1.63 / sqrt(n), and the sample mean 1 within 4 standard errors
TEST(Weibull, DrawsFollowTheDistribution)
{
  const int n = 20000;
  for (double k : {3.0, 6.0, 12.0}) {
    std::vector<double> x(n);
    double sum = 0.0, sum2 = 0.0;
    for (int i = 0; i < n; i++) {
      x[i] = weibull_factor(k, hashed_uniform(4711, i + 1, WEIBULL_STRENGTH));
      sum += x[i];
      sum2 += x[i] * x[i];
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_NEAR(mean, 1.0, 4.0 * sd / std::sqrt(n)) << k;
    // the coefficient of variation of a Weibull variate: sqrt(G(1+2/k)/G(1+1/k)^2 - 1)
    const double cv = std::sqrt(std::tgamma(1 + 2 / k) / std::pow(std::tgamma(1 + 1 / k), 2) - 1.0);
    EXPECT_NEAR(sd / cv, 1.0, 0.05) << k;
    EXPECT_LT(weibull_ks_statistic(k, x.data(), n), 1.63 / std::sqrt(n)) << k;
  }
  // a wrong shape is rejected by the same statistic
  std::vector<double> x(n);
  for (int i = 0; i < n; i++) x[i] = weibull_factor(6.0, hashed_uniform(4711, i + 1, 1));
  EXPECT_GT(weibull_ks_statistic(4.0, x.data(), n), 1.63 / std::sqrt(n));
}

TEST(Weibull, HashIsDeterministicAndStreamsDiffer)
{
  EXPECT_EQ(hashed_uniform(1, 77, 1), hashed_uniform(1, 77, 1));
  EXPECT_NE(hashed_uniform(1, 77, 1), hashed_uniform(1, 77, 2));
  EXPECT_NE(hashed_uniform(1, 77, 1), hashed_uniform(2, 77, 1));
  EXPECT_NE(hashed_uniform(1, 77, 1), hashed_uniform(1, 78, 1));
  for (long id = 1; id < 1000; id++) {
    const double u = hashed_uniform(123, id, 1);
    EXPECT_GT(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
  // the bond's factors are symmetric in its two ends
  EXPECT_EQ(bond_modulus_factor(0.7, 1.3), bond_modulus_factor(1.3, 0.7));
  EXPECT_EQ(bond_strength_factor(0.7, 1.3), 0.7);
}

TEST(Weibull, MaterialWordsAndModel)
{
  Material m = parse_material_line("rock 10e9 G0 50 2500 weibull_E 6 weibull_strength 3");
  EXPECT_EQ(m.weibull_modulus, 6.0);
  EXPECT_EQ(m.weibull_strength, 3.0);
  EXPECT_THROW(parse_material_line("rock 10e9 G0 50 weibull_E 0"), std::invalid_argument);
  EXPECT_THROW(parse_material_line("rock 10e9 G0 50 weibull_E -2"), std::invalid_argument);
  m = parse_material_keywords({"E", "1e9", "G0", "5", "weibull_strength", "12"});
  EXPECT_EQ(m.weibull_strength, 12.0);
  BondModel model;
  model.resize(2);
  model.set_seed(99);
  std::vector<BondMaterial> mats = {{0, 0}, {10e9, 50.0, 0.0, 6.0, 0.0}, {10e9, 50.0}};
  model.calibrate(Model::PLANE_STRESS, 2e-3, InterlayerRule::MIN, {0, 1, 1}, mats);
  EXPECT_TRUE(model.heterogeneous());
  double w[2];
  const double x0[3] = {1.5e-3, -0.0, 0.0}, same[3] = {1.5e-3, 0.0, 0.0};
  model.particle_factors(1, x0, w);
  EXPECT_EQ(w[0], weibull_factor(6.0, hashed_uniform(99, position_key(same), WEIBULL_MODULUS)));
  EXPECT_EQ(w[1], 1.0);
  const double moved[3] = {1.5e-3 + 1e-18, 0.0, 0.0};
  EXPECT_NE(position_key(moved), position_key(same));
  model.particle_factors(2, x0, w);
  EXPECT_EQ(w[0], 1.0);
  EXPECT_EQ(w[1], 1.0);
}

// The pair style's log of its constants: the lines per type and per pair
// of types carry the calibrated model's numbers (read back here with
// printf's %g, against which {fmt}'s is checked too), NULL types and
// plies get their own lines, and one material in two types makes no pair
// line.

#include "peri_shale_pair_report.h"

#include "gtest/gtest.h"

#include <cstdio>
#include <string>
#include <vector>

using PeriShale::BondModel;
using PeriShale::InterlayerRule;
using PeriShale::Material;
using PeriShale::Model;

namespace {
constexpr double DELTA = 1.2e-3;

std::string g(const char *format, double v)
{
  char buf[64];
  snprintf(buf, sizeof(buf), format, v);
  return buf;
}

Material material(const std::string &name, double e, double g0)
{
  Material m;
  m.name = name;
  m.youngs_modulus = e;
  m.fracture_value = g0;
  return m;
}

// types 1 and 2 of one rock, 3 of another, 4 NULL; an interface between
// 1 and 3 (type 2 meets type 3 through inter-layer bonds)
struct Body {
  std::vector<Material> materials = {material("shale", 23.4e9, 31.0),
                                     material("sand", 9.1e9, 12.0)};
  std::vector<int> tmap = {-1, 0, 0, 1, -1};
  BondModel model;
  explicit Body(Model dim = Model::PLANE_STRESS, bool ply = false)
  {
    model.resize(4);
    model.set_interface(1, 3, 20.0, 0.0);
    if (ply) {
      PeriShale::BeddingInput in;
      in.angle_deg = 30.0;
      in.e_normal = 15e9;
      model.set_ply(2, in);
    }
    std::vector<PeriShale::BondMaterial> bm(5, PeriShale::BondMaterial{0.0, 0.0});
    for (int i = 1; i <= 3; i++)
      bm[i] = {materials[tmap[i]].youngs_modulus, materials[tmap[i]].g0(dim)};
    model.calibrate(dim, DELTA, InterlayerRule::MIN, {0, 1, 1, 1, 0}, bm);
  }
  std::string report() const
  {
    return PeriShale::pair_type_report(model, InterlayerRule::MIN, materials, tmap);
  }
};
}    // namespace

TEST(PairReport, TypeAndPairLinesCarryTheModelsNumbers)
{
  const Body b;
  const std::string r = b.report();
  EXPECT_NE(r.find("  type 1 material shale: E = 2.34e+10 Pa, G0 = 31 J/m^2, c0 = " +
                   g("%.6g", b.model.peak_modulus(1, 1)) +
                   ", s0 = " + g("%.6g", b.model.breaking_stretch(1, 1)) + "\n"),
            std::string::npos)
      << r;
  EXPECT_NE(r.find("  type 4: NULL (no bonds)\n"), std::string::npos);
  EXPECT_NE(
      r.find("  types 1-3 interface: G0 = 20 J/m^2, c0 = " + g("%.6g", b.model.peak_modulus(1, 3)) +
             " (mean of the two types), breaks at s = " +
             g("%.6g", b.model.breaking_stretch(1, 3)) + "\n"),
      std::string::npos)
      << r;
  EXPECT_NE(r.find("  types 2-3 inter-layer: c0 = " + g("%.6g", b.model.peak_modulus(2, 3)) +
                   " (halves "),
            std::string::npos)
      << r;
  EXPECT_NE(
      r.find(", breaks together at s = " + g("%.6g", b.model.breaking_stretch(2, 3)) + " (min)\n"),
      std::string::npos);
  // one material in types 1 and 2: no pair line; none with the NULL type
  EXPECT_EQ(r.find("types 1-2"), std::string::npos);
  EXPECT_EQ(r.find("-4 "), std::string::npos);
}

TEST(PairReport, PliesGetTheirStiffness)
{
  const Body b(Model::PLANE_STRESS, true);
  const std::string r = b.report();
  const std::string ply = "    bedding at 30 deg: g = 1 + " + g("%.6g", b.model.ply(2).a);
  EXPECT_NE(r.find(ply), std::string::npos) << r;
  EXPECT_NE(r.find("(implied: bond-based PD has C66 = C12)"), std::string::npos);
  // a ply's lines follow its type's line
  EXPECT_LT(r.find("  type 2 material"), r.find(ply));
  EXPECT_LT(r.find(ply), r.find("  type 3 material"));
}

TEST(PairReport, SettingsLines)
{
  PeriShale::PairSettings s;
  s.horizon = 0.002;
  const std::string a =
      PeriShale::pair_settings_report(s, 2, 5e-4, "avx2", "avx512f", 5e-4, "lattice");
  EXPECT_EQ(
      a,
      "PERI_SHALE pair peri/shale: horizon 0.002 m, model plane_stress (bond-based nu = 0.3333), "
      "interlayer rule min, thickness 0.0005 m (z box length), contact off, bond rows "
      "avx2, bond blocks avx512f\n"
      "  m = delta/dx = 4 (dx = 0.0005 m from lattice)\n");
  s.model = Model::THREE_D;
  s.contact = 1;
  s.blocks = 0;
  EXPECT_EQ(PeriShale::pair_settings_report(s, 3, 1.0, "default", "default", 0.0, "lattice"),
            "PERI_SHALE pair peri/shale: horizon 0.002 m, model 3d (bond-based nu = 0.25), "
            "interlayer rule "
            "min, contact on, bond rows default\n");
}

// a state-based material says so, with its nu and moduli
TEST(PairReport, StateBasedTypeLine)
{
  Material m;
  m.name = "glass_nu";
  m.youngs_modulus = 72e9;
  m.fracture_value = 3.8;
  m.poisson_given = true;
  m.poisson = 0.22;
  BondModel model;
  model.resize(1);
  PeriShale::BondMaterial bm{72e9, 3.8};
  bm.lps = true;
  bm.poisson = 0.22;
  model.calibrate(Model::PLANE_STRESS, 2e-3, InterlayerRule::MIN, {0, 1},
                  {PeriShale::BondMaterial{0, 0}, bm});
  const std::string r = PeriShale::pair_type_report(model, InterlayerRule::MIN, {m}, {-1, 0});
  EXPECT_NE(r.find("state-based (linear peridynamic solid): nu = 0.22, K = 4.61538e+10 Pa, mu = "
                   "2.95082e+10 Pa"),
            std::string::npos)
      << r;
}

// The checks of pair peri/shale's input as verdicts: empty for input that
// is fine, else the message the pair style stops or warns with.

#include "peri_shale_pair_checks.h"

#include "gtest/gtest.h"

#include <string>
#include <vector>

using PeriShale::BondModel;
using PeriShale::Material;

namespace {
bool names(const std::string &text, const std::vector<std::string> &needles)
{
  for (const auto &n : needles)
    if (text.find(n) == std::string::npos) return false;
  return !text.empty();
}

Material material(const std::string &name, double e, double g0, double density = 0.0)
{
  Material m;
  m.name = name;
  m.youngs_modulus = e;
  m.fracture_value = g0;
  m.density = density;
  return m;
}
}    // namespace

TEST(PairChecks, HorizonAgainstTheBox)
{
  const double prd[3] = {0.1, 0.05, 1.0};
  const int periodic[3] = {0, 1, 0};
  EXPECT_EQ(PeriShale::horizon_spans_box(0.002, prd, 2), "");
  // (z is not an edge in 2d)
  EXPECT_TRUE(names(PeriShale::horizon_spans_box(2.0, prd, 2),
                    {"horizon 2 m", "longest edge 0.1 m", "0.002 for 2 mm"}));
  EXPECT_EQ(PeriShale::periodic_edge_too_short(0.002, prd, periodic, 2), "");
  EXPECT_EQ(PeriShale::periodic_edge_too_short(0.03, prd, periodic, 2),
            "Pair style peri/shale: the periodic box length 0.05 in y must exceed twice the "
            "horizon 0.03");
}

TEST(PairChecks, TypeWithoutMaterial)
{
  EXPECT_EQ(PeriShale::type_without_material({0, 1, 1}, 2), "");
  EXPECT_TRUE(names(PeriShale::type_without_material({0, 1, 0, 0}, 3),
                    {"type 2 has no material", "pair_coeff 2 2 E"}));
}

TEST(PairChecks, CoarseHorizon)
{
  EXPECT_EQ(PeriShale::coarse_horizon(0.002, 0.0005), "");
  EXPECT_EQ(PeriShale::coarse_horizon(0.002, 0.001), "");
  EXPECT_TRUE(names(PeriShale::coarse_horizon(0.0015, 0.001),
                    {"m = 1.5 particle spacings", "dx = 0.001 m", "at least 2"}));
}

TEST(PairChecks, ImplausibleInputsInSi)
{
  BondModel model;
  model.resize(2);
  const std::vector<Material> materials = {material("shale", 1e10, 50.0)};
  EXPECT_EQ(PeriShale::implausible_inputs(model, materials, {-1, 0, -1}), "");
  model.set_interface(1, 2, 1e-3, 0.0);
  EXPECT_EQ(PeriShale::implausible_inputs(model, materials, {-1, 0, -1}),
            "Pair style peri/shale, interface 1-2: G0 = 0.001 J/m^2 is outside 0.01 to 1e7 "
            "J/m^2 (pair_style keyword check_units no accepts it)");
  model.set_interface(1, 2, 20.0, 72.0);
  EXPECT_TRUE(names(PeriShale::implausible_inputs(model, materials, {-1, 0, -1}),
                    {"interface 1-2: E = 72 Pa", "1 MPa to 10 TPa"}));
  model.set_interface(1, 2, 0.0, 0.0);
  EXPECT_TRUE(
      names(PeriShale::implausible_inputs(model, {material("glass", 72.0, 5.0)}, {-1, 0, 0}),
            {"Pair style peri/shale, type 1: material glass: E = 72 Pa", "check_units no"}));
}

TEST(PairChecks, VolumeAgainstTheLatticeCell)
{
  const double dx = 1e-3, h = 2e-3;
  EXPECT_EQ(PeriShale::volume_verdict(dx * dx * h, dx, h, 2).error, "");
  EXPECT_EQ(PeriShale::volume_verdict(dx * dx * h, dx, h, 2).warning, "");
  const auto off = PeriShale::volume_verdict(1.05 * dx * dx * dx, dx, h, 3);
  EXPECT_EQ(off.error, "");
  EXPECT_TRUE(names(off.warning, {"differs from the lattice cell 1e-09 m^3", "spacing 0.001 m)"}));
  // create_atoms' 1 m^3
  const auto forgotten = PeriShale::volume_verdict(1.0, dx, h, 2);
  EXPECT_TRUE(
      names(forgotten.error,
            {"mean particle volume 1 m^3 is 5e+08 times", "spacing 0.001 m times the thickness"}));
  EXPECT_EQ(forgotten.warning, "");
}

TEST(PairChecks, Densities)
{
  const std::vector<Material> materials = {material("shale", 1e10, 50.0, 2500.0),
                                           material("sand", 1e10, 50.0)};
  const std::vector<int> tmap = {-1, 0, 1, -1};
  const int type[5] = {1, 2, 3, 1, 1};
  const double rmass[5] = {2500.0, 1.0, 1.0, 2400.0, 2600.0};
  const PeriShale::DensityScan scan = PeriShale::scan_densities(5, type, rmass, materials, tmap);
  EXPECT_EQ(scan.bad, 2);
  EXPECT_EQ(scan.type, 1);
  EXPECT_EQ(scan.density, 2400.0);
  EXPECT_EQ(PeriShale::density_warning(7, scan, materials, tmap),
            "Pair peri/shale: 7 particles have a density that differs from their material's "
            "(e.g. type 1: 2400 vs 2500 kg/m^3); set it with 'set type 1 density'");
  EXPECT_EQ(PeriShale::density_warning(7, PeriShale::DensityScan(), materials, tmap),
            "Pair peri/shale: 7 particles have a density that differs from their material's");
  EXPECT_EQ(PeriShale::scan_densities(1, type, rmass, materials, tmap).bad, 0);
}

// What pair_style and pair_coeff peri/shale say, parsed without LAMMPS:
// the settings with their defaults and the model from the box, a bedding
// plane's and a ply's keywords, the list of materials the types name, and
// each error's message (the pair style stops with it as it is).

#include "peri_shale_pair_input.h"

#include "gtest/gtest.h"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

using PeriShale::BeddingInput;
using PeriShale::InterfaceInput;
using PeriShale::Material;
using PeriShale::MissingValue;
using PeriShale::Model;
using PeriShale::PairSettings;
using PeriShale::WordReader;

namespace {
// numbers as strtod reads a whole word, yes/no words as LAMMPS's; a word
// that is neither is an error of its own (LAMMPS's, in the pair style)
WordReader reader()
{
  WordReader r;
  r.is_number = [](const std::string &w) {
    char *end = nullptr;
    std::strtod(w.c_str(), &end);
    return !w.empty() && *end == '\0';
  };
  r.value = [r](const std::string &w) {
    if (!r.is_number(w)) throw std::runtime_error("not a number: " + w);
    return std::strtod(w.c_str(), nullptr);
  };
  r.logical = [](const std::string &w) {
    if (w == "yes" || w == "on" || w == "true" || w == "1") return 1;
    if (w == "no" || w == "off" || w == "false" || w == "0") return 0;
    throw std::runtime_error("not yes or no: " + w);
  };
  return r;
}

// the time-step policy's keywords, taken by the hook
std::vector<std::string> hooked;
bool hook(const std::string &key, const std::string &value)
{
  if (key.rfind("timestep_", 0) != 0) return false;
  hooked.push_back(key + "=" + value);
  return true;
}

PairSettings style(const std::vector<std::string> &words, int dimension = 2)
{
  PairSettings s;
  PeriShale::parse_pair_style_words(words, dimension, reader(), hook, s);
  return s;
}

std::string style_error(const std::vector<std::string> &words, int dimension = 2)
{
  try {
    style(words, dimension);
  } catch (std::invalid_argument &e) {
    return e.what();
  }
  return "";
}

std::string bedding_error(const std::vector<std::string> &words, int dimension)
{
  try {
    PeriShale::parse_bedding_words(words, dimension, reader());
  } catch (std::invalid_argument &e) {
    return e.what();
  }
  return "";
}
}    // namespace

TEST(PairInput, StyleDefaultsAndTheModelFromTheBox)
{
  const PairSettings s = style({"0.002"});
  EXPECT_EQ(s.horizon, 0.002);
  EXPECT_EQ(s.model, Model::PLANE_STRESS);
  EXPECT_EQ(s.model_set, 0);
  EXPECT_EQ(s.rule, PeriShale::InterlayerRule::MIN);
  EXPECT_EQ(s.thickness_box, 1);
  EXPECT_EQ(s.contact, 0);
  EXPECT_EQ(s.contact_scale, 15.0);
  EXPECT_EQ(s.runaway, 10.0);
  EXPECT_EQ(s.check_units, 1);
  EXPECT_EQ(s.blocks, 1);
  EXPECT_EQ(s.shared_constants, 1);
  EXPECT_EQ(style({"0.002"}, 3).model, Model::THREE_D);
}

TEST(PairInput, StyleKeywordsAndTheHook)
{
  hooked.clear();
  const PairSettings s = style({"3e-3",
                                "model",
                                "plane_strain",
                                "interlayer",
                                "energy",
                                "thickness",
                                "5e-4",
                                "timestep_check",
                                "error",
                                "contact",
                                "yes",
                                "contact_scale",
                                "4",
                                "runaway",
                                "0",
                                "check_units",
                                "no",
                                "blocks",
                                "off",
                                "constants",
                                "full",
                                "timestep_safety",
                                "0.5"});
  EXPECT_EQ(s.model, Model::PLANE_STRAIN);
  EXPECT_EQ(s.model_set, 1);
  EXPECT_EQ(s.rule, PeriShale::InterlayerRule::ENERGY);
  EXPECT_EQ(s.thickness_box, 0);
  EXPECT_EQ(s.thickness, 5e-4);
  EXPECT_EQ(s.contact, 1);
  EXPECT_EQ(s.contact_scale, 4.0);
  EXPECT_EQ(s.runaway, 0.0);
  EXPECT_EQ(s.check_units, 0);
  EXPECT_EQ(s.blocks, 0);
  EXPECT_EQ(s.shared_constants, 0);
  EXPECT_EQ(hooked, (std::vector<std::string>{"timestep_check=error", "timestep_safety=0.5"}));
}

TEST(PairInput, AStyleCommandStartsFromTheDefaultsButKeepsTheContactSpacing)
{
  PairSettings s;
  PeriShale::parse_pair_style_words({"0.002", "contact", "yes", "runaway", "3"}, 2, reader(), hook,
                                    s);
  s.contact_dx = 5e-4;
  PeriShale::parse_pair_style_words({"0.004"}, 2, reader(), hook, s);
  EXPECT_EQ(s.horizon, 0.004);
  EXPECT_EQ(s.contact, 0);
  EXPECT_EQ(s.runaway, 10.0);
  EXPECT_EQ(s.contact_dx, 5e-4);
}

TEST(PairInput, StyleErrorsNameTheWord)
{
  EXPECT_EQ(style_error({"-1"}), "Pair style peri/shale horizon must be > 0, got -1");
  EXPECT_EQ(style_error({"0.002", "model", "membrane"}),
            "Pair style peri/shale model must be plane_stress, plane_strain or 3d, got membrane");
  EXPECT_EQ(style_error({"0.002", "interlayer", "avg"}),
            "Pair style peri/shale interlayer must be min, energy or max, got avg");
  EXPECT_EQ(style_error({"0.002", "thickness", "0"}),
            "Pair style peri/shale thickness must be > 0 or 'box', got 0");
  EXPECT_EQ(style_error({"0.002", "constants", "half"}),
            "Pair style peri/shale constants must be shared or full, got half");
  EXPECT_EQ(style_error({"0.002", "contact_scale", "0"}),
            "Pair style peri/shale contact_scale must be > 0, got 0");
  EXPECT_EQ(style_error({"0.002", "runaway", "-1"}),
            "Pair style peri/shale runaway must be >= 0 (0 = no check), got -1");
  EXPECT_EQ(style_error({"0.002", "model", "3d"}),
            "Pair style peri/shale model 3d needs a 3d box, but dimension is 2");
  EXPECT_EQ(style_error({"0.002", "thickness", "1e-3"}, 3),
            "Pair style peri/shale thickness applies to 2d only");
  EXPECT_NE(style_error({"0.002", "colour", "red"})
                .find("Unknown pair style peri/shale keyword "
                      "colour (expected model, interlayer"),
            std::string::npos);
  // a keyword without its value: what LAMMPS's missing_cmd_args names
  try {
    style({"0.002", "contact"});
    FAIL() << "no error";
  } catch (MissingValue &e) {
    EXPECT_STREQ(e.what(), "pair_style peri/shale contact");
  }
  EXPECT_THROW(style({}), MissingValue);
  // a word that is no number: the reader's own error
  EXPECT_THROW(style({"0.002", "runaway", "far"}), std::runtime_error);
}

TEST(PairInput, Interface)
{
  const InterfaceInput in =
      PeriShale::parse_interface_words({"G0", "20", "E", "5e9"}, "1", "2", reader());
  EXPECT_EQ(in.g0, 20.0);
  EXPECT_EQ(in.e, 5e9);
  EXPECT_EQ(PeriShale::parse_interface_words({"G0", "7"}, "1", "2", reader()).e, 0.0);
  auto error = [](const std::vector<std::string> &words) -> std::string {
    try {
      PeriShale::parse_interface_words(words, "*", "*", reader());
    } catch (std::invalid_argument &e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error({"G0", "-1"}), "pair_coeff peri/shale interface G0 must be > 0, got -1");
  EXPECT_EQ(error({"E", "1e9"}),
            "pair_coeff peri/shale interface between types * and * needs G0 value");
  EXPECT_EQ(error({"KIC", "1e6"}),
            "pair_coeff peri/shale interface: unknown keyword KIC (expected G0, E, strength)");
  EXPECT_EQ(error({"G0"}), "pair_coeff peri/shale interface G0");
}

TEST(PairInput, BeddingIn2dAnd3d)
{
  const BeddingInput a = PeriShale::parse_bedding_words(
      {"30", "E_normal", "5e9", "G0_along", "12", "nu12", "0.2"}, 2, reader());
  EXPECT_EQ(a.angle_deg, 30.0);
  EXPECT_EQ(a.e_normal, 5e9);
  EXPECT_EQ(a.g0_along, 12.0);
  EXPECT_EQ(a.nu12, 0.2);
  const BeddingInput b = PeriShale::parse_bedding_words({"0", "1", "1"}, 3, reader());
  EXPECT_EQ(b.normal[0], 0.0);
  EXPECT_EQ(b.normal[1], 1.0);
  EXPECT_EQ(b.normal[2], 1.0);
  // each keyword defaults to the isotropic value (0 here: the model fills it)
  EXPECT_EQ(b.e_normal, 0.0);
  EXPECT_EQ(b.g0_along, 0.0);
}

TEST(PairInput, BeddingErrorsNameTheWord)
{
  EXPECT_EQ(bedding_error({"30", "E_normal", "-1e9"}, 2),
            "pair_coeff peri/shale bedding E_normal must be > 0, got -1e9");
  EXPECT_EQ(bedding_error({"30", "Ex", "1e9"}, 2),
            "pair_coeff peri/shale bedding: unknown keyword Ex (expected E_normal, G0_along, "
            "nu12)");
  EXPECT_EQ(bedding_error({"0", "0", "0", "E_normal", "5e9"}, 3),
            "pair_coeff peri/shale bedding: in 3d the bedding is given by its normal nx ny nz, "
            "got 0 0 0");
  EXPECT_EQ(bedding_error({"30", "E_normal", "5e9"}, 3),
            "pair_coeff peri/shale bedding: in 3d the bedding is given by its normal nx ny nz, "
            "got E_normal where component 2 should be");
  EXPECT_EQ(bedding_error({"0", "0", "1", "E_normal", "5e9"}, 2),
            "pair_coeff peri/shale bedding: in 2d the bedding is given by one angle, then "
            "keywords; got the extra number 0");
  EXPECT_EQ(bedding_error({}, 2), "pair_coeff peri/shale bedding");
  EXPECT_EQ(bedding_error({"30", "nu12"}, 2), "pair_coeff peri/shale bedding nu12");
}

TEST(PairInput, MaterialLists)
{
  std::vector<Material> found;
  PeriShale::add_material_entry(found, "shale 1e10 G0 50");
  PeriShale::add_material_entry(found, "sand 5e9 KIC 1e6 2300");
  EXPECT_THROW(PeriShale::add_material_entry(found, "shale 2e10 G0 40"), std::invalid_argument);
  try {
    PeriShale::add_material_entry(found, "sand 2e10 G0 40");
  } catch (std::invalid_argument &e) {
    EXPECT_STREQ(e.what(), "material sand is defined twice");
  }
  ASSERT_EQ(found.size(), 2u);
  EXPECT_EQ(PeriShale::material_names(found), " shale sand");
  ASSERT_NE(PeriShale::find_material(found, "sand"), nullptr);
  EXPECT_EQ(PeriShale::find_material(found, "sand")->density, 2300.0);
  EXPECT_EQ(PeriShale::find_material(found, "basalt"), nullptr);

  // a material given again by name replaces the first, at its index
  std::vector<Material> materials;
  Material m = found[0];
  EXPECT_EQ(PeriShale::store_material(materials, m), 0);
  EXPECT_EQ(PeriShale::store_material(materials, found[1]), 1);
  m.youngs_modulus = 3e10;
  EXPECT_EQ(PeriShale::store_material(materials, m), 0);
  ASSERT_EQ(materials.size(), 2u);
  EXPECT_EQ(materials[0].youngs_modulus, 3e10);
}

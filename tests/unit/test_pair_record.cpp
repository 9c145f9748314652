// The pair style's restart record: its settings and type tables (the
// materials, the type map, the interfaces and the plies) round trip bit
// for bit through the record's bytes; a missing setting takes its default,
// and a record that does not fit is an error naming what.

#include "peri_shale_pair_record.h"

#include "gtest/gtest.h"

#include <stdexcept>
#include <string>
#include <vector>

using PeriShale::BondModel;
using PeriShale::Material;
using PeriShale::PairSettings;
using PeriShale::Record;

namespace {
Record through_bytes(const Record &r)
{
  const auto b = r.bytes();
  return Record::parse(b.data(), b.size());
}

std::string take_error(const Record &r, int ntypes)
{
  std::vector<Material> materials;
  std::vector<int> tmap(ntypes + 1, -1);
  BondModel model;
  model.resize(ntypes);
  try {
    PeriShale::take_type_tables(r, ntypes, materials, tmap, model);
  } catch (std::invalid_argument &e) {
    return e.what();
  }
  return "";
}
}    // namespace

TEST(PairRecord, SettingsRoundTrip)
{
  PairSettings s;
  s.horizon = 1.0 / 3.0;
  s.model = PeriShale::Model::PLANE_STRAIN;
  s.model_set = 1;
  s.rule = PeriShale::InterlayerRule::MAX;
  s.thickness_box = 0;
  s.thickness = 7e-4;
  s.contact = 1;
  s.contact_scale = 3.5;
  s.runaway = 0.0;
  s.check_units = 0;
  s.blocks = 0;
  s.shared_constants = 0;
  s.contact_dx = 0.1 / 3.0;
  Record r;
  PeriShale::put_settings(r, s);
  const Record q = through_bytes(r);
  EXPECT_EQ(q.value("layout", 0.0), PeriShale::PAIR_RECORD_LAYOUT);
  PairSettings t;
  PeriShale::take_settings(q, t);
  EXPECT_EQ(t.horizon, s.horizon);
  EXPECT_EQ(t.model, s.model);
  EXPECT_EQ(t.model_set, 1);
  EXPECT_EQ(t.rule, s.rule);
  EXPECT_EQ(t.thickness_box, 0);
  EXPECT_EQ(t.thickness, s.thickness);
  EXPECT_EQ(t.contact, 1);
  EXPECT_EQ(t.contact_scale, 3.5);
  EXPECT_EQ(t.runaway, 0.0);
  EXPECT_EQ(t.check_units, 0);
  EXPECT_EQ(t.blocks, 0);
  EXPECT_EQ(t.shared_constants, 0);
  EXPECT_EQ(t.contact_dx, s.contact_dx);
}

TEST(PairRecord, MissingSettingsTakeTheirDefaultsAndBadOnesAreErrors)
{
  Record r;
  r.put("horizon", 0.002);
  r.put("model", 2);
  r.put("interlayer", 1);
  PairSettings t;
  t.contact_scale = 1.0;
  PeriShale::take_settings(r, t);
  EXPECT_EQ(t.model, PeriShale::Model::THREE_D);
  EXPECT_EQ(t.contact_scale, 15.0);
  EXPECT_EQ(t.blocks, 1);
  EXPECT_EQ(t.shared_constants, 1);
  r.put("model", 3);
  EXPECT_THROW(PeriShale::take_settings(r, t), std::invalid_argument);
  r.put("model", 0);
  r.put("horizon", 0.0);
  try {
    PeriShale::take_settings(r, t);
    FAIL() << "no error";
  } catch (std::invalid_argument &e) {
    EXPECT_STREQ(e.what(), "corrupt restart settings");
  }
}

TEST(PairRecord, TypeTablesRoundTrip)
{
  std::vector<Material> materials(2);
  materials[0].name = "shale";
  materials[0].youngs_modulus = 2.34e10;
  materials[0].fracture = PeriShale::FractureInput::KIC;
  materials[0].fracture_value = 0.99e6;
  materials[0].density = 2500.0;
  materials[1].name = "sand";
  materials[1].youngs_modulus = 1.0 / 3.0 * 1e10;
  materials[1].fracture_value = 12.0;
  const std::vector<int> tmap = {-1, 1, -1, 0};
  BondModel model;
  model.resize(3);
  model.set_interface(1, 3, 20.0, 5e9);
  PeriShale::BeddingInput in;
  in.angle_deg = 30.0;
  in.e_normal = 1e10;
  in.nu12 = 0.2;
  in.normal[0] = 0.6;
  model.set_ply(3, in);

  Record r;
  PeriShale::put_type_tables(r, 3, materials, tmap, model);
  const Record q = through_bytes(r);
  std::vector<Material> m2;
  std::vector<int> t2 = {-1, 7, 7, 7};    // (entries 1..ntypes are the map)
  BondModel model2;
  model2.resize(3);
  PeriShale::take_type_tables(q, 3, m2, t2, model2);
  ASSERT_EQ(m2.size(), 2u);
  for (int k = 0; k < 2; k++) {
    EXPECT_EQ(m2[k].name, materials[k].name);
    EXPECT_EQ(m2[k].youngs_modulus, materials[k].youngs_modulus);
    EXPECT_EQ(m2[k].fracture, materials[k].fracture);
    EXPECT_EQ(m2[k].fracture_value, materials[k].fracture_value);
    EXPECT_EQ(m2[k].density, materials[k].density);
  }
  EXPECT_EQ(t2, tmap);
  EXPECT_EQ(model2.interface_fracture_energy(3, 1), 20.0);
  EXPECT_EQ(model2.interface_modulus(1, 3), 5e9);
  EXPECT_FALSE(model2.is_interface(1, 2));
  EXPECT_FALSE(model2.ply_given(1));
  ASSERT_TRUE(model2.ply_given(3));
  EXPECT_EQ(model2.ply_input(3).angle_deg, 30.0);
  EXPECT_EQ(model2.ply_input(3).e_normal, 1e10);
  EXPECT_EQ(model2.ply_input(3).nu12, 0.2);
  EXPECT_EQ(model2.ply_input(3).normal[0], 0.6);
  EXPECT_EQ(model2.ply_input(3).normal[2], 1.0);

  // tables for another number of types, a type map pointing past the
  // materials, a material that is not valid
  EXPECT_EQ(take_error(q, 2),
            "the restart file's type tables are for another number of types than 2");
  Record bad = q;
  bad.put("type_material", {-1.0, 2.0, 0.0});
  EXPECT_EQ(take_error(bad, 3), "corrupt restart type map");
  bad = q;
  bad.put("material.1", {-1.0, 12.0, 0.0, 0.0});
  EXPECT_EQ(take_error(bad, 3).rfind("restart material sand: Young's modulus E must be > 0", 0),
            0u);
  bad.put("materials", -1.0);
  EXPECT_EQ(take_error(bad, 3), "corrupt restart materials");
}

// The bond families' global restart state: a tagged record round trips bit
// for bit, a list of numbers of format 5 (files before the tagged records)
// reads, and a state this version cannot continue names what is wrong.

#include "peri_shale_family_record.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

using PeriShale::FamilyState;

namespace {
FamilyState sample()
{
  FamilyState s;
  s.built = 1;
  s.row_width = 28;
  s.dissipated = std::nextafter(0.1, 1.0);
  s.lost = 3;
  s.ref_prd[0] = 0.05;
  s.ref_prd[1] = 0.04;
  s.ref_prd[2] = 1.0e-3;
  s.dt_silling = 1.1e-7;
  s.dt_directional = 1.3e-7;
  s.dt_network = 1.2e-7;
  s.body_size = 0.064;
  s.horizon = 4.0e-3;
  s.thickness = 1.0e-3;
  s.atom_format = 5;
  s.atom_fields = "family_volume precut_volume";
  return s;
}
}    // namespace

TEST(FamilyRecord, RoundTripBitForBit)
{
  const FamilyState s = sample();
  const std::string bytes = PeriShale::family_record(s);
  const FamilyState t = PeriShale::family_state(bytes.data());
  EXPECT_EQ(t.built, s.built);
  EXPECT_EQ(t.row_width, s.row_width);
  EXPECT_EQ(t.dissipated, s.dissipated);
  EXPECT_EQ(t.lost, s.lost);
  for (int k = 0; k < 3; k++) EXPECT_EQ(t.ref_prd[k], s.ref_prd[k]);
  EXPECT_EQ(t.dt_silling, s.dt_silling);
  EXPECT_EQ(t.dt_directional, s.dt_directional);
  EXPECT_EQ(t.dt_network, s.dt_network);
  EXPECT_EQ(t.body_size, s.body_size);
  EXPECT_EQ(t.horizon, s.horizon);
  EXPECT_EQ(t.thickness, s.thickness);
  EXPECT_EQ(t.atom_format, 5);
  EXPECT_EQ(t.atom_fields, s.atom_fields);
  EXPECT_EQ(PeriShale::family_state_problem(t, 5, s.atom_fields), "");
}

TEST(FamilyRecord, ListOfNumbersOfFormatFiveReads)
{
  const FamilyState s = sample();
  std::vector<double> list = {5.0,    1.0,    28.0,  s.dissipated, 0.0,    0.05,   0.04,
                              1.0e-3, 1.1e-7, 0.064, 4.0e-3,       1.0e-3, 1.3e-7, 1.2e-7};
  std::memcpy(&list[4], &s.lost, sizeof(s.lost));
  const FamilyState t = PeriShale::family_state(reinterpret_cast<const char *>(list.data()));
  EXPECT_EQ(t.atom_format, 5);
  EXPECT_EQ(t.row_width, 28);
  EXPECT_EQ(t.lost, 3);
  EXPECT_EQ(t.dt_network, 1.2e-7);
  EXPECT_EQ(t.atom_fields, "family_volume precut_volume");
  list[0] = 6.0;
  EXPECT_THROW(PeriShale::family_state(reinterpret_cast<const char *>(list.data())),
               std::invalid_argument);
}

TEST(FamilyRecord, UnreadableStatesNameTheProblem)
{
  FamilyState s = sample();
  const std::string fields = s.atom_fields;
  s.atom_format = 3;    // (an old format: read)
  EXPECT_EQ(PeriShale::family_state_problem(s, 5, fields), "");
  s.atom_format = 9;
  EXPECT_EQ(PeriShale::family_state_problem(s, 5, fields), "the per-atom bond data has format 9");
  s = sample();
  s.atom_fields = "family_volume precut_volume weibull_factor";
  EXPECT_EQ(PeriShale::family_state_problem(s, 5, fields),
            "the per-atom bond data holds family_volume precut_volume weibull_factor, this "
            "PERI_SHALE reads family_volume precut_volume");
  s = sample();
  s.row_width = 0;
  EXPECT_EQ(PeriShale::family_state_problem(s, 5, fields), "invalid partner count 0");
}

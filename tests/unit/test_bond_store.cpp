// The per-bond storage registry: fields declared once are grown, widened,
// copied, cleared and packed with their rows; tables are contiguous rows,
// 64-byte aligned, as the force loops expect.

#include "peri_shale_bond_store.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstdint>

using PeriShale::BondStore;

namespace {
struct Fields {
  BondStore s;
  int link, len, derived, n, vol, pos;
  Fields()
  {
    link = s.add_entry_int("partner", BondStore::WIDENS);
    len = s.add_entry_double("length", BondStore::WIDENS);
    derived = s.add_entry_double("stiffness", 0);
    n = s.add_row_int("entries", 0, 0);
    vol = s.add_row_double("volume", BondStore::TRAVELS | BondStore::RESTART, -1.0);
    pos = s.add_row_double("position", BondStore::TRAVELS, NAN, 3);
  }
};
}    // namespace

TEST(BondStore, RowsGrowKeepingTheirValuesAndClearTheNewOnes)
{
  Fields f;
  f.s.rewidth(4, 3, 0);
  for (int i = 0; i < 3; i++) {
    f.s.row_int(f.n)[i] = i + 1;
    f.s.row_double(f.vol)[i] = 10.0 * i;
    for (int k = 0; k < 4; k++) {
      f.s.entry_int(f.link)[i][k] = 100 * i + k;
      f.s.entry_double(f.len)[i][k] = 0.5 * (100 * i + k);
    }
  }
  f.s.resize_rows(50);
  EXPECT_EQ(f.s.rows(), 50);
  for (int i = 0; i < 3; i++) {
    EXPECT_EQ(f.s.row_int(f.n)[i], i + 1);
    EXPECT_EQ(f.s.row_double(f.vol)[i], 10.0 * i);
    for (int k = 0; k < 4; k++) EXPECT_EQ(f.s.entry_int(f.link)[i][k], 100 * i + k);
  }
  for (int i = 3; i < 50; i++) {
    EXPECT_EQ(f.s.row_int(f.n)[i], 0);
    EXPECT_EQ(f.s.row_double(f.vol)[i], -1.0);
    EXPECT_TRUE(std::isnan(f.s.row_double_rows(f.pos)[i][2]));
  }
  // contiguous rows of the width, aligned
  int **link = f.s.entry_int(f.link);
  EXPECT_EQ(link[7] - link[0], 7 * 4);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(link[0]) % 64, 0u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(f.s.row_double(f.vol)) % 64, 0u);
}

TEST(BondStore, WideningKeepsTheWideningFieldsOfTheKeptRows)
{
  Fields f;
  f.s.rewidth(2, 4, 0);
  for (int i = 0; i < 4; i++) {
    f.s.row_int(f.n)[i] = 2;
    for (int k = 0; k < 2; k++) f.s.entry_double(f.len)[i][k] = i + 0.25 * k;
  }
  f.s.rewidth(5, 6, 3);    // rows 0-2 kept, 3 dropped and cleared, 4-5 new
  EXPECT_EQ(f.s.width(), 5);
  EXPECT_EQ(f.s.rows(), 6);
  for (int i = 0; i < 3; i++) {
    EXPECT_EQ(f.s.row_int(f.n)[i], 2);
    for (int k = 0; k < 2; k++) EXPECT_EQ(f.s.entry_double(f.len)[i][k], i + 0.25 * k);
  }
  for (int i = 3; i < 6; i++) EXPECT_EQ(f.s.row_int(f.n)[i], 0);
  // narrower: the first entries stay
  f.s.rewidth(1, 6, 6);
  EXPECT_EQ(f.s.entry_double(f.len)[2][0], 2.0);
}

TEST(BondStore, CopyClearAndPackCoverEveryField)
{
  Fields f;
  f.s.rewidth(3, 4, 0);
  f.s.row_int(f.n)[1] = 2;
  f.s.row_double(f.vol)[1] = 7.5;
  for (int d = 0; d < 3; d++) f.s.row_double_rows(f.pos)[1][d] = d + 0.5;
  for (int k = 0; k < 2; k++) {
    f.s.entry_int(f.link)[1][k] = 40 + k;
    f.s.entry_double(f.derived)[1][k] = 1.0 / (k + 1);
  }
  f.s.copy_row(1, 3, 2);
  EXPECT_EQ(f.s.row_int(f.n)[3], 2);
  EXPECT_EQ(f.s.row_double(f.vol)[3], 7.5);
  EXPECT_EQ(f.s.row_double_rows(f.pos)[3][2], 2.5);
  EXPECT_EQ(f.s.entry_int(f.link)[3][1], 41);
  EXPECT_EQ(f.s.entry_double(f.derived)[3][1], 0.5);

  // what travels: volume then position; what restarts: volume
  EXPECT_EQ(f.s.row_record_size(BondStore::TRAVELS), 4);
  EXPECT_EQ(f.s.row_record_size(BondStore::RESTART), 1);
  EXPECT_EQ(f.s.row_record_names(BondStore::TRAVELS),
            (std::vector<std::string>{"volume", "position"}));
  double buf[8];
  EXPECT_EQ(f.s.pack_row_fields(3, BondStore::TRAVELS, buf), 4);
  EXPECT_EQ(buf[0], 7.5);
  EXPECT_EQ(buf[3], 2.5);
  f.s.clear_row(3);
  EXPECT_EQ(f.s.row_int(f.n)[3], 0);
  EXPECT_EQ(f.s.row_double(f.vol)[3], -1.0);
  EXPECT_EQ(f.s.unpack_row_fields(0, BondStore::TRAVELS, buf), 4);
  EXPECT_EQ(f.s.row_double(f.vol)[0], 7.5);
  EXPECT_EQ(f.s.row_double_rows(f.pos)[0][1], 1.5);
  EXPECT_GT(f.s.memory_usage(), 4.0 * 3 * (sizeof(int) + 2 * sizeof(double)));
}

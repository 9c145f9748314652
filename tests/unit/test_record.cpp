// Restart records of tagged sections: round trip bit for bit, defaults for
// missing sections, unknown sections skipped, a truncated or foreign
// buffer an error, and a marker no earlier layout starts with.

#include "peri_shale_record.h"

#include "gtest/gtest.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

using PeriShale::Record;

TEST(Record, RoundTripBitForBit)
{
  Record r;
  const double tiny = std::nextafter(1.0, 2.0) - 1.0;
  r.put("format", 6);
  r.put("values", {0.1, -0.0, tiny, std::numeric_limits<double>::infinity()});
  r.put("empty", std::vector<double>{});
  r.put_text("names", "family_volume precut_volume");
  const auto b = r.bytes();
  ASSERT_TRUE(Record::starts_record(b.data(), b.size()));
  EXPECT_EQ(Record::length(b.data()), b.size());
  const Record q = Record::parse(b.data());
  EXPECT_EQ(q.value("format", 0.0), 6.0);
  ASSERT_EQ(q.values("values").size(), 4u);
  EXPECT_EQ(q.values("values")[0], 0.1);
  EXPECT_TRUE(std::signbit(q.values("values")[1]));
  EXPECT_EQ(q.values("values")[2], tiny);
  EXPECT_TRUE(q.has("empty"));
  EXPECT_EQ(q.text("names"), "family_volume precut_volume");
  // a reader that knows fewer sections takes its own and defaults the rest
  EXPECT_EQ(q.value("added_later", -7.0), -7.0);
  EXPECT_EQ(q.text("other", "none"), "none");
}

TEST(Record, TruncatedOrForeignBuffersAreErrors)
{
  Record r;
  r.put("a", {1.0, 2.0, 3.0});
  const auto b = r.bytes();
  for (std::size_t n = 8; n < b.size(); n++)
    EXPECT_THROW(Record::parse(b.data(), n), std::invalid_argument) << n;
  const double old[3] = {5.0, 1.0, 2.0};    // a bond-family record of format 5
  EXPECT_FALSE(Record::starts_record(reinterpret_cast<const char *>(old), sizeof(old)));
  EXPECT_THROW(Record::parse(reinterpret_cast<const char *>(old), sizeof(old)),
               std::invalid_argument);
}

TEST(Record, MarkerIsANaNThatNoEarlierLayoutStartsWith)
{
  const double m = Record::marker();
  EXPECT_TRUE(std::isnan(m));
  // the load fix's layout 2 starts with the quiet NaN
  const double q = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(std::memcmp(&m, &q, 8), 0);
  EXPECT_FALSE(Record::starts_record(reinterpret_cast<const char *>(&q), 8));
}

/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The package's one restart record format: tagged sections, each a name
   and a list of numbers (or a text). A writer puts what it has; a reader
   takes the sections it knows, gives a missing one its default and skips
   the others. So a new field is a new section and needs no new version,
   and a file from a later version that adds sections still reads. The
   record starts with a NaN of its own bit pattern, which no earlier layout
   of the package's restart data begins with (those begin with a positive
   horizon, a format number 3 to 5, or a work that is never NaN or the
   quiet NaN), so every reader tells the formats apart from the first eight
   bytes, and its length follows them. No LAMMPS header: unit tested on its own.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_RECORD_H
#define LMP_PERI_SHALE_RECORD_H

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace PeriShale {

class Record {
 public:
  void put(const std::string &tag, const std::vector<double> &values);
  void put(const std::string &tag, double value) { put(tag, std::vector<double>{value}); }
  void put_text(const std::string &tag, const std::string &text);
  bool has(const std::string &tag) const { return numbers.count(tag) || texts.count(tag); }
  // a section's numbers (empty when missing) and its first number (the
  // default when missing)
  const std::vector<double> &values(const std::string &tag) const;
  double value(const std::string &tag, double missing) const;
  std::string text(const std::string &tag, const std::string &missing = "") const;
  // the record as bytes and back; parse() throws std::invalid_argument
  // naming what is wrong when the bytes are not a whole record
  std::vector<char> bytes() const;
  static Record parse(const char *buf, std::size_t n);
  // the same when only the start of the buffer is known (a LAMMPS fix's
  // global restart data): the record's length is in its header
  static Record parse(const char *buf) { return parse(buf, length(buf)); }
  // a record's length in bytes from its first twelve (0 if not a record)
  static std::size_t length(const char *buf);
  // the first eight bytes are a record's
  static bool starts_record(const char *buf, std::size_t n);
  // the record's first eight bytes as a double (a NaN)
  static double marker();

 private:
  std::map<std::string, std::vector<double>> numbers;
  std::map<std::string, std::string> texts;
};

}    // namespace PeriShale

#endif

/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   Restart records of tagged sections (see peri_shale_record.h).
------------------------------------------------------------------------- */

#include "peri_shale_record.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace PeriShale {

namespace {
  // a NaN with the payload "PSREC1": not the quiet NaN (0x7ff8...)
  constexpr std::uint64_t MAGIC = 0x7ff4505352454331ULL;
  const std::vector<double> NONE;

  void put_u32(std::vector<char> &out, std::uint32_t v)
  {
    char b[4];
    std::memcpy(b, &v, 4);
    out.insert(out.end(), b, b + 4);
  }

  struct Reader {
    const char *p;
    std::size_t n, at = 0;
    void need(std::size_t k, const char *what)
    {
      if (at + k > n)
        throw std::invalid_argument(std::string("restart record ends inside ") + what + " (" +
                                    std::to_string(n) + " bytes)");
    }
    std::uint32_t u32(const char *what)
    {
      need(4, what);
      std::uint32_t v;
      std::memcpy(&v, p + at, 4);
      at += 4;
      return v;
    }
  };
}    // namespace

void Record::put(const std::string &tag, const std::vector<double> &v)
{
  texts.erase(tag);
  numbers[tag] = v;
}

void Record::put_text(const std::string &tag, const std::string &text)
{
  numbers.erase(tag);
  texts[tag] = text;
}

const std::vector<double> &Record::values(const std::string &tag) const
{
  const auto it = numbers.find(tag);
  return it == numbers.end() ? NONE : it->second;
}

double Record::value(const std::string &tag, double missing) const
{
  const auto &v = values(tag);
  return v.empty() ? missing : v[0];
}

std::string Record::text(const std::string &tag, const std::string &missing) const
{
  const auto it = texts.find(tag);
  return it == texts.end() ? missing : it->second;
}

double Record::marker()
{
  double d;
  std::memcpy(&d, &MAGIC, 8);
  return d;
}

bool Record::starts_record(const char *buf, std::size_t n)
{
  if (n < 8) return false;
  std::uint64_t m;
  std::memcpy(&m, buf, 8);
  return m == MAGIC;
}

std::size_t Record::length(const char *buf)
{
  if (!starts_record(buf, 8)) return 0;
  std::uint32_t n;
  std::memcpy(&n, buf + 8, 4);
  return n;
}

// magic, total length, section count, then per section: name length, name, kind ('d'
// numbers or 't' text), count, then 8 bytes per number or the text's bytes
std::vector<char> Record::bytes() const
{
  std::vector<char> out(8);
  std::memcpy(out.data(), &MAGIC, 8);
  put_u32(out, 0);    // (the length, below)
  put_u32(out, static_cast<std::uint32_t>(numbers.size() + texts.size()));
  for (const auto &s : numbers) {
    put_u32(out, static_cast<std::uint32_t>(s.first.size()));
    out.insert(out.end(), s.first.begin(), s.first.end());
    out.push_back('d');
    put_u32(out, static_cast<std::uint32_t>(s.second.size()));
    const std::size_t at = out.size();
    out.resize(at + 8 * s.second.size());
    if (!s.second.empty()) std::memcpy(out.data() + at, s.second.data(), 8 * s.second.size());
  }
  for (const auto &s : texts) {
    put_u32(out, static_cast<std::uint32_t>(s.first.size()));
    out.insert(out.end(), s.first.begin(), s.first.end());
    out.push_back('t');
    put_u32(out, static_cast<std::uint32_t>(s.second.size()));
    out.insert(out.end(), s.second.begin(), s.second.end());
  }
  const auto total = static_cast<std::uint32_t>(out.size());
  std::memcpy(out.data() + 8, &total, 4);
  return out;
}

Record Record::parse(const char *buf, std::size_t n)
{
  if (!starts_record(buf, n)) throw std::invalid_argument("not a PERI_SHALE restart record");
  Reader in{buf, n, 8};
  Record r;
  const std::uint32_t total = in.u32("the length");
  if (total != n)
    throw std::invalid_argument("restart record of " + std::to_string(total) + " bytes given " +
                                std::to_string(n));
  const std::uint32_t count = in.u32("the section count");
  for (std::uint32_t s = 0; s < count; s++) {
    const std::uint32_t len = in.u32("a section name");
    in.need(len + 1, "a section name");
    const std::string name(buf + in.at, len);
    in.at += len;
    const char kind = buf[in.at++];
    const std::uint32_t k = in.u32(name.c_str());
    if (kind == 'd') {
      in.need(8 * static_cast<std::size_t>(k), name.c_str());
      std::vector<double> v(k);
      if (k) std::memcpy(v.data(), buf + in.at, 8 * static_cast<std::size_t>(k));
      in.at += 8 * static_cast<std::size_t>(k);
      r.numbers[name] = v;
    } else if (kind == 't') {
      in.need(k, name.c_str());
      r.texts[name] = std::string(buf + in.at, k);
      in.at += k;
    } else {
      throw std::invalid_argument("restart record section " + name + " has an unknown kind");
    }
  }
  return r;
}

}    // namespace PeriShale

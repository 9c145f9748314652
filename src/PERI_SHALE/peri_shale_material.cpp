/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "peri_shale_material.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace PeriShale {

double Material::g0(Model model) const
{
  if (fracture == FractureInput::G0) return fracture_value;
  return fracture_energy_from_toughness(model, youngs_modulus, fracture_value);
}

double parse_number(const std::string &word, const std::string &what)
{
  const char *s = word.c_str();
  char *end = nullptr;
  errno = 0;
  const double v = std::strtod(s, &end);
  if (word.empty() || end == s || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw std::invalid_argument("expected a number for " + what + ", got '" + word + "'");
  return v;
}

std::vector<std::string> split_words(const std::string &line)
{
  std::istringstream in(line);
  std::vector<std::string> words;
  std::string w;
  while (in >> w) words.push_back(w);
  return words;
}

static std::string num(double v)
{
  char buf[64];
  snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

static FractureInput parse_fracture_key(const std::string &word)
{
  if (word == "G0") return FractureInput::G0;
  if (word == "KIC") return FractureInput::KIC;
  throw std::invalid_argument("expected G0 or KIC as fracture property, got '" + word + "'");
}

void validate_material(const Material &m)
{
  if (!(m.youngs_modulus > 0.0))
    throw std::invalid_argument("Young's modulus E must be > 0 (Pa), got " + num(m.youngs_modulus));
  const char *key = (m.fracture == FractureInput::G0) ? "G0 must be > 0 (J/m^2)"
                                                      : "KIC must be > 0 (Pa m^0.5)";
  if (!(m.fracture_value > 0.0))
    throw std::invalid_argument(std::string(key) + ", got " + num(m.fracture_value));
  if (m.density < 0.0)
    throw std::invalid_argument("density must be > 0 (kg/m^3), got " + num(m.density));
}

Material parse_material_line(const std::string &line)
{
  const auto words = split_words(line);
  if (words.size() != 4 && words.size() != 5)
    throw std::invalid_argument("expected 'name E G0|KIC value [density]', got " +
                                std::to_string(words.size()) + " words");
  Material m;
  m.name = words[0];
  m.youngs_modulus = parse_number(words[1], "E of " + m.name);
  m.fracture = parse_fracture_key(words[2]);
  m.fracture_value = parse_number(words[3], words[2] + " of " + m.name);
  if (words.size() == 5) {
    m.density = parse_number(words[4], "density of " + m.name);
    if (!(m.density > 0.0))
      throw std::invalid_argument("density of " + m.name + " must be > 0 (kg/m^3), got '" +
                                  words[4] + "'");
  }
  validate_material(m);
  return m;
}

Material parse_material_keywords(const std::vector<std::string> &words)
{
  Material m;
  bool have_e = false, have_frac = false;
  for (std::size_t i = 0; i < words.size(); i += 2) {
    const std::string &key = words[i];
    if (i + 1 >= words.size()) throw std::invalid_argument("missing value after '" + key + "'");
    const std::string &val = words[i + 1];
    if (key == "E") {
      m.youngs_modulus = parse_number(val, "E");
      have_e = true;
    } else if (key == "G0" || key == "KIC") {
      if (have_frac) throw std::invalid_argument("give only one of G0 or KIC");
      m.fracture = parse_fracture_key(key);
      m.fracture_value = parse_number(val, key);
      have_frac = true;
    } else if (key == "density") {
      m.density = parse_number(val, "density");
      if (!(m.density > 0.0))
        throw std::invalid_argument("density must be > 0 (kg/m^3), got '" + val + "'");
    } else {
      throw std::invalid_argument("unknown keyword '" + key + "' (expected E, G0, KIC, density)");
    }
  }
  if (!have_e) throw std::invalid_argument("missing Young's modulus: 'E value'");
  if (!have_frac)
    throw std::invalid_argument("missing fracture property: 'G0 value' or 'KIC value'");
  validate_material(m);
  return m;
}

}    // namespace PeriShale

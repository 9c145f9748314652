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
  if (poisson_given && model != Model::PLANE_STRESS)
    return fracture_value * fracture_value / youngs_modulus * (1.0 - poisson * poisson);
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
  if (m.strength < 0.0)
    throw std::invalid_argument("strength must be > 0 (Pa), got " + num(m.strength));
  if (m.weibull_modulus < 0.0 || m.weibull_strength < 0.0)
    throw std::invalid_argument("a Weibull shape must be > 0");
  if (m.poisson_given && !(m.poisson > -1.0 && m.poisson < 0.5))
    throw std::invalid_argument("Poisson's ratio nu must be in (-1, 0.5), got " + num(m.poisson));
}

// the optional keywords of a material: strength, weibull_E, weibull_strength, nu
static bool material_keyword(Material &m, const std::string &key, const std::string &val,
                             const std::string &who)
{
  if (key == "strength") {
    const double v = parse_number(val, "strength" + who);
    if (!(v > 0.0))
      throw std::invalid_argument("strength" + who + " must be > 0 (Pa), got '" + val + "'");
    m.strength = v;
    return true;
  }
  if (key == "weibull_E" || key == "weibull_strength") {
    const double v = parse_number(val, key + who);
    if (!(v > 0.0))
      throw std::invalid_argument(key + who + " (a Weibull shape) must be > 0, got '" + val + "'");
    (key == "weibull_E" ? m.weibull_modulus : m.weibull_strength) = v;
    return true;
  }
  if (key == "nu") {
    const double v = parse_number(val, "nu" + who);
    if (!(v > -1.0 && v < 0.5))
      throw std::invalid_argument("nu" + who + " (Poisson's ratio) must be in (-1, 0.5), got '" +
                                  val + "'");
    m.poisson = v;
    m.poisson_given = true;
    return true;
  }
  return false;
}

std::string implausible_in_si(const Material &m)
{
  const std::string who = "material " + m.name + ": ";
  const double e = m.youngs_modulus;
  if (e < 1.0e6)
    return who + "E = " + num(e) +
        " Pa is below 1 MPa; units si take E in Pa (a modulus given in GPa, e.g. 72 for "
        "glass, is 7.2e10 Pa)";
  if (e > 1.0e13) return who + "E = " + num(e) + " Pa is above 10 TPa (stiffer than diamond)";
  const double v = m.fracture_value;
  if (m.fracture == FractureInput::G0) {
    if (v < 1.0e-2)
      return who + "G0 = " + num(v) + " J/m^2 is below 0.01 J/m^2; G0 is in J/m^2 (N/m)";
    if (v > 1.0e7)
      return who + "G0 = " + num(v) +
          " J/m^2 is above 1e7 J/m^2 (a value in J/mm^2 or mJ/m^2 scale slip?)";
  } else {
    if (v < 1.0e3)
      return who + "KIC = " + num(v) +
          " Pa m^0.5 is below 1e3; KIC is in Pa m^0.5 (a toughness given in MPa m^0.5, e.g. "
          "0.99, is 0.99e6)";
    if (v > 1.0e9) return who + "KIC = " + num(v) + " Pa m^0.5 is above 1e9 Pa m^0.5";
  }
  if (m.density > 0.0 && (m.density < 10.0 || m.density > 3.0e4))
    return who + "density = " + num(m.density) +
        " kg/m^3 is outside 10 to 30000 kg/m^3 (g/cm^3 given as kg/m^3?)";
  return "";
}

Material parse_material_line(const std::string &line)
{
  const auto words = split_words(line);
  // name E G0|KIC value [density], then keyword value pairs
  std::size_t npos = words.size();
  for (std::size_t k = 4; k < words.size(); k++)
    if (words[k] == "strength" || words[k] == "weibull_E" || words[k] == "weibull_strength" ||
        words[k] == "nu") {
      npos = k;
      break;
    }
  if ((npos != 4 && npos != 5) || (words.size() - npos) % 2 != 0)
    throw std::invalid_argument(
        "expected 'name E G0|KIC value [density] [strength value] [weibull_E k] "
        "[weibull_strength k] [nu value]', got " +
        std::to_string(words.size()) + " words");
  Material m;
  m.name = words[0];
  m.youngs_modulus = parse_number(words[1], "E of " + m.name);
  m.fracture = parse_fracture_key(words[2]);
  m.fracture_value = parse_number(words[3], words[2] + " of " + m.name);
  if (npos == 5) {
    m.density = parse_number(words[4], "density of " + m.name);
    if (!(m.density > 0.0))
      throw std::invalid_argument("density of " + m.name + " must be > 0 (kg/m^3), got '" +
                                  words[4] + "'");
  }
  for (std::size_t k = npos; k + 1 < words.size(); k += 2)
    if (!material_keyword(m, words[k], words[k + 1], " of " + m.name))
      throw std::invalid_argument("unknown keyword '" + words[k] + "' of " + m.name);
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
    } else if (!material_keyword(m, key, val, "")) {
      throw std::invalid_argument(
          "unknown keyword '" + key +
          "' (expected E, G0, KIC, density, strength, weibull_E, weibull_strength, nu)");
    }
  }
  if (!have_e) throw std::invalid_argument("missing Young's modulus: 'E value'");
  if (!have_frac)
    throw std::invalid_argument("missing fracture property: 'G0 value' or 'KIC value'");
  validate_material(m);
  return m;
}

void material_to_record(const Material &m, double *v)
{
  v[0] = m.youngs_modulus;
  v[1] = m.fracture_value;
  v[2] = m.density;
  v[3] = (m.fracture == FractureInput::KIC) ? 1.0 : 0.0;
}

void material_from_record(Material &m, const double *v)
{
  m.youngs_modulus = v[0];
  m.fracture_value = v[1];
  m.density = v[2];
  m.fracture = (v[3] > 0.5) ? FractureInput::KIC : FractureInput::G0;
}

}    // namespace PeriShale

/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   A rock material record and the parsing of one line of a PERI_SHALE
   material file. Pure C++: errors are thrown as std::invalid_argument with
   a message that names the offending word; the LAMMPS glue adds the file
   name and line number.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_MATERIAL_H
#define LMP_PERI_SHALE_MATERIAL_H

#include "peri_shale_physics.h"

#include <string>
#include <vector>

namespace PeriShale {

// How the fracture property of a material was given.
enum class FractureInput { G0, KIC };

struct Material {
  std::string name;
  double youngs_modulus = 0.0;    // E (Pa)
  FractureInput fracture = FractureInput::G0;
  double fracture_value = 0.0;    // G0 (J/m^2) or K_IC (Pa m^0.5)
  double density = 0.0;           // kg/m^3; 0 = not given
  double strength = 0.0;          // tensile strength (Pa) of the softening law; 0 = brittle
  // Weibull shapes of the per-particle modulus and strength factors (0:
  // homogeneous; peri_shale_weibull.h)
  double weibull_modulus = 0.0, weibull_strength = 0.0;
  // Poisson's ratio (keyword nu): given, the material is a linear
  // peridynamic solid (state-based, peri_shale_lps.h); not given, the
  // paper's bond-based model with its fixed ratio
  bool poisson_given = false;
  double poisson = 0.0;

  // G0 (J/m^2) for a dimension model (K_IC is converted, G0 used as given;
  // with the material's own Poisson ratio when it has one)
  double g0(Model model) const;
};

// Parse a double that must use the whole word and be finite.
// Throws std::invalid_argument naming `what` and the word.
double parse_number(const std::string &word, const std::string &what);

// Split on whitespace.
std::vector<std::string> split_words(const std::string &line);

// One material line: "name E G0|KIC value [density] [keyword value ...]",
// keywords strength, weibull_E, weibull_strength, nu. E, the fracture
// value, the density, the strength and the Weibull shapes must be > 0, nu
// in (-1, 1/2).
Material parse_material_line(const std::string &line);

// Explicit per-type form of pair_coeff after the two type arguments:
// "E value G0|KIC value [density value] [strength value] [weibull_E k]
// [weibull_strength k] [nu value]".
Material parse_material_keywords(const std::vector<std::string> &words);

// Check a material's numbers (positive, finite); throws with a message.
void validate_material(const Material &m);

// A material's numbers as a fixed record (E, fracture value, density, 1 for
// K_IC / 0 for G0) and back: the one layout for broadcasting and for
// restart files (the name, the strength and the Weibull shapes travel
// separately).
constexpr int MATERIAL_RECORD = 4;
void material_to_record(const Material &m, double *v);
void material_from_record(Material &m, const double *v);

// Plausibility in si units for rock, glass, ceramics and metals: an empty
// string, or what is implausible and the likely unit slip. Bounds:
// 1 MPa <= E <= 10 TPa, 1e-2 <= G0 <= 1e7 J/m^2, 1e3 <= KIC <= 1e9 Pa m^0.5,
// 10 <= density <= 3e4 kg/m^3 (when given).
std::string implausible_in_si(const Material &m);

// Lowest horizon ratio m = delta/dx the package accepts: below it most of a
// family sits near the horizon, where the conical micro-modulus vanishes, and
// the lattice is far softer than E.
constexpr double MIN_HORIZON_RATIO = 2.0;

}    // namespace PeriShale

#endif

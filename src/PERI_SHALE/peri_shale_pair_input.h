/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   What pair_style and pair_coeff peri/shale say: the pair style's
   settings, a bedding plane between two types (pair_coeff I J interface),
   an anisotropic ply (pair_coeff I I bedding), and the list of materials
   the types name. Pure C++: errors are thrown as std::invalid_argument
   with the message the pair style stops with; numbers and yes/no words
   are read by the caller's WordReader (the pair style passes LAMMPS's,
   which stop with LAMMPS's own messages).
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_PAIR_INPUT_H
#define LMP_PERI_SHALE_PAIR_INPUT_H

#include "peri_shale_bedding.h"
#include "peri_shale_material.h"

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace PeriShale {

// How a number word is read (value), whether a word is a number
// (is_number) and how a yes/no word is read (logical: 1 or 0): LAMMPS's
// utils::numeric, utils::is_double and utils::logical in the pair style,
// which keeps their messages for a word that is neither
struct WordReader {
  std::function<double(const std::string &)> value;
  std::function<bool(const std::string &)> is_number;
  std::function<int(const std::string &)> logical;
};

// A keyword without its value: what() is the command LAMMPS's
// utils::missing_cmd_args names ("pair_coeff peri/shale interface G0")
class MissingValue : public std::invalid_argument {
 public:
  explicit MissingValue(const std::string &command) : std::invalid_argument(command) {}
};

// The settings of pair_style peri/shale (each default is the keyword's)
struct PairSettings {
  double horizon = 0.0;    // delta (m)
  Model model = Model::PLANE_STRESS;
  int model_set = 0;    // keyword model given (else the box's dimension picks it)
  InterlayerRule rule = InterlayerRule::MIN;
  int thickness_box = 1;     // 1: the 2d thickness is the z box length
  double thickness = 0.0;    // keyword thickness (m), with thickness_box 0
  int contact = 0;           // short-range contact force
  double contact_scale = 15.0;
  double runaway = 10.0;       // in body sizes (0: no check)
  int check_units = 1;         // plausibility of the materials in si
  int blocks = 1;              // bond blocks
  int shared_constants = 1;    // constants shared (else full: two doubles per entry)
  long seed = 0;               // of the Weibull heterogeneity (0: none given)
  int tally_rows = 1;          // global energy/virial steps on the vectorised rows (0: exact loop)
  // the particle spacing of the contact distances: fixed at the first
  // run with contact (0 until then), kept by later pair_style commands
  double contact_dx = 0.0;
  int calibrate_lattice = 0;    // 1: calibrate lattice (0: the paper's continuum calibration)
  int surface = 0;              // 1: surface energy (the surface correction)
  // the lattice of that calibration (and of the surface correction's bulk
  // reference): its spacing (m) and a particle's area
  // (2d) or volume (3d), fixed at the first run with it (0 until then) and
  // kept by later pair_style commands, as the contact spacing
  double lattice_dx = 0.0;
  double lattice_cell = 0.0;
};

// A keyword that another part of the pair style reads (the time-step
// policy's): true when it took the keyword and its value
using KeywordHook = std::function<bool(const std::string &key, const std::string &value)>;

// pair_style peri/shale delta keyword value ...: the words after the style
// name into s (all but contact_dx start from their defaults) for a box of
// `dimension`; other() is asked first about each keyword
void parse_pair_style_words(const std::vector<std::string> &words, int dimension,
                            const WordReader &read, const KeywordHook &other, PairSettings &s);

// pair_coeff I J interface G0 value [E value]: G0 (J/m^2) and E (Pa; 0:
// not given) from the words after "interface"; itypes and jtypes are the
// two type words, named when G0 is missing
struct InterfaceInput {
  double g0 = 0.0;
  double e = 0.0;
  double strength = 0.0;    // tensile strength (Pa) of the softening law; 0: brittle
};
InterfaceInput parse_interface_words(const std::vector<std::string> &words,
                                     const std::string &itypes, const std::string &jtypes,
                                     const WordReader &read);

// pair_coeff I I bedding angle|nx ny nz [E_normal value] [G0_along value]
// [nu12 value]: the ply from the words after "bedding" in a box of
// `dimension` (2: one angle in degrees from x; 3: the bedding's normal)
BeddingInput parse_bedding_words(const std::vector<std::string> &words, int dimension,
                                 const WordReader &read);

// Put m into the list (replacing a material of the same name): its index
int store_material(std::vector<Material> &materials, const Material &m);

// One entry of a material file appended to found; throws for a line that
// is no material and for a name found already
void add_material_entry(std::vector<Material> &found, const std::string &line);

// The material of that name in the list (nullptr if none), and the list's
// names, each after a space
const Material *find_material(const std::vector<Material> &materials, const std::string &name);
std::string material_names(const std::vector<Material> &materials);

}    // namespace PeriShale

#endif

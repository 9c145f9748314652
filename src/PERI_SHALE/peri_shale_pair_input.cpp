/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   What pair_style and pair_coeff peri/shale say (see
   peri_shale_pair_input.h).
------------------------------------------------------------------------- */

#include "peri_shale_pair_input.h"

#include <cmath>

namespace PeriShale {

/* ----------------------------------------------------------------------
   the horizon, then keyword value pairs; the model follows the box unless
   given, and must fit it
------------------------------------------------------------------------- */

static void parse_pair_style_keyword(const std::string &key, const std::string &val,
                                     const WordReader &read, PairSettings &s)
{
  if (key == "model") {
    if (!parse_model(val, s.model))
      throw std::invalid_argument(
          "Pair style peri/shale model must be plane_stress, plane_strain or 3d, got " + val);
    s.model_set = 1;
  } else if (key == "interlayer") {
    if (!parse_interlayer_rule(val, s.rule))
      throw std::invalid_argument(
          "Pair style peri/shale interlayer must be min, energy or max, got " + val);
  } else if (key == "thickness") {
    if (val == "box") {
      s.thickness_box = 1;
    } else {
      s.thickness_box = 0;
      s.thickness = read.value(val);
      if (!(s.thickness > 0.0))
        throw std::invalid_argument("Pair style peri/shale thickness must be > 0 or 'box', got " +
                                    val);
    }
  } else if (key == "contact") {
    s.contact = read.logical(val);
  } else if (key == "contact_scale") {
    s.contact_scale = read.value(val);
    if (!(s.contact_scale > 0.0))
      throw std::invalid_argument("Pair style peri/shale contact_scale must be > 0, got " + val);
  } else if (key == "runaway") {
    s.runaway = read.value(val);
    if (s.runaway < 0.0)
      throw std::invalid_argument(
          "Pair style peri/shale runaway must be >= 0 (0 = no check), got " + val);
  } else if (key == "check_units") {
    s.check_units = read.logical(val);
  } else if (key == "blocks") {
    s.blocks = read.logical(val);
  } else if (key == "constants") {
    if (val != "shared" && val != "full")
      throw std::invalid_argument("Pair style peri/shale constants must be shared or full, got " +
                                  val);
    s.shared_constants = (val == "shared") ? 1 : 0;
  } else if (key == "tally") {
    if (val != "rows" && val != "exact")
      throw std::invalid_argument("Pair style peri/shale tally must be rows or exact, got " + val);
    s.tally_rows = (val == "rows") ? 1 : 0;
  } else if (key == "seed") {
    const double v = read.value(val);
    if (!(v >= 1.0) || v != std::floor(v) || v > 2147483647.0)
      throw std::invalid_argument(
          "Pair style peri/shale seed must be an integer from 1 to 2147483647, got " + val);
    s.seed = static_cast<long>(v);
  } else if (key == "calibrate") {
    if (val == "continuum")
      s.calibrate_lattice = 0;
    else if (val == "lattice")
      s.calibrate_lattice = 1;
    else
      throw std::invalid_argument(
          "Pair style peri/shale calibrate must be continuum or lattice, got " + val);
  } else if (key == "surface") {
    if (val == "none")
      s.surface = 0;
    else if (val == "energy")
      s.surface = 1;
    else
      throw std::invalid_argument("Pair style peri/shale surface must be none or energy, got " +
                                  val);
  } else {
    throw std::invalid_argument(
        "Unknown pair style peri/shale keyword " + key +
        " (expected model, interlayer, thickness, timestep_check, timestep_safety, "
        "timestep_estimate, contact, contact_scale, runaway, check_units, blocks, constants, seed, "
        "tally, calibrate, surface)");
  }
}

void parse_pair_style_words(const std::vector<std::string> &words, int dimension,
                            const WordReader &read, const KeywordHook &other, PairSettings &s)
{
  if (words.empty()) throw MissingValue("pair_style peri/shale");
  // each pair_style command starts from the defaults, but for the contact
  // spacing of an earlier run
  const double contact_dx = s.contact_dx;
  const double lattice_dx = s.lattice_dx, lattice_cell = s.lattice_cell;
  s = PairSettings();
  s.contact_dx = contact_dx;
  s.lattice_dx = lattice_dx;
  s.lattice_cell = lattice_cell;
  s.horizon = read.value(words[0]);
  if (!(s.horizon > 0.0))
    throw std::invalid_argument("Pair style peri/shale horizon must be > 0, got " + words[0]);
  for (std::size_t k = 1; k < words.size(); k += 2) {
    const std::string &key = words[k];
    if (k + 1 >= words.size()) throw MissingValue("pair_style peri/shale " + key);
    if (!other(key, words[k + 1])) parse_pair_style_keyword(key, words[k + 1], read, s);
  }
  if (!s.model_set) s.model = (dimension == 3) ? Model::THREE_D : Model::PLANE_STRESS;
  if (model_dimension(s.model) != dimension)
    throw std::invalid_argument("Pair style peri/shale model " + std::string(model_name(s.model)) +
                                " needs a " + std::to_string(model_dimension(s.model)) +
                                "d box, but dimension is " + std::to_string(dimension));
  if (dimension == 3 && !s.thickness_box)
    throw std::invalid_argument("Pair style peri/shale thickness applies to 2d only");
}

/* ---------------------------------------------------------------------- */

InterfaceInput parse_interface_words(const std::vector<std::string> &words,
                                     const std::string &itypes, const std::string &jtypes,
                                     const WordReader &read)
{
  InterfaceInput in;
  for (std::size_t k = 0; k < words.size(); k += 2) {
    const std::string &key = words[k];
    if (k + 1 >= words.size()) throw MissingValue("pair_coeff peri/shale interface " + key);
    double *target = nullptr;
    if (key == "G0")
      target = &in.g0;
    else if (key == "E")
      target = &in.e;
    else if (key == "strength")
      target = &in.strength;
    else
      throw std::invalid_argument("pair_coeff peri/shale interface: unknown keyword " + key +
                                  " (expected G0, E, strength)");
    *target = read.value(words[k + 1]);
    if (!(*target > 0.0))
      throw std::invalid_argument("pair_coeff peri/shale interface " + key + " must be > 0, got " +
                                  words[k + 1]);
  }
  if (!(in.g0 > 0.0))
    throw std::invalid_argument("pair_coeff peri/shale interface between types " + itypes +
                                " and " + jtypes + " needs G0 value");
  return in;
}

/* ----------------------------------------------------------------------
   the bedding's direction (2d: its angle from x; 3d: its normal), then the
   keywords; each value defaults to the isotropic one (0 here)
------------------------------------------------------------------------- */

static void parse_bedding_direction(const std::vector<std::string> &words, int nlead,
                                    const WordReader &read, BeddingInput &in)
{
  if (nlead == 1) {
    in.angle_deg = read.value(words[0]);
    if (!std::isfinite(in.angle_deg))
      throw std::invalid_argument("pair_coeff peri/shale bedding angle must be finite, got " +
                                  words[0]);
    return;
  }
  for (int d = 0; d < 3; d++)
    if (!read.is_number(words[d]))
      throw std::invalid_argument(
          "pair_coeff peri/shale bedding: in 3d the bedding is given by its normal nx ny nz, "
          "got " +
          words[d] + " where component " + std::to_string(d + 1) + " should be");
  for (int d = 0; d < 3; d++) in.normal[d] = read.value(words[d]);
  const double nn =
      in.normal[0] * in.normal[0] + in.normal[1] * in.normal[1] + in.normal[2] * in.normal[2];
  if (!(nn > 0.0) || !std::isfinite(nn))
    throw std::invalid_argument(
        "pair_coeff peri/shale bedding: in 3d the bedding is given by its normal nx ny nz, got " +
        words[0] + " " + words[1] + " " + words[2]);
}

BeddingInput parse_bedding_words(const std::vector<std::string> &words, int dimension,
                                 const WordReader &read)
{
  const int nlead = (dimension == 2) ? 1 : 3;
  if (static_cast<int>(words.size()) < nlead) throw MissingValue("pair_coeff peri/shale bedding");
  BeddingInput in;
  parse_bedding_direction(words, nlead, read, in);
  for (std::size_t k = nlead; k < words.size(); k += 2) {
    const std::string &key = words[k];
    if (k + 1 >= words.size()) throw MissingValue("pair_coeff peri/shale bedding " + key);
    double *target = nullptr;
    if (key == "E_normal")
      target = &in.e_normal;
    else if (key == "G0_along")
      target = &in.g0_along;
    else if (key == "nu12")
      target = &in.nu12;
    else if (read.is_number(key))
      throw std::invalid_argument("pair_coeff peri/shale bedding: in " + std::to_string(dimension) +
                                  "d the bedding is given by " +
                                  (nlead == 1 ? "one angle" : "a normal nx ny nz") +
                                  ", then keywords; got the extra number " + key);
    else
      throw std::invalid_argument("pair_coeff peri/shale bedding: unknown keyword " + key +
                                  " (expected E_normal, G0_along, nu12)");
    *target = read.value(words[k + 1]);
    if (!(*target > 0.0) || !std::isfinite(*target))
      throw std::invalid_argument("pair_coeff peri/shale bedding " + key + " must be > 0, got " +
                                  words[k + 1]);
  }
  return in;
}

/* ---------------------------------------------------------------------- */

int store_material(std::vector<Material> &materials, const Material &m)
{
  int index = -1;
  for (std::size_t k = 0; k < materials.size(); k++)
    if (materials[k].name == m.name) index = static_cast<int>(k);
  if (index < 0) {
    materials.push_back(m);
    return static_cast<int>(materials.size()) - 1;
  }
  materials[index] = m;
  return index;
}

void add_material_entry(std::vector<Material> &found, const std::string &line)
{
  Material m = parse_material_line(line);
  for (const auto &other : found)
    if (other.name == m.name)
      throw std::invalid_argument("material " + m.name + " is defined twice");
  found.push_back(m);
}

const Material *find_material(const std::vector<Material> &materials, const std::string &name)
{
  const Material *hit = nullptr;
  for (const auto &m : materials)
    if (m.name == name) hit = &m;
  return hit;
}

std::string material_names(const std::vector<Material> &materials)
{
  std::string known;
  for (const auto &m : materials) known += " " + m.name;
  return known;
}

}    // namespace PeriShale

/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   The global restart state of the bond families (see
   peri_shale_family_record.h).
------------------------------------------------------------------------- */

#include "peri_shale_family_record.h"

#include "peri_shale_record.h"

#include <cstring>
#include <stdexcept>
#include <vector>

namespace PeriShale {

std::string family_record(const FamilyState &s)
{
  Record r;
  r.put("built", s.built);
  r.put("row_width", s.row_width);
  r.put("dissipated", s.dissipated);
  r.put("lost", static_cast<double>(s.lost));
  r.put("reference_box", {s.ref_prd[0], s.ref_prd[1], s.ref_prd[2]});
  r.put("timestep_silling", s.dt_silling);
  r.put("timestep_directional", s.dt_directional);
  r.put("timestep_network", s.dt_network);
  r.put("body_size", s.body_size);
  r.put("horizon", s.horizon);
  r.put("thickness", s.thickness);
  r.put("atom_format", s.atom_format);
  r.put_text("atom_fields", s.atom_fields);
  const std::vector<char> b = r.bytes();
  return std::string(b.begin(), b.end());
}

FamilyState family_state(const char *buf)
{
  FamilyState s;
  if (Record::starts_record(buf, 8)) {
    const Record r = Record::parse(buf);
    s.built = static_cast<int>(r.value("built", 0.0));
    s.row_width = static_cast<int>(r.value("row_width", 0.0));
    s.dissipated = r.value("dissipated", 0.0);
    s.lost = static_cast<std::int64_t>(r.value("lost", 0.0));
    const auto &box = r.values("reference_box");
    if (box.size() != 3) throw std::invalid_argument("the reference box is missing");
    for (int k = 0; k < 3; k++) s.ref_prd[k] = box[k];
    s.dt_silling = r.value("timestep_silling", 0.0);
    s.dt_directional = r.value("timestep_directional", 0.0);
    s.dt_network = r.value("timestep_network", 0.0);
    s.body_size = r.value("body_size", 0.0);
    s.horizon = r.value("horizon", 0.0);
    s.thickness = r.value("thickness", 0.0);
    s.atom_format = static_cast<int>(r.value("atom_format", 0.0));
    s.atom_fields = r.text("atom_fields");
    return s;
  }
  // formats 3 to 5: format, built, width, dissipated, lost (the bits of
  // an integer), reference box, Silling-Askari dt, body size, horizon,
  // thickness, directional dt, network dt (format 4 on)
  double list[14];
  std::memcpy(list, buf, 13 * sizeof(double));
  const int format = static_cast<int>(list[0]);
  if (format != 5 && format != 4 && format != 3)
    throw std::invalid_argument("bond-family format " + std::to_string(format));
  if (format >= 4) std::memcpy(list + 13, buf + 13 * sizeof(double), sizeof(double));
  s.built = static_cast<int>(list[1]);
  s.row_width = static_cast<int>(list[2]);
  s.dissipated = list[3];
  std::memcpy(&s.lost, &list[4], sizeof(s.lost));
  for (int k = 0; k < 3; k++) s.ref_prd[k] = list[5 + k];
  s.dt_silling = list[8];
  s.body_size = list[9];
  s.horizon = list[10];
  s.thickness = list[11];
  s.dt_directional = list[12];
  s.dt_network = (format >= 4) ? list[13] : 0.0;
  s.atom_format = format;
  s.atom_fields = "family_volume precut_volume";
  return s;
}

/* ---------------------------------------------------------------------- */

std::string family_state_problem(const FamilyState &s, int format, const std::string &fields)
{
  // (formats 3 and 4 are read as well: they hold what format 5 holds and
  // each entry's reference length)
  if (s.atom_format != format && s.atom_format != 4 && s.atom_format != 3)
    return "the per-atom bond data has format " + std::to_string(s.atom_format);
  if (s.atom_fields != fields)
    return "the per-atom bond data holds " + s.atom_fields + ", this PERI_SHALE reads " + fields;
  if (s.row_width < 1) return "invalid partner count " + std::to_string(s.row_width);
  return "";
}

}    // namespace PeriShale

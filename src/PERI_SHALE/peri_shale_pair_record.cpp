/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   The layouts 1 to 3 of pair peri/shale's restart data (see
   peri_shale_pair_record.h).
------------------------------------------------------------------------- */

#include "peri_shale_pair_record.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace PeriShale {

Record read_pair_layouts_1_to_3(double horizon, int ntypes, const ReadItems &read)
{
  Record r;
  auto i32 = [&]() {
    int v = 0;
    read(&v, sizeof(int), 1);
    return static_cast<double>(v);
  };
  auto f64 = [&]() {
    double v = 0.0;
    read(&v, sizeof(double), 1);
    return v;
  };
  // the settings, in the order they were written
  r.put("horizon", horizon);
  r.put("model", i32());
  r.put("model_set", i32());
  r.put("interlayer", i32());
  r.put("thickness_box", i32());
  r.put("thickness", f64());
  r.put("timestep_check", i32());
  r.put("timestep_safety", f64());
  r.put("contact", i32());
  r.put("contact_scale", f64());
  r.put("runaway", f64());
  r.put("check_units", i32());
  r.put("contact_dx", f64());
  r.put("timestep_estimate", i32());
  // the layout's number, negative (layout 1 has none: this is its count of
  // materials)
  const int v = static_cast<int>(i32());
  const int layout = (v < 0) ? -v : 1;
  if (layout > 3)
    throw std::invalid_argument("restart file layout " + std::to_string(layout) +
                                " is not one this version reads");
  r.put("layout", layout);
  // (layouts 1 and 2 have no blocks setting: the default)
  r.put("blocks", (layout >= 3) ? i32() : 1.0);
  const int nmat = (v < 0) ? static_cast<int>(i32()) : v;
  if (nmat < 0 || nmat > 100000) throw std::invalid_argument("corrupt restart materials");
  r.put("materials", nmat);
  for (int m = 0; m < nmat; m++) {
    const int len = static_cast<int>(i32());
    if (len < 0 || len > 4096) throw std::invalid_argument("corrupt restart materials");
    std::string name(len, ' ');
    if (len) read(&name[0], 1, len);
    std::vector<double> rec(4);
    read(rec.data(), sizeof(double), 4);
    r.put_text("material." + std::to_string(m) + ".name", name);
    r.put("material." + std::to_string(m), rec);
  }
  std::vector<double> tmap(ntypes);
  for (int i = 0; i < ntypes; i++) tmap[i] = i32();
  r.put("type_material", tmap);
  std::vector<double> g0(static_cast<std::size_t>(ntypes) * ntypes),
      e(static_cast<std::size_t>(ntypes) * ntypes);
  for (int i = 0; i < ntypes; i++) {
    if (ntypes) read(&g0[static_cast<std::size_t>(i) * ntypes], sizeof(double), ntypes);
    if (ntypes) read(&e[static_cast<std::size_t>(i) * ntypes], sizeof(double), ntypes);
  }
  r.put("interface_g0", g0);
  r.put("interface_E", e);
  // layout 2 on: the anisotropic plies
  std::vector<double> set(ntypes, 0.0), ply(7 * static_cast<std::size_t>(ntypes), 0.0);
  for (int i = 0; i < ntypes; i++) ply[7 * i + 6] = 1.0;
  if (layout >= 2)
    for (int i = 0; i < ntypes; i++) {
      set[i] = i32();
      read(&ply[7 * static_cast<std::size_t>(i)], sizeof(double), 7);
    }
  r.put("ply_set", set);
  r.put("ply", ply);
  return r;
}

}    // namespace PeriShale

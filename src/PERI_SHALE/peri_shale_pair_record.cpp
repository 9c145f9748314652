/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   The layouts 1 to 3 of pair peri/shale's restart data and its type
   tables (see peri_shale_pair_record.h).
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

/* ---------------------------------------------------------------------- */

void put_settings(Record &r, const PairSettings &s)
{
  r.put("layout", PAIR_RECORD_LAYOUT);
  r.put("horizon", s.horizon);
  r.put("model", static_cast<int>(s.model));
  r.put("model_set", s.model_set);
  r.put("interlayer", static_cast<int>(s.rule));
  r.put("thickness_box", s.thickness_box);
  r.put("thickness", s.thickness);
  r.put("contact", s.contact);
  r.put("contact_scale", s.contact_scale);
  r.put("runaway", s.runaway);
  r.put("check_units", s.check_units);
  r.put("contact_dx", s.contact_dx);
  r.put("blocks", s.blocks);
  if (s.seed > 0) r.put("seed", static_cast<double>(s.seed));
  if (!s.tally_rows) r.put("tally_rows", 0.0);
  // (only when not the default: older versions read such files too)
  if (!s.shared_constants) r.put("shared_constants", 0.0);
  // (only with calibrate lattice: a continuum record is the one it always was)
  if (s.calibrate_lattice) r.put("calibrate_lattice", 1.0);
  if (s.surface) r.put("surface", 1.0);
  if (s.calibrate_lattice || s.surface) {
    r.put("lattice_dx", s.lattice_dx);
    r.put("lattice_cell", s.lattice_cell);
  }
}

void take_settings(const Record &r, PairSettings &s)
{
  s.horizon = r.value("horizon", 0.0);
  const int imodel = static_cast<int>(r.value("model", -1.0));
  const int irule = static_cast<int>(r.value("interlayer", -1.0));
  if (imodel < 0 || imodel > 2 || irule < 0 || irule > 2 || !(s.horizon > 0.0))
    throw std::invalid_argument("corrupt restart settings");
  s.model = static_cast<Model>(imodel);
  s.rule = static_cast<InterlayerRule>(irule);
  s.model_set = static_cast<int>(r.value("model_set", 0.0));
  s.thickness_box = static_cast<int>(r.value("thickness_box", 1.0));
  s.thickness = r.value("thickness", 0.0);
  s.contact = static_cast<int>(r.value("contact", 0.0));
  s.contact_scale = r.value("contact_scale", 15.0);
  s.runaway = r.value("runaway", 10.0);
  s.check_units = static_cast<int>(r.value("check_units", 1.0));
  s.contact_dx = r.value("contact_dx", 0.0);
  s.blocks = static_cast<int>(r.value("blocks", 1.0));
  s.seed = static_cast<long>(r.value("seed", 0.0));
  s.tally_rows = static_cast<int>(r.value("tally_rows", 1.0));
  s.shared_constants = static_cast<int>(r.value("shared_constants", 1.0));
  s.calibrate_lattice = static_cast<int>(r.value("calibrate_lattice", 0.0));
  s.surface = static_cast<int>(r.value("surface", 0.0));
  s.lattice_dx = r.value("lattice_dx", 0.0);
  s.lattice_cell = r.value("lattice_cell", 0.0);
}

/* ---------------------------------------------------------------------- */

void put_type_tables(Record &r, int ntypes, const std::vector<Material> &materials,
                     const std::vector<int> &type_material, const BondModel &model)
{
  r.put("materials", static_cast<double>(materials.size()));
  for (std::size_t m = 0; m < materials.size(); m++) {
    std::vector<double> v(MATERIAL_RECORD);
    material_to_record(materials[m], v.data());
    r.put("material." + std::to_string(m), v);
    r.put_text("material." + std::to_string(m) + ".name", materials[m].name);
    // (the softening law's strength only where one was given: a brittle
    // material's record is the one it always was)
    if (materials[m].strength > 0.0)
      r.put("material." + std::to_string(m) + ".strength", materials[m].strength);
    if (materials[m].weibull_modulus > 0.0 || materials[m].weibull_strength > 0.0)
      r.put("material." + std::to_string(m) + ".weibull",
            std::vector<double>{materials[m].weibull_modulus, materials[m].weibull_strength});
    if (materials[m].poisson_given)
      r.put("material." + std::to_string(m) + ".nu", materials[m].poisson);
  }
  std::vector<double> tmap;
  for (int i = 1; i <= ntypes; i++) tmap.push_back(type_material[i]);
  r.put("type_material", tmap);
  model.put_inputs(r);
}

/* ---------------------------------------------------------------------- */

void take_type_tables(const Record &r, int ntypes, std::vector<Material> &materials,
                      std::vector<int> &type_material, BondModel &model)
{
  const int n = static_cast<int>(r.value("materials", -1.0));
  if (n < 0 || n > 100000) throw std::invalid_argument("corrupt restart materials");
  materials.assign(n, Material());
  for (int m = 0; m < n; m++) {
    const auto &v = r.values("material." + std::to_string(m));
    if (static_cast<int>(v.size()) != MATERIAL_RECORD)
      throw std::invalid_argument("corrupt restart materials");
    materials[m].name = r.text("material." + std::to_string(m) + ".name");
    material_from_record(materials[m], v.data());
    materials[m].strength = r.value("material." + std::to_string(m) + ".strength", 0.0);
    const std::string wtag = "material." + std::to_string(m) + ".weibull";
    if (r.has(wtag)) {
      const auto &w = r.values(wtag);
      if (w.size() != 2) throw std::invalid_argument("corrupt restart materials");
      materials[m].weibull_modulus = w[0];
      materials[m].weibull_strength = w[1];
    }
    const std::string ntag = "material." + std::to_string(m) + ".nu";
    if (r.has(ntag)) {
      materials[m].poisson_given = true;
      materials[m].poisson = r.value(ntag, 0.0);
    }
    try {
      validate_material(materials[m]);
    } catch (std::exception &e) {
      throw std::invalid_argument("restart material " + materials[m].name + ": " + e.what());
    }
  }
  const auto &tmap = r.values("type_material");
  if (tmap.size() != static_cast<std::size_t>(ntypes))
    throw std::invalid_argument(
        "the restart file's type tables are for another number of types than " +
        std::to_string(ntypes));
  for (int i = 1; i <= ntypes; i++) {
    type_material[i] = static_cast<int>(tmap[i - 1]);
    if (type_material[i] >= n || type_material[i] < -1)
      throw std::invalid_argument("corrupt restart type map");
  }
  model.take_inputs(r);
}

}    // namespace PeriShale

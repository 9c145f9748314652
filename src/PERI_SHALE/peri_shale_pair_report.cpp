/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   The pair style's log of its constants (see peri_shale_pair_report.h).
------------------------------------------------------------------------- */

#include "peri_shale_pair_report.h"

#include "math_const.h"

#include "fmt/format.h"

namespace PeriShale {

std::string pair_settings_report(const PairSettings &s, int dimension, double thickness,
                                 const std::string &rows_isa, const std::string &blocks_isa,
                                 double dx, const std::string &dx_source)
{
  std::string mesg = fmt::format(
      "PERI_SHALE pair peri/shale: horizon {:.6g} m, model {} (bond-based nu = {:.4g}), interlayer "
      "rule {}",
      s.horizon, model_name(s.model), poisson_ratio(s.model), interlayer_rule_name(s.rule));
  if (dimension == 2)
    mesg += fmt::format(", thickness {:.6g} m ({})", thickness,
                        s.thickness_box ? "z box length" : "set");
  mesg += fmt::format(", contact {}", s.contact ? "on" : "off");
  mesg += fmt::format(", bond rows {}", rows_isa);
  if (s.blocks) mesg += fmt::format(", bond blocks {}", blocks_isa);
  if (!s.tally_rows) mesg += ", tally exact";
  if (s.calibrate_lattice) mesg += ", calibrate lattice";
  if (s.surface) mesg += ", surface correction energy";
  mesg += "\n";
  if (dx > 0.0)
    mesg += fmt::format("  m = delta/dx = {:.4g} (dx = {:.6g} m from {})\n", s.horizon / dx, dx,
                        dx_source);
  return mesg;
}

/* ----------------------------------------------------------------------
   a ply's lines: its direction factors and the stiffness they make
------------------------------------------------------------------------- */

static std::string ply_report(const BondModel &model, int i)
{
  const Bedding &b = model.ply(i);
  if (b.dim == 3)
    return fmt::format(
        "    bedding normal ({:.4g} {:.4g} {:.4g}): g = 1 + {:.6g} P2(mu), s_c^2 ~ (1 + {:.6g} "
        "P2(mu))/g, mu = cos(bond, normal) (E_eq = {:.6g} Pa, G0_eq = {:.6g} J/m^2; c0 and "
        "s0 above are the equivalent isotropic ones)\n"
        "    model stiffness: C11 = C22 = {:.6g}, C33 = {:.6g}, C13 = C44 = {:.6g}, C12 = "
        "C66 = {:.6g} Pa (implied: bond-based PD has the Cauchy relations); G0 across / "
        "along the bedding {:.6g} / {:.6g} J/m^2\n",
        b.nrm[0], b.nrm[1], b.nrm[2], b.a, b.r2, b.e_equiv, b.g0_equiv, b.c11, b.c33, b.c13, b.c12,
        bedding_fracture_energy(b, 0.5 * LAMMPS_NS::MathConst::MY_PI),
        bedding_fracture_energy(b, 0.0));
  const double g_along = bedding_fracture_energy(b, 0.5 * LAMMPS_NS::MathConst::MY_PI);
  const double g_across = bedding_fracture_energy(b, 0.0);
  return fmt::format(
      "    bedding at {:.6g} deg: g = 1 + {:.6g} cos 2psi + {:.6g} cos 4psi, "
      "s_c^2 ~ (1 + {:.6g} cos 2psi)/g (E_eq = {:.6g} Pa, G0_eq = {:.6g} J/m^2; c0 and s0 "
      "above are the equivalent isotropic ones)\n"
      "    model stiffness: C11 = {:.6g}, C22 = {:.6g}, C12 = C66 = {:.6g} Pa, so nu12 = "
      "{:.4g}, G12 = {:.6g} Pa{}; G0 across / along the bedding {:.6g} / {:.6g} J/m^2\n",
      model.ply_input(i).angle_deg, b.a, b.b, b.r2, b.e_equiv, b.g0_equiv, b.c11, b.c22, b.c12,
      b.nu12, b.g12,
      model.ply_input(i).nu12 > 0.0 ? " (as given)" : " (implied: bond-based PD has C66 = C12)",
      g_across, g_along);
}

/* ----------------------------------------------------------------------
   a pair of types with a material each: an interface, an inter-layer
   bond, or nothing (one material)
------------------------------------------------------------------------- */

// the softening law of a pair, when it softens (else nothing)
static std::string softening_report(const BondModel &model, int i, int j)
{
  if (!model.softens(i, j)) return "";
  return fmt::format(
      "    softening (bilinear) instead: elastic to s = {:.6g}, broken at s = {:.6g} "
      "(s0 s1 = sc^2 = {:.6g}: the same G0)\n",
      model.softening_onset(i, j), model.softening_end(i, j),
      model.breaking_stretch(i, j) * model.breaking_stretch(i, j));
}

static std::string pair_report(const BondModel &model, InterlayerRule rule,
                               const std::vector<Material> &materials,
                               const std::vector<int> &type_material, int i, int j)
{
  if (model.is_interface(i, j)) {
    const double e = model.interface_modulus(i, j);
    const double st = model.interface_strength(i, j);
    return fmt::format("  types {}-{} interface: G0 = {:.6g} J/m^2{}, c0 = {:.6g} ({}), breaks "
                       "at s = {:.6g}\n",
                       i, j, model.interface_fracture_energy(i, j),
                       st > 0.0 ? fmt::format(", strength {:.6g} Pa", st) : std::string(),
                       model.peak_modulus(i, j),
                       e > 0.0 ? fmt::format("E = {:.6g} Pa", e)
                               : std::string("mean of the two types"),
                       model.breaking_stretch(i, j)) +
        softening_report(model, i, j);
  }
  if (type_material[i] == type_material[j]) return "";
  const Model dim_model = model.model();
  const double delta = model.horizon();
  return fmt::format("  types {}-{} inter-layer: c0 = {:.6g} (halves {:.6g} + {:.6g}), "
                     "s0 halves {:.6g} / {:.6g}, breaks together at s = {:.6g} ({})\n",
                     i, j, model.peak_modulus(i, j),
                     0.5 * conical_c0(dim_model, materials[type_material[i]].youngs_modulus, delta),
                     0.5 * conical_c0(dim_model, materials[type_material[j]].youngs_modulus, delta),
                     model.half_stretch_i(i, j), model.half_stretch_j(i, j),
                     model.breaking_stretch(i, j), interlayer_rule_name(rule)) +
      softening_report(model, i, j);
}

/* ----------------------------------------------------------------------
   the lattice calibration of type t's bonds (t = 0: the isotropic types'):
   the continuum calibration's errors on this lattice, and what is left
------------------------------------------------------------------------- */

std::string lattice_report(const BondModel &model, int t, const char *indent)
{
  if (!model.lattice_calibrated()) return std::string();
  const LatticeCorrection &c = model.lattice_correction_of(t);
  const int dim = c.dim;
  const int i11 = 0, i12 = 2, i22 = (dim == 2) ? 4 : 9;
  auto pct = [](double got, double want) {
    return 100.0 * (got / want - 1.0);
  };
  std::string mesg = fmt::format(
      "{}calibrate lattice ({}): spacing {:.6g} m, {} partners; the continuum calibration "
      "on it: C11 {:+.2f} %, C22 {:+.2f} %, C12 {:+.2f} %, cut energies",
      indent, t == 0 ? "isotropic types" : "this ply", model.calibration_lattice().dx, c.partners,
      pct(c.before[i11], c.target[i11]), pct(c.before[i22], c.target[i22]),
      pct(c.before[i12], c.target[i12]));
  for (int k = 0; k < dim; k++)
    mesg += fmt::format(" {:+.2f} %", pct(c.g_before[k], c.g_target[k]));
  mesg += fmt::format(" (normal x{}); corrected: within {:.1e} of C11, bond factors from {:.4f}\n",
                      dim == 2 ? ", y" : ", y, z", c.residual, c.min_factor);
  return mesg;
}

/* ---------------------------------------------------------------------- */

std::string pair_type_report(const BondModel &model, InterlayerRule rule,
                             const std::vector<Material> &materials,
                             const std::vector<int> &type_material)
{
  const int ntypes = model.ntypes();
  auto has_material = [&](int i) {
    return type_material[i] >= 0;
  };
  std::string mesg;
  for (int i = 1; i <= ntypes; i++) {
    if (!has_material(i)) {
      mesg += fmt::format("  type {}: NULL (no bonds)\n", i);
      continue;
    }
    const Material &m = materials[type_material[i]];
    mesg += fmt::format("  type {} material {}: E = {:.6g} Pa, G0 = {:.6g} J/m^2{}{}, c0 = {:.6g}, "
                        "s0 = {:.6g}\n",
                        i, m.name, m.youngs_modulus, m.g0(model.model()),
                        m.fracture == FractureInput::KIC
                            ? fmt::format(" (from KIC = {:.6g} Pa m^0.5)", m.fracture_value)
                            : "",
                        m.strength > 0.0 ? fmt::format(", strength {:.6g} Pa", m.strength)
                                         : std::string(),
                        model.peak_modulus(i, i), model.breaking_stretch(i, i));
    if (model.state_based())
      mesg +=
          fmt::format("    state-based (linear peridynamic solid): nu = {:.4g}, K = {:.6g} Pa, mu "
                      "= {:.6g} Pa (c0 above: its deviatoric part's), s0 from the cut "
                      "integral\n",
                      m.poisson, model.lps_moduli_of(i).bulk, model.lps_moduli_of(i).shear);
    mesg += softening_report(model, i, i);
    if (model.weibull_modulus_shape(i) > 0.0 || model.weibull_strength_shape(i) > 0.0)
      mesg += fmt::format("    Weibull heterogeneity (seed {}): per-particle factors of mean 1, "
                          "modulus shape {}, strength shape {} (a bond: the mean of its ends' "
                          "modulus factors, the smaller strength factor)\n",
                          model.weibull_seed(),
                          model.weibull_modulus_shape(i) > 0.0
                              ? fmt::format("{:g}", model.weibull_modulus_shape(i))
                              : std::string("none"),
                          model.weibull_strength_shape(i) > 0.0
                              ? fmt::format("{:g}", model.weibull_strength_shape(i))
                              : std::string("none"));
    if (model.ply_given(i)) mesg += ply_report(model, i);
    if (model.has_ply(i)) mesg += lattice_report(model, i, "    ");
  }
  // (the isotropic correction: for the isotropic types and the interfaces)
  bool iso = false;
  for (int i = 1; i <= ntypes; i++)
    for (int j = 1; j <= ntypes; j++)
      iso = iso || (has_material(i) && !model.has_ply(i)) || model.is_interface(i, j);
  if (model.lattice_calibrated() && iso) mesg += lattice_report(model, 0, "  ");
  for (int i = 1; i <= ntypes; i++)
    for (int j = i + 1; j <= ntypes; j++) {
      if (!has_material(i) || !has_material(j)) continue;
      mesg += pair_report(model, rule, materials, type_material, i, j);
    }
  return mesg;
}

}    // namespace PeriShale

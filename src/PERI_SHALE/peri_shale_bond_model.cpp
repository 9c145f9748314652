/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
   The bond model (see peri_shale_bond_model.h).
------------------------------------------------------------------------- */

#include "peri_shale_bond_model.h"

#include "peri_shale_weibull.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace PeriShale {

void BondModel::resize(int ntypes)
{
  nt = ntypes + 1;
  const std::size_t n = static_cast<std::size_t>(nt);
  g0_iface.assign(n * n, 0.0);
  e_iface.assign(n * n, 0.0);
  st_iface.assign(n * n, 0.0);
  soft_s0.assign(n * n, 0.0);
  soft_s1.assign(n * n, 0.0);
  nsoft = 0;
  wk_e.assign(n, 0.0);
  wk_s.assign(n, 0.0);
  nhetero = 0;
  ply_set.assign(n, 0);
  ply_in.assign(n, BeddingInput());
  forms.assign(n, 0);
  plies.assign(n, Bedding());
  c0.assign(n * n, 0.0);
  sc.assign(n * n, 0.0);
  s0i.assign(n * n, 0.0);
  s0j.assign(n * n, 0.0);
  sc_min.assign(n, 0.0);
  lpsk.assign(n, LpsModuli());
  nlps = 0;
}

void BondModel::set_interface(int i, int j, double g0, double e, double strength)
{
  g0_iface[at(i, j)] = g0_iface[at(j, i)] = g0;
  e_iface[at(i, j)] = e_iface[at(j, i)] = e;
  st_iface[at(i, j)] = st_iface[at(j, i)] = strength;
}

void BondModel::set_ply(int i, const BeddingInput &in)
{
  ply_set[i] = 1;
  ply_in[i] = in;
}

bool BondModel::any_ply() const
{
  return std::any_of(ply_set.begin(), ply_set.end(), [](char s) {
    return s != 0;
  });
}

/* ----------------------------------------------------------------------
   the inputs in a restart record, and back (types 1..ntypes)
------------------------------------------------------------------------- */

void BondModel::put_inputs(Record &r) const
{
  std::vector<double> g0, e, st, set, ply;
  for (int i = 1; i < nt; i++) {
    for (int j = 1; j < nt; j++) {
      g0.push_back(g0_iface[at(i, j)]);
      e.push_back(e_iface[at(i, j)]);
      st.push_back(st_iface[at(i, j)]);
    }
    const BeddingInput in = ply_set[i] ? ply_in[i] : BeddingInput();
    set.push_back(ply_set[i] ? 1.0 : 0.0);
    ply.insert(ply.end(),
               {in.angle_deg, in.e_normal, in.g0_along, in.nu12, in.normal[0], in.normal[1],
                in.normal[2]});
  }
  r.put("interface_g0", g0);
  r.put("interface_E", e);
  // (only when some interface has a strength: the record of a brittle
  // model is the one it always was)
  if (std::any_of(st.begin(), st.end(), [](double v) {
        return v > 0.0;
      }))
    r.put("interface_strength", st);
  r.put("ply_set", set);
  r.put("ply", ply);
}

void BondModel::take_inputs(const Record &r)
{
  const auto &g0 = r.values("interface_g0");
  const auto &e = r.values("interface_E");
  const auto &set = r.values("ply_set");
  const auto &ply = r.values("ply");
  const std::vector<double> st = r.has("interface_strength") ? r.values("interface_strength")
                                                             : std::vector<double>();
  const std::size_t n = nt - 1;
  if (g0.size() != n * n || e.size() != n * n || set.size() != n || ply.size() != 7 * n ||
      (!st.empty() && st.size() != n * n))
    throw std::invalid_argument(
        "the restart file's type tables are for another number of types than " + std::to_string(n));
  for (int i = 1; i < nt; i++) {
    for (int j = 1; j < nt; j++)
      if (j != i)
        set_interface(i, j, g0[(i - 1) * n + j - 1], e[(i - 1) * n + j - 1],
                      st.empty() ? 0.0 : st[(i - 1) * n + j - 1]);
    if (!(set[i - 1] > 0.0)) continue;
    const double *v = &ply[7 * (i - 1)];
    BeddingInput in;
    in.angle_deg = v[0];
    in.e_normal = v[1];
    in.g0_along = v[2];
    in.nu12 = v[3];
    for (int d = 0; d < 3; d++) in.normal[d] = v[4 + d];
    set_ply(i, in);
  }
}

/* ----------------------------------------------------------------------
   the constants of every type pair: a ply's equivalent isotropic material
   first, then the conical c0 and the breaking stretch of each pair (one
   material, or the two parallel bonds of an inter-layer bond with the
   rule's stretch), a bedding plane's own c0 and stretch where one is given
------------------------------------------------------------------------- */

void BondModel::calibrate(Model model, double horizon, InterlayerRule rule,
                          const std::vector<char> &forms_in,
                          const std::vector<BondMaterial> &materials,
                          const LatticeSpec &lattice_spec)
{
  dim_model = model;
  lattice = lattice_spec;
  delta = horizon;
  forms = forms_in;
  forms.resize(nt, 0);
  plies.assign(nt, Bedding());
  std::vector<BondMaterial> bm(nt, BondMaterial{0.0, 0.0});
  for (int i = 1; i < nt; i++) {
    if (!forms[i]) continue;
    bm[i] = materials[i];
    if (!ply_set[i]) continue;
    BeddingInput in = ply_in[i];
    in.e_along = materials[i].youngs_modulus;
    in.g0_across = materials[i].g0;
    if (!(in.e_normal > 0.0)) in.e_normal = in.e_along;
    if (!(in.g0_along > 0.0)) in.g0_along = in.g0_across;
    try {
      plies[i] = bedding_constants(model, in);
    } catch (std::exception &e) {
      throw PlyError(i, e.what());
    }
    bm[i] = BondMaterial{plies[i].e_equiv, plies[i].g0_equiv, materials[i].strength};
  }
  for (int i = 1; i < nt; i++)
    for (int j = 1; j < nt; j++) {
      const std::size_t ij = at(i, j);
      if (!forms[i] || !forms[j]) {
        c0[ij] = sc[ij] = s0i[ij] = s0j[ij] = 0.0;
        continue;
      }
      const BondConstants b = bond_constants(model, bm[i], bm[j], delta, rule);
      c0[ij] = b.c0;
      sc[ij] = b.sc;
      s0i[ij] = b.s0_i;
      s0j[ij] = b.s0_j;
      if (g0_iface[ij] > 0.0) {
        // a bedding plane: its own stiffness (or the plies' mean) and the
        // stretch that makes breaking the bonds across it cost its G0
        if (e_iface[ij] > 0.0) c0[ij] = conical_c0(model, e_iface[ij], delta);
        sc[ij] = plane_critical_stretch(model, c0[ij], g0_iface[ij], delta);
      }
    }
  calibrate_state_based(materials, rule);
  calibrate_softening(bm);
  if (lattice.on()) {
    for (int i = 1; i < nt; i++)
      if (forms[i] && bm[i].strength > 0.0)
        throw StrengthError(i, i,
                            "calibrate lattice does not take strengths (the softening law's "
                            "onset is calibrated on the continuum): give this type's material no "
                            "strength, or use calibrate continuum");
    for (int i = 1; i < nt; i++)
      for (int j = 1; j < nt; j++)
        if (forms[i] && forms[j] && st_iface[at(i, j)] > 0.0)
          throw StrengthError(std::min(i, j), std::max(i, j),
                              "calibrate lattice does not take strengths (the softening law's "
                              "onset is calibrated on the continuum); use calibrate continuum");
    calibrate_lattice();
  }
  nhetero = 0;
  for (int i = 1; i < nt; i++) {
    wk_e[i] = forms[i] ? materials[i].weibull_modulus : 0.0;
    wk_s[i] = forms[i] ? materials[i].weibull_strength : 0.0;
    if (wk_e[i] > 0.0 || wk_s[i] > 0.0) nhetero++;
  }
  // per type, the smallest stretch at which one of its bonds breaks or
  // starts to soften: a row stretched less than that everywhere is linear
  // and breaks nothing (the vectorised rows)
  for (int i = 1; i < nt; i++) {
    double smin = HUGE_VAL;
    for (int j = 1; j < nt; j++)
      if (forms[i] && forms[j]) smin = std::min(smin, soft_s0[at(i, j)]);
    sc_min[i] = forms[i] ? smin : 0.0;
  }
}

/* ----------------------------------------------------------------------
   the linear peridynamic solid: every bond-forming material a Poisson
   ratio, or none; per type its moduli, per pair the breaking stretch of
   the two ends' halves (each half its own material's state) by the rule,
   an interface's from its G0 over the mean cut integral of its two sides
------------------------------------------------------------------------- */

void BondModel::calibrate_state_based(const std::vector<BondMaterial> &bm, InterlayerRule rule)
{
  lpsk.assign(nt, LpsModuli());
  nlps = 0;
  int first = 0, without = 0;
  for (int i = 1; i < nt; i++) {
    if (!forms[i]) continue;
    if (bm[i].lps) {
      nlps++;
      if (!first) first = i;
    } else if (!without) {
      without = i;
    }
  }
  if (!nlps) return;
  if (without)
    throw StateBasedError(without, without,
                          "has no Poisson ratio, but the material of type " +
                              std::to_string(first) +
                              " has one (nu): the state-based model needs every bonded "
                              "material's (give nu on its line or in pair_coeff)");
  auto refuse = [](int i, int j, const std::string &what) {
    throw StateBasedError(i, j,
                          what +
                              " is a bond-based idea the state-based model (nu) does not "
                              "take yet; drop nu to use it");
  };
  const int dim = model_dimension(dim_model);
  const double m0 = lps_weighted_volume(dim, delta);
  std::vector<double> cut(nt, 0.0), s_own(nt, 0.0);
  for (int i = 1; i < nt; i++) {
    if (!forms[i]) continue;
    if (ply_set[i]) refuse(i, i, "an anisotropic ply (pair_coeff bedding)");
    if (bm[i].strength > 0.0) refuse(i, i, "a tensile strength (the softening law)");
    if (bm[i].weibull_modulus > 0.0 || bm[i].weibull_strength > 0.0)
      refuse(i, i, "a Weibull shape (heterogeneity)");
    try {
      lpsk[i] = lps_moduli(dim_model, bm[i].youngs_modulus, bm[i].poisson);
      cut[i] = lps_cut_integral(lpsk[i], delta);
      s_own[i] = lps_critical_stretch(lpsk[i], bm[i].g0, delta);
    } catch (std::invalid_argument &e) {
      throw StateBasedError(i, i, e.what());
    }
  }
  if (lattice.on()) refuse(first, first, "calibrate lattice");
  for (int i = 1; i < nt; i++)
    for (int j = 1; j < nt; j++) {
      if (!forms[i] || !forms[j]) continue;
      const std::size_t ij = at(i, j);
      const LpsModuli &ki = lpsk[i], &kj = lpsk[j];
      c0[ij] = dim * (dim + 2.0) * (ki.shear + kj.shear) / m0;
      s0i[ij] = s_own[i];
      s0j[ij] = s_own[j];
      if (g0_iface[ij] > 0.0) {
        if (e_iface[ij] > 0.0 || st_iface[ij] > 0.0)
          refuse(std::min(i, j), std::max(i, j),
                 "an interface's own modulus or strength (its bonds take their ends' moduli)");
        sc[ij] = sqrt(2.0 * g0_iface[ij] / (cut[i] + cut[j]));
        continue;
      }
      if (bm[i].youngs_modulus == bm[j].youngs_modulus && bm[i].g0 == bm[j].g0 &&
          bm[i].poisson == bm[j].poisson) {
        sc[ij] = s_own[i];
        continue;
      }
      switch (rule) {
        case InterlayerRule::MIN:
          sc[ij] = std::min(s_own[i], s_own[j]);
          break;
        case InterlayerRule::MAX:
          sc[ij] = std::max(s_own[i], s_own[j]);
          break;
        case InterlayerRule::ENERGY:
          // (the cut integrals weigh the halves, as E does for bonds)
          sc[ij] = sqrt((cut[i] * s_own[i] * s_own[i] + cut[j] * s_own[j] * s_own[j]) /
                        (cut[i] + cut[j]));
          break;
      }
    }
}

/* ----------------------------------------------------------------------
   the softening laws: a material's from its strength (its own c0 and
   brittle stretch); an interface's from its own strength; an inter-layer
   bond between two materials of which one or both have a strength softens
   from the smaller of its two materials' onsets (a brittle material's
   onset: its critical stretch) to
   the stretch that keeps the rule's fracture energy, s1 = sc^2 / s0; a
   bond whose onset is not below its breaking stretch is brittle. Every
   other bond: s0 = s1 = sc, the paper's law.
------------------------------------------------------------------------- */

void BondModel::calibrate_softening(const std::vector<BondMaterial> &bm)
{
  nsoft = 0;
  std::vector<double> onset(nt, 0.0);
  for (int i = 1; i < nt; i++) {
    if (!forms[i]) continue;
    const std::size_t ii = at(i, i);
    onset[i] = sc[ii];
    if (!(bm[i].strength > 0.0)) continue;
    if (ply_set[i])
      throw StrengthError(i, i,
                          "a ply (pair_coeff bedding) cannot take a strength: the softening "
                          "law is isotropic; give this type's material no strength");
    try {
      const double c0m = conical_c0(dim_model, bm[i].youngs_modulus, delta);
      const double scm = critical_stretch(dim_model, bm[i].youngs_modulus, bm[i].g0, delta);
      onset[i] = softening_law(dim_model, c0m, delta, scm, bm[i].strength).s0;
    } catch (std::invalid_argument &e) {
      throw StrengthError(i, i, e.what());
    }
  }
  for (int i = 1; i < nt; i++)
    for (int j = 1; j < nt; j++) {
      const std::size_t ij = at(i, j);
      soft_s0[ij] = soft_s1[ij] = sc[ij];
      if (!forms[i] || !forms[j]) continue;
      if (g0_iface[ij] > 0.0) {
        if (!(st_iface[ij] > 0.0)) continue;
        try {
          const SofteningLaw law = softening_law(dim_model, c0[ij], delta, sc[ij], st_iface[ij]);
          soft_s0[ij] = law.s0;
          soft_s1[ij] = law.s1;
        } catch (std::invalid_argument &e) {
          throw StrengthError(std::min(i, j), std::max(i, j), e.what());
        }
      } else {
        // (between two brittle materials: the paper's inter-layer bond)
        const bool either = bm[i].strength > 0.0 || bm[j].strength > 0.0;
        const double s0 = std::min(onset[i], onset[j]);
        if (either && s0 < sc[ij]) {
          soft_s0[ij] = s0;
          soft_s1[ij] = sc[ij] * sc[ij] / s0;
        }
      }
      if (soft_s1[ij] > soft_s0[ij]) nsoft++;
    }
}

/* ----------------------------------------------------------------------
   the lattice calibration: one correction for every isotropic type (the
   lattice alone decides it), one per ply from its direction factors
------------------------------------------------------------------------- */

void BondModel::calibrate_lattice()
{
  const int dim = model_dimension(dim_model);
  auto one = [](const double *) {
    return 1.0;
  };
  lcorr_iso = lattice_correction(dim, delta, lattice, one, one);
  lcorr.assign(nt, LatticeCorrection());
  for (int i = 1; i < nt; i++) {
    if (!has_ply(i)) continue;
    const Bedding &bed = plies[i];
    auto g = [&bed](const double *n) {
      return bedding_factors(bed, n).g;
    };
    auto h = [&bed](const double *n) {
      const BondFactors f = bedding_factors(bed, n);
      return f.g * f.q * f.q;
    };
    try {
      lcorr[i] = lattice_correction(dim, delta, lattice, g, h);
    } catch (std::exception &e) {
      throw PlyError(i, e.what());
    }
  }
}

// one end's factors: its ply's (or 1), times the lattice's correction
BondFactors BondModel::end_factors(int t, const double *d, bool ply) const
{
  BondFactors f;
  if (ply) f = bedding_factors(plies[t], d);
  if (!lattice.on()) return f;
  const double dz = (dim_model == Model::THREE_D) ? d[2] : 0.0;
  const double r = sqrt(d[0] * d[0] + d[1] * d[1] + dz * dz);
  const double n[3] = {d[0] / r, d[1] / r, dz / r};
  const LatticeCorrection &c = ply ? lcorr[t] : lcorr_iso;
  const double l = lattice_stiffness_factor(c, n);
  f.g *= l;
  f.q *= sqrt(lattice_energy_factor(c, n) / l);
  return f;
}

/* ----------------------------------------------------------------------
   a bond between two plies takes the mean of its ends' factors, a bond
   across an interface none (the interface's own constants); the lattice
   calibration's correction on top (an interface's: the isotropic one)
------------------------------------------------------------------------- */

BondFactors BondModel::factors(int i, int j, const double *d) const
{
  BondFactors fac;
  if (lattice.on()) {
    if (is_interface(i, j)) return end_factors(i, d, false);
    const BondFactors fi = end_factors(i, d, has_ply(i));
    if (i == j) return fi;
    const BondFactors fj = end_factors(j, d, has_ply(j));
    fac.g = 0.5 * (fi.g + fj.g);
    fac.q = 0.5 * (fi.q + fj.q);
    return fac;
  }
  if (is_interface(i, j) || !(has_ply(i) || has_ply(j))) return fac;
  BondFactors fi, fj;
  if (has_ply(i)) fi = bedding_factors(plies[i], d);
  if (has_ply(j)) fj = bedding_factors(plies[j], d);
  if (i == j) return fi;
  fac.g = 0.5 * (fi.g + fj.g);
  fac.q = 0.5 * (fi.q + fj.q);
  return fac;
}

void BondModel::particle_factors(int i, const double *x0, double *w) const
{
  const std::int64_t id = position_key(x0);
  w[0] = (wk_e[i] > 0.0) ? weibull_factor(wk_e[i], hashed_uniform(seed, id, WEIBULL_MODULUS)) : 1.0;
  w[1] = (wk_s[i] > 0.0) ? weibull_factor(wk_s[i], hashed_uniform(seed, id, WEIBULL_STRENGTH))
                         : 1.0;
}

std::vector<double> BondModel::timestep_constants(double inv_thickness) const
{
  std::vector<double> v;
  for (int i = 1; i < nt; i++)
    for (int j = 1; j < nt; j++) v.push_back(c0[at(i, j)]);
  v.push_back(delta);
  v.push_back(inv_thickness);
  // the heterogeneity's seed and shapes (none without)
  if (heterogeneous()) {
    v.push_back(static_cast<double>(seed));
    for (int i = 1; i < nt; i++) v.insert(v.end(), {wk_e[i], wk_s[i]});
  }
  // the state-based model: the moduli (none without)
  if (state_based())
    for (int i = 1; i < nt; i++) v.insert(v.end(), {lpsk[i].bulk, lpsk[i].shear});
  // the lattice calibration: its lattice (none without)
  if (lattice.on()) v.insert(v.end(), {lattice.dx, lattice.cell});
  // anisotropic plies: their stiffness factors too (none without plies)
  if (any_ply())
    for (int i = 1; i < nt; i++)
      if (ply_set[i]) v.insert(v.end(), {plies[i].a, plies[i].b, plies[i].dir[0], plies[i].dir[1]});
  return v;
}

}    // namespace PeriShale

/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The bond model: what one bond between two particle types is, in one
   value type free of LAMMPS (after the per-type-pair model objects of
   LAMMPS's GRANULAR package and CabanaPD's force models, which keep the
   law apart from the loops that apply it).

   It holds what pair_coeff gives per type and per type pair (the rock
   material of each type, bedding planes between two types, anisotropic
   plies), calibrates the constants of every type pair from it (the conical
   micro-modulus, the breaking stretch, the two-parallel-bond inter-layer
   rule) and answers, per bond entry: the micro-modulus, the stiffness the
   force loops use, the breaking stretch, the energy. These are the one
   definition of each: the pair style parses into the model, and the bond
   fix, the force kernels (rows, blocks, exact row), the computes and the
   time-step estimates read it.

   A new bond law is a new model (see the developer page): it adds its
   inputs here, its calibration in calibrate() and its per-entry answers;
   the loops that read the model do not change.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_BOND_MODEL_H
#define LMP_PERI_SHALE_BOND_MODEL_H

#include "peri_shale_bedding.h"
#include "peri_shale_lattice_calibration.h"
#include "peri_shale_lps.h"
#include "peri_shale_physics.h"
#include "peri_shale_record.h"
#include "peri_shale_softening.h"

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace PeriShale {

// A ply that calibrate() could not reach: the type and why.
class PlyError : public std::invalid_argument {
 public:
  PlyError(int type, const std::string &why) : std::invalid_argument(why), itype(type) {}
  int itype;
};

// A strength the model cannot give a bond between types i and j (j == i:
// a material's; j != i: an interface's), and why.
class StrengthError : public std::invalid_argument {
 public:
  StrengthError(int i, int j, const std::string &why) :
      std::invalid_argument(why), itype(i), jtype(j)
  {
  }
  int itype, jtype;
};

// A state-based (LPS) model the calibration cannot build: the types (j ==
// i: a material's) and why.
class StateBasedError : public std::invalid_argument {
 public:
  StateBasedError(int i, int j, const std::string &why) :
      std::invalid_argument(why), itype(i), jtype(j)
  {
  }
  int itype, jtype;
};

class BondModel {
 public:
  // ---- inputs (types 1..ntypes; resize() clears them all) ----
  void resize(int ntypes);
  int ntypes() const { return nt - 1; }
  // a bedding plane between two different types: its fracture energy g0
  // (J/m^2) and optionally its Young's modulus e (Pa; 0: the two plies'
  // mean stiffness, as an inter-layer bond); symmetric
  // (and optionally its tensile strength, Pa: 0 for the brittle law)
  void set_interface(int i, int j, double g0, double e, double strength = 0.0);
  double interface_fracture_energy(int i, int j) const { return g0_iface[at(i, j)]; }
  double interface_modulus(int i, int j) const { return e_iface[at(i, j)]; }
  double interface_strength(int i, int j) const { return st_iface[at(i, j)]; }
  bool is_interface(int i, int j) const { return g0_iface[at(i, j)] > 0.0; }
  // an anisotropic ply for type i (its material gives E and G0 along)
  void set_ply(int i, const BeddingInput &in);
  bool ply_given(int i) const { return ply_set[i] != 0; }
  const BeddingInput &ply_input(int i) const { return ply_in[i]; }
  // some type was given a ply (then the bond entries carry their own
  // direction factor and breaking stretch)
  bool any_ply() const;

  // its restart record: the inputs (interfaces, plies) as sections of a
  // record (interface_g0, interface_E, interface_strength: per type pair,
  // row-major; ply_set, ply: per type, 7 numbers each), and back (a record
  // without interface_strength: brittle interfaces); take_inputs() throws
  // std::invalid_argument for tables of another number of types
  void put_inputs(Record &r) const;
  void take_inputs(const Record &r);

  // the seed of the Weibull heterogeneity (0: none given); the shapes are
  // the materials' (calibrate())
  void set_seed(long s) { seed = s; }
  long weibull_seed() const { return seed; }

  // ---- calibration ----
  // materials[t]: E (Pa), G0 (J/m^2, for this model) and the tensile
  // strength (Pa; 0: the paper's brittle law) of type t's material;
  // forms[t] 0 for a type without bonds (NULL). Throws PlyError for a ply
  // the model cannot reach, for a ply with a strength (the softening law
  // is isotropic) and for a strength above what the bond can carry.
  // With a lattice (calibrate lattice: its spacing and a partner's area
  // or volume) each bond entry's factors also correct the continuum
  // calibration for the square or cubic lattice's bulk family
  // (peri_shale_lattice_calibration.h); a strength then throws
  // StrengthError (the softening law is calibrated on the continuum).
  void calibrate(Model model, double delta, InterlayerRule rule, const std::vector<char> &forms,
                 const std::vector<BondMaterial> &materials,
                 const LatticeSpec &lattice = LatticeSpec());

  // ---- the linear peridynamic solid (after calibrate) ----
  // every bond-forming material has a Poisson ratio: the state-based model
  // (peri_shale_lps.h), whose loops read a type's moduli below; a pair's
  // breaking stretch is its rule's (energy: the cut integrals' weights),
  // an interface's from its G0 and the mean cut integral of its two sides;
  // its peak_modulus() the deviatoric part's, d (d + 2) (mu_i + mu_j) / m0
  // (contact and the time-step estimates). Plies, strengths, Weibull
  // shapes, the lattice calibration and an interface modulus are bond-based
  // ideas: calibrate() throws StateBasedError naming the type
  bool state_based() const { return nlps > 0; }
  const LpsModuli &lps_moduli_of(int i) const { return lpsk[i]; }
  // ---- per type and type pair (after calibrate) ----
  // the lattice calibration is on; the lattice; type i's correction (a
  // ply's own, else the isotropic one, which bonds across an interface use
  // too); the bulk family's size it was computed for
  bool lattice_calibrated() const { return lattice.on(); }
  const LatticeSpec &calibration_lattice() const { return lattice; }
  const LatticeCorrection &lattice_correction_of(int i) const
  {
    return has_ply(i) ? lcorr[i] : lcorr_iso;
  }
  int lattice_partners() const { return lcorr_iso.partners; }
  // the bond entries carry their own factors and breaking stretches (plies
  // or the lattice calibration)
  bool entry_factors() const { return any_ply() || lattice.on(); }
  Model model() const { return dim_model; }
  double horizon() const { return delta; }
  bool forms_bonds(int i) const { return forms[i] != 0; }
  // a type with a ply (given and with a material)
  bool has_ply(int i) const { return ply_set[i] && forms[i]; }
  // the ply's constants (the isotropic default for a type without one)
  const Bedding &ply(int i) const { return plies[i]; }
  // c0 of the conical micro-modulus of a bond between types i and j
  // (Pa/m^3 in 2d, Pa/m^4 in 3d; 0 when one type forms no bonds)
  double peak_modulus(int i, int j) const { return c0[at(i, j)]; }
  // the stretch at which such a bond breaks (times the entry's q factor
  // for a ply), and each parallel half's own critical stretch
  double breaking_stretch(int i, int j) const { return sc[at(i, j)]; }
  double half_stretch_i(int i, int j) const { return s0i[at(i, j)]; }
  double half_stretch_j(int i, int j) const { return s0j[at(i, j)]; }
  // type i's row of breaking stretches (indexed by the partner's type)
  const double *breaking_stretches(int i) const { return sc.data() + at(i, 0); }
  // the softening law of a bond between types i and j (the bilinear law of
  // peri_shale_softening.h): elastic to s0, broken at s1 (s1 > s0); a
  // brittle bond has s0 = s1 = its breaking stretch and softens() false
  bool softens(int i, int j) const { return soft_s1[at(i, j)] > soft_s0[at(i, j)]; }
  double softening_onset(int i, int j) const { return soft_s0[at(i, j)]; }
  double softening_end(int i, int j) const { return soft_s1[at(i, j)]; }
  // some type pair softens (the bond rows then carry each entry's damage)
  bool any_softening() const { return nsoft > 0; }
  // per type: the smallest stretch at which one of its bonds breaks or
  // starts to soften (0 for NULL): a row stretched less everywhere is
  // linear (the vectorised rows)
  double min_breaking_stretch(int i) const { return sc_min[i]; }
  const double *min_breaking_stretches() const { return sc_min.data(); }

  // Weibull heterogeneity (peri_shale_weibull.h): some type has a shape;
  // type i's shapes (0: that property homogeneous); a particle's factors
  // (modulus, strength) from its type and reference position x0, 1 where
  // homogeneous
  bool heterogeneous() const { return nhetero > 0; }
  double weibull_modulus_shape(int i) const { return wk_e[i]; }
  double weibull_strength_shape(int i) const { return wk_s[i]; }
  void particle_factors(int i, const double *x0, double *w) const;
  // a softening entry's end s1 for its onset s0 (a strength factor moved
  // the pair's onset): the pair's end times its onset over s0, so
  // s0 s1 = sc^2 still (the pair's end, bit for bit, at the pair's onset)
  double entry_softening_end(int i, int j, double s0) const
  {
    return soft_s1[at(i, j)] * (soft_s0[at(i, j)] / s0);
  }

  // the per-pair tables, row-major (ntypes + 1)^2 (for the pair style's
  // extract())
  const double *peak_modulus_table() const { return c0.data(); }
  const double *breaking_stretch_table() const { return sc.data(); }
  const double *half_stretch_i_table() const { return s0i.data(); }
  const double *half_stretch_j_table() const { return s0j.data(); }

  // ---- per bond entry ----
  // the direction factors (g, q) of a bond between types i and j with
  // reference vector d (partner minus particle): the plies' (the mean of
  // the two ends' between two plies), exactly 1 for isotropic types and
  // across an interface
  BondFactors factors(int i, int j, const double *d) const;
  // the micro-modulus c(xi) = c0 g (1 - xi/delta) of the entry
  double micro_modulus(int i, int j, double xi, double g = 1.0) const
  {
    return (c0[at(i, j)] * g) * conical_shape(xi, delta);
  }
  // the stiffness the force loops use, K = c(xi) A_j / xi: the force
  // density per unit of (r - xi) / r along the bond, for a partner of area
  // (2d) or volume (3d) a_j
  // (the state-based model: the entry's influence times the partner's area
  // or volume, w(xi) A_j, what its loops read; peri_shale_state_rows.h)
  double entry_stiffness(int i, int j, double xi, double a_j, double g = 1.0) const
  {
    if (nlps > 0) return lps_influence(xi, delta) * a_j;
    return micro_modulus(i, j, xi, g) * a_j / xi;
  }
  // the breaking test: a bond of reference length xi stretched to length
  // r breaks beyond the stretch s (the vectorised rows and the blocks ask
  // the same of a row's smallest stretch, to send the row to the exact
  // loop, which decides with this)
  static bool breaks(double r, double xi, double s) { return r > xi + s * xi; }
  // the entry's breaking stretch (q: its factor from factors())
  double entry_breaking_stretch(int i, int j, double q) const { return sc[at(i, j)] * q; }
  // the micro-potential w = c s^2 xi / 2 of a bond stretched to length r
  // (J/m^6, J/m^4 in 2d); a softened bond's is its secant's, times its
  // factor softening_factor(s0, s1, kappa)
  double energy(int i, int j, double r, double xi, double g = 1.0) const
  {
    return bond_energy(micro_modulus(i, j, xi, g), bond_stretch(r, xi), xi);
  }

  // the numbers the stable time step depends on, with the 2d thickness's
  // inverse (when they change, the reference estimates are computed again)
  std::vector<double> timestep_constants(double inv_thickness) const;

 private:
  std::size_t at(int i, int j) const
  {
    return static_cast<std::size_t>(i) * static_cast<std::size_t>(nt) + static_cast<std::size_t>(j);
  }
  void calibrate_softening(const std::vector<BondMaterial> &bm);
  void calibrate_lattice();
  void calibrate_state_based(const std::vector<BondMaterial> &bm, InterlayerRule rule);
  BondFactors end_factors(int t, const double *d, bool ply) const;
  int nt = 1;    // ntypes + 1
  Model dim_model = Model::PLANE_STRESS;
  double delta = 0.0;
  std::vector<double> g0_iface, e_iface, st_iface;    // per pair
  std::vector<char> ply_set;                          // per type
  std::vector<BeddingInput> ply_in;
  std::vector<char> forms;
  std::vector<Bedding> plies;
  std::vector<double> c0, sc, s0i, s0j;    // per pair
  std::vector<double> soft_s0, soft_s1;    // per pair
  int nsoft = 0;                           // pairs that soften
  std::vector<double> wk_e, wk_s;          // per type: Weibull shapes
  int nhetero = 0;                         // types with a shape
  long seed = 0;
  std::vector<double> sc_min;              // per type
  LatticeSpec lattice;                     // off: the continuum calibration
  std::vector<LatticeCorrection> lcorr;    // per type with a ply
  LatticeCorrection lcorr_iso;             // every isotropic type's
  std::vector<LpsModuli> lpsk;             // per type: the state-based moduli
  int nlps = 0;                            // bond-forming types with a Poisson ratio
};

}    // namespace PeriShale

#endif

/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(peri/shale,PairPeriShale);
// clang-format on
#else

#ifndef LMP_PAIR_PERI_SHALE_H
#define LMP_PAIR_PERI_SHALE_H

#include "pair.h"
#include "pair_peri_shale_blocks.h"
#include "pair_peri_shale_contact.h"
#include "pair_peri_shale_timestep.h"
#include "peri_shale_bond_model.h"
#include "peri_shale_material.h"
#include "peri_shale_pair_input.h"
#include "peri_shale_physics.h"
#include "peri_shale_record.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {

// Bond-based peridynamics with the conical micro-modulus of Cheng, Wang and
// Luo: per-type rock materials, critical stretch from the fracture energy,
// and inter-layer bonds made of two parallel bonds that break together.
class PairPeriShale : public Pair {
 public:
  // the pair style peri/shale (or peri/shale/omp) of this LAMMPS instance,
  // found with force->pair_match; nullptr if there is none
  static PairPeriShale *lookup(class LAMMPS *lmp);
  // the same, or an error "<who> requires pair style peri/shale"
  static PairPeriShale *find(class LAMMPS *lmp, const std::string &who);
  PairPeriShale(class LAMMPS *);
  ~PairPeriShale() override;
  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void write_restart(FILE *) override;
  void read_restart(FILE *) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;
  void *extract(const char *, int &) override;
  double memory_usage() override;

  // ---- read-only interface for the family fix and the computes ----
  double horizon() const { return cfg.horizon; }
  PeriShale::Model model() const { return cfg.model; }
  // 2D thickness h (1 in 3D): a particle's area (2D) is vfrac / h
  double thickness() const { return thick; }
  double inv_thickness() const { return 1.0 / thick; }
  bool has_material(int itype) const { return type2mat[itype] >= 0; }
  void minimum_image(double *d) const;
  // lattice spacing: from the lattice if one is defined, else from particle volumes
  double grid_spacing() const;
  // the time-step policy (pair_peri_shale_timestep.h): its settings, and
  // at the setup of every run the reference stable time steps (computed
  // once, stored in the bond fix), fix peri/shale/timestep and the check
  const PairPeriShaleTimestep &timestep_policy() const { return dtpolicy; }
  void setup() override;
  // the stable time step of the estimate in use (s; 0 before the families)
  double stable_timestep() const { return dtpolicy.stable(bonds); }
  // what the policy and its estimates read
  PairPeriShaleTimestep::Context timestep_context() const;
  bool contact_enabled() const { return cfg.contact != 0; }
  // contact: the largest contact distance (m) and the radial stiffness
  // k c0 / delta of a closed contact between types i and j (force density
  // per unit partner area and length; 0 with contact off)
  double contact_reach() const { return 1.35 * cfg.contact_dx; }
  // the neighbor cutoff that finds every partner within the horizon,
  // lattice points exactly on it included (a list keeps r < cutoff)
  double family_cutoff() const { return cfg.horizon * (1.0 + 1.0e-6); }
  double sortbin_set = 0.0;    // the sort bin size this pair style set (0: none)
  double contact_stiffness(int itype, int jtype) const
  {
    return cfg.contact ? cfg.contact_scale * bmodel.peak_modulus(itype, jtype) / cfg.horizon : 0.0;
  }
  // a particle farther than this many body sizes from its reference
  // position stops the run (0: never)
  double runaway_factor() const { return cfg.runaway; }
  // an intact bond longer than this is lost: the horizon plus the neighbor
  // skin, the reach within which every rank is sure to see the partner
  double bond_reach() const;
  // minimize lost bonds in this force call (lost: this rank's): an error
  void check_minimize_losses(bigint lost);
  // bond energy density w (J/m^6, J/m^4 in 2D) of a bond of types it-jt;
  // g: the bond's direction factor of an anisotropic ply (exactly 1 otherwise)
  double bond_energy(int itype, int jtype, double r, double r0, double g = 1.0) const;
  // the state-based model: the strain energy density (J/m^3, J/m^2 in 2d)
  // of local particle i from its intact bonds now (jlocal: the current
  // partner indices; 0 without the weighted volumes)
  double state_energy_density(int i, int *const *jlocal) const;
  double critical_stretch(int itype, int jtype) const
  {
    return bmodel.breaking_stretch(itype, jtype);
  }
  double peak_modulus(int itype, int jtype) const { return bmodel.peak_modulus(itype, jtype); }
  // the bond model every loop reads (calibrated at each init)
  const PeriShale::BondModel &bond_model() const { return bmodel; }
  // owned particles the bond blocks computed at the last rebuild (this rank)
  long particles_in_blocks() const { return blocks.particles_in_blocks(); }
  // owned particles times steps the blocks computed since the pair style
  // was defined (this rank)
  bigint particle_steps_in_blocks() const { return blocks.particle_steps(); }
  bigint blocks_kept() const { return blocks.kept(); }
  // Young's modulus of the material of a type (0 for NULL types)
  double youngs_modulus_of(int itype) const
  {
    return has_material(itype) ? materials[type2mat[itype]].youngs_modulus : 0.0;
  }

 protected:
  // pair_style's settings (and the contact spacing fixed at the first run)
  PeriShale::PairSettings cfg;
  double thick;    // the 2d thickness in use (1 in 3d)

  std::vector<PeriShale::Material> materials;
  std::vector<int> type2mat;    // -1 = NULL (no bonds)
  // per type: pair_coeff (or a restart file) gave it a material or NULL;
  // init_style() names a type left out (LAMMPS's own check, on setflag,
  // names none: setflag is 1 throughout)
  std::vector<char> type_given;
  // the bond model: pair_coeff's interfaces and plies, and the constants
  // of every type pair once calibrated (setup_tables, at each init)
  PeriShale::BondModel bmodel;
  // its tables as rows for extract(): c0, sc, s0_i, s0_j
  std::vector<double *> extract_rows[4];
  void extract_views();
  // restart files: one tagged record (layout 4); layouts 1 to 3 read too
  PeriShale::Record settings_record() const;
  PeriShale::Record restart_record() const;
  void apply_settings(const PeriShale::Record &r);
  void apply_materials(const PeriShale::Record &r);
  int reported;
  PairPeriShaleTimestep dtpolicy;
  double dt_crit_cache = 0.0;

  class FixPeriShaleBonds *bonds;

  // the bond and contact loops (pair_peri_shale_kernel.h) with what they
  // read for this force call
  struct PairPeriShaleLoops loops() const;
  // the state-based model (every bonded material with nu): its force call,
  // and its loops with the per-particle coefficients (state_coef: 3 per
  // local and ghost particle, sized for this call)
  void compute_state(int eflag, int vflag);
  struct PairPeriShaleStateLoops state_loops(const struct PairPeriShaleLoops &run);
  std::vector<double> state_coef;
  bool global_tally_only() const { return !eflag_atom && !vflag_atom && !cvflag_atom; }
  // contact candidates (contact yes), updated at each force call
  PairPeriShaleContact contact;

  // bond blocks (pair_peri_shale_blocks.h): the rows of particles on a
  // lattice computed eight at a time from a grid copy of the positions;
  // same bits as the rows (pair_style keyword blocks)
  // (the blocks copy each entry's stiffness when they are built; a
  // softening bond's changes as it softens: the rows compute such bodies)
  bool blocks_active() const
  {
    return cfg.blocks != 0 && !bmodel.any_softening() && !bmodel.state_based();
  }
  PairPeriShaleBlocks blocks;
  // before a step's loops (serial): whether the blocks compute this step
  // (blocks.on() then says so to the loops)
  bool blocks_step(int evflag_now);

  void allocate();
  void read_file(const std::string &file, int narg, char **arg);
  void set_type_material(int ilo, int ihi, const PeriShale::Material &m);
  void coeff_interface(int narg, char **arg);
  void setup_tables();
  void push_bond_settings();
  void coeff_bedding(int narg, char **arg);
  PeriShale::WordReader word_reader();
  bool any_bedding() const;
  void report();
  void check_densities();
  void check_volumes();
  void set_calibration_lattice();
  void check_resolution();
  void stop_if(const char *file, int line, const std::string &why);
};

}    // namespace LAMMPS_NS

#endif
#endif

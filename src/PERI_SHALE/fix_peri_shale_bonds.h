/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(PERI_SHALE_BONDS,FixPeriShaleBonds);
// clang-format on
#else

#ifndef LMP_FIX_PERI_SHALE_BONDS_H
#define LMP_FIX_PERI_SHALE_BONDS_H

#include "fix.h"
#include "lmptype.h"
#include "peri_shale_bond_model.h"
#include "peri_shale_bond_store.h"
#include "peri_shale_break_log.h"
#include "peri_shale_entry_constants.h"
#include "peri_shale_family_record.h"
#include "peri_shale_nofail.h"
#include "peri_shale_partner_links.h"
#include "peri_shale_ply_rows.h"
#include "peri_shale_positions.h"
#include "peri_shale_row_constants.h"
#include "peri_shale_row_records.h"

#include <memory>
#include <string>
#include <vector>

namespace LAMMPS_NS {

// Internal fix that owns the peridynamic bond families of pair peri/shale.
//
// Each particle stores every partner of its reference family (both ends of a
// bond store it): one int that names the partner, and the reference length.
// The int is the partner's local index while the run's lists are valid
// (refreshed whenever LAMMPS re-neighbors) and its atom ID otherwise (before
// atoms move: exchange, sorting, deletion, a rebuild of the ghosts); a broken
// entry holds the negated ID at all times.
// Families are built once, before the first force call of the first run,
// from an occasional full neighbor list; they travel with atoms between
// ranks and are written to and read from restart files.
//
// Reproducibility: a particle's entries are kept in one canonical order, by
// the reference vector to the partner (independent of atom IDs, of the
// order of atoms on a rank and of the domain decomposition), and every sum
// over a family (forces, family and intact volumes, the stable time step)
// runs in that order. Each end of a bond computes it for itself, so the
// trajectory does not depend on how a run is split, restarted, rebalanced
// or distributed. Everything fixed by the reference configuration (no-fail
// zones, the stable time step) is computed once and carried along.
//
// Only pair peri/shale's kernel breaks bonds; everything else reads.
class FixPeriShaleBonds : public Fix {
 public:
  FixPeriShaleBonds(class LAMMPS *, int, char **);
  ~FixPeriShaleBonds() override;
  int setmask() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup_pre_exchange() override;
  void pre_exchange() override;
  void min_pre_exchange() override { pre_exchange(); }
  void setup_post_neighbor() override;
  void post_neighbor() override;
  void min_post_neighbor() override { post_neighbor(); }
  void post_integrate() override;
  void setup_pre_neighbor() override;
  void pre_neighbor() override;
  void post_run() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  int pack_border(int, int *, double *) override;
  int unpack_border(int, int, double *) override;
  void unpack_forward_comm(int, int, double *) override;
  void write_data_header(FILE *, int) override;

  // ---- read-only interface for the pair, computes and tests ----
  bool built() const { return built_flag != 0; }
  int max_partner() const { return maxpartner; }
  const int *npartner_of() const { return npartner; }
  // number of times the lists were refreshed (changes whenever local
  // indices do)
  bigint refresh_count() const { return links.nrefresh; }
  // positions put back after LAMMPS rounded them (all ranks, since the
  // start; see xkeep below)
  bigint restored_positions() const { return nrestored; }
  // the partner's atom ID of entry k of local particle i (negative once the
  // bond is broken; LOST_PARTNER when it can no longer be named)
  tagint partner_tag(int i, int k) const { return links.partner_tag(link_rows(), i, k); }
  // per local and ghost atom, its ID as the partner lists know it (the atom
  // ID during a run)
  const tagint *list_ids() const { return tag0; }
  // each entry's reference length xi and, for the kernel (valid from
  // re-neighboring to re-neighboring), its K = c(xi) A_j / xi, the force
  // density per unit of (r - xi)/r along the bond (the state-based model:
  // w(xi) A_j, the influence times the partner's area or volume); shared
  // pairs or two doubles per entry (peri_shale_entry_constants.h). Broken
  // and lost entries have partner index -1.
  const PeriShale::EntryConstants &constants() const { return *consts; }
  // the same as rows of doubles: only in the per-entry layout (the
  // state-based model always has it; nullptr otherwise)
  double *const *reference_length() const { return consts->full_xi(); }
  double *const *bond_stiffness() const { return consts->full_k(); }
  // with anisotropic plies (else nullptr): per entry the micro-modulus
  // factor g and the breaking stretch, and per row the smallest breaking
  // stretch of its entries (valid from re-neighboring to re-neighboring)
  // (also with Weibull heterogeneity: the factors include the bond's modulus
  // factor, the stretches its strength factor; a softening pair's entry
  // holds the stretch where it starts to soften)
  double *const *bond_factor() const { return (bedding_on || hetero_on) ? plies.g : nullptr; }
  double *const *bond_breaking_stretch() const
  {
    return (bedding_on || hetero_on) ? plies.s : nullptr;
  }
  const double *row_min_stretch() const { return (bedding_on || hetero_on) ? plies.smin : nullptr; }
  // with Weibull heterogeneity (else nullptr): per local particle its
  // modulus and strength factors
  double *const *weibull_factors() const { return wrow; }
  // the surface correction's factors of a local particle along x, y, z (nullptr: none)
  double *const *surface_factors() const { return surface_on ? srow : nullptr; }
  // the state-based model's weighted volume m of each local particle, from
  // its reference family (nullptr: bond-based)
  const double *weighted_volume() const { return state_on ? wvol : nullptr; }
  // with a softening law (else nullptr): per entry its damage, the largest
  // stretch it reached beyond the onset (0: undamaged); the kernel's exact
  // row updates it, the entry's stiffness follows it (bond_stiffness())
  double *const *peak_stretch() const { return kappa; }
  // (in a run; negative: broken, the partner's negated ID)
  int *const *partner_index() const { return link; }
  // for the force loop: the links must be local indices (they are after
  // every set-up and re-neighboring; 'run ... pre no' skips both, so a
  // command that moved atoms before it leaves IDs in the lists)
  void require_local_links() const
  {
    if (built_flag && (!links.local || links.counts_changed())) links.not_local();
  }
  // the same for readers outside the force loop (computes, which LAMMPS may
  // invoke between runs after commands that moved atoms): looked up again
  // when the ghosts were rebuilt since, an error naming `who` when atoms
  // moved with no rebuild (collective)
  int *const *current_partner_index(const char *who);
  const double *family_volume() const { return vfamily; }
  // part of family_volume() that pre-cracks removed (counted as damage)
  const double *precut_volume() const { return vprecut; }
  // volume of the intact partners of local particle i, and their number
  // (kept up to date by the kernel as bonds break: O(1) to read)
  double intact_volume(int i, int *n = nullptr) const
  {
    if (n) *n = nintact[i];
    return vintact[i];
  }
  // number of broken (or lost) entries of local particle i
  const int *nbroken_of() const { return nbroken; }
  // damage of local particle i: all of its reference family, or only the
  // bonds that existed when the families were built (pre-cuts excluded)
  double damage(int i, bool grown_only) const;
  // minimum image of a reference-position difference in the box the
  // families were built in (x0 lives in that box, not the current one)
  void reference_minimum_image(double *d) const;
  // the box length along axis c when the families were built
  double reference_box_length(int c) const { return ref.ref_prd[c]; }
  // total energy dissipated by broken bonds (J; J/m in 2D), all ranks
  double dissipated_energy() const;
  // number of bonds lost because a partner was no longer a ghost
  bigint lost_bonds() const;
  // per-atom no-fail flag (ghosts included while a no-fail zone exists)
  const int *nofail_flags() const { return nofail.flags; }
  // the reference stable time steps (s), stored here and in restart files;
  // the pair style computes them (its time-step policy: when, which
  // estimate, the check) and the constants they were computed with
  struct ReferenceTimesteps {
    double silling = 0.0, directional = 0.0, network = 0.0;    // network: 0 = not computed
    std::vector<double> constants;    // empty after a restart file: those of the file
  };
  ReferenceTimesteps reference_timesteps() const
  {
    return {ref.dt_silling, ref.dt_directional, ref.dt_network, dt_constants};
  }
  void set_reference_timesteps(const ReferenceTimesteps &r)
  {
    ref.dt_silling = r.silling;
    ref.dt_directional = r.directional;
    ref.dt_network = r.network;
    dt_constants = r.constants;
  }
  double silling_askari_timestep() const { return ref.dt_silling; }
  double directional_timestep() const { return ref.dt_directional; }
  // the network limit (s) once computed (timestep_estimate network), else 0
  double network_limit_timestep() const { return ref.dt_network; }
  // the families were built at the setup of this run
  bool built_at_this_setup() const { return fresh_setup != 0; }
  // forward communication of a 3-vector per atom (v: 3 per local and ghost
  // atom; the ghosts' values are filled in), for the pair's Lanczos iteration
  void forward_comm_vector3(std::vector<double> &v);
  // 2d thickness (m) when the families were built (0 before)
  double reference_thickness() const { return ref.thickness; }

  // ---- the log of broken bonds (compute peri/shale/broken/local) ----
  // (peri_shale_break_log.h; log_break() is thread-safe)
  using BrokenBond = PeriShaleBreakLog::Record;
  void set_break_log(bool on) { breaks.on = on; }
  bool break_log() const { return breaks.on; }
  void log_break(const BrokenBond &b) { breaks.add(b); }
  std::vector<BrokenBond> take_break_log() { return breaks.take(); }

  // ---- used by the pair kernel only ----
  void add_dissipated(double e) { dissipated_local += e; }
  void add_lost(bigint n) { lost_local += n; }
  // local particle i broke (or lost) entries: recount its summary, in the
  // canonical order (so the value never depends on when it was counted)
  void recount_row(int i);
  // What the bond service needs from its pair style, pushed by the pair at
  // every init (before this fix's init, which refuses to run without it):
  // the fix reads no pair style.
  struct Settings {
    double horizon = 0.0;        // bond length limit (m)
    double list_cutoff = 0.0;    // neighbor cutoff for the families (m, >= horizon)
    double thickness = 1.0;      // 2d thickness (m; 1 in 3d)
    double runaway = 0.0;        // blow-up limit in sizes of the body (0: off)
    bool contact = false;        // the pair has a contact force (for messages)
    // the lengths and stiffnesses as shared pairs where the model allows
    // (pair keyword constants; else two doubles per entry)
    bool shared_constants = true;
    // the bond model, calibrated: which types form bonds, each entry's
    // stiffness, direction factors and breaking stretch
    PeriShale::BondModel model;
    // the surface correction (peri_shale_surface.h) and the lattice of its
    // bulk reference (also calibrate lattice's)
    bool surface = false;
    PeriShale::LatticeSpec lattice;
  };
  void configure(const Settings &s);

  static constexpr const char *ID = "PERI_SHALE_BONDS";
  // tag of a broken entry whose partner can no longer be named (deleted or
  // renumbered away while out of reach)
  static constexpr tagint LOST_PARTNER = -MAXSMALLINT;
  // the bond fix of pair peri/shale, or an error naming `who` when there is none
  static FixPeriShaleBonds *find(class LAMMPS *lmp, const std::string &who);

 private:
  int built_flag;
  int maxpartner;
  int *npartner;
  int **link;    // >= 0 intact (local index or ID), < 0 broken (-ID)
  // each entry's reference length and stiffness (see constants())
  std::unique_ptr<PeriShale::EntryConstants> consts;
  int bedding_on = 0;             // some type is an anisotropic ply, or the lattice calibration
  PeriShalePlyRows plies{lmp};    // its per-entry constants (peri_shale_ply_rows.h)
  double *vfamily;                // sum of partner volumes of the reference family
  double *vprecut;                // part of vfamily removed by pre-cracks
  tagint *tag0;                   // the particle's own ID as the partner lists know it
  PeriShaleNoFail nofail{lmp};    // 1: its bonds never break (local + ghost)
  // bond-state summary of each local particle, recounted at re-neighboring
  // and whenever one of its bonds breaks
  int *nbroken;                // entries broken or lost
  double **kappa = nullptr;    // softening damage per entry (nullptr: no softening)
  double **wrow = nullptr;     // Weibull factors per local particle (nullptr: homogeneous)
  int hetero_on = 0;           // the model is heterogeneous
  std::vector<double> wall;    // the factors of local and ghost particles, 3 each
  double **srow = nullptr;     // surface factors per local particle (nullptr: no correction)
  int surface_on = 0;          // the surface correction applies
  std::vector<double> sall;    // the surface factors of local and ghost particles, 3 each
  double *wvol = nullptr;      // weighted volumes per local particle (nullptr: bond-based)
  int state_on = 0;            // the state-based model applies
  int *nintact;                // entries intact with the partner present
  double *vintact;             // volume of those partners
  int comm_mode = 0;           // forward communication: 0 no-fail flags, 1 tag0, 2 a 3-vector
  std::vector<double> *commvec = nullptr;    // the 3-vector being communicated
  int fresh_setup = 0;                       // families built at this run's setup
  int restart_layout = 5;    // bond-family format of the restart file read (per-atom layout)
  // which the links are, local indices or IDs (peri_shale_partner_links.h)
  PeriShalePartnerLinks links{lmp};
  PeriShaleLinkRows link_rows() const { return {npartner, link, consts.get(), tag0, nrows}; }
  // positions kept across LAMMPS's rounding of them (peri_shale_positions.h)
  double **xkeep = nullptr;
  PeriShalePositions positions{lmp};
  bigint nrestored = 0;    // positions put back (all ranks), for the tests
  void keep_positions();
  void restore_kept_positions(bool at_setup);
  int nrows = 0;                // atoms with a row (partner list and numbers; local atoms need one)
  int nmax_atoms = 0;           // no-fail slots initialised so far
  bigint nfree_reported = 0;    // particles without bonds, last warned about
  // what the families were built with and from, and the reference stable
  // time steps (Silling-Askari, directional, network: 0 = not computed):
  // the global restart state (peri_shale_family_record.h; its counts and
  // dissipated energy are filled in when it is written)
  PeriShale::FamilyState ref;
  std::vector<double> dt_constants;    // pair constants ref's time steps were computed with
  double dissipated_local, dissipated_restart;
  bigint lost_local, lost_restart;
  class NeighList *list;
  PeriShaleBreakLog breaks;
  Settings cfg;          // from the pair style (configure())
  int configured = 0;    // configure() was called since the last init()
  bool forms_bonds(int itype) const { return cfg.model.forms_bonds(itype); }

  void enable_at_build(bool on, int which, const char *why);
  void surface_factors_from(const std::vector<double> &s, const std::vector<char> &full);
  void build_families();
  void follow_renumbering();
  struct PeriShaleRowsView rows_view() const;
  void restore_reference_lengths();
  void links_to_tags();
  void update_nofail();
  void check_runaway();
  void check_softening_kept();
  void refresh_local_indices();
  void update_bond_constants();
  void report_bond_lists();
  // the layout of the lengths and stiffnesses the settings ask for
  PeriShale::EntryConstants::Layout wanted_layout() const;
  PeriShale::RowInputs row_inputs() const;
  void reallocate_partners(int newmax);
  void ensure_rows(int n);
  // the rows (per-bond storage): a new per-bond or per-particle array is a
  // field declared in the constructor; the members below are views of
  // them, set again whenever the rows change shape (sync_views)
  PeriShale::BondStore store;
  struct {
    int link, r0, kbond, cidx, npartner, vfamily, vprecut, xkeep, nbroken, kappa, wfac, sfac, wvol,
        nintact, vintact;
  } field{};
  void sync_views();
  // the rows as exchange and restart records (peri_shale_row_records.h)
  PeriShaleRowRecords records{store, links};
};

}    // namespace LAMMPS_NS

#endif
#endif

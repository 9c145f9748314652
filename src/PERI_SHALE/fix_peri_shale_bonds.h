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

#include <string>
#include <vector>

namespace LAMMPS_NS {

// Internal fix that owns the peridynamic bond families of pair peri/shale.
//
// Each particle stores every partner of its reference family (both ends of a
// bond store it): the partner's tag (negative once the bond is broken), the
// reference length, and a local index refreshed whenever LAMMPS re-neighbors.
// Families are built once, before the first force call of the first run,
// from an occasional full neighbor list; they travel with atoms between
// ranks and are written to and read from restart files.
//
// Only pair peri/shale's kernel breaks bonds; everything else reads.
class FixPeriShaleBonds : public Fix {
 public:
  FixPeriShaleBonds(class LAMMPS *, int, char **);
  ~FixPeriShaleBonds() override;
  int setmask() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup_post_neighbor() override;
  void post_neighbor() override;
  void min_post_neighbor() override { post_neighbor(); }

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
  void unpack_forward_comm(int, int, double *) override;

  // ---- read-only interface for the pair, computes and tests ----
  bool built() const { return built_flag != 0; }
  int max_partner() const { return maxpartner; }
  const int *npartner_of() const { return npartner; }
  // the first nown[i] entries of particle i are the bonds it computes
  // (valid from re-neighboring to re-neighboring)
  const int *nown_of() const { return nown; }
  // number of times the lists were refreshed (changes whenever local
  // indices, entry order or nown do)
  bigint refresh_count() const { return nrefresh; }
  tagint *const *partner_tags() const { return partner; }
  double *const *reference_length() const { return r0; }
  int *const *partner_index() const { return jlocal; }
  const double *family_volume() const { return vfamily; }
  // part of family_volume() that pre-cracks removed (counted as damage)
  const double *precut_volume() const { return vprecut; }
  // volume of the intact partners of local particle i, and their number
  // (kept up to date by the kernel as bonds break: O(1))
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
  // total energy dissipated by broken bonds (J; J/m in 2D), all ranks
  double dissipated_energy() const;
  // number of bonds lost because a partner was no longer a ghost
  bigint lost_bonds() const;
  // per-atom no-fail flag (ghosts included while a no-fail zone exists)
  const int *nofail_flags() const { return nofail; }
  // stable time step of the current intact bonds (all ranks), s
  double stable_timestep() const;
  // the value computed at the last setup
  double last_stable_timestep() const { return last_dtcrit; }

  // ---- used by load fixes to define no-fail zones, at setup ----
  void mark_nofail(int i);
  void activate_nofail();

  // ---- used by the pair kernel only ----
  void add_dissipated(double e) { dissipated_local += e; }
  void add_lost(bigint n) { lost_local += n; }
  // mark the copy of bond (i -> tag) held by local atom j as broken
  // (vi: volume of particle i)
  void break_reverse_copy(int j, tagint itag, double vi);
  // entry of local particle i to a present partner of volume vj broke
  void count_break(int i, double vj)
  {
#if defined(_OPENMP)
#pragma omp atomic
#endif
    nbroken[i]++;
#if defined(_OPENMP)
#pragma omp atomic
#endif
    nintact[i]--;
#if defined(_OPENMP)
#pragma omp atomic
#endif
    vintact[i] -= vj;
  }
  // entry of local particle i to an absent partner was marked lost
  void count_lost(int i)
  {
#if defined(_OPENMP)
#pragma omp atomic
#endif
    nbroken[i]++;
  }
  // the pair style this fix serves
  void set_pair(class PairPeriShale *p)
  {
    pair = p;
  }

  static constexpr const char *ID = "PERI_SHALE_BONDS";
  // the bond fix of pair peri/shale, or an error naming `who` when there is none
  static FixPeriShaleBonds *find(class LAMMPS *lmp, const std::string &who);

 private:
  int built_flag;
  int maxpartner;
  int *npartner;
  tagint **partner;    // > 0 intact, < 0 broken (|tag| = partner)
  double **r0;         // reference bond length
  int **jlocal;        // local index of partner (closest image), -1 if absent
  double *vfamily;     // sum of partner volumes of the reference family
  double *vprecut;     // part of vfamily removed by pre-cracks
  int *nofail;         // 1: bonds of this particle never break
  int *nown;           // entries computed by this particle (first in its list)
  // bond-state summary of each local particle, recounted at re-neighboring
  // and updated by the kernel when a bond breaks
  int *nbroken;       // entries broken or lost
  int *nintact;       // entries intact with the partner present
  double *vintact;    // volume of those partners
  int nofail_active;
  int nrows = 0;         // atoms with a row (partner list and numbers; local atoms need one)
  int nmax_atoms = 0;    // no-fail slots initialised so far
  bigint nrefresh = 0;
  double last_dtcrit = 0.0;
  double ref_prd[3] = {0.0, 0.0, 0.0};    // periodic lengths of the reference box
  double dissipated_local, dissipated_restart;
  bigint lost_local, lost_restart;
  class NeighList *list;
  class PairPeriShale *pair;

  enum { BOND, CUT_COUNTED, CUT_IGNORED };
  int bond_state(const double *xi, const double *d,
                 const std::vector<class FixPeriShaleCrack *> &cracks) const;
  void check_timestep();
  void build_families();
  void refresh_local_indices();
  void reallocate_partners(int newmax);
  void ensure_rows(int n);
  void resize_numbers(int n);
  void clear_row(int i);
};

}    // namespace LAMMPS_NS

#endif
#endif

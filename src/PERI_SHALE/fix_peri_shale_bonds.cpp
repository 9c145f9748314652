/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "fix_peri_shale_bonds.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "my_page.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "peri_shale_bond_checks.h"
#include "peri_shale_bond_rows.h"
#include "peri_shale_family_builder.h"
#include "peri_shale_family_shaper.h"
#include "peri_shale_geometry.h"
#include "peri_shale_numerics.h"
#include "peri_shale_physics.h"
#include "peri_shale_record.h"
#include "update.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <unordered_map>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

// per-atom restart data, format 5: per particle only the partner tags (two
// to a double when tags are 32-bit), the reference lengths restored from
// the reference positions at the next set-up; format 4 stored each entry's
// tag and length (two doubles), format 3 is format 4 without the network
// limit (formats 3 to 5 had their global state as a list of numbers, now a
// tagged record)
static constexpr int ATOM_FORMAT = 5;

namespace {
// doubles that hold n partner tags in a restart file of format 5
constexpr bool TWO_TAGS_PER_DOUBLE = sizeof(tagint) == 4;
int tag_words(int n)
{
  return TWO_TAGS_PER_DOUBLE ? (n + 1) / 2 : n;
}
}    // namespace

FixPeriShaleBonds::FixPeriShaleBonds(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), built_flag(0), maxpartner(1), npartner(nullptr), link(nullptr),
    r0(nullptr), kbond(nullptr), vfamily(nullptr), vprecut(nullptr), tag0(nullptr), nofail(nullptr),
    nbroken(nullptr), nintact(nullptr), vintact(nullptr), nofail_active(0), dissipated_local(0.0),
    dissipated_restart(0.0), lost_local(0), lost_restart(0), list(nullptr)
{
  if (narg != 3)
    error->all(FLERR, "Fix {} is internal to pair peri/shale and takes no arguments", style);
  comm_forward = 3;
  comm_border = 1;    // (the ID the lists know, so that a rebuilt ghost set is noticed)
  restart_global = 1;
  restart_peratom = 1;
  maxexchange_dynamic = 1;
  maxexchange = 0;
  create_attribute = 1;
  wd_header = 1;

  // the rows: per entry the partner and the reference length (kept when the
  // rows widen), the kernel's stiffness (computed at re-neighboring); per
  // particle the entry count, the family volumes (with the particle and in
  // restart files), the kept position (with the particle) and the bond-state
  // summary (recounted where it is)
  using Store = PeriShale::BondStore;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  field.link = store.add_entry_int("partner", Store::WIDENS);
  field.r0 = store.add_entry_double("reference_length", Store::WIDENS);
  field.kbond = store.add_entry_double("stiffness", 0);
  field.npartner = store.add_row_int("entries", 0, 0);
  field.vfamily = store.add_row_double("family_volume", Store::TRAVELS | Store::RESTART, 0.0);
  field.vprecut = store.add_row_double("precut_volume", Store::TRAVELS | Store::RESTART, 0.0);
  field.xkeep = store.add_row_double("kept_position", Store::TRAVELS, nan, 3);
  field.nbroken = store.add_row_int("broken", 0, 0);
  field.nintact = store.add_row_int("intact", 0, 0);
  field.vintact = store.add_row_double("intact_volume", 0, 0.0);
  sync_views();
  grow_arrays(atom->nmax);
  ensure_rows(atom->nlocal);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  atom->add_callback(Atom::BORDER);
}

/* ---------------------------------------------------------------------- */

FixPeriShaleBonds::~FixPeriShaleBonds()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  atom->delete_callback(id, Atom::BORDER);
  memory->destroy(gbond);
  memory->destroy(sbond);
  memory->destroy(smin_row);
  memory->destroy(nofail);
  memory->destroy(tag0);
}

/* ---------------------------------------------------------------------- */

FixPeriShaleBonds *FixPeriShaleBonds::find(LAMMPS *lmp, const std::string &who)
{
  FixPeriShaleBonds *bonds = nullptr;
  for (auto *f : lmp->modify->get_fix_by_style(ID))
    if (!bonds) bonds = dynamic_cast<FixPeriShaleBonds *>(f);
  if (!bonds || !lmp->force->pair_match("^peri/shale", 0))
    lmp->error->all(FLERR, "{} requires pair style peri/shale", who);
  return bonds;
}

/* ---------------------------------------------------------------------- */

int FixPeriShaleBonds::setmask()
{
  return PRE_EXCHANGE | MIN_PRE_EXCHANGE | POST_NEIGHBOR | MIN_POST_NEIGHBOR | POST_RUN |
      POST_INTEGRATE | PRE_NEIGHBOR;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::init()
{
  // the pair style's init_style() (force->init comes before modify->init)
  // pushed the settings; without them the pair style is not peri/shale
  if (!configured) {
    if (built_flag)
      error->all(FLERR,
                 "The bond families of pair style peri/shale exist, but the pair style is now "
                 "{}; bond states cannot be carried to another pair style (use 'clear' to "
                 "start a new simulation)",
                 force->pair_style ? force->pair_style : "none");
    error->all(FLERR, "Fix {} requires pair style peri/shale", style);
  }
  configured = 0;
  if (built_flag && cfg.horizon != ref_delta)
    error->all(FLERR,
               "Pair style peri/shale: the horizon is now {} m, but the bonds were built with "
               "{} m; the horizon cannot change once bonds exist (redefine pair_style with the "
               "same horizon, or 'clear' and start again)",
               cfg.horizon, ref_delta);
  if (input->command && strcmp(input->command, "rerun") == 0)
    error->all(FLERR,
               "rerun cannot be used with pair style peri/shale: bond states follow the "
               "history of a run, which a dump file does not hold (continue runs from restart "
               "files; dump the damage with compute peri/shale/damage/atom)");
  if (update->whichflag == 2 && comm->me == 0)
    utils::logmesg(lmp, "PERI_SHALE: bonds do not break during minimization\n");
  // the families: every partner within the horizon (a list of its own when
  // the pair style's list is only the contact range)
  if (!built_flag)
    neighbor->add_request(this, NeighConst::REQ_FULL | NeighConst::REQ_OCCASIONAL)
        ->set_cutoff(cfg.list_cutoff);
  maxexchange = exchange_fixed() + tag_words(maxpartner);
  // positions before anything of this run rounds them (fix balance at the
  // set-up), unless the last run's end kept them
  positions.keep_each_step = modify->get_fix_by_style("^balance$").empty() ? 0 : 1;
  if (!positions.kept) keep_positions();
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::configure(const Settings &s)
{
  if (s.model.ntypes() != atom->ntypes || !(s.horizon > 0.0) || s.model.horizon() != s.horizon ||
      !(s.list_cutoff >= s.horizon) || !(s.thickness > 0.0))
    error->all(FLERR,
               "Fix {}: inconsistent settings from the pair style (horizon {}, "
               "thickness {}, {} types for {})",
               style, s.horizon, s.thickness, s.model.ntypes(), atom->ntypes);
  cfg = s;
  bedding_on = s.model.any_ply() ? 1 : 0;
  configured = 1;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::init_list(int, NeighList *ptr)
{
  list = ptr;
}

/* ----------------------------------------------------------------------
   a particle far from its reference position means the run has blown up:
   stop before LAMMPS grows a shrink-wrapped box (and its bins) without end
------------------------------------------------------------------------- */

void FixPeriShaleBonds::setup_pre_exchange()
{
  links_to_tags();
  check_runaway();
}

void FixPeriShaleBonds::pre_exchange()
{
  links_to_tags();
  check_runaway();
}

/* ----------------------------------------------------------------------
   positions across LAMMPS's rounding of them (see xkeep in the header):
   kept where nothing of LAMMPS can have rounded them yet, put back before
   the neighbor lists are built
------------------------------------------------------------------------- */

void FixPeriShaleBonds::keep_positions()
{
  ensure_rows(atom->nlocal);
  positions.keep(xkeep);
}

void FixPeriShaleBonds::restore_kept_positions(bool at_setup)
{
  nrestored += positions.restore(xkeep, at_setup, built_flag != 0);
}

void FixPeriShaleBonds::check_runaway()
{
  if (built_flag) positions.check_runaway(cfg.runaway, MAX(ref_extent, cfg.horizon));
}

void FixPeriShaleBonds::post_integrate()
{
  // (before this step's pre_exchange, where fix balance acts; without a fix
  // balance the kept positions are no longer those of the particles: a run
  // without set-up, 'run ... pre no', must not put them back)
  if (positions.keep_each_step)
    keep_positions();
  else
    positions.kept = 0;
}

void FixPeriShaleBonds::setup_pre_neighbor()
{
  restore_kept_positions(true);
}

void FixPeriShaleBonds::pre_neighbor()
{
  restore_kept_positions(false);
}

/* ----------------------------------------------------------------------
   setup of a run: build the families once (before the first force call,
   so step 0 already has them), follow renumbered atoms, refresh local
   partner indices, check the bonds, the no-fail zones, the time step
------------------------------------------------------------------------- */

void FixPeriShaleBonds::setup_post_neighbor()
{
  const bool fresh = !built_flag;
  if (fresh)
    build_families();
  else
    follow_renumbering();
  refresh_local_indices();
  if (!fresh) {
    PeriShaleBondChecks checks(lmp);
    const PeriShaleRowsView rows = rows_view();
    checks.consistency(rows);
    checks.volumes(rows);
  }
  // (the reference time steps: the pair style's setup(), next)
  fresh_setup = fresh ? 1 : 0;

  // no-fail zones are a property of the reference configuration: each load
  // fix marks its zone once (and keeps it across migration and restarts)
  for (auto *f : modify->get_fix_list())
    if (auto *shaper = dynamic_cast<PeriShaleFamilyShaper *>(f)) shaper->mark_zone(this);
  update_nofail();
  update_bond_constants();
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::post_neighbor()
{
  refresh_local_indices();
  update_nofail();
  update_bond_constants();
}

/* ----------------------------------------------------------------------
   per-entry constants of the kernel from the bond model: the stiffness
   from the types and volumes of both ends (the breaking length is
   computed in the kernel: storing it cost 8 bytes per entry for no
   measurable speed); with anisotropic plies each entry's direction
   factors from its reference vector, its breaking stretch and each row's
   smallest one (for the kernel's vectorised rows). With isotropic factors
   (exactly 1) the stiffness is bitwise the one without plies.
------------------------------------------------------------------------- */

void FixPeriShaleBonds::update_bond_constants()
{
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  const double *vfrac = atom->vfrac;
  double **x0 = atom->x0;
  const double inv_h = 1.0 / cfg.thickness;
  const PeriShale::BondModel &model = cfg.model;
  if (bedding_on && (bed_rows < nrows || bed_width != maxpartner)) {
    memory->destroy(gbond);
    memory->destroy(sbond);
    memory->destroy(smin_row);
    bed_rows = MAX(nrows, 1);
    bed_width = maxpartner;
    memory->create(gbond, bed_rows, bed_width, "peri/shale:gbond");
    memory->create(sbond, bed_rows, bed_width, "peri/shale:sbond");
    memory->create(smin_row, bed_rows, "peri/shale:smin_row");
  }
  for (int i = 0; i < nlocal; i++) {
    const int itype = type[i];
    double smin = HUGE_VAL;
    for (int k = 0; k < npartner[i]; k++) {
      const int j = link[i][k];
      if (j < 0) {
        kbond[i][k] = 0.0;
        if (bedding_on) {
          gbond[i][k] = 0.0;
          sbond[i][k] = HUGE_VAL;
        }
        continue;
      }
      const int jtype = type[j];
      if (!bedding_on) {
        kbond[i][k] = model.entry_stiffness(itype, jtype, r0[i][k], vfrac[j] * inv_h);
        continue;
      }
      double d[3] = {x0[j][0] - x0[i][0], x0[j][1] - x0[i][1], x0[j][2] - x0[i][2]};
      reference_minimum_image(d);
      const PeriShale::BondFactors fac = model.factors(itype, jtype, d);
      kbond[i][k] = model.entry_stiffness(itype, jtype, r0[i][k], vfrac[j] * inv_h, fac.g);
      gbond[i][k] = fac.g;
      sbond[i][k] = model.entry_breaking_stretch(itype, jtype, fac.q);
      smin = MIN(smin, sbond[i][k]);
    }
    if (bedding_on) smin_row[i] = smin;
  }
}

/* ----------------------------------------------------------------------
   no-fail flags of local particles from the zones of the load fixes, and
   of ghosts by communication: bonds with an end on a flagged particle
   never break
------------------------------------------------------------------------- */

void FixPeriShaleBonds::update_nofail()
{
  std::vector<const int *> zones;
  for (auto *f : modify->get_fix_list())
    if (auto *shaper = dynamic_cast<PeriShaleFamilyShaper *>(f))
      if (const int *z = shaper->zone_flags()) zones.push_back(z);
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  int local = 0;
  for (int i = 0; i < nlocal; i++) {
    int flag = 0;
    for (const int *z : zones) flag |= z[i];
    nofail[i] = flag;
    local |= flag;
  }
  MPI_Allreduce(&local, &nofail_active, 1, MPI_INT, MPI_MAX, world);
  if (nofail_active) {
    comm_mode = 0;
    comm->forward_comm(this);
  } else {
    for (int i = nlocal; i < nall; i++) nofail[i] = 0;
  }
}

int FixPeriShaleBonds::pack_forward_comm(int n, int *list, double *buf, int /*pbc_flag*/,
                                         int * /*pbc*/)
{
  if (comm_mode == 2) {
    int m = 0;
    for (int k = 0; k < n; k++)
      for (int d = 0; d < 3; d++) buf[m++] = (*commvec)[3 * list[k] + d];
    return m;
  }
  if (comm_mode == 1) {
    for (int k = 0; k < n; k++) buf[k] = ubuf(tag0[list[k]]).d;
  } else {
    for (int k = 0; k < n; k++) buf[k] = nofail[list[k]];
  }
  return n;
}

void FixPeriShaleBonds::unpack_forward_comm(int n, int first, double *buf)
{
  if (comm_mode == 2) {
    int m = 0;
    for (int k = 0; k < n; k++)
      for (int d = 0; d < 3; d++) (*commvec)[3 * (first + k) + d] = buf[m++];
    return;
  }
  if (comm_mode == 1) {
    links_to_tags();    // (the IDs of local-index links are read from tag0)
    for (int k = 0; k < n; k++) tag0[first + k] = (tagint) ubuf(buf[k]).i;
  } else {
    for (int k = 0; k < n; k++) nofail[first + k] = static_cast<int>(buf[k]);
  }
}

/* ----------------------------------------------------------------------
   border communication (LAMMPS rebuilds the ghosts): the ID the lists know
   travels with each ghost, and the local partner indices are no longer
   those of the ghosts until they are refreshed
------------------------------------------------------------------------- */

int FixPeriShaleBonds::pack_border(int n, int *list, double *buf)
{
  for (int k = 0; k < n; k++) buf[k] = ubuf(tag0[list[k]]).d;
  return n;
}

int FixPeriShaleBonds::unpack_border(int n, int first, double *buf)
{
  links_to_tags();    // (before the ghosts' IDs are overwritten)
  if (first + n > nmax_atoms) grow_arrays(atom->nmax);
  for (int k = 0; k < n; k++) tag0[first + k] = (tagint) ubuf(buf[k]).i;
  ghosts_rebuilt = 1;
  return n;
}

/* ----------------------------------------------------------------------
   the partner indices for a reader outside the force loop (computes): in
   a run they are those of the last re-neighboring. Between runs LAMMPS
   commands may have moved atoms (balance, write_restart, delete_atoms,
   displace_atoms, ...): after a rebuild of the ghosts (which also resets
   LAMMPS's ID map) the indices are looked up again from the partner IDs,
   without changing any bond state (a partner out of reach is only absent
   from this view; the next run's set-up decides); after atoms moved with
   no rebuild of the ghosts there is nothing valid to look up, and the
   reader stops with a message.
------------------------------------------------------------------------- */

int *const *FixPeriShaleBonds::current_partner_index(const char *who)
{
  const int mine = ((atoms_moved || counts_changed()) && !ghosts_rebuilt) ? 1 : 0;
  int any = 0;
  MPI_Allreduce(&mine, &any, 1, MPI_INT, MPI_MAX, world);
  if (any)
    error->all(FLERR,
               "{}: particles were moved, deleted or exchanged between ranks since the last "
               "run (balance, delete_atoms, displace_atoms, ...) and their bond partners are not "
               "known again until the next run's set-up; use 'run 0' first",
               who);
  // the ghosts were rebuilt (and LAMMPS's ID map with them): look the
  // partners up, if every intact one is there (nothing may change a bond's
  // state here: a partner out of reach is for the next set-up to decide)
  int absent = 0, anyabsent = 0;
  if (!links_local) {
    for (int i = 0; i < atom->nlocal && !absent; i++)
      for (int k = 0; k < npartner[i]; k++) {
        const int t = link[i][k];
        if (t > 0 && atom->map(t) < 0) absent = 1;
      }
  }
  MPI_Allreduce(&absent, &anyabsent, 1, MPI_INT, MPI_MAX, world);
  if (anyabsent)
    error->all(FLERR,
               "{}: some bond partners are out of reach of their particles' ranks since the "
               "last run (atoms were moved); use 'run 0' first",
               who);
  if (!links_local) {
    nrefresh++;
    for (int i = 0; i < atom->nlocal; i++)
      for (int k = 0; k < npartner[i]; k++)
        if (link[i][k] > 0) link[i][k] = domain->closest_image(i, atom->map(link[i][k]));
    links_local = 1;
    // (every intact partner is there: rows received since have their lengths)
    if (lengths_pending) restore_reference_lengths();
  }
  nlocal_refreshed = atom->nlocal;
  nghost_refreshed = atom->nghost;
  atoms_moved = 0;
  ghosts_rebuilt = 0;
  return link;
}

/* ----------------------------------------------------------------------
   forward communication of a 3-vector per atom for the pair style (the
   Lanczos iteration of its network time step)
------------------------------------------------------------------------- */

void FixPeriShaleBonds::forward_comm_vector3(std::vector<double> &v)
{
  if (v.size() < 3 * static_cast<size_t>(atom->nlocal + atom->nghost))
    error->all(FLERR, "Fix {}: vector too short for forward communication", style);
  commvec = &v;
  comm_mode = 2;
  comm->forward_comm(this, 3);
  comm_mode = 0;
  commvec = nullptr;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::reference_minimum_image(double *d) const
{
  PeriShale::periodic_minimum_image(d, ref_prd, domain->periodicity);
}

/* ----------------------------------------------------------------------
   the families, from the reference positions: every partner within the
   horizon whose bond no pre-crack cuts, in the canonical order (by the
   reference vector to the partner); the builder collects the candidates,
   the rows are filled here
------------------------------------------------------------------------- */

void FixPeriShaleBonds::build_families()
{
  using Builder = PeriShaleFamilyBuilder;
  for (int k = 0; k < 3; k++) ref_prd[k] = domain->prd[k];
  Builder builder(lmp);
  Builder::Inputs in;
  in.model = &cfg.model;
  in.horizon = cfg.horizon;
  in.list_cutoff = cfg.list_cutoff;
  in.ref_prd = ref_prd;
  const int globalmax = builder.collect(list, in);

  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  const int *type = atom->type;
  const double *vfrac = atom->vfrac;
  reallocate_partners(MAX(globalmax, 1));
  ensure_rows(nlocal);
  links_local = 0;

  Builder::Totals totals;
  int nmin_local = INT_MAX;
  for (int i = 0; i < nlocal; i++) {
    npartner[i] = 0;
    vfamily[i] = 0.0;
    vprecut[i] = 0.0;
    tag0[i] = tag[i];
    for (std::size_t m = builder.first(i); m < builder.first(i) + builder.count(i); m++) {
      const Builder::Kept &cd = builder.kept(m);
      const double v = vfrac[cd.j];
      if (cd.state == Builder::BOND) {
        const int k = npartner[i]++;
        link[i][k] = static_cast<int>(tag[cd.j]);
        r0[i][k] = cd.r;
        vfamily[i] += v;
      } else {
        totals.cut++;
        if (cd.state == Builder::CUT_COUNTED) {
          vfamily[i] += v;
          vprecut[i] += v;
        }
      }
    }
    if (!forms_bonds(type[i])) continue;
    totals.entries += npartner[i];
    totals.particles++;
    nmin_local = MIN(nmin_local, npartner[i]);
  }
  builder.release();
  totals.min_entries = nmin_local;

  built_flag = 1;
  ref_delta = cfg.horizon;
  ref_thick = cfg.thickness;
  maxexchange = exchange_fixed() + tag_words(maxpartner);
  // the size of the reference body, for the blow-up check
  ref_extent = builder.reference_extent();
  totals.bytes = memory_usage();
  builder.report(totals, maxpartner, sizeof(int) + 2 * sizeof(double));
}

/* ----------------------------------------------------------------------
   atom IDs changed since the partner lists were written (delete_atoms
   with compress yes, reset_atoms id, ...): translate every partner ID, by
   the old and new IDs of the local and ghost particles. A partner that is
   gone (deleted) or out of reach becomes a lost, broken entry.
------------------------------------------------------------------------- */

void FixPeriShaleBonds::follow_renumbering()
{
  links_to_tags();
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;
  int changed = 0, any = 0;
  for (int i = 0; i < nlocal; i++)
    if (tag0[i] != 0 && tag0[i] != tag[i]) changed = 1;
  MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_MAX, world);

  // particles created since the families were built (create_atoms, or
  // read_data add) have none: say so, naming one (an impactor may be meant
  // to be free; a filled-in hole is not bonded to the body)
  bigint nnew = 0, allnew = 0;
  tagint first_new = MAXTAGINT, first_all = MAXTAGINT;
  for (int i = 0; i < nlocal; i++)
    if (tag0[i] == 0) {
      nnew++;
      first_new = MIN(first_new, tag[i]);
    }
  MPI_Allreduce(&nnew, &allnew, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&first_new, &first_all, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  if (allnew > 0 && comm->me == 0)
    error->warning(FLERR,
                   "Pair peri/shale: {} particles (e.g. ID {}) were created after the bond "
                   "families were built and have no bonds: they move as free particles (with "
                   "contact, if on). Bonds form only at the first run; to bond new particles "
                   "to the body, create them before it",
                   allnew, first_all);
  if (!any) {
    for (int i = 0; i < nlocal; i++) tag0[i] = tag[i];
    return;
  }

  comm_mode = 1;
  comm->forward_comm(this);
  comm_mode = 0;
  const int nall = nlocal + atom->nghost;
  std::unordered_map<tagint, tagint> renamed;
  renamed.reserve(2 * nall);
  for (int i = 0; i < nall; i++)
    if (tag0[i] != 0) renamed[tag0[i]] = tag[i];

  bigint nrenamed = 0, nlost_intact = 0, nlost_broken = 0;
  for (int i = 0; i < nlocal; i++) {
    if (tag0[i] != 0 && tag0[i] != tag[i]) nrenamed++;
    for (int k = 0; k < npartner[i]; k++) {
      const tagint t = link[i][k];
      if (t == LOST_PARTNER) continue;
      const auto it = renamed.find(t > 0 ? t : -t);
      if (it != renamed.end()) {
        check_id_range(it->second);
        link[i][k] = static_cast<int>((t > 0) ? it->second : -it->second);
      } else {
        link[i][k] = static_cast<int>(LOST_PARTNER);
        if (t > 0) {
          nlost_intact++;
          lost_local++;
        } else {
          nlost_broken++;
        }
      }
    }
  }
  for (int i = 0; i < nlocal; i++) tag0[i] = tag[i];

  bigint counts[3] = {nrenamed, nlost_intact, nlost_broken}, all[3];
  MPI_Allreduce(counts, all, 3, MPI_LMP_BIGINT, MPI_SUM, world);
  if (comm->me == 0)
    utils::logmesg(lmp,
                   "PERI_SHALE: atom IDs changed since the bonds were built ({} particles "
                   "renumbered, e.g. by delete_atoms compress yes or reset_atoms id); the bond "
                   "families follow the new IDs ({} intact bond ends to particles that no longer "
                   "exist counted as lost)\n",
                   all[0], all[1]);
}

/* ----------------------------------------------------------------------
   every intact bond's reference length must still be the distance of its
   two particles' reference positions: anything else means the partner
   lists and the atoms no longer belong together
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   the particle volumes are part of the bonds (family volumes, damage, the
   stiffness): a particle whose partners are all within reach must find
   their volumes summing to its family volume of the build (less what
   pre-cracks removed). `set ... volume` after the first run would
   otherwise give damage from two different volumes (an intact particle of
   a body whose volumes were doubled: damage -1, clamped to 0; a damaged
   one less damaged).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   the sum of a per-rank count of bad cases over all ranks; when it is not
   zero, the example of the first rank with one is sent to every rank (for
   an error message that all ranks give)
------------------------------------------------------------------------- */

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::refresh_local_indices()
{
  // local index of every intact partner (its closest image), then each
  // particle's summary; the entries keep their canonical order
  // An intact partner that is no longer within reach of this rank (not
  // even as a ghost) makes the bond lost: counted, and broken from now on.
  links_to_tags();
  nrefresh++;
  atoms_moved = 0;
  ghosts_rebuilt = 0;
  ensure_rows(atom->nlocal);
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) {
    const int n = npartner[i];
    int *l = link[i];
    for (int k = 0; k < n; k++) {
      const int t = l[k];
      if (t < 0) continue;
      int j = atom->map(t);
      if (j >= 0) j = domain->closest_image(i, j);
      if (j < 0) {
        l[k] = -t;
        lost_local++;
      } else {
        l[k] = j;
      }
    }
  }
  links_local = 1;
  nlocal_refreshed = nlocal;
  nghost_refreshed = atom->nghost;
  // the ghosts' IDs as the lists know them (here the atom IDs: the families
  // follow renumbering before this), for links_to_tags()
  const tagint *tag = atom->tag;
  for (int g = nlocal; g < nlocal + atom->nghost; g++) tag0[g] = tag[g];
  for (int i = 0; i < nlocal; i++) recount_row(i);
  if (lengths_pending) restore_reference_lengths();
}

/* ----------------------------------------------------------------------
   links to partner IDs, before local indices or the ghosts' IDs change
   (every writer of tag0 and every move of local atoms calls it first, so
   tag0[j] is the ID of a link's partner j whenever the links are local)
------------------------------------------------------------------------- */

void FixPeriShaleBonds::links_to_tags()
{
  if (!links_local) return;
  links_local = 0;
  const int n = MIN(nrows, atom->nlocal);
  for (int i = 0; i < n; i++) {
    int *l = link[i];
    for (int k = 0; k < npartner[i]; k++)
      if (l[k] >= 0) l[k] = static_cast<int>(tag0[l[k]]);
  }
}

bool FixPeriShaleBonds::counts_changed() const
{
  return atom->nlocal != nlocal_refreshed || atom->nghost != nghost_refreshed;
}

void FixPeriShaleBonds::links_not_local() const
{
  error->one(FLERR,
             "Pair style peri/shale: particles were moved, deleted or exchanged between ranks "
             "before a 'run ... pre no' (which skips the set-up that finds the bond partners "
             "again); use 'pre yes' after such commands");
}

// partner IDs are kept in an int (with the broken ends' negated)
void FixPeriShaleBonds::check_id_range(tagint t) const
{
  if (t >= static_cast<tagint>(MAXSMALLINT) || t < 0)
    error->one(FLERR,
               "Pair style peri/shale: atom ID {} is too large; the bond lists store partner "
               "IDs up to {} (renumber with reset_atoms id)",
               t, MAXSMALLINT - 1);
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::recount_row(int i)
{
  const double *vfrac = atom->vfrac;
  const int *l = link[i];
  int nb = 0, ni = 0;
  double vi = 0.0;
  // (links are local indices here: intact entries are >= 0)
  for (int k = 0; k < npartner[i]; k++) {
    if (l[k] < 0) {
      nb++;
    } else {
      ni++;
      vi += vfrac[l[k]];
    }
  }
  nbroken[i] = nb;
  nintact[i] = ni;
  vintact[i] = vi;
}

/* ---------------------------------------------------------------------- */

double FixPeriShaleBonds::damage(int i, bool grown_only) const
{
  const double vref = grown_only ? vfamily[i] - vprecut[i] : vfamily[i];
  return PeriShale::damage(intact_volume(i), vref);
}

/* ----------------------------------------------------------------------
   after a run: say so when particles have lost every bond
------------------------------------------------------------------------- */

void FixPeriShaleBonds::post_run()
{
  keep_positions();
  if (!built_flag) return;
  bigint nfree = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (npartner[i] > 0 && nbroken[i] == npartner[i]) nfree++;
  MPI_Allreduce(&nfree, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all > nfree_reported && comm->me == 0)
    error->warning(FLERR,
                   "Pair peri/shale: {} of {} particles have lost every bond: the body has "
                   "fragmented (free particles move on unbonded{})",
                   all, atom->natoms, cfg.contact ? ", with contact" : "");
  nfree_reported = MAX(nfree_reported, all);
}

/* ----------------------------------------------------------------------
   write_data writes no bond states: say so, in the log and in the file
------------------------------------------------------------------------- */

void FixPeriShaleBonds::write_data_header(FILE *fp, int)
{
  if (!built_flag) return;
  fputs("# PERI_SHALE: this file holds no bond states (broken bonds, pre-cracks); "
        "restart files keep them\n",
        fp);
  error->warning(FLERR,
                 "write_data: the bond states of pair peri/shale (broken bonds, pre-cracks) "
                 "are not written to data files; a body read back from it is intact, with its "
                 "current positions as the reference. Use write_restart to keep them");
}

/* ---------------------------------------------------------------------- */

double FixPeriShaleBonds::dissipated_energy() const
{
  double e = 0.0;
  MPI_Allreduce(&dissipated_local, &e, 1, MPI_DOUBLE, MPI_SUM, world);
  return e + dissipated_restart;
}

/* ---------------------------------------------------------------------- */

bigint FixPeriShaleBonds::lost_bonds() const
{
  bigint n = 0;
  MPI_Allreduce(&lost_local, &n, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  return n + lost_restart;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::reallocate_partners(int newmax)
{
  // rows for the local atoms (and a little room for arrivals), keeping
  // their existing entries
  const int nlocal = atom->nlocal;
  const int nkeep = MIN(nrows, nlocal);
  const int nmax = MIN(nlocal + nlocal / 64 + 16, atom->nmax);
  const int ncopy = MIN(newmax, maxpartner);
  for (int i = 0; i < nkeep; i++) npartner[i] = MIN(npartner[i], ncopy);
  store.rewidth(newmax, nmax, nkeep);
  sync_views();
  maxpartner = newmax;
  nrows = nmax;
}

// the rows as the checks read them
PeriShaleRowsView FixPeriShaleBonds::rows_view() const
{
  PeriShaleRowsView v;
  v.npartner = npartner;
  v.link = link;
  v.r0 = r0;
  v.vfamily = vfamily;
  v.vprecut = vprecut;
  v.nbroken = nbroken;
  v.tag0 = tag0;
  v.model = &cfg.model;
  v.ref_prd = ref_prd;
  v.lost_partner = LOST_PARTNER;
  return v;
}

// the row pointers of the store's fields (after every change of its shape)
void FixPeriShaleBonds::sync_views()
{
  link = store.entry_int(field.link);
  r0 = store.entry_double(field.r0);
  kbond = store.entry_double(field.kbond);
  npartner = store.row_int(field.npartner);
  vfamily = store.row_double(field.vfamily);
  vprecut = store.row_double(field.vprecut);
  xkeep = store.row_double_rows(field.xkeep);
  nbroken = store.row_int(field.nbroken);
  nintact = store.row_int(field.nintact);
  vintact = store.row_double(field.vintact);
}

// doubles of an exchange record besides the partner tags: the entry count,
// the fields that travel, the ID the lists know
int FixPeriShaleBonds::exchange_fixed() const
{
  return 2 + store.row_record_size(PeriShale::BondStore::TRAVELS);
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::grow_arrays(int nmax)
{
  // the no-fail flag and the ID the lists know are needed for ghosts too;
  // everything else lives in rows for local atoms, see ensure_rows()
  memory->grow(nofail, nmax, "peri/shale:nofail");
  memory->grow(tag0, nmax, "peri/shale:tag0");
  for (int i = nmax_atoms; i < nmax; i++) {
    nofail[i] = 0;
    tag0[i] = 0;
  }
  nmax_atoms = MAX(nmax_atoms, nmax);
}

/* ----------------------------------------------------------------------
   rows (partner lists and per-particle numbers) for at least the first n
   atoms. LAMMPS's per-atom capacity (atom->nmax) also counts ghosts and
   grows in large chunks, and a row is maxpartner entries long, so rows are
   grown here, on demand, for local atoms only (never beyond atom->nmax).
   New rows start empty.
------------------------------------------------------------------------- */

void FixPeriShaleBonds::ensure_rows(int n)
{
  if (n <= nrows) return;
  int want = MAX(n, nrows + nrows / 8 + 64);
  want = MIN(want, atom->nmax);
  want = MAX(want, n);
  store.resize_rows(want);
  sync_views();
  nrows = want;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::copy_arrays(int i, int j, int /*delflag*/)
{
  mark_atoms_moved();
  ensure_rows(j + 1);
  store.copy_row(i, j, npartner[i]);
  tag0[j] = tag0[i];
  nofail[j] = nofail[i];
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::set_arrays(int i)
{
  // a new local atom: an empty row and no identity in any list yet
  mark_atoms_moved();
  ensure_rows(i + 1);
  store.clear_row(i);
  nofail[i] = 0;
  tag0[i] = 0;
}

/* ---------------------------------------------------------------------- */

int FixPeriShaleBonds::pack_exchange(int i, double *buf)
{
  // (as in restart files: the partner IDs only; the receiving rank computes
  // the reference lengths again at its next re-neighboring, bit for bit)
  links_to_tags();
  int m = 0;
  buf[m++] = npartner[i];
  m += store.pack_row_fields(i, PeriShale::BondStore::TRAVELS, buf + m);
  buf[m++] = ubuf(tag0[i]).d;
  m += pack_tags(i, buf + m);
  return m;
}

/* ---------------------------------------------------------------------- */

int FixPeriShaleBonds::unpack_exchange(int nlocal, double *buf)
{
  mark_atoms_moved();
  ensure_rows(nlocal + 1);
  int m = 0;
  store.clear_row(nlocal);
  npartner[nlocal] = static_cast<int>(buf[m++]);
  m += store.unpack_row_fields(nlocal, PeriShale::BondStore::TRAVELS, buf + m);
  tag0[nlocal] = (tagint) ubuf(buf[m++]).i;
  nofail[nlocal] = 0;    // (set again after re-neighboring)
  m += unpack_tags(nlocal, npartner[nlocal], buf + m);
  return m;
}

/* ----------------------------------------------------------------------
   the partner IDs of row i into buf (two 32-bit IDs to a double: a broken
   entry's negative ID makes a NaN pattern, which is only ever copied, never
   computed with); returns the doubles written. Unpacking marks the row's
   reference lengths as to be restored (NaN) at the next refresh.
------------------------------------------------------------------------- */

int FixPeriShaleBonds::pack_tags(int i, double *buf) const
{
  const int n = npartner[i];
  int m = 0;
  if (TWO_TAGS_PER_DOUBLE) {
    for (int k = 0; k < n; k += 2) {
      const uint64_t lo = static_cast<uint32_t>(partner_tag(i, k));
      const uint64_t hi = (k + 1 < n) ? static_cast<uint32_t>(partner_tag(i, k + 1)) : 0U;
      buf[m++] = ubuf(static_cast<int64_t>(lo | (hi << 32))).d;
    }
  } else {
    for (int k = 0; k < n; k++) buf[m++] = ubuf(partner_tag(i, k)).d;
  }
  return m;
}

int FixPeriShaleBonds::unpack_tags(int i, int n, const double *buf)
{
  int *t = link[i];
  int m = 0;
  if (TWO_TAGS_PER_DOUBLE) {
    for (int k = 0; k < n; k += 2) {
      const auto bits = static_cast<uint64_t>(ubuf(buf[m++]).i);
      t[k] = static_cast<int32_t>(bits & 0xffffffffU);
      if (k + 1 < n) t[k + 1] = static_cast<int32_t>(bits >> 32);
    }
  } else {
    for (int k = 0; k < n; k++) t[k] = static_cast<int>(ubuf(buf[m++]).i);
  }
  for (int k = 0; k < n; k++) r0[i][k] = std::numeric_limits<double>::quiet_NaN();
  if (n > 0) lengths_pending = 1;
  return m;
}

/* ----------------------------------------------------------------------
   global state (one tagged record, peri_shale_record.h): built flag, row
   width, dissipated energy, lost bonds, reference box, stable time steps,
   body size, horizon and thickness of the build, and the layout of the
   per-atom data (format 5: the entry count, the row fields named, the ID,
   the partner tags). Files of formats 3 to 5 (a list of numbers) read too.
------------------------------------------------------------------------- */

void FixPeriShaleBonds::write_restart(FILE *fp)
{
  const double dissipated = dissipated_energy();
  const bigint lost = lost_bonds();
  if (comm->me != 0) return;
  PeriShale::Record r;
  r.put("built", built_flag);
  r.put("row_width", maxpartner);
  r.put("dissipated", dissipated);
  r.put("lost", static_cast<double>(lost));
  r.put("reference_box", {ref_prd[0], ref_prd[1], ref_prd[2]});
  r.put("timestep_silling", ref_dtcrit);
  r.put("timestep_directional", ref_dtcrit_dir);
  r.put("timestep_network", ref_dtcrit_net);
  r.put("body_size", ref_extent);
  r.put("horizon", ref_delta);
  r.put("thickness", ref_thick);
  r.put("atom_format", ATOM_FORMAT);
  std::string names;
  for (const auto &n : store.row_record_names(PeriShale::BondStore::RESTART))
    names += (names.empty() ? "" : " ") + n;
  r.put_text("atom_fields", names);
  const std::vector<char> bytes = r.bytes();
  int size = static_cast<int>(bytes.size());
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(bytes.data(), 1, bytes.size(), fp);
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::restart(char *buf)
{
  PeriShale::Record r;
  if (PeriShale::Record::starts_record(buf, 8)) {
    try {
      r = PeriShale::Record::parse(buf);
    } catch (std::exception &e) {
      error->all(FLERR, "Fix {}: corrupt restart data: {}", style, e.what());
    }
    std::string names;
    for (const auto &n : store.row_record_names(PeriShale::BondStore::RESTART))
      names += (names.empty() ? "" : " ") + n;
    const int format = static_cast<int>(r.value("atom_format", 0.0));
    if (format != ATOM_FORMAT || r.text("atom_fields") != names)
      error->all(FLERR,
                 "Fix {}: the restart file's per-atom bond data (format {}: {}) is not what this "
                 "PERI_SHALE reads (format {}: {})",
                 style, format, r.text("atom_fields"), ATOM_FORMAT, names);
  } else {
    // formats 3 to 5: a list of numbers
    auto *list = (double *) buf;
    const int version = static_cast<int>(list[0]);
    if (version != 5 && version != 4 && version != 3)
      error->all(FLERR,
                 "Fix {}: the restart file has bond-family format {}, this PERI_SHALE reads "
                 "formats 3 to 5 and tagged records (restart files of earlier versions cannot be "
                 "continued; start again from the input deck)",
                 style, version);
    r.put("built", list[1]);
    r.put("row_width", list[2]);
    r.put("dissipated", list[3]);
    r.put("lost", static_cast<double>(ubuf(list[4]).i));
    r.put("reference_box", {list[5], list[6], list[7]});
    r.put("timestep_silling", list[8]);
    r.put("body_size", list[9]);
    r.put("horizon", list[10]);
    r.put("thickness", list[11]);
    r.put("timestep_directional", list[12]);
    r.put("timestep_network", (version >= 4) ? list[13] : 0.0);
    r.put("atom_format", version);
  }
  built_flag = static_cast<int>(r.value("built", 0.0));
  const int newmax = static_cast<int>(r.value("row_width", 0.0));
  if (newmax < 1)
    error->all(FLERR, "Fix {}: restart file has invalid partner count {}", style, newmax);
  // the energy dissipated before the restart is counted once, on rank 0
  dissipated_restart = (comm->me == 0) ? r.value("dissipated", 0.0) : 0.0;
  lost_restart = (comm->me == 0) ? static_cast<bigint>(r.value("lost", 0.0)) : 0;
  const auto &box = r.values("reference_box");
  for (int k = 0; k < 3; k++) ref_prd[k] = (box.size() == 3) ? box[k] : 0.0;
  ref_dtcrit = r.value("timestep_silling", 0.0);
  ref_dtcrit_dir = r.value("timestep_directional", 0.0);
  ref_dtcrit_net = r.value("timestep_network", 0.0);
  ref_extent = r.value("body_size", 0.0);
  ref_delta = r.value("horizon", 0.0);
  ref_thick = r.value("thickness", 0.0);
  restart_layout = static_cast<int>(r.value("atom_format", 0.0));
  lengths_pending = (restart_layout >= 5) ? 1 : 0;
  dt_constants.clear();
  dissipated_local = 0.0;
  lost_local = 0;
  reallocate_partners(newmax);
  maxexchange = exchange_fixed() + tag_words(maxpartner);
}

/* ---------------------------------------------------------------------- */

int FixPeriShaleBonds::pack_restart(int i, double *buf)
{
  const int n = npartner[i];
  int m = 0;
  buf[m++] = size_restart(i);
  buf[m++] = n;
  m += store.pack_row_fields(i, PeriShale::BondStore::RESTART, buf + m);
  buf[m++] = ubuf(tag0[i]).d;
  m += pack_tags(i, buf + m);
  return m;
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::unpack_restart(int nlocal, int nth)
{
  ensure_rows(nlocal + 1);
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  m++;
  const int n = static_cast<int>(extra[nlocal][m++]);
  if (n > maxpartner || n < 0)
    error->one(FLERR, "Fix {}: restart atom has {} partners, more than the {} declared", style, n,
               maxpartner);
  // (what the record holds: the entry count, the restart fields of format
  // 5, which formats 3 and 4 had too, the ID, the entries)
  store.clear_row(nlocal);
  npartner[nlocal] = n;
  m += store.unpack_row_fields(nlocal, PeriShale::BondStore::RESTART, &extra[nlocal][m]);
  tag0[nlocal] = (tagint) ubuf(extra[nlocal][m++]).i;
  links_to_tags();
  if (restart_layout < 5) {
    int *t = link[nlocal];
    for (int k = 0; k < n; k++) {
      t[k] = static_cast<int>(ubuf(extra[nlocal][m++]).i);
      r0[nlocal][k] = extra[nlocal][m++];
    }
  } else {
    // (the lengths: restored from the reference positions at the next set-up)
    unpack_tags(nlocal, n, &extra[nlocal][m]);
  }
}

/* ---------------------------------------------------------------------- */

int FixPeriShaleBonds::size_restart(int nlocal)
{
  return 3 + store.row_record_size(PeriShale::BondStore::RESTART) + tag_words(npartner[nlocal]);
}

/* ---------------------------------------------------------------------- */

int FixPeriShaleBonds::maxsize_restart()
{
  return 3 + store.row_record_size(PeriShale::BondStore::RESTART) + tag_words(maxpartner);
}

/* ----------------------------------------------------------------------
   after rows were read from a restart file of format 5 or received from
   another rank (both carry the partner IDs only), at the refresh that
   follows: their entries' reference lengths from the two reference
   positions, with the arithmetic the families were built with (the same
   bits). An intact entry whose partner is out of reach was just counted
   lost; broken entries need no length (nothing reads it).
------------------------------------------------------------------------- */

void FixPeriShaleBonds::restore_reference_lengths()
{
  lengths_pending = 0;
  double **x0 = atom->x0;
  for (int i = 0; i < atom->nlocal; i++) {
    // (a row read or received has every length NaN, its first one too)
    if (npartner[i] == 0 || !std::isnan(r0[i][0])) continue;
    for (int k = 0; k < npartner[i]; k++) {
      if (!std::isnan(r0[i][k])) continue;
      const int j = link[i][k];
      if (j < 0) continue;
      double d[3] = {x0[j][0] - x0[i][0], x0[j][1] - x0[i][1], x0[j][2] - x0[i][2]};
      reference_minimum_image(d);
      r0[i][k] = PeriShale::bond_vector_length(d);
    }
  }
}

/* ---------------------------------------------------------------------- */

double FixPeriShaleBonds::memory_usage()
{
  const double rows = nrows;
  double bytes = atom->nmax * (sizeof(int) + sizeof(tagint));         // no-fail flags, list IDs
  bytes += rows * (3 * sizeof(int) + 3 * sizeof(double));             // per-particle numbers
  bytes += rows * 3 * sizeof(double);                                 // kept positions
  bytes += rows * maxpartner * (sizeof(int) + 2 * sizeof(double));    // entries
  bytes += static_cast<double>(bed_rows) * (bed_width * 2.0 + 1.0) * sizeof(double);    // plies
  return bytes;
}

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
#include "peri_shale_family_record.h"
#include "peri_shale_family_shaper.h"
#include "peri_shale_geometry.h"
#include "peri_shale_numerics.h"
#include "peri_shale_partner_links.h"
#include "peri_shale_physics.h"
#include "peri_shale_row_constants.h"
#include "peri_shale_row_records.h"
#include "peri_shale_surface.h"
#include "update.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <limits>
#include <unordered_map>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ---------------------------------------------------------------------- */

FixPeriShaleBonds::FixPeriShaleBonds(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), built_flag(0), maxpartner(1), npartner(nullptr), link(nullptr),
    vfamily(nullptr), vprecut(nullptr), tag0(nullptr), nbroken(nullptr), nintact(nullptr),
    vintact(nullptr), dissipated_local(0.0), dissipated_restart(0.0), lost_local(0),
    lost_restart(0), list(nullptr)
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
  // (the length and the stiffness of each entry: two doubles, or an index
  // of a shared pair, peri_shale_entry_constants.h; the shared layout until
  // the settings say otherwise)
  field.r0 = store.add_entry_double("reference_length", Store::WIDENS | Store::OPTIONAL);
  field.kbond = store.add_entry_double("stiffness", Store::OPTIONAL);
  field.cidx = store.add_entry_int("constants", Store::WIDENS | Store::OPTIONAL);
  consts = std::make_unique<PeriShale::EntryConstants>(store, field.r0, field.kbond, field.cidx);
  consts->reset(PeriShale::EntryConstants::SHARED);
  field.npartner = store.add_row_int("entries", 0, 0);
  field.vfamily = store.add_row_double("family_volume", Store::TRAVELS | Store::RESTART, 0.0);
  field.vprecut = store.add_row_double("precut_volume", Store::TRAVELS | Store::RESTART, 0.0);
  field.xkeep = store.add_row_double("kept_position", Store::TRAVELS, nan, 3);
  field.nbroken = store.add_row_int("broken", 0, 0);
  // the softening law's damage of each entry, the largest stretch it
  // reached beyond its onset (0: undamaged); storage only with the law
  field.kappa = store.add_entry_double(
      "peak_stretch", Store::TRAVELS | Store::RESTART | Store::WIDENS | Store::OPTIONAL);
  // Weibull heterogeneity: the particle's modulus and strength factors,
  // drawn when the bonds are built; storage only with heterogeneity
  field.wfac = store.add_row_double("weibull_factors",
                                    Store::TRAVELS | Store::RESTART | Store::OPTIONAL, 1.0, 2);
  // the surface correction: the particle's factors along the axes, from its
  // family when the bonds are built; storage only with the correction
  field.sfac = store.add_row_double("surface_factors",
                                    Store::TRAVELS | Store::RESTART | Store::OPTIONAL, 1.0, 3);
  // the state-based model: the particle's weighted volume m (fixed by the
  // reference family when the bonds are built); storage only with it
  field.wvol = store.add_row_double("weighted_volume",
                                    Store::TRAVELS | Store::RESTART | Store::OPTIONAL, 0.0);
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
  if (built_flag && cfg.horizon != ref.horizon)
    error->all(FLERR,
               "Pair style peri/shale: the horizon is now {} m, but the bonds were built with "
               "{} m; the horizon cannot change once bonds exist (redefine pair_style with the "
               "same horizon, or 'clear' and start again)",
               cfg.horizon, ref.horizon);
  check_softening_kept();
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
  maxexchange = records.size(PeriShale::BondStore::TRAVELS, maxpartner);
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
  surface_on = s.surface ? 1 : 0;
  bedding_on = (s.model.entry_factors() || s.surface) ? 1 : 0;
  // (the surface factors come from the families when they are built: bonds
  // built without them have none)
  enable_at_build(surface_on != 0, field.sfac,
                  "Pair style peri/shale surface energy: the bonds were built without the "
                  "surface correction; give it on the pair_style line before the first run (or "
                  "'clear' and start again)");
  if (s.model.any_softening() && !store.enabled(field.kappa)) {
    store.enable(field.kappa);
    sync_views();
  }
  // (the Weibull factors are drawn when the bonds are built: bonds built
  // without them are homogeneous for good)
  hetero_on = s.model.heterogeneous() ? 1 : 0;
  enable_at_build(hetero_on != 0, field.wfac,
                  "Pair style peri/shale: a material has a Weibull shape now, but the bonds were "
                  "built without heterogeneity; give the shapes and the seed before the first run "
                  "(or 'clear' and start again)");
  // (the weighted volumes come from the reference families: bonds built
  // bond-based have none)
  state_on = s.model.state_based() ? 1 : 0;
  enable_at_build(state_on != 0, field.wvol,
                  "Pair style peri/shale: a material has a Poisson ratio (nu) now, but the bonds "
                  "were built bond-based, without the state-based model's weighted volumes; give "
                  "nu before the first run (or 'clear' and start again)");
  // (the layout of the lengths and stiffnesses: shared pairs unless the
  // model or the keyword needs them per entry; the rows keep their numbers)
  if (consts->layout() != wanted_layout())
    consts->arrange(wanted_layout(), MIN(atom->nlocal, nrows), npartner);
  configured = 1;
}

PeriShale::EntryConstants::Layout FixPeriShaleBonds::wanted_layout() const
{
  // (the softening law changes an entry's stiffness in the kernel, bond by
  // bond; the state-based rows read the per-entry rows)
  const bool per_entry = !cfg.shared_constants || cfg.model.any_softening() ||
      cfg.model.state_based();
  return per_entry ? PeriShale::EntryConstants::FULL : PeriShale::EntryConstants::SHARED;
}

/* ----------------------------------------------------------------------
   an optional per-particle field that the family build fills: its storage
   when `on`, an error (why) when the bonds were built without it
------------------------------------------------------------------------- */

void FixPeriShaleBonds::enable_at_build(bool on, int which, const char *why)
{
  if (!on || store.enabled(which)) return;
  if (built_flag) error->all(FLERR, why);
  store.enable(which);
  sync_views();
}

/* ----------------------------------------------------------------------
   bonds softened by an earlier run (or a restart file's) keep their damage:
   a model without softening now would drop it silently
------------------------------------------------------------------------- */

void FixPeriShaleBonds::check_softening_kept()
{
  if (wrow && !cfg.model.heterogeneous() && built_flag)
    error->all(FLERR,
               "Pair style peri/shale: the bonds were built with Weibull heterogeneity, but no "
               "material has a Weibull shape now; the particles' factors cannot be dropped (give "
               "the shapes and the seed again, or 'clear' and start again)");
  if (!kappa || cfg.model.any_softening() || !built_flag) return;
  bigint mine = 0, all = 0;
  for (int i = 0; i < atom->nlocal; i++)
    for (int k = 0; k < npartner[i]; k++)
      if (link[i][k] >= 0 && kappa[i][k] > 0.0) mine++;
  MPI_Allreduce(&mine, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all > 0)
    error->all(FLERR,
               "Pair style peri/shale: {} bond ends carry softening damage from an earlier run "
               "or the restart file, but no material or interface has a strength now; the "
               "damage cannot be dropped (give the strengths again, or 'clear' and start "
               "again)",
               all);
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
  if (built_flag) positions.check_runaway(cfg.runaway, MAX(ref.body_size, cfg.horizon));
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
  if (fresh) report_bond_lists();
}

/* ----------------------------------------------------------------------
   the bond lists' memory, after the first stiffnesses (a rank whose pairs
   are too many to share turns per entry there: Weibull heterogeneity)
------------------------------------------------------------------------- */

void FixPeriShaleBonds::report_bond_lists()
{
  double mine[3] = {memory_usage(), 0.0,
                    consts->layout() == PeriShale::EntryConstants::SHARED ? 1.0 : 0.0};
  for (int i = 0; i < atom->nlocal; i++) mine[1] += npartner[i];
  double all[3];
  MPI_Allreduce(mine, all, 3, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me != 0 || !(all[1] > 0.0)) return;
  const int nshared = static_cast<int>(all[2]);
  utils::logmesg(lmp,
                 "PERI_SHALE bond lists: {:.3g} MB on all ranks, {:.1f} bytes per entry (lengths "
                 "and stiffnesses {}; each row holds the longest family)\n",
                 all[0] / 1048576.0, all[0] / all[1],
                 nshared == comm->nprocs ? std::string("shared")
                     : nshared == 0
                     ? std::string("per entry")
                     : fmt::format("shared on {} of {} ranks", nshared, comm->nprocs));
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::post_neighbor()
{
  refresh_local_indices();
  update_nofail();
  update_bond_constants();
}

/* ----------------------------------------------------------------------
   per-entry constants of the kernel from the bond model (the breaking
   length is computed in the kernel: storing it cost 8 bytes per entry for
   no measurable speed); the plies' per-entry arrays only with plies
------------------------------------------------------------------------- */

PeriShale::RowInputs FixPeriShaleBonds::row_inputs() const
{
  PeriShale::RowInputs in;
  in.nrows = atom->nlocal;
  in.npartner = npartner;
  in.link = link;
  in.type = atom->type;
  in.vfrac = atom->vfrac;
  in.x0 = atom->x0;
  in.inv_thickness = 1.0 / cfg.thickness;
  in.ref_prd = ref.ref_prd;
  in.periodicity = domain->periodicity;
  in.nthreads = comm->nthreads;
  return in;
}

void FixPeriShaleBonds::update_bond_constants()
{
  const bool entries = bedding_on || hetero_on;
  if (entries) plies.ensure(nrows, maxpartner);
  // the Weibull factors of local particles and, by communication, of ghosts
  const double *w = nullptr;
  if (hetero_on && wrow) {
    const int nall = atom->nlocal + atom->nghost;
    wall.assign(3 * static_cast<std::size_t>(nall), 1.0);
    for (int i = 0; i < atom->nlocal; i++) {
      wall[3 * i] = wrow[i][0];
      wall[3 * i + 1] = wrow[i][1];
    }
    forward_comm_vector3(wall);
    w = wall.data();
  }
  // the surface factors likewise
  const double *sf = nullptr;
  if (surface_on && srow) {
    const int nall = atom->nlocal + atom->nghost;
    sall.assign(3 * static_cast<std::size_t>(nall), 1.0);
    for (int i = 0; i < atom->nlocal; i++)
      for (int k = 0; k < 3; k++) sall[3 * i + k] = srow[i][k];
    forward_comm_vector3(sall);
    sf = sall.data();
  }
  PeriShale::row_constants(cfg.model, row_inputs(), *consts, entries ? plies.g : nullptr, plies.s,
                           plies.smin, kappa, w, sf);
}

/* ----------------------------------------------------------------------
   no-fail flags of local particles from the zones of the load fixes, and
   of ghosts by communication: bonds with an end on a flagged particle
   never break
------------------------------------------------------------------------- */

void FixPeriShaleBonds::update_nofail()
{
  if (nofail.collect()) {
    comm_mode = 0;
    comm->forward_comm(this);
  } else {
    nofail.clear_ghosts();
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
    for (int k = 0; k < n; k++) buf[k] = nofail.flags[list[k]];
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
    for (int k = 0; k < n; k++) nofail.flags[first + k] = static_cast<int>(buf[k]);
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
  links.ghosts_rebuilt = 1;
  return n;
}

/* ----------------------------------------------------------------------
   the partner links (peri_shale_partner_links.h): refreshed to local
   indices at re-neighboring, then each particle's summary; rows read or
   received since get their reference lengths
------------------------------------------------------------------------- */

void FixPeriShaleBonds::refresh_local_indices()
{
  ensure_rows(atom->nlocal);
  lost_local += links.refresh(link_rows());
  for (int i = 0; i < atom->nlocal; i++) recount_row(i);
  if (links.lengths_pending) restore_reference_lengths();
}

void FixPeriShaleBonds::follow_renumbering()
{
  lost_local += links.follow_renumbering(link_rows(), LOST_PARTNER, [this]() {
    comm_mode = 1;
    comm->forward_comm(this);
    comm_mode = 0;
  });
}

int *const *FixPeriShaleBonds::current_partner_index(const char *who)
{
  const bool was_local = links.local != 0;
  links.for_reader(link_rows(), who);
  // (every intact partner is there: rows received since have their lengths)
  if (!was_local && links.lengths_pending) restore_reference_lengths();
  return link;
}

void FixPeriShaleBonds::links_to_tags()
{
  links.to_tags(link_rows());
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
  PeriShale::periodic_minimum_image(d, ref.ref_prd, domain->periodicity);
}

/* ----------------------------------------------------------------------
   the surface correction's factors of the local particles (pure:
   peri_shale_surface.h) from their geometric moments (3 each) and whether
   their families are full, and their range in the log (collective)
------------------------------------------------------------------------- */

void FixPeriShaleBonds::surface_factors_from(const std::vector<double> &s,
                                             const std::vector<char> &full)
{
  const int dim = domain->dimension, nlocal = atom->nlocal;
  double bulk[3];
  PeriShale::bulk_surface_moments(dim, cfg.horizon, cfg.lattice, bulk);
  bigint partial = 0;
  double range[2] = {HUGE_VAL, -HUGE_VAL};
  for (int i = 0; i < nlocal; i++) {
    PeriShale::surface_factors(dim, &s[3 * i], bulk, full[i] != 0, srow[i]);
    if (full[i]) continue;
    partial++;
    for (int k = 0; k < dim; k++) {
      range[0] = MIN(range[0], srow[i][k]);
      range[1] = MAX(range[1], srow[i][k]);
    }
  }
  bigint allpartial = 0;
  double lo = 0.0, hi = 0.0;
  MPI_Allreduce(&partial, &allpartial, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  MPI_Allreduce(&range[0], &lo, 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&range[1], &hi, 1, MPI_DOUBLE, MPI_MAX, world);
  if (comm->me == 0 && allpartial > 0)
    utils::logmesg(lmp,
                   "PERI_SHALE surface correction (energy method): {} particles with a partial "
                   "family, their factors along the axes from {:.4f} to {:.4f}\n",
                   allpartial, lo, hi);
}

/* ----------------------------------------------------------------------
   the families, from the reference positions: every partner within the
   horizon whose bond no pre-crack cuts, in the canonical order (by the
   reference vector to the partner); the builder counts the candidates, the
   rows are allocated to the longest family, the builder fills them
------------------------------------------------------------------------- */

void FixPeriShaleBonds::build_families()
{
  using Builder = PeriShaleFamilyBuilder;
  for (int k = 0; k < 3; k++) ref.ref_prd[k] = domain->prd[k];
  Builder builder(lmp);
  Builder::Inputs in;
  in.model = &cfg.model;
  in.horizon = cfg.horizon;
  in.list_cutoff = cfg.list_cutoff;
  in.ref_prd = ref.ref_prd;
  in.contact = cfg.contact;
  const int globalmax = builder.collect(list, in);
  // the lattice calibration and the surface correction are for the bulk
  // family of one lattice
  const int nfull = static_cast<int>(
      PeriShale::lattice_family(domain->dimension, cfg.lattice.dx, cfg.horizon).size());
  if ((cfg.model.lattice_calibrated() || cfg.surface) && globalmax != nfull)
    error->all(FLERR,
               "Pair style peri/shale {}: the fullest bond family has {} partners, but a bulk "
               "particle of the {} lattice of spacing {:.6g} m has {} within the horizon {:.6g} "
               "m: the particles are not on that lattice, or none is farther than the horizon "
               "from every free surface; use {}",
               cfg.model.lattice_calibrated() ? "calibrate lattice" : "surface energy", globalmax,
               domain->dimension == 2 ? "square" : "simple cubic", cfg.lattice.dx, nfull,
               cfg.horizon,
               cfg.model.lattice_calibrated() ? "calibrate continuum" : "surface none");

  reallocate_partners(MAX(globalmax, 1));
  ensure_rows(atom->nlocal);
  links.local = 0;
  consts->reset(wanted_layout());
  Builder::Rows rows{npartner, link, consts.get(), vfamily, vprecut, tag0};
  // (the surface correction's moments come from the same candidates)
  std::vector<double> smom;
  std::vector<char> sfull;
  if (srow) {
    smom.assign(3 * static_cast<std::size_t>(atom->nlocal) + 3, 0.0);
    sfull.assign(atom->nlocal + 1, 0);
    rows.surface = smom.data();
    rows.full = sfull.data();
    rows.nfull = nfull;
    rows.dim = domain->dimension;
    rows.inv_thickness = 1.0 / cfg.thickness;
  }
  if (state_on && wvol) {
    rows.weighted = wvol;
    rows.inv_thickness = 1.0 / cfg.thickness;
  }
  Builder::Totals totals = builder.fill(rows);
  // (no bond has softened yet)
  if (kappa)
    for (int i = 0; i < atom->nlocal; i++)
      for (int k = 0; k < npartner[i]; k++) kappa[i][k] = 0.0;
  // each particle's Weibull factors, from the seed and its reference
  // position (kept from now on: the same after restarts and renumbering)
  if (wrow)
    for (int i = 0; i < atom->nlocal; i++)
      cfg.model.particle_factors(atom->type[i], atom->x0[i], wrow[i]);
  // the surface correction's factors, from the geometric family
  if (srow) surface_factors_from(smom, sfull);

  built_flag = 1;
  ref.horizon = cfg.horizon;
  ref.thickness = cfg.thickness;
  maxexchange = records.size(PeriShale::BondStore::TRAVELS, maxpartner);
  // the size of the reference body, for the blow-up check
  ref.body_size = builder.reference_extent();
  builder.report(totals, maxpartner);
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
  const bigint all = PeriShaleBondChecks(lmp).fragments(rows_view(), nfree_reported, cfg.contact);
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
  v.constants = consts.get();
  v.vfamily = vfamily;
  v.vprecut = vprecut;
  v.nbroken = nbroken;
  v.tag0 = tag0;
  v.model = &cfg.model;
  v.ref_prd = ref.ref_prd;
  v.lost_partner = LOST_PARTNER;
  return v;
}

// the row pointers of the store's fields (after every change of its shape)
void FixPeriShaleBonds::sync_views()
{
  link = store.entry_int(field.link);
  if (consts) consts->sync();
  npartner = store.row_int(field.npartner);
  vfamily = store.row_double(field.vfamily);
  vprecut = store.row_double(field.vprecut);
  xkeep = store.row_double_rows(field.xkeep);
  nbroken = store.row_int(field.nbroken);
  kappa = store.entry_double(field.kappa);
  wrow = store.row_double_rows(field.wfac);
  srow = store.row_double_rows(field.sfac);
  wvol = store.row_double(field.wvol);
  nintact = store.row_int(field.nintact);
  vintact = store.row_double(field.vintact);
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::grow_arrays(int nmax)
{
  // the no-fail flag and the ID the lists know are needed for ghosts too;
  // everything else lives in rows for local atoms, see ensure_rows()
  nofail.grow(nmax);
  memory->grow(tag0, nmax, "peri/shale:tag0");
  for (int i = nmax_atoms; i < nmax; i++) { tag0[i] = 0; }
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
  links.atoms_move(link_rows());
  ensure_rows(j + 1);
  store.copy_row(i, j, npartner[i]);
  tag0[j] = tag0[i];
  nofail.flags[j] = nofail.flags[i];
}

/* ---------------------------------------------------------------------- */

void FixPeriShaleBonds::set_arrays(int i)
{
  // a new local atom: an empty row and no identity in any list yet
  links.atoms_move(link_rows());
  ensure_rows(i + 1);
  store.clear_row(i);
  nofail.flags[i] = 0;
  tag0[i] = 0;
}

/* ----------------------------------------------------------------------
   the rows as records (peri_shale_row_records.h): a row that moves to
   another rank, a row in a restart file
------------------------------------------------------------------------- */

int FixPeriShaleBonds::pack_exchange(int i, double *buf)
{
  // (the receiving rank computes the reference lengths again at its next
  // re-neighboring, bit for bit)
  links_to_tags();
  return records.pack(link_rows(), i, PeriShale::BondStore::TRAVELS, buf);
}

int FixPeriShaleBonds::unpack_exchange(int nlocal, double *buf)
{
  links.atoms_move(link_rows());
  ensure_rows(nlocal + 1);
  nofail.flags[nlocal] = 0;    // (set again after re-neighboring)
  return records.unpack(link_rows(), nlocal, PeriShale::BondStore::TRAVELS, buf);
}

int FixPeriShaleBonds::pack_restart(int i, double *buf)
{
  buf[0] = size_restart(i);
  return 1 + records.pack(link_rows(), i, PeriShale::BondStore::RESTART, buf + 1);
}

void FixPeriShaleBonds::unpack_restart(int nlocal, int nth)
{
  ensure_rows(nlocal + 1);
  const double *buf = atom->extra[nlocal];
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(buf[m]);
  const int n = PeriShaleRowRecords::entries(buf + m + 1);
  if (n > maxpartner || n < 0)
    error->one(FLERR, "Fix {}: restart atom has {} partners, more than the {} declared", style, n,
               maxpartner);
  links_to_tags();
  records.unpack(link_rows(), nlocal, PeriShale::BondStore::RESTART, buf + m + 1, restart_layout);
}

int FixPeriShaleBonds::size_restart(int i)
{
  return 1 + records.size(PeriShale::BondStore::RESTART, npartner[i]);
}

int FixPeriShaleBonds::maxsize_restart()
{
  return 1 + records.size(PeriShale::BondStore::RESTART, maxpartner);
}

/* ----------------------------------------------------------------------
   global state (one tagged record, peri_shale_family_record.h): built
   flag, row width, dissipated energy, lost bonds, reference box, stable
   time steps, body size, horizon and thickness of the build, and the
   format and fields of the per-atom data. Files of formats 3 to 5 (a list
   of numbers) read too.
------------------------------------------------------------------------- */

void FixPeriShaleBonds::write_restart(FILE *fp)
{
  PeriShale::FamilyState st = ref;
  st.dissipated = dissipated_energy();
  st.lost = lost_bonds();
  if (comm->me != 0) return;
  st.built = built_flag;
  st.row_width = maxpartner;
  st.atom_format = PeriShaleRowRecords::ATOM_FORMAT;
  st.atom_fields = records.field_names(PeriShale::BondStore::RESTART);
  const std::string bytes = PeriShale::family_record(st);
  int size = static_cast<int>(bytes.size());
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(bytes.data(), 1, bytes.size(), fp);
}

void FixPeriShaleBonds::restart(char *buf)
{
  PeriShale::FamilyState st;
  try {
    st = PeriShale::family_state(buf);
  } catch (std::exception &e) {
    error->all(FLERR,
               "Fix {}: this PERI_SHALE cannot continue the restart file's bond families ({}; "
               "it reads formats 3 to 5 and tagged records; start again from the input deck)",
               style, e.what());
  }
  // (a file of a heterogeneous body: its particles' factors come with it)
  if (st.atom_fields.find("weibull_factors") != std::string::npos && !store.enabled(field.wfac)) {
    store.enable(field.wfac);
    sync_views();
  }
  // (a file of a run with the surface correction: its factors come with it)
  if (st.atom_fields.find("surface_factors") != std::string::npos && !store.enabled(field.sfac)) {
    store.enable(field.sfac);
    sync_views();
  }
  // (a file of a state-based run: its weighted volumes come with it)
  if (st.atom_fields.find("weighted_volume") != std::string::npos && !store.enabled(field.wvol)) {
    store.enable(field.wvol);
    sync_views();
  }
  // (a file of a softening run: its damage comes with it)
  if (st.atom_fields.find("peak_stretch[entry]") != std::string::npos &&
      !store.enabled(field.kappa)) {
    store.enable(field.kappa);
    sync_views();
  }
  const std::string problem = PeriShale::family_state_problem(
      st, PeriShaleRowRecords::ATOM_FORMAT, records.field_names(PeriShale::BondStore::RESTART));
  if (!problem.empty()) error->all(FLERR, "Fix {}: the restart file's {}", style, problem);
  built_flag = st.built;
  // the energy dissipated before the restart is counted once, on rank 0
  dissipated_restart = (comm->me == 0) ? st.dissipated : 0.0;
  lost_restart = (comm->me == 0) ? static_cast<bigint>(st.lost) : 0;
  ref = st;
  restart_layout = st.atom_format;
  links.lengths_pending = (restart_layout >= 5) ? 1 : 0;
  dt_constants.clear();
  dissipated_local = 0.0;
  lost_local = 0;
  reallocate_partners(st.row_width);
  maxexchange = records.size(PeriShale::BondStore::TRAVELS, maxpartner);
}

/* ----------------------------------------------------------------------
   after rows were read from a restart file of format 5 or received from
   another rank (both carry the partner IDs only), at the refresh that
   follows (an intact entry whose partner is out of reach was just counted
   lost; broken entries need no length: nothing reads it)
------------------------------------------------------------------------- */

void FixPeriShaleBonds::restore_reference_lengths()
{
  links.lengths_pending = 0;
  PeriShale::restore_reference_lengths(row_inputs(), *consts);
}

/* ---------------------------------------------------------------------- */

double FixPeriShaleBonds::memory_usage()
{
  const double rows = nrows;
  double bytes = atom->nmax * (sizeof(int) + sizeof(tagint));    // no-fail flags, list IDs
  bytes += rows * (3 * sizeof(int) + 3 * sizeof(double));        // per-particle numbers
  bytes += rows * 3 * sizeof(double);                            // kept positions
  bytes += rows * maxpartner * sizeof(int);                      // partners
  bytes += rows * maxpartner *
      (consts->layout() == PeriShale::EntryConstants::SHARED ? sizeof(int) : 2 * sizeof(double));
  bytes += consts->memory_usage();    // the shared pairs
  bytes += plies.memory_usage();
  bytes += breaks.memory_usage();
  return bytes;
}

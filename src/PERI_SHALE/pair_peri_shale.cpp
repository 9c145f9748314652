/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   pair_style peri/shale: conical micro-modulus bond-based peridynamics of
   Cheng, Wang and Luo, "Dynamic Fracture Analysis for Shale Material by
   Peridynamic Modelling". Physics constants come from peri_shale_physics,
   the words of its commands, its checks, its log and its restart record
   are pure (peri_shale_pair_*.h); this file is the LAMMPS glue.
------------------------------------------------------------------------- */

#include "pair_peri_shale.h"

#include "pair_peri_shale_files.h"
#include "pair_peri_shale_kernel.h"
#include "pair_peri_shale_state_kernel.h"
#include "peri_shale_bond_rows.h"
#include "peri_shale_geometry.h"
#include "peri_shale_pair_checks.h"
#include "peri_shale_pair_input.h"
#include "peri_shale_pair_record.h"
#include "peri_shale_pair_report.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "lattice.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

using namespace LAMMPS_NS;
using PeriShale::Material;

/* ---------------------------------------------------------------------- */

PairPeriShale::PairPeriShale(LAMMPS *lmp) :
    Pair(lmp), thick(1.0), reported(0), dtpolicy(lmp), bonds(nullptr), contact(lmp), blocks(lmp)
{
  single_enable = 0;
  restartinfo = 1;
  one_coeff = 0;
  manybody_flag = 0;
  no_virial_fdotr_compute = 1;
  centroidstressflag = CENTROID_SAME;
}

/* ---------------------------------------------------------------------- */

PairPeriShale::~PairPeriShale()
{
  if (copymode) return;
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

/* ----------------------------------------------------------------------
   forces of all bonds and (if enabled) contact; the loops themselves are
   the templates of pair_peri_shale_kernel.h, shared with peri/shale/omp
------------------------------------------------------------------------- */

PairPeriShale *PairPeriShale::lookup(LAMMPS *lmp)
{
  // (as a sub-style of pair_style hybrid the style refuses to run, see
  // init_style, so the top-level pair is the one)
  Pair *p = lmp->force->pair_match("^peri/shale", 0);
  return (p && p == lmp->force->pair) ? dynamic_cast<PairPeriShale *>(p) : nullptr;
}

PairPeriShale *PairPeriShale::find(LAMMPS *lmp, const std::string &who)
{
  PairPeriShale *p = lookup(lmp);
  if (!p) lmp->error->all(FLERR, "{} requires pair style peri/shale", who);
  return p;
}

/* ---------------------------------------------------------------------- */

void PairPeriShale::compute(int eflag, int vflag)
{
  if (bmodel.state_based()) {
    compute_state(eflag, vflag);
    return;
  }
  bonds->require_local_links();
  ev_init(eflag, vflag);
  double dissipated = 0.0;
  bigint lost = 0;
  auto tally = [this](int i, double evdwl, double fpair, double delx, double dely, double delz) {
    ev_tally_full(i, evdwl, 0.0, fpair, delx, dely, delz);
  };
  if (cfg.contact) contact.update(list, bonds, bmodel, cfg.contact_dx);
  const int inum = cfg.contact ? list->inum : 0;
  blocks_step(evflag);
  const PairPeriShaleLoops run = loops();
  if (evflag && global_tally_only()) {
    PairPeriShaleGlobalTally sums;
    run.run<1>(0, atom->nlocal, 0, inum, atom->f, sums, dissipated, lost);
    if (eflag_global) eng_vdwl += sums.e;
    if (vflag_global)
      for (int k = 0; k < 6; k++) virial[k] += sums.v[k];
  } else if (evflag) {
    run.run<1>(0, atom->nlocal, 0, inum, atom->f, tally, dissipated, lost);
  } else {
    run.run<0>(0, atom->nlocal, 0, inum, atom->f, tally, dissipated, lost);
  }
  bonds->add_dissipated(dissipated);
  if (lost) bonds->add_lost(lost);
  if (update->whichflag == 2) check_minimize_losses(lost);
}

/* ----------------------------------------------------------------------
   the state-based model (pair_peri_shale_state_kernel.h): the states of
   the local particles, their coefficients to the ghosts, the forces
------------------------------------------------------------------------- */

void PairPeriShale::compute_state(int eflag, int vflag)
{
  bonds->require_local_links();
  ev_init(eflag, vflag);
  double dissipated = 0.0;
  bigint lost = 0;
  if (cfg.contact) contact.update(list, bonds, bmodel, cfg.contact_dx);
  const int inum = cfg.contact ? list->inum : 0;
  const int nlocal = atom->nlocal;
  const PairPeriShaleLoops run = loops();
  const PairPeriShaleStateLoops state = state_loops(run);
  if (domain->dimension == 2)
    state.states<1>(0, nlocal, dissipated, lost);
  else
    state.states<0>(0, nlocal, dissipated, lost);
  bonds->forward_comm_vector3(state_coef);
  auto forces = [&](auto &tally) {
    if (domain->dimension == 2)
      state.forces<1, 1>(0, nlocal, atom->f, tally);
    else
      state.forces<1, 0>(0, nlocal, atom->f, tally);
    if (inum) run.contact_loop<1>(0, inum, atom->f, tally);
  };
  auto tally = [this](int i, double evdwl, double fpair, double delx, double dely, double delz) {
    ev_tally_full(i, evdwl, 0.0, fpair, delx, dely, delz);
  };
  if (evflag && global_tally_only()) {
    PairPeriShaleGlobalTally sums;
    forces(sums);
    if (eflag_global) eng_vdwl += sums.e;
    if (vflag_global)
      for (int k = 0; k < 6; k++) virial[k] += sums.v[k];
  } else if (evflag) {
    forces(tally);
  } else {
    if (domain->dimension == 2)
      state.forces<0, 1>(0, nlocal, atom->f, tally);
    else
      state.forces<0, 0>(0, nlocal, atom->f, tally);
    if (inum) run.contact_loop<0>(0, inum, atom->f, tally);
  }
  bonds->add_dissipated(dissipated);
  if (lost) bonds->add_lost(lost);
  if (update->whichflag == 2) check_minimize_losses(lost);
}

PairPeriShaleStateLoops PairPeriShale::state_loops(const PairPeriShaleLoops &run)
{
  const double *wvol = bonds->weighted_volume();
  if (!wvol)
    error->all(FLERR,
               "Pair style peri/shale: the state-based model (nu) has no weighted volumes; the "
               "bonds were built bond-based");
  state_coef.assign(3 * static_cast<std::size_t>(atom->nlocal + atom->nghost), 0.0);
  return PairPeriShaleStateLoops{run, wvol, state_coef.data()};
}

double PairPeriShale::state_energy_density(int i, int *const *jlocal) const
{
  const double *wvol = bonds->weighted_volume();
  if (!wvol || !(wvol[i] > 0.0)) return 0.0;
  const int n = bonds->npartner_of()[i];
  const PeriShale::StateRow row{
      n, jlocal[i], bonds->reference_length()[i], bonds->bond_stiffness()[i], atom->x[0], i};
  std::vector<double> len(n + PeriShale::BOND_LANES), scratch(PeriShale::state_row_scratch(n));
  double pqr[3];
  PeriShale::state_row_lengths(row, domain->dimension, len.data());
  PeriShale::state_row_sums(row, len.data(), scratch.data(), pqr);
  return PeriShale::lps_energy_density_of_sums(bmodel.lps_moduli_of(atom->type[i]), wvol[i], pqr[0],
                                               pqr[1], pqr[2]);
}

/* ----------------------------------------------------------------------
   a line search of minimize moved particles so far that intact bonds were
   stretched beyond the reach every decomposition sees (they are lost, as
   in a run): the minimizer's step is too long for the bonds; stop
   (collective: every rank evaluates the same trial)
------------------------------------------------------------------------- */

void PairPeriShale::check_minimize_losses(bigint lost)
{
  bigint all = 0;
  MPI_Allreduce(&lost, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all == 0) return;
  const double dx = grid_spacing();
  error->all(FLERR,
             "Pair style peri/shale: a line search of minimize stretched {} intact bond ends "
             "beyond the horizon plus the neighbor skin ({:.4g} m), where they are lost; its "
             "step is too long for the bonds: limit it with min_modify dmax (e.g. {:.3g} m, a "
             "tenth of the particle spacing; LAMMPS's default is 0.1 distance units, 0.1 m in "
             "si)",
             all, bond_reach(), 0.1 * dx);
}

/* ----------------------------------------------------------------------
   what the loops read for this force call
------------------------------------------------------------------------- */

PairPeriShaleLoops PairPeriShale::loops() const
{
  PairPeriShaleLoops l;
  l.x = atom->x[0];
  l.xrows = atom->x;
  l.type = atom->type;
  l.vfrac = atom->vfrac;
  l.bonds = bonds;
  l.blocks = const_cast<PairPeriShaleBlocks *>(&blocks);
  l.model = &bmodel;
  if (cfg.contact) {
    l.contact = &contact;
    l.ilist = list->ilist;
  }
  l.contact_scale = cfg.contact_scale;
  l.contact_dx = cfg.contact_dx;
  l.inv_h = inv_thickness();
  l.reach = bond_reach();
  l.freeze = (update->whichflag == 2);
  l.tally_rows = cfg.tally_rows != 0;
  l.eflag = eflag_either != 0;
  // (steps that tally: whether the rows' energy term needs its division)
  if (eflag_either || vflag_either) {
    const int nall = atom->nlocal + atom->nghost;
    const double *vf = atom->vfrac;
    bool same = nall > 0;
    for (int i = 1; i < nall && same; i++) same = vf[i] == vf[0];
    l.uniform_volume = same;
  }
  l.dimension = domain->dimension;
  l.log_breaks = bonds->break_log();
  l.time = update->atime + static_cast<double>(update->ntimestep - update->atimestep) * update->dt;
  l.mask = atom->mask;
  return l;
}

/* ----------------------------------------------------------------------
   pair_style peri/shale delta keyword value ...
------------------------------------------------------------------------- */

void PairPeriShale::settings(int narg, char **arg)
{
  dtpolicy.reset();
  auto timestep_keyword = [this](const std::string &key, const std::string &val) {
    return dtpolicy.keyword(key, val);
  };
  try {
    PeriShale::parse_pair_style_words({arg, arg + narg}, domain->dimension, word_reader(),
                                      timestep_keyword, cfg);
  } catch (PeriShale::MissingValue &e) {
    utils::missing_cmd_args(FLERR, e.what(), error);
  } catch (std::invalid_argument &e) {
    error->all(FLERR, e.what());
  }
  reported = 0;
}

/* ----------------------------------------------------------------------
   the number and yes/no words of pair_style and pair_coeff as LAMMPS reads
   them (its messages for a word that is neither)
------------------------------------------------------------------------- */

PeriShale::WordReader PairPeriShale::word_reader()
{
  PeriShale::WordReader read;
  read.value = [this](const std::string &word) {
    return utils::numeric(FLERR, word, false, lmp);
  };
  read.is_number = [](const std::string &word) {
    return utils::is_double(word);
  };
  read.logical = [this](const std::string &word) {
    return utils::logical(FLERR, word, false, lmp);
  };
  return read;
}

/* ---------------------------------------------------------------------- */

void PairPeriShale::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 1;
  bmodel.resize(atom->ntypes);
  extract_views();
  type2mat.assign(n, -1);
  type_given.assign(n, 0);
}

/* ----------------------------------------------------------------------
   pair_coeff * * file M1 M2 ... (NULL for a type without bonds)
   pair_coeff I J E value G0|KIC value [density value]   (I == J)
------------------------------------------------------------------------- */

void PairPeriShale::coeff(int narg, char **arg)
{
  if (narg < 3) utils::missing_cmd_args(FLERR, "pair_coeff peri/shale", error);
  if (!allocated) allocate();
  const int ntypes = atom->ntypes;
  if (strcmp(arg[2], "interface") == 0) {
    coeff_interface(narg, arg);
    return;
  }
  if (strcmp(arg[2], "bedding") == 0) {
    coeff_bedding(narg, arg);
    return;
  }

  if (strcmp(arg[2], "E") == 0) {
    int ilo, ihi, jlo, jhi;
    utils::bounds(FLERR, arg[0], 1, ntypes, ilo, ihi, error);
    utils::bounds(FLERR, arg[1], 1, ntypes, jlo, jhi, error);
    if (ilo != jlo || ihi != jhi)
      error->all(FLERR,
                 "pair_coeff peri/shale: give materials per type (I I or * *), got {} {}; "
                 "bonds between types follow from the two-parallel-bond rule",
                 arg[0], arg[1]);
    std::vector<std::string> words(arg + 2, arg + narg);
    Material m;
    try {
      m = PeriShale::parse_material_keywords(words);
    } catch (std::exception &e) {
      error->all(FLERR, "pair_coeff peri/shale for type {}: {}", arg[0], e.what());
    }
    m.name = fmt::format("type{}", arg[0]);
    set_type_material(ilo, ihi, m);
  } else {
    if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
      error->all(FLERR, "pair_coeff peri/shale with a material file needs '* *', got {} {}", arg[0],
                 arg[1]);
    if (narg != 3 + ntypes)
      error->all(FLERR,
                 "pair_coeff peri/shale: {} material names for {} atom types (file {}); "
                 "give one name or NULL per type",
                 narg - 3, ntypes, arg[2]);
    read_file(arg[2], narg - 3, arg + 3);
  }
  reported = 0;
}

/* ----------------------------------------------------------------------
   pair_coeff I J interface G0 value [E value]   (I != J)
   a bedding plane: the bonds between types I and J break at the stretch
   that makes the plane's fracture energy G0 (and, with E, have the
   micro-modulus of that Young's modulus instead of the mean of the plies')
------------------------------------------------------------------------- */

void PairPeriShale::coeff_interface(int narg, char **arg)
{
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  PeriShale::InterfaceInput in;
  try {
    in = PeriShale::parse_interface_words({arg + 3, arg + narg}, arg[0], arg[1], word_reader());
  } catch (PeriShale::MissingValue &e) {
    utils::missing_cmd_args(FLERR, e.what(), error);
  } catch (std::invalid_argument &e) {
    error->all(FLERR, e.what());
  }
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = jlo; j <= jhi; j++) {
      if (i == j) continue;
      bmodel.set_interface(i, j, in.g0, in.e, in.strength);
      count++;
    }
  if (!count)
    error->all(FLERR,
               "pair_coeff peri/shale interface {} {}: an interface joins two different types",
               arg[0], arg[1]);
}

/* ----------------------------------------------------------------------
   pair_coeff I I bedding angle [E_normal value] [G0_along value] [nu12 value]
   an anisotropic ply (2d plane stress): the bedding at `angle` degrees from
   x; the type's material gives E and G0 along/across the bedding, these
   keywords the modulus across it and the fracture energy of a crack along
   it (each defaults to the isotropic value)
------------------------------------------------------------------------- */

void PairPeriShale::coeff_bedding(int narg, char **arg)
{
  int ilo, ihi, jlo, jhi;
  utils::bounds(FLERR, arg[0], 1, atom->ntypes, ilo, ihi, error);
  utils::bounds(FLERR, arg[1], 1, atom->ntypes, jlo, jhi, error);
  if (ilo != jlo || ihi != jhi)
    error->all(FLERR, "pair_coeff peri/shale bedding is per type (I I or * *), got {} {}", arg[0],
               arg[1]);
  PeriShale::BeddingInput in;
  try {
    in = PeriShale::parse_bedding_words({arg + 3, arg + narg}, domain->dimension, word_reader());
  } catch (PeriShale::MissingValue &e) {
    utils::missing_cmd_args(FLERR, e.what(), error);
  } catch (std::invalid_argument &e) {
    error->all(FLERR, e.what());
  }
  for (int i = ilo; i <= ihi; i++) bmodel.set_ply(i, in);
  reported = 0;
}

bool PairPeriShale::any_bedding() const
{
  return bmodel.any_ply();
}

/* ----------------------------------------------------------------------
   a check's verdict (peri_shale_pair_checks.h): an empty text, or the
   message to stop with
------------------------------------------------------------------------- */

void PairPeriShale::stop_if(const char *file, int line, const std::string &why)
{
  if (!why.empty()) error->all(file, line, why);
}

/* ---------------------------------------------------------------------- */

void PairPeriShale::set_type_material(int ilo, int ihi, const Material &m)
{
  const int index = PeriShale::store_material(materials, m);
  for (int i = ilo; i <= ihi; i++) {
    type2mat[i] = index;
    type_given[i] = 1;
  }
}

/* ----------------------------------------------------------------------
   the materials named after pair_coeff * * file, one per type (NULL: no
   bonds)
------------------------------------------------------------------------- */

void PairPeriShale::read_file(const std::string &file, int nnames, char **names)
{
  const std::vector<Material> found = PairPeriShaleFiles(lmp).read_materials(file);
  for (int i = 0; i < nnames; i++) {
    const int itype = i + 1;
    if (strcmp(names[i], "NULL") == 0) {
      type2mat[itype] = -1;
      continue;
    }
    const Material *hit = PeriShale::find_material(found, names[i]);
    if (!hit)
      error->all(FLERR,
                 "pair_coeff peri/shale: material {} for type {} is not in file {} "
                 "(it has:{})",
                 names[i], itype, file, PeriShale::material_names(found));
    set_type_material(itype, itype, *hit);
  }
  // every type is accounted for (NULL types simply have no bonds)
  for (int i = 1; i <= atom->ntypes; i++) type_given[i] = 1;
}

/* ---------------------------------------------------------------------- */

void PairPeriShale::init_style()
{
  // the bond fix, the loads and the computes work with the pair style
  // itself; as a sub-style of pair_style hybrid they would not find it
  if (force->pair != this)
    error->all(FLERR,
               "Pair style peri/shale cannot be a sub-style of pair_style {}; use it as the "
               "only pair style (it has its own contact force: keyword contact)",
               force->pair_style);
  stop_if(FLERR, PeriShale::horizon_spans_box(cfg.horizon, domain->prd, domain->dimension));
  stop_if(FLERR, PeriShale::type_without_material(type_given, atom->ntypes));
  if (!atom->peri_flag || !atom->vfrac_flag || !atom->rmass_flag)
    error->all(FLERR, "Pair style peri/shale requires atom style peri, but atom style is {}",
               atom->get_style());
  // in 2d the bond loop leaves z out (LAMMPS keeps z at 0 there; a
  // particle moved off the plane, e.g. by 'set atom ... z', is an error)
  if (domain->dimension == 2) {
    tagint off = 0, alloff = 0;
    for (int i = 0; i < atom->nlocal && !off; i++)
      if (atom->x[i][2] != 0.0) off = atom->tag[i];
    MPI_Allreduce(&off, &alloff, 1, MPI_LMP_TAGINT, MPI_MAX, world);
    if (alloff)
      error->all(FLERR,
                 "Pair style peri/shale: particle {} has z != 0 in a 2d run (2d particles lie "
                 "in the plane z = 0)",
                 alloff);
  }
  if (atom->map_style == Atom::MAP_NONE)
    error->all(FLERR,
               "Pair style peri/shale requires an atom map: use 'atom_modify map array' "
               "before the box is created");
  if (domain->triclinic)
    error->all(FLERR, "Pair style peri/shale requires an orthogonal simulation box");
  stop_if(FLERR,
          PeriShale::periodic_edge_too_short(cfg.horizon, domain->prd, domain->periodicity,
                                             domain->dimension));
  if (PeriShale::model_dimension(cfg.model) != domain->dimension)
    error->all(FLERR, "Pair style peri/shale model {} contradicts the {}d box",
               PeriShale::model_name(cfg.model), domain->dimension);

  bool any = false;
  for (int i = 1; i <= atom->ntypes; i++) any = any || has_material(i);
  if (!any) error->all(FLERR, "Pair style peri/shale: no atom type has a material (pair_coeff)");

  if (domain->dimension == 2) {
    thick = cfg.thickness_box ? domain->zprd : cfg.thickness;
    if (!(thick > 0.0)) error->all(FLERR, "Pair style peri/shale: 2d thickness is {}", thick);
  } else {
    thick = 1.0;
  }

  // the internal fix that holds the bond families

  auto fixes = modify->get_fix_by_style(FixPeriShaleBonds::ID);
  if (fixes.empty()) {
    bonds = dynamic_cast<FixPeriShaleBonds *>(
        modify->add_fix(fmt::format("{} all {}", FixPeriShaleBonds::ID, FixPeriShaleBonds::ID)));
  } else {
    bonds = dynamic_cast<FixPeriShaleBonds *>(fixes.front());
  }
  if (!bonds) error->all(FLERR, "Pair style peri/shale could not create its bond fix");

  // the 2d thickness turns particle volumes into areas: once bonds exist it
  // stays what it was when they were built (a change_box in z must not
  // silently change the stiffness)
  if (domain->dimension == 2 && bonds->built() && bonds->reference_thickness() > 0.0 &&
      thick != bonds->reference_thickness()) {
    if (comm->me == 0)
      error->warning(FLERR,
                     "Pair style peri/shale: the 2d thickness would now be {:.6g} m; the "
                     "bonds keep the thickness {:.6g} m they were built with (particle areas "
                     "are volume / thickness)",
                     thick, bonds->reference_thickness());
    thick = bonds->reference_thickness();
  }

  if (cfg.contact) {
    neighbor->add_request(this, NeighConst::REQ_FULL);
    // fixed at the first run (and kept in restart files): the contact
    // distances must not change when a later run has no lattice
    if (!(cfg.contact_dx > 0.0)) cfg.contact_dx = grid_spacing();
    if (!(cfg.contact_dx > 0.0))
      error->all(FLERR,
                 "Pair style peri/shale contact needs the particle spacing: define a "
                 "lattice or give the particles a volume");
    // the list is only for contact candidates, so its cutoff is the contact
    // range (init_one): about 26 instead of 180 neighbors per particle at m
    // = 3 in 3d. The bonds need ghosts to the horizon plus the skin: the
    // communication cutoff is raised to it (as comm_modify cutoff would)
    comm->cutghostuser = MAX(comm->cutghostuser, family_cutoff() + neighbor->skin);
    // LAMMPS sorts atoms in bins of half the neighbor cutoff unless told
    // otherwise; with the short contact list those bins would be finer than
    // the particle spacing, and the bond rows' partners less local in memory
    // (S3: 4 % more time per step). Keep the bins of the horizon's reach
    // (results do not depend on the order of atoms)
    // (a size the user gave with atom_modify sort stays)
    if (atom->userbinsize == 0.0 || atom->userbinsize == sortbin_set) {
      atom->userbinsize = 0.5 * (family_cutoff() + neighbor->skin);
      sortbin_set = atom->userbinsize;
    }
  } else if (sortbin_set > 0.0 && atom->userbinsize == sortbin_set) {
    atom->userbinsize = 0.0;
    sortbin_set = 0.0;
  }

  if (cfg.check_units) stop_if(FLERR, PeriShale::implausible_inputs(bmodel, materials, type2mat));
  set_calibration_lattice();
  setup_tables();
  push_bond_settings();
  if (!reported) report();
  check_densities();
  check_volumes();
  check_resolution();
  reported = 1;
}

/* ---------------------------------------------------------------------- */

void PairPeriShale::setup_tables()
{
  const int ntypes = atom->ntypes;
  std::vector<char> forms(ntypes + 1, 0);
  std::vector<PeriShale::BondMaterial> bm(ntypes + 1, PeriShale::BondMaterial{0.0, 0.0});
  for (int i = 1; i <= ntypes; i++) {
    if (!has_material(i)) continue;
    const Material &m = materials[type2mat[i]];
    forms[i] = 1;
    bm[i] =
        PeriShale::BondMaterial{m.youngs_modulus,   m.g0(cfg.model), m.strength, m.weibull_modulus,
                                m.weibull_strength, m.poisson_given, m.poisson};
  }
  // the heterogeneity needs its seed, and a seed needs a heterogeneous material
  int hetero_type = 0;
  for (int i = 1; i <= ntypes && !hetero_type; i++)
    if (bm[i].weibull_modulus > 0.0 || bm[i].weibull_strength > 0.0) hetero_type = i;
  if (hetero_type && cfg.seed <= 0)
    error->all(FLERR,
               "Pair style peri/shale: material {} of type {} has a Weibull shape (weibull_E "
               "{:g}, weibull_strength {:g}) but pair_style has no seed: add 'seed N' (N > 0)",
               materials[type2mat[hetero_type]].name, hetero_type, bm[hetero_type].weibull_modulus,
               bm[hetero_type].weibull_strength);
  if (!hetero_type && cfg.seed > 0)
    error->all(FLERR,
               "Pair style peri/shale seed {}: no material has a Weibull shape (weibull_E k or "
               "weibull_strength k on its line of the material file or in pair_coeff)",
               cfg.seed);
  bmodel.set_seed(cfg.seed);
  const PeriShale::LatticeSpec lattice = cfg.calibrate_lattice
      ? PeriShale::LatticeSpec{cfg.lattice_dx, cfg.lattice_cell}
      : PeriShale::LatticeSpec();
  try {
    bmodel.calibrate(cfg.model, cfg.horizon, cfg.rule, forms, bm, lattice);
  } catch (PeriShale::PlyError &e) {
    error->all(FLERR, "pair_coeff peri/shale bedding for type {} (material {}): {}", e.itype,
               materials[type2mat[e.itype]].name, e.what());
  } catch (PeriShale::StrengthError &e) {
    if (e.itype == e.jtype)
      error->all(FLERR, "pair_coeff peri/shale strength of type {} (material {}): {}", e.itype,
                 materials[type2mat[e.itype]].name, e.what());
    error->all(FLERR, "pair_coeff peri/shale interface {} {} strength: {}", e.itype, e.jtype,
               e.what());
  } catch (PeriShale::StateBasedError &e) {
    if (e.itype == e.jtype)
      error->all(FLERR, "pair_coeff peri/shale nu: type {} (material {}): {}", e.itype,
                 materials[type2mat[e.itype]].name, e.what());
    error->all(FLERR, "pair_coeff peri/shale nu: interface {} {}: {}", e.itype, e.jtype, e.what());
  } catch (std::invalid_argument &e) {
    error->all(FLERR, "Pair style peri/shale {}", e.what());
  }
  // (the state-based model's weighted volumes correct free surfaces
  // themselves; the energy method's factors scale bond-based bonds)
  if (bmodel.state_based() && cfg.surface)
    error->all(FLERR,
               "Pair style peri/shale surface energy: the materials have a Poisson ratio (nu), "
               "the state-based model, whose weighted volumes already correct free surfaces; use "
               "surface none");
  // a ply whose tensor the lattice cannot hold: the nearest it can
  if (bmodel.lattice_calibrated() && !reported && comm->me == 0)
    for (int i = 1; i <= ntypes; i++)
      if (bmodel.has_ply(i) && bmodel.lattice_correction_of(i).residual > 0.005)
        error->warning(FLERR,
                       "Pair style peri/shale calibrate lattice: the ply of type {} (material {}) "
                       "has a stiffness tensor this lattice cannot hold at m = {:.4g}; it gets "
                       "the nearest one, {:.2g} % of C11 off ({}; a larger horizon in spacings "
                       "reaches it)",
                       i, materials[type2mat[i]].name, cfg.horizon / cfg.lattice_dx,
                       100.0 * bmodel.lattice_correction_of(i).residual,
                       PeriShale::unreached_components(bmodel.lattice_correction_of(i),
                                                       0.5 * bmodel.peak_modulus(i, i), 0.005));
  extract_views();
}

/* ----------------------------------------------------------------------
   calibrate lattice: the lattice's spacing and a particle's area (2d) or
   volume (3d), fixed at the first run with it (collective)
------------------------------------------------------------------------- */

void PairPeriShale::set_calibration_lattice()
{
  if (!(cfg.calibrate_lattice || cfg.surface) || cfg.lattice_dx > 0.0) return;
  double vmin = HUGE_VAL, vmax = -HUGE_VAL;
  for (int i = 0; i < atom->nlocal; i++) {
    vmin = MIN(vmin, atom->vfrac[i]);
    vmax = MAX(vmax, atom->vfrac[i]);
  }
  double all[2] = {0.0, 0.0};
  MPI_Allreduce(&vmin, &all[0], 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&vmax, &all[1], 1, MPI_DOUBLE, MPI_MAX, world);
  if (atom->natoms == 0 || !(all[0] > 0.0))
    error->all(FLERR,
               "Pair style peri/shale {} needs the particles (with their volumes) before the "
               "first run",
               cfg.calibrate_lattice ? "calibrate lattice" : "surface energy");
  if (all[0] != all[1])
    error->all(FLERR,
               "Pair style peri/shale {} is for particles of one volume (a lattice's cell); "
               "their volumes range from {:.6g} to {:.6g} m^3",
               cfg.calibrate_lattice ? "calibrate lattice" : "surface energy", all[0], all[1]);
  const double dx = grid_spacing();
  if (!(dx > 0.0))
    error->all(FLERR, "Pair style peri/shale {}: no particle spacing found",
               cfg.calibrate_lattice ? "calibrate lattice" : "surface energy");
  cfg.lattice_dx = dx;
  cfg.lattice_cell = (domain->dimension == 2) ? all[0] / thick : all[0];
}

/* ----------------------------------------------------------------------
   the model's per-pair tables as LAMMPS's extract() gives them (rows of
   a 2d array)
------------------------------------------------------------------------- */

void PairPeriShale::extract_views()
{
  const int n = atom->ntypes + 1;
  const double *tab[4] = {bmodel.peak_modulus_table(), bmodel.breaking_stretch_table(),
                          bmodel.half_stretch_i_table(), bmodel.half_stretch_j_table()};
  for (int t = 0; t < 4; t++) {
    extract_rows[t].resize(n);
    for (int i = 0; i < n; i++) extract_rows[t][i] = const_cast<double *>(tab[t]) + i * n;
  }
}

/* ----------------------------------------------------------------------
   what the bond fix needs, pushed at every init (it reads no pair style)
------------------------------------------------------------------------- */

void PairPeriShale::push_bond_settings()
{
  const int ntypes = atom->ntypes;
  FixPeriShaleBonds::Settings s;
  s.horizon = cfg.horizon;
  s.list_cutoff = family_cutoff() + neighbor->skin;
  s.thickness = thick;
  s.runaway = cfg.runaway;
  s.contact = cfg.contact != 0;
  s.shared_constants = cfg.shared_constants != 0;
  s.model = bmodel;
  s.surface = cfg.surface != 0;
  s.lattice = PeriShale::LatticeSpec{cfg.lattice_dx, cfg.lattice_cell};
  bonds->configure(s);
}

/* ----------------------------------------------------------------------
   log the constants in use: per material and per pair of materials
------------------------------------------------------------------------- */

void PairPeriShale::report()
{
  const double dx = grid_spacing();    // collective: before the rank test
  if (comm->me != 0) return;
  const bool lattice = domain->lattice && domain->lattice->style != Lattice::NONE;
  utils::logmesg(lmp,
                 PeriShale::pair_settings_report(cfg, domain->dimension, thick,
                                                 PeriShale::bond_row_isa(),
                                                 PeriShale::bond_block_isa(), dx,
                                                 lattice ? "lattice" : "mean particle volume") +
                     PeriShale::pair_type_report(bmodel, cfg.rule, materials, type2mat));
}

/* ----------------------------------------------------------------------
   warn if particle densities differ from the materials' densities
------------------------------------------------------------------------- */

void PairPeriShale::check_densities()
{
  const PeriShale::DensityScan scan =
      PeriShale::scan_densities(atom->nlocal, atom->type, atom->rmass, materials, type2mat);
  int allbad = 0;
  MPI_Allreduce(&scan.bad, &allbad, 1, MPI_INT, MPI_SUM, world);
  if (allbad && comm->me == 0)
    error->warning(FLERR, PeriShale::density_warning(allbad, scan, materials, type2mat));
}

/* ----------------------------------------------------------------------
   warn if the particle volumes do not match the lattice spacing (e.g. a
   forgotten "set ... volume", which leaves create_atoms' 1 m^3)
------------------------------------------------------------------------- */

void PairPeriShale::check_volumes()
{
  if (!domain->lattice || domain->lattice->style == Lattice::NONE) return;
  const double dx = domain->lattice->xlattice;
  double vsum = 0.0;
  for (int i = 0; i < atom->nlocal; i++) vsum += atom->vfrac[i];
  double all = 0.0;
  MPI_Allreduce(&vsum, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  if (atom->natoms == 0) return;
  const PeriShale::VolumeVerdict verdict = PeriShale::volume_verdict(
      all / static_cast<double>(atom->natoms), dx, thick, domain->dimension);
  stop_if(FLERR, verdict.error);
  if (!reported && comm->me == 0 && !verdict.warning.empty())
    error->warning(FLERR, verdict.warning);
}

/* ----------------------------------------------------------------------
   the horizon must hold a family: m = delta/dx of at least
   PeriShale::MIN_HORIZON_RATIO (dx from the lattice or the particle volumes)
------------------------------------------------------------------------- */

void PairPeriShale::check_resolution()
{
  const double dx = grid_spacing();
  if (!(dx > 0.0)) return;
  stop_if(FLERR, PeriShale::coarse_horizon(cfg.horizon, dx));
}

/* ---------------------------------------------------------------------- */

double PairPeriShale::bond_reach() const
{
  return cfg.horizon + neighbor->skin;
}

/* ---------------------------------------------------------------------- */

double PairPeriShale::init_one(int /*i*/, int /*j*/)
{
  // bonds live in the family fix; the cutoff sizes the ghosts and, with
  // contact, the contact candidates' list (the ghosts then still reach the
  // horizon: init_style raises the communication cutoff)
  if (cfg.contact) return MIN(family_cutoff(), contact_reach());
  return family_cutoff();
}

/* ---------------------------------------------------------------------- */

void PairPeriShale::minimum_image(double *d) const
{
  PeriShale::periodic_minimum_image(d, domain->prd, domain->periodicity);
}

/* ---------------------------------------------------------------------- */

double PairPeriShale::grid_spacing() const
{
  if (domain->lattice && domain->lattice->style != Lattice::NONE) return domain->lattice->xlattice;
  // from the particle volumes (areas in 2d): exactly the common volume when
  // all are equal (the same on any number of ranks), else the mean
  double vmin = HUGE_VAL, vmax = -HUGE_VAL, vsum = 0.0;
  for (int i = 0; i < atom->nlocal; i++) {
    vmin = MIN(vmin, atom->vfrac[i]);
    vmax = MAX(vmax, atom->vfrac[i]);
    vsum += atom->vfrac[i];
  }
  double all[3] = {0.0, 0.0, 0.0};
  MPI_Allreduce(&vmin, &all[0], 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&vmax, &all[1], 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(&vsum, &all[2], 1, MPI_DOUBLE, MPI_SUM, world);
  if (atom->natoms == 0 || all[2] <= 0.0) return 0.0;
  const double v = (all[0] == all[1]) ? all[0] : all[2] / static_cast<double>(atom->natoms);
  return (domain->dimension == 2) ? sqrt(v / thick) : cbrt(v);
}

/* ---------------------------------------------------------------------- */

double PairPeriShale::bond_energy(int itype, int jtype, double r, double r0, double g) const
{
  return bmodel.energy(itype, jtype, r, r0, g);
}

/* ----------------------------------------------------------------------
   restart: one tagged record (peri_shale_record.h) of the settings, the
   materials, the type map, the interfaces and the plies; files of layouts
   1 to 3 read too (peri_shale_pair_record.h)
------------------------------------------------------------------------- */

PeriShale::Record PairPeriShale::settings_record() const
{
  PeriShale::Record r;
  PeriShale::put_settings(r, cfg);
  r.put("timestep_check", dtpolicy.check);
  r.put("timestep_safety", dtpolicy.safety);
  r.put("timestep_estimate", dtpolicy.estimate);
  return r;
}

void PairPeriShale::apply_settings(const PeriShale::Record &r)
{
  try {
    PeriShale::take_settings(r, cfg);
  } catch (std::invalid_argument &e) {
    error->all(FLERR, "Pair style peri/shale: {}", e.what());
  }
  dtpolicy.check = static_cast<int>(r.value("timestep_check", PairPeriShaleTimestep::CHECK_WARN));
  dtpolicy.safety = r.value("timestep_safety", 1.0);
  dtpolicy.estimate = static_cast<int>(r.value("timestep_estimate", 0.0));
}

PeriShale::Record PairPeriShale::restart_record() const
{
  PeriShale::Record r = settings_record();
  PeriShale::put_type_tables(r, atom->ntypes, materials, type2mat, bmodel);
  return r;
}

void PairPeriShale::apply_materials(const PeriShale::Record &r)
{
  try {
    PeriShale::take_type_tables(r, atom->ntypes, materials, type2mat, bmodel);
  } catch (std::invalid_argument &e) {
    error->all(FLERR, "Pair style peri/shale: {}", e.what());
  }
  // (a NULL type is given too: it was, in the run that wrote the file)
  for (int i = 1; i <= atom->ntypes; i++) type_given[i] = 1;
}

void PairPeriShale::write_restart_settings(FILE *fp)
{
  const std::vector<char> bytes = settings_record().bytes();
  fwrite(bytes.data(), 1, bytes.size(), fp);
}

void PairPeriShale::read_restart_settings(FILE *fp)
{
  apply_settings(PairPeriShaleFiles(lmp).read_record(fp, true, atom->ntypes));
}

void PairPeriShale::write_restart(FILE *fp)
{
  const std::vector<char> bytes = restart_record().bytes();
  fwrite(bytes.data(), 1, bytes.size(), fp);
}

void PairPeriShale::read_restart(FILE *fp)
{
  // A file written in the middle of a run (the restart command) holds the
  // simulated time as of that run's start plus the steps since (atime at
  // atimestep, and the current step); the next run's Integrate::init() sets
  // the reference step to the current one without adding those steps, so
  // the time (and with it a load's start and ramp) would go back to the run's
  // start. Add them now, as the run would have at its end; a file written
  // between runs has atimestep = the current step, and nothing changes.
  update->update_time();
  const PeriShale::Record r = PairPeriShaleFiles(lmp).read_record(fp, false, atom->ntypes);
  apply_settings(r);
  allocate();
  apply_materials(r);
}

/* ---------------------------------------------------------------------- */

void *PairPeriShale::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "horizon") == 0) return (void *) &cfg.horizon;
  if (strcmp(str, "thickness") == 0) return (void *) &thick;
  if (strcmp(str, "dt_crit") == 0 && bonds) {
    dt_crit_cache = stable_timestep();
    return (void *) &dt_crit_cache;
  }
  dim = 2;
  if (strcmp(str, "c0") == 0) return (void *) extract_rows[0].data();
  if (strcmp(str, "sc") == 0) return (void *) extract_rows[1].data();
  if (strcmp(str, "s0_i") == 0) return (void *) extract_rows[2].data();
  if (strcmp(str, "s0_j") == 0) return (void *) extract_rows[3].data();
  return nullptr;
}

/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   at the setup of every run, after the bond fix has built or refreshed the
   families (setup_post_neighbor) and before the first force call
------------------------------------------------------------------------- */

void PairPeriShale::setup()
{
  if (!bonds || !bonds->built()) return;
  dtpolicy.run_setup(timestep_context());
  // (the bond blocks are logged at the run's first step that uses them:
  // built here they would be built again at the next re-neighboring)
  blocks.run_setup();
}

PairPeriShaleTimestep::Context PairPeriShale::timestep_context() const
{
  PairPeriShaleTimestep::Context c;
  c.bonds = bonds;
  c.model = &bmodel;
  c.inv_thickness = inv_thickness();
  c.contact_reach = cfg.contact ? contact_reach() : -1.0;
  c.contact_scale = cfg.contact_scale;
  return c;
}

/* ---------------------------------------------------------------------- */

bool PairPeriShale::blocks_step(int evflag_now)
{
  // (a step that tallies only the global energy and virial: the blocks
  // tally it with the rows, unless tally exact)
  const bool tally_ok = evflag_now && global_tally_only() && cfg.tally_rows;
  return blocks.step(blocks_active(), bonds, bmodel.min_breaking_stretches(), evflag_now, tally_ok,
                     inv_thickness());
}

/* ---------------------------------------------------------------------- */

double PairPeriShale::memory_usage()
{
  const double n = atom->ntypes + 1;
  return 8.0 * n * n * sizeof(double) + 4.0 * n * sizeof(double *) + contact.memory_usage() +
      blocks.memory_usage();
}

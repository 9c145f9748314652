/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   pair_style peri/shale: conical micro-modulus bond-based peridynamics of
   Cheng, Wang and Luo, "Dynamic Fracture Analysis for Shale Material by
   Peridynamic Modelling". Physics constants come from peri_shale_physics;
   this file is the LAMMPS glue and the bond kernel.
------------------------------------------------------------------------- */

#include "pair_peri_shale.h"

#include "pair_peri_shale_kernel.h"
#include "peri_shale_bond_rows.h"
#include "peri_shale_geometry.h"
#include "peri_shale_pair_record.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "lattice.h"
#include "math_const.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neigh_request.h"
#include "neighbor.h"
#include "potential_file_reader.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

using namespace LAMMPS_NS;
using PeriShale::Material;
using PeriShale::Model;

/* ---------------------------------------------------------------------- */

PairPeriShale::PairPeriShale(LAMMPS *lmp) :
    Pair(lmp), delta(0.0), dim_model(Model::PLANE_STRESS), model_set(0),
    rule(PeriShale::InterlayerRule::MIN), thickness_box(1), thick_user(0.0), thick(1.0),
    reported(0), dtpolicy(lmp), contact_flag(0), contact_scale(15.0), contact_dx(0.0),
    runaway(10.0), check_units(1), bonds(nullptr), contact(lmp), blocks(lmp)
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
  bonds->require_local_links();
  ev_init(eflag, vflag);
  double dissipated = 0.0;
  bigint lost = 0;
  auto tally = [this](int i, double evdwl, double fpair, double delx, double dely, double delz) {
    ev_tally_full(i, evdwl, 0.0, fpair, delx, dely, delz);
  };
  if (contact_flag) contact.update(list, bonds, bmodel, contact_dx);
  const int inum = contact_flag ? list->inum : 0;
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
  if (contact_flag) {
    l.contact = &contact;
    l.ilist = list->ilist;
  }
  l.contact_scale = contact_scale;
  l.contact_dx = contact_dx;
  l.inv_h = inv_thickness();
  l.reach = bond_reach();
  l.freeze = (update->whichflag == 2);
  l.eflag = eflag_either != 0;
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
  if (narg < 1) utils::missing_cmd_args(FLERR, "pair_style peri/shale", error);
  delta = utils::numeric(FLERR, arg[0], false, lmp);
  if (!(delta > 0.0))
    error->all(FLERR, "Pair style peri/shale horizon must be > 0, got {}", arg[0]);

  model_set = 0;
  rule = PeriShale::InterlayerRule::MIN;
  thickness_box = 1;
  thick_user = 0.0;
  dtpolicy.reset();
  contact_flag = 0;
  contact_scale = 15.0;
  runaway = 10.0;
  check_units = 1;
  blocks_flag = 1;

  int iarg = 1;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) utils::missing_cmd_args(FLERR, "pair_style peri/shale " + key, error);
    const std::string val = arg[iarg + 1];
    if (key == "model") {
      if (!PeriShale::parse_model(val, dim_model))
        error->all(FLERR,
                   "Pair style peri/shale model must be plane_stress, plane_strain or 3d, got {}",
                   val);
      model_set = 1;
    } else if (key == "interlayer") {
      if (!PeriShale::parse_interlayer_rule(val, rule))
        error->all(FLERR, "Pair style peri/shale interlayer must be min, energy or max, got {}",
                   val);
    } else if (key == "thickness") {
      if (val == "box") {
        thickness_box = 1;
      } else {
        thickness_box = 0;
        thick_user = utils::numeric(FLERR, val, false, lmp);
        if (!(thick_user > 0.0))
          error->all(FLERR, "Pair style peri/shale thickness must be > 0 or 'box', got {}", val);
      }
    } else if (dtpolicy.keyword(key, val)) {
      // (timestep_check, timestep_safety, timestep_estimate)
    } else if (key == "contact") {
      contact_flag = utils::logical(FLERR, val, false, lmp);
    } else if (key == "contact_scale") {
      contact_scale = utils::numeric(FLERR, val, false, lmp);
      if (!(contact_scale > 0.0))
        error->all(FLERR, "Pair style peri/shale contact_scale must be > 0, got {}", val);
    } else if (key == "runaway") {
      runaway = utils::numeric(FLERR, val, false, lmp);
      if (runaway < 0.0)
        error->all(FLERR, "Pair style peri/shale runaway must be >= 0 (0 = no check), got {}", val);
    } else if (key == "check_units") {
      check_units = utils::logical(FLERR, val, false, lmp);
    } else if (key == "blocks") {
      blocks_flag = utils::logical(FLERR, val, false, lmp);
    } else {
      error->all(FLERR,
                 "Unknown pair style peri/shale keyword {} (expected model, interlayer, "
                 "thickness, timestep_check, timestep_safety, timestep_estimate, contact, "
                 "contact_scale, runaway, check_units, blocks)",
                 key);
    }
    iarg += 2;
  }
  if (!model_set) dim_model = (domain->dimension == 3) ? Model::THREE_D : Model::PLANE_STRESS;
  if (PeriShale::model_dimension(dim_model) != domain->dimension)
    error->all(FLERR, "Pair style peri/shale model {} needs a {}d box, but dimension is {}",
               PeriShale::model_name(dim_model), PeriShale::model_dimension(dim_model),
               domain->dimension);
  if (domain->dimension == 3 && !thickness_box)
    error->all(FLERR, "Pair style peri/shale thickness applies to 2d only");
  reported = 0;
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
  double g0 = 0.0, e = 0.0;
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg)
      utils::missing_cmd_args(FLERR, fmt::format("pair_coeff peri/shale interface {}", arg[iarg]),
                              error);
    const std::string key = arg[iarg];
    double *target = nullptr;
    if (key == "G0")
      target = &g0;
    else if (key == "E")
      target = &e;
    else
      error->all(FLERR, "pair_coeff peri/shale interface: unknown keyword {} (expected G0, E)",
                 key);
    *target = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (!(*target > 0.0))
      error->all(FLERR, "pair_coeff peri/shale interface {} must be > 0, got {}", key,
                 arg[iarg + 1]);
  }
  if (!(g0 > 0.0))
    error->all(FLERR, "pair_coeff peri/shale interface between types {} and {} needs G0 value",
               arg[0], arg[1]);
  int count = 0;
  for (int i = ilo; i <= ihi; i++)
    for (int j = jlo; j <= jhi; j++) {
      if (i == j) continue;
      bmodel.set_interface(i, j, g0, e);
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
  // 2d: the bedding's angle from x; 3d: its normal
  const int nlead = (domain->dimension == 2) ? 1 : 3;
  if (narg < 3 + nlead) utils::missing_cmd_args(FLERR, "pair_coeff peri/shale bedding", error);
  PeriShale::BeddingInput in;
  if (nlead == 1) {
    in.angle_deg = utils::numeric(FLERR, arg[3], false, lmp);
    if (!std::isfinite(in.angle_deg))
      error->all(FLERR, "pair_coeff peri/shale bedding angle must be finite, got {}", arg[3]);
  } else {
    for (int d = 0; d < 3; d++)
      if (!utils::is_double(arg[3 + d]))
        error->all(FLERR,
                   "pair_coeff peri/shale bedding: in 3d the bedding is given by its normal nx "
                   "ny nz, got {} where component {} should be",
                   arg[3 + d], d + 1);
    for (int d = 0; d < 3; d++) in.normal[d] = utils::numeric(FLERR, arg[3 + d], false, lmp);
    const double nn =
        in.normal[0] * in.normal[0] + in.normal[1] * in.normal[1] + in.normal[2] * in.normal[2];
    if (!(nn > 0.0) || !std::isfinite(nn))
      error->all(FLERR,
                 "pair_coeff peri/shale bedding: in 3d the bedding is given by its normal nx ny "
                 "nz, got {} {} {}",
                 arg[3], arg[4], arg[5]);
  }
  for (int iarg = 3 + nlead; iarg < narg; iarg += 2) {
    if (iarg + 1 >= narg)
      utils::missing_cmd_args(FLERR, fmt::format("pair_coeff peri/shale bedding {}", arg[iarg]),
                              error);
    const std::string key = arg[iarg];
    double *target = nullptr;
    if (key == "E_normal")
      target = &in.e_normal;
    else if (key == "G0_along")
      target = &in.g0_along;
    else if (key == "nu12")
      target = &in.nu12;
    else if (utils::is_double(key))
      error->all(FLERR,
                 "pair_coeff peri/shale bedding: in {}d the bedding is given by {}, then "
                 "keywords; got the extra number {}",
                 domain->dimension, nlead == 1 ? "one angle" : "a normal nx ny nz", key);
    else
      error->all(FLERR,
                 "pair_coeff peri/shale bedding: unknown keyword {} (expected E_normal, "
                 "G0_along, nu12)",
                 key);
    *target = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
    if (!(*target > 0.0) || !std::isfinite(*target))
      error->all(FLERR, "pair_coeff peri/shale bedding {} must be > 0, got {}", key, arg[iarg + 1]);
  }
  for (int i = ilo; i <= ihi; i++) bmodel.set_ply(i, in);
  reported = 0;
}

bool PairPeriShale::any_bedding() const
{
  return bmodel.any_ply();
}

/* ---------------------------------------------------------------------- */

void PairPeriShale::set_type_material(int ilo, int ihi, const Material &m)
{
  int index = -1;
  for (std::size_t k = 0; k < materials.size(); k++)
    if (materials[k].name == m.name) index = static_cast<int>(k);
  if (index < 0) {
    materials.push_back(m);
    index = static_cast<int>(materials.size()) - 1;
  } else {
    materials[index] = m;
  }
  for (int i = ilo; i <= ihi; i++) {
    type2mat[i] = index;
    type_given[i] = 1;
  }
}

/* ----------------------------------------------------------------------
   read the material file on rank 0, broadcast the materials named
------------------------------------------------------------------------- */

void PairPeriShale::read_file(const std::string &file, int nnames, char **names)
{
  std::vector<Material> found;
  std::string errmsg;

  if (comm->me == 0) {
    const std::string path = utils::get_potential_file_path(file);
    if (path.empty())
      error->one(FLERR,
                 "pair_coeff peri/shale: cannot open material file {} (looked in the "
                 "current folder and LAMMPS_POTENTIALS)",
                 file);
    const std::string units = utils::get_potential_units(path, "peri/shale");
    if (units.empty())
      error->one(FLERR, "pair_coeff peri/shale: material file {} has no 'UNITS: si' tag", file);
    if (!units.empty() && units != "si")
      error->one(FLERR,
                 "pair_coeff peri/shale: material file {} is in {} units; peri/shale "
                 "needs units si",
                 file, units);
    PotentialFileReader reader(lmp, file, "peri/shale material");
    char *line;
    int lineno = 0;
    try {
      while ((line = reader.next_line())) {
        lineno++;
        Material m = PeriShale::parse_material_line(line);
        for (const auto &other : found)
          if (other.name == m.name)
            throw std::invalid_argument("material " + m.name + " is defined twice");
        found.push_back(m);
      }
    } catch (std::exception &e) {
      error->one(FLERR, "pair_coeff peri/shale: material file {}, entry {}: {}", file, lineno,
                 e.what());
    }
  }

  // broadcast: count, then each record
  int n = found.size();
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  if (comm->me != 0) found.resize(n);
  for (auto &m : found) bcast_material(m);

  for (int i = 0; i < nnames; i++) {
    const int itype = i + 1;
    if (strcmp(names[i], "NULL") == 0) {
      type2mat[itype] = -1;
      continue;
    }
    const Material *hit = nullptr;
    for (const auto &m : found)
      if (m.name == names[i]) hit = &m;
    if (!hit) {
      std::string known;
      for (const auto &m : found) known += " " + m.name;
      error->all(FLERR,
                 "pair_coeff peri/shale: material {} for type {} is not in file {} "
                 "(it has:{})",
                 names[i], itype, file, known);
    }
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
  // a horizon that spans the whole box is a slip of units (2 for 2 mm):
  // say so before LAMMPS's neighbor bins refuse it without a reason
  {
    const int dim = domain->dimension;
    double longest = 0.0;
    for (int d = 0; d < dim; d++) longest = MAX(longest, domain->prd[d]);
    if (longest > 0.0 && delta >= longest)
      error->all(FLERR,
                 "Pair peri/shale: horizon {:.6g} m is as long as the whole box or longer (its "
                 "longest edge {:.6g} m); the horizon is a length in the units of the deck (m "
                 "with units si: 0.002 for 2 mm), a few particle spacings",
                 delta, longest);
  }
  for (int i = 1; i <= atom->ntypes; i++)
    if (!type_given[i])
      error->all(FLERR,
                 "Pair peri/shale: type {} has no material: give it one (pair_coeff {} {} E "
                 "value G0 value, or pair_coeff * * file name ... with a name per type), or "
                 "NULL in pair_coeff * * file ... for particles without bonds",
                 i, i, i);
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
  const double *prd = domain->prd;
  for (int d = 0; d < domain->dimension; d++)
    if (domain->periodicity[d] && prd[d] <= 2.0 * delta)
      error->all(FLERR,
                 "Pair style peri/shale: the periodic box length {} in {} must exceed "
                 "twice the horizon {}",
                 prd[d], "xyz"[d], delta);
  if (PeriShale::model_dimension(dim_model) != domain->dimension)
    error->all(FLERR, "Pair style peri/shale model {} contradicts the {}d box",
               PeriShale::model_name(dim_model), domain->dimension);

  bool any = false;
  for (int i = 1; i <= atom->ntypes; i++) any = any || has_material(i);
  if (!any) error->all(FLERR, "Pair style peri/shale: no atom type has a material (pair_coeff)");

  if (domain->dimension == 2) {
    thick = thickness_box ? domain->zprd : thick_user;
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

  if (contact_flag) {
    neighbor->add_request(this, NeighConst::REQ_FULL);
    // fixed at the first run (and kept in restart files): the contact
    // distances must not change when a later run has no lattice
    if (!(contact_dx > 0.0)) contact_dx = grid_spacing();
    if (!(contact_dx > 0.0))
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

  if (check_units) check_plausible_materials();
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
    bm[i] = PeriShale::BondMaterial{m.youngs_modulus, m.g0(dim_model)};
  }
  try {
    bmodel.calibrate(dim_model, delta, rule, forms, bm);
  } catch (PeriShale::PlyError &e) {
    error->all(FLERR, "pair_coeff peri/shale bedding for type {} (material {}): {}", e.itype,
               materials[type2mat[e.itype]].name, e.what());
  }
  extract_views();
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
  s.horizon = delta;
  s.list_cutoff = family_cutoff() + neighbor->skin;
  s.thickness = thick;
  s.runaway = runaway;
  s.contact = contact_flag != 0;
  s.model = bmodel;
  bonds->configure(s);
}

/* ----------------------------------------------------------------------
   log the constants in use: per material and per pair of materials
------------------------------------------------------------------------- */

void PairPeriShale::report()
{
  const double dx = grid_spacing();    // collective: before the rank test
  if (comm->me != 0) return;

  const std::string dxsource = (domain->lattice && domain->lattice->style != Lattice::NONE)
      ? "lattice"
      : "mean particle volume";

  std::string mesg = fmt::format(
      "PERI_SHALE pair peri/shale: horizon {:.6g} m, model {} (nu = {:.4g}), interlayer rule {}",
      delta, PeriShale::model_name(dim_model), PeriShale::poisson_ratio(dim_model),
      PeriShale::interlayer_rule_name(rule));
  if (domain->dimension == 2)
    mesg += fmt::format(", thickness {:.6g} m ({})", thick, thickness_box ? "z box length" : "set");
  mesg += fmt::format(", contact {}", contact_flag ? "on" : "off");
  mesg += fmt::format(", bond rows {}", PeriShale::bond_row_isa());
  if (blocks_flag) mesg += fmt::format(", bond blocks {}", PeriShale::bond_block_isa());
  mesg += "\n";
  if (dx > 0.0)
    mesg +=
        fmt::format("  m = delta/dx = {:.4g} (dx = {:.6g} m from {})\n", delta / dx, dx, dxsource);

  const int ntypes = atom->ntypes;
  for (int i = 1; i <= ntypes; i++) {
    if (!has_material(i)) {
      mesg += fmt::format("  type {}: NULL (no bonds)\n", i);
      continue;
    }
    const Material &m = materials[type2mat[i]];
    mesg += fmt::format("  type {} material {}: E = {:.6g} Pa, G0 = {:.6g} J/m^2{}, c0 = {:.6g}, "
                        "s0 = {:.6g}\n",
                        i, m.name, m.youngs_modulus, m.g0(dim_model),
                        m.fracture == PeriShale::FractureInput::KIC
                            ? fmt::format(" (from KIC = {:.6g} Pa m^0.5)", m.fracture_value)
                            : "",
                        bmodel.peak_modulus(i, i), bmodel.breaking_stretch(i, i));
    if (bmodel.ply_given(i) && bmodel.ply(i).dim == 3) {
      const PeriShale::Bedding &b = bmodel.ply(i);
      mesg += fmt::format(
          "    bedding normal ({:.4g} {:.4g} {:.4g}): g = 1 + {:.6g} P2(mu), s_c^2 ~ (1 + {:.6g} "
          "P2(mu))/g, mu = cos(bond, normal) (E_eq = {:.6g} Pa, G0_eq = {:.6g} J/m^2; c0 and "
          "s0 above are the equivalent isotropic ones)\n"
          "    model stiffness: C11 = C22 = {:.6g}, C33 = {:.6g}, C13 = C44 = {:.6g}, C12 = "
          "C66 = {:.6g} Pa (implied: bond-based PD has the Cauchy relations); G0 across / "
          "along the bedding {:.6g} / {:.6g} J/m^2\n",
          b.nrm[0], b.nrm[1], b.nrm[2], b.a, b.r2, b.e_equiv, b.g0_equiv, b.c11, b.c33, b.c13,
          b.c12, PeriShale::bedding_fracture_energy(b, 0.5 * MathConst::MY_PI),
          PeriShale::bedding_fracture_energy(b, 0.0));
    } else if (bmodel.ply_given(i)) {
      const PeriShale::Bedding &b = bmodel.ply(i);
      const double g_along = PeriShale::bedding_fracture_energy(b, 0.5 * MathConst::MY_PI);
      const double g_across = PeriShale::bedding_fracture_energy(b, 0.0);
      mesg += fmt::format(
          "    bedding at {:.6g} deg: g = 1 + {:.6g} cos 2psi + {:.6g} cos 4psi, "
          "s_c^2 ~ (1 + {:.6g} cos 2psi)/g (E_eq = {:.6g} Pa, G0_eq = {:.6g} J/m^2; c0 and s0 "
          "above are the equivalent isotropic ones)\n"
          "    model stiffness: C11 = {:.6g}, C22 = {:.6g}, C12 = C66 = {:.6g} Pa, so nu12 = "
          "{:.4g}, G12 = {:.6g} Pa{}; G0 across / along the bedding {:.6g} / {:.6g} J/m^2\n",
          bmodel.ply_input(i).angle_deg, b.a, b.b, b.r2, b.e_equiv, b.g0_equiv, b.c11, b.c22, b.c12,
          b.nu12, b.g12,
          bmodel.ply_input(i).nu12 > 0.0 ? " (as given)"
                                         : " (implied: bond-based PD has C66 = C12)",
          g_across, g_along);
    }
  }
  for (int i = 1; i <= ntypes; i++)
    for (int j = i + 1; j <= ntypes; j++) {
      if (!has_material(i) || !has_material(j)) continue;
      if (bmodel.is_interface(i, j)) {
        const double e = bmodel.interface_modulus(i, j);
        mesg += fmt::format("  types {}-{} interface: G0 = {:.6g} J/m^2, c0 = {:.6g} ({}), breaks "
                            "at s = {:.6g}\n",
                            i, j, bmodel.interface_fracture_energy(i, j), bmodel.peak_modulus(i, j),
                            e > 0.0 ? fmt::format("E = {:.6g} Pa", e)
                                    : std::string("mean of the two types"),
                            bmodel.breaking_stretch(i, j));
        continue;
      }
      if (type2mat[i] == type2mat[j]) continue;
      mesg += fmt::format(
          "  types {}-{} inter-layer: c0 = {:.6g} (halves {:.6g} + {:.6g}), "
          "s0 halves {:.6g} / {:.6g}, breaks together at s = {:.6g} ({})\n",
          i, j, bmodel.peak_modulus(i, j),
          0.5 * PeriShale::conical_c0(dim_model, materials[type2mat[i]].youngs_modulus, delta),
          0.5 * PeriShale::conical_c0(dim_model, materials[type2mat[j]].youngs_modulus, delta),
          bmodel.half_stretch_i(i, j), bmodel.half_stretch_j(i, j), bmodel.breaking_stretch(i, j),
          PeriShale::interlayer_rule_name(rule));
    }
  utils::logmesg(lmp, mesg);
}

/* ----------------------------------------------------------------------
   warn if particle densities differ from the materials' densities
------------------------------------------------------------------------- */

void PairPeriShale::check_densities()
{
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  const double *rmass = atom->rmass;
  int bad = 0, badtype = 0;
  double badval = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!has_material(type[i])) continue;
    const double rho = materials[type2mat[type[i]]].density;
    if (rho > 0.0 && fabs(rmass[i] - rho) > 1.0e-6 * rho) {
      if (!bad) {
        badtype = type[i];
        badval = rmass[i];
      }
      bad++;
    }
  }
  int allbad = 0;
  MPI_Allreduce(&bad, &allbad, 1, MPI_INT, MPI_SUM, world);
  if (allbad && comm->me == 0) {
    if (bad)
      error->warning(
          FLERR,
          "Pair peri/shale: {} particles have a density that differs from their "
          "material's (e.g. type {}: {} vs {} kg/m^3); set it with 'set type {} density'",
          allbad, badtype, badval, materials[type2mat[badtype]].density, badtype);
    else
      error->warning(FLERR,
                     "Pair peri/shale: {} particles have a density that differs from their "
                     "material's",
                     allbad);
  }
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
  const double v = all / static_cast<double>(atom->natoms);
  const double expect = (domain->dimension == 2) ? dx * dx * thick : dx * dx * dx;
  const double ratio = v / expect;
  if (ratio > 10.0 || ratio < 0.1)
    error->all(FLERR,
               "Pair peri/shale: mean particle volume {:.6g} m^3 is {:.3g} times the lattice "
               "cell {:.6g} m^3 (spacing {:.6g} m{}); set the volume with 'set ... volume' "
               "(dx^2 times the thickness in 2d, dx^3 in 3d)",
               v, ratio, expect, dx, domain->dimension == 2 ? " times the thickness" : "");
  if (reported) return;
  if (comm->me == 0 && fabs(ratio - 1.0) > 0.01)
    error->warning(FLERR,
                   "Pair peri/shale: mean particle volume {:.6g} m^3 differs from the "
                   "lattice cell {:.6g} m^3 (spacing {:.6g} m{}); check 'set ... volume'",
                   v, expect, dx, domain->dimension == 2 ? " times the thickness" : "");
}

/* ----------------------------------------------------------------------
   the horizon must hold a family: m = delta/dx of at least
   PeriShale::MIN_HORIZON_RATIO (dx from the lattice or the particle volumes)
------------------------------------------------------------------------- */

void PairPeriShale::check_resolution()
{
  const double dx = grid_spacing();
  if (!(dx > 0.0)) return;
  const double m = delta / dx;
  if (m < PeriShale::MIN_HORIZON_RATIO * (1.0 - 1.0e-6))
    error->all(FLERR,
               "Pair style peri/shale: horizon {:.6g} m is m = {:.4g} particle spacings (dx = "
               "{:.6g} m); m must be at least {} (3 to 4 is usual): with fewer, most bonds sit "
               "near the horizon, where the conical micro-modulus vanishes, and the body is far "
               "softer than E",
               delta, m, dx, PeriShale::MIN_HORIZON_RATIO);
}

/* ----------------------------------------------------------------------
   materials far outside rock, glass, ceramics and metals in si units are
   most likely a unit slip (GPa for Pa): an error, unless check_units no
------------------------------------------------------------------------- */

void PairPeriShale::check_plausible_materials()
{
  for (int i = 1; i <= atom->ntypes; i++)
    for (int j = i + 1; j <= atom->ntypes; j++) {
      if (!bmodel.is_interface(i, j)) continue;
      const double g0 = bmodel.interface_fracture_energy(i, j);
      const double e = bmodel.interface_modulus(i, j);
      if (g0 < 1.0e-2 || g0 > 1.0e7)
        error->all(FLERR,
                   "Pair style peri/shale, interface {}-{}: G0 = {} J/m^2 is outside 0.01 to "
                   "1e7 J/m^2 (pair_style keyword check_units no accepts it)",
                   i, j, g0);
      if (e > 0.0 && (e < 1.0e6 || e > 1.0e13))
        error->all(FLERR,
                   "Pair style peri/shale, interface {}-{}: E = {} Pa is outside 1 MPa to 10 TPa "
                   "(si units take E in Pa; pair_style keyword check_units no accepts it)",
                   i, j, e);
    }
  for (int i = 1; i <= atom->ntypes; i++) {
    if (!has_material(i)) continue;
    const std::string why = PeriShale::implausible_in_si(materials[type2mat[i]]);
    if (!why.empty())
      error->all(FLERR,
                 "Pair style peri/shale, type {}: {} (pair_style keyword check_units no "
                 "accepts it)",
                 i, why);
  }
}

/* ---------------------------------------------------------------------- */

double PairPeriShale::bond_reach() const
{
  return delta + neighbor->skin;
}

/* ---------------------------------------------------------------------- */

double PairPeriShale::init_one(int /*i*/, int /*j*/)
{
  // bonds live in the family fix; the cutoff sizes the ghosts and, with
  // contact, the contact candidates' list (the ghosts then still reach the
  // horizon: init_style raises the communication cutoff)
  if (contact_flag) return MIN(family_cutoff(), contact_reach());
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
  r.put("layout", PeriShale::PAIR_RECORD_LAYOUT);
  r.put("horizon", delta);
  r.put("model", static_cast<int>(dim_model));
  r.put("model_set", model_set);
  r.put("interlayer", static_cast<int>(rule));
  r.put("thickness_box", thickness_box);
  r.put("thickness", thick_user);
  r.put("timestep_check", dtpolicy.check);
  r.put("timestep_safety", dtpolicy.safety);
  r.put("timestep_estimate", dtpolicy.estimate);
  r.put("contact", contact_flag);
  r.put("contact_scale", contact_scale);
  r.put("runaway", runaway);
  r.put("check_units", check_units);
  r.put("contact_dx", contact_dx);
  r.put("blocks", blocks_flag);
  return r;
}

void PairPeriShale::apply_settings(const PeriShale::Record &r)
{
  delta = r.value("horizon", 0.0);
  const int imodel = static_cast<int>(r.value("model", -1.0));
  const int irule = static_cast<int>(r.value("interlayer", -1.0));
  if (imodel < 0 || imodel > 2 || irule < 0 || irule > 2 || !(delta > 0.0))
    error->all(FLERR, "Pair style peri/shale: corrupt restart settings");
  dim_model = static_cast<Model>(imodel);
  rule = static_cast<PeriShale::InterlayerRule>(irule);
  model_set = static_cast<int>(r.value("model_set", 0.0));
  thickness_box = static_cast<int>(r.value("thickness_box", 1.0));
  thick_user = r.value("thickness", 0.0);
  dtpolicy.check = static_cast<int>(r.value("timestep_check", PairPeriShaleTimestep::CHECK_WARN));
  dtpolicy.safety = r.value("timestep_safety", 1.0);
  dtpolicy.estimate = static_cast<int>(r.value("timestep_estimate", 0.0));
  contact_flag = static_cast<int>(r.value("contact", 0.0));
  contact_scale = r.value("contact_scale", 15.0);
  runaway = r.value("runaway", 10.0);
  check_units = static_cast<int>(r.value("check_units", 1.0));
  contact_dx = r.value("contact_dx", 0.0);
  blocks_flag = static_cast<int>(r.value("blocks", 1.0));
}

PeriShale::Record PairPeriShale::restart_record() const
{
  PeriShale::Record r = settings_record();
  const int ntypes = atom->ntypes;
  r.put("materials", static_cast<double>(materials.size()));
  for (std::size_t m = 0; m < materials.size(); m++) {
    std::vector<double> v(PeriShale::MATERIAL_RECORD);
    PeriShale::material_to_record(materials[m], v.data());
    r.put("material." + std::to_string(m), v);
    r.put_text("material." + std::to_string(m) + ".name", materials[m].name);
  }
  std::vector<double> tmap, g0, e, set, ply;
  for (int i = 1; i <= ntypes; i++) {
    tmap.push_back(type2mat[i]);
    for (int j = 1; j <= ntypes; j++) {
      g0.push_back(bmodel.interface_fracture_energy(i, j));
      e.push_back(bmodel.interface_modulus(i, j));
    }
    const bool given = bmodel.ply_given(i);
    const PeriShale::BeddingInput in = given ? bmodel.ply_input(i) : PeriShale::BeddingInput();
    set.push_back(given ? 1.0 : 0.0);
    ply.insert(ply.end(),
               {in.angle_deg, in.e_normal, in.g0_along, in.nu12, in.normal[0], in.normal[1],
                in.normal[2]});
  }
  r.put("type_material", tmap);
  r.put("interface_g0", g0);
  r.put("interface_E", e);
  r.put("ply_set", set);
  r.put("ply", ply);
  return r;
}

void PairPeriShale::apply_materials(const PeriShale::Record &r)
{
  const int ntypes = atom->ntypes;
  const int n = static_cast<int>(r.value("materials", -1.0));
  if (n < 0 || n > 100000) error->all(FLERR, "Pair style peri/shale: corrupt restart materials");
  materials.assign(n, Material());
  for (int m = 0; m < n; m++) {
    const auto &v = r.values("material." + std::to_string(m));
    if (static_cast<int>(v.size()) != PeriShale::MATERIAL_RECORD)
      error->all(FLERR, "Pair style peri/shale: corrupt restart materials");
    materials[m].name = r.text("material." + std::to_string(m) + ".name");
    PeriShale::material_from_record(materials[m], v.data());
    try {
      PeriShale::validate_material(materials[m]);
    } catch (std::exception &e) {
      error->all(FLERR, "Pair style peri/shale: restart material {}: {}", materials[m].name,
                 e.what());
    }
  }
  const auto &tmap = r.values("type_material");
  const auto &g0 = r.values("interface_g0");
  const auto &e = r.values("interface_E");
  const auto &set = r.values("ply_set");
  const auto &ply = r.values("ply");
  const std::size_t nt = ntypes;
  if (tmap.size() != nt || g0.size() != nt * nt || e.size() != nt * nt || set.size() != nt ||
      ply.size() != 7 * nt)
    error->all(FLERR,
               "Pair style peri/shale: the restart file's type tables are for another number "
               "of types than {}",
               ntypes);
  for (int i = 1; i <= ntypes; i++) {
    type2mat[i] = static_cast<int>(tmap[i - 1]);
    if (type2mat[i] >= n || type2mat[i] < -1)
      error->all(FLERR, "Pair style peri/shale: corrupt restart type map");
    for (int j = 1; j <= ntypes; j++)
      if (j != i) bmodel.set_interface(i, j, g0[(i - 1) * nt + j - 1], e[(i - 1) * nt + j - 1]);
    if (!(set[i - 1] > 0.0)) continue;
    const double *v = &ply[7 * (i - 1)];
    PeriShale::BeddingInput in;
    in.angle_deg = v[0];
    in.e_normal = v[1];
    in.g0_along = v[2];
    in.nu12 = v[3];
    for (int d = 0; d < 3; d++) in.normal[d] = v[4 + d];
    bmodel.set_ply(i, in);
  }
  // (a NULL type is given too: it was, in the run that wrote the file)
  for (int i = 1; i <= ntypes; i++) type_given[i] = 1;
}

/* ----------------------------------------------------------------------
   the record on rank 0 from a tagged record or a file of an old layout,
   then on every rank (settings_only: a tagged record only)
------------------------------------------------------------------------- */

PeriShale::Record PairPeriShale::read_record(FILE *fp, bool settings_only)
{
  std::vector<char> bytes;
  if (comm->me == 0) {
    double head = 0.0;
    utils::sfread(FLERR, &head, sizeof(double), 1, fp, nullptr, error);
    if (PeriShale::Record::starts_record(reinterpret_cast<char *>(&head), 8)) {
      std::uint32_t len = 0;
      utils::sfread(FLERR, &len, sizeof(len), 1, fp, nullptr, error);
      if (len < 16 || len > (1u << 30))
        error->one(FLERR, "Pair style peri/shale: corrupt restart record of {} bytes", len);
      bytes.resize(len);
      std::memcpy(bytes.data(), &head, 8);
      std::memcpy(bytes.data() + 8, &len, 4);
      utils::sfread(FLERR, bytes.data() + 12, 1, len - 12, fp, nullptr, error);
    } else if (settings_only) {
      error->one(FLERR, "Pair style peri/shale: restart settings of an old layout");
    } else {
      auto read = [&](void *ptr, std::size_t size, std::size_t count) {
        utils::sfread(FLERR, ptr, size, count, fp, nullptr, error);
      };
      try {
        bytes = PeriShale::read_pair_layouts_1_to_3(head, atom->ntypes, read).bytes();
      } catch (std::exception &e) {
        error->one(FLERR, "Pair style peri/shale: {}", e.what());
      }
    }
  }
  int len = static_cast<int>(bytes.size());
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  bytes.resize(len);
  MPI_Bcast(bytes.data(), len, MPI_CHAR, 0, world);
  try {
    return PeriShale::Record::parse(bytes.data(), bytes.size());
  } catch (std::exception &e) {
    error->all(FLERR, "Pair style peri/shale: corrupt restart record: {}", e.what());
  }
  return {};
}

void PairPeriShale::write_restart_settings(FILE *fp)
{
  const std::vector<char> bytes = settings_record().bytes();
  fwrite(bytes.data(), 1, bytes.size(), fp);
}

void PairPeriShale::read_restart_settings(FILE *fp)
{
  apply_settings(read_record(fp, true));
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
  const PeriShale::Record r = read_record(fp, false);
  apply_settings(r);
  allocate();
  apply_materials(r);
}

/* ----------------------------------------------------------------------
   one material from rank 0 to every rank (name, then its record)
------------------------------------------------------------------------- */

void PairPeriShale::bcast_material(PeriShale::Material &m)
{
  int len = m.name.size();
  MPI_Bcast(&len, 1, MPI_INT, 0, world);
  std::vector<char> buf(m.name.begin(), m.name.end());
  buf.resize(len);
  MPI_Bcast(buf.data(), len, MPI_CHAR, 0, world);
  m.name.assign(buf.begin(), buf.end());
  double v[PeriShale::MATERIAL_RECORD];
  PeriShale::material_to_record(m, v);
  MPI_Bcast(v, PeriShale::MATERIAL_RECORD, MPI_DOUBLE, 0, world);
  PeriShale::material_from_record(m, v);
}

/* ---------------------------------------------------------------------- */

void *PairPeriShale::extract(const char *str, int &dim)
{
  dim = 0;
  if (strcmp(str, "horizon") == 0) return (void *) &delta;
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
  c.contact_reach = contact_flag ? contact_reach() : -1.0;
  c.contact_scale = contact_scale;
  return c;
}

/* ---------------------------------------------------------------------- */

bool PairPeriShale::blocks_step(int evflag_now)
{
  return blocks.step(blocks_active(), bonds, bmodel.min_breaking_stretches(), evflag_now);
}

/* ---------------------------------------------------------------------- */

double PairPeriShale::memory_usage()
{
  const double n = atom->ntypes + 1;
  return 8.0 * n * n * sizeof(double) + 4.0 * n * sizeof(double *) + contact.memory_usage() +
      blocks.memory_usage();
}

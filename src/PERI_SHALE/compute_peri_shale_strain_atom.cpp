/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "compute_peri_shale_strain_atom.h"

#include "atom.h"
#include "domain.h"
#include "error.h"
#include "fix_peri_shale_bonds.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "pair_peri_shale.h"
#include "peri_shale_strain.h"
#include "update.h"

using namespace LAMMPS_NS;

static constexpr int NCOLS = 13;

/* ---------------------------------------------------------------------- */

ComputePeriShaleStrainAtom::ComputePeriShaleStrainAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), values(nullptr), bonds(nullptr), pair(nullptr)
{
  if (narg != 3) error->all(FLERR, "Compute {} takes no arguments after the group", style);
  peratom_flag = 1;
  size_peratom_cols = NCOLS;
}

ComputePeriShaleStrainAtom::~ComputePeriShaleStrainAtom()
{
  memory->destroy(values);
}

/* ---------------------------------------------------------------------- */

void ComputePeriShaleStrainAtom::init()
{
  bonds = FixPeriShaleBonds::find(lmp, fmt::format("Compute {}", style));
  pair = PairPeriShale::find(lmp, fmt::format("Compute {}", style));
}

/* ----------------------------------------------------------------------
   columns: strain xx yy zz xy xz yz, stress xx yy zz xy xz yz, von Mises
------------------------------------------------------------------------- */

void ComputePeriShaleStrainAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    memory->destroy(values);
    nmax = atom->nmax;
    memory->create(values, nmax, NCOLS, "peri/shale/strain/atom:values");
    array_atom = values;
  }
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const int *type = atom->type;
  const double *vfrac = atom->vfrac;
  double **x = atom->x;
  double **x0 = atom->x0;
  const int *npartner = bonds->npartner_of();
  int *const *jlocal = bonds->current_partner_index("Compute peri/shale/strain/atom");
  const double delta = pair->horizon();
  const int dim = domain->dimension;

  for (int i = 0; i < nlocal; i++) {
    for (int c = 0; c < NCOLS; c++) values[i][c] = 0.0;
    if (!(mask[i] & groupbit) || !bonds->built() || !pair->has_material(type[i])) continue;
    PeriShale::ShapeTensor shape(dim);
    for (int k = 0; k < npartner[i]; k++) {
      const int j = jlocal[i][k];
      if (j < 0) continue;
      double d0[3] = {x0[j][0] - x0[i][0], x0[j][1] - x0[i][1], x0[j][2] - x0[i][2]};
      bonds->reference_minimum_image(d0);
      const Eigen::Vector3d xi(d0[0], d0[1], d0[2]);
      const Eigen::Vector3d y(x[j][0] - x[i][0], x[j][1] - x[i][1], x[j][2] - x[i][2]);
      // conical influence, like the micro-modulus
      shape.add_bond(xi, y, PeriShale::conical_shape(xi.norm(), delta) * vfrac[j]);
    }
    Eigen::Matrix3d F;
    if (!shape.deformation_gradient(F)) continue;
    const Eigen::Matrix3d eps = PeriShale::small_strain(F);
    const Eigen::Matrix3d sig =
        PeriShale::hooke_stress(pair->model(), pair->youngs_modulus_of(type[i]), eps);
    const int idx[6][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};
    for (int c = 0; c < 6; c++) {
      values[i][c] = eps(idx[c][0], idx[c][1]);
      values[i][6 + c] = sig(idx[c][0], idx[c][1]);
    }
    values[i][12] = PeriShale::von_mises(sig);
  }
}

/* ---------------------------------------------------------------------- */

double ComputePeriShaleStrainAtom::memory_usage()
{
  return static_cast<double>(NCOLS) * nmax * sizeof(double);
}

/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   What pair peri/shale reads from files (see pair_peri_shale_files.h).
------------------------------------------------------------------------- */

#include "pair_peri_shale_files.h"

#include "comm.h"
#include "error.h"
#include "peri_shale_pair_input.h"
#include "peri_shale_pair_record.h"
#include "potential_file_reader.h"

#include <cstdint>
#include <cstring>
#include <exception>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   read the material file on rank 0, broadcast its materials
------------------------------------------------------------------------- */

std::vector<PeriShale::Material> PairPeriShaleFiles::read_materials(const std::string &file)
{
  std::vector<PeriShale::Material> found;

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
        PeriShale::add_material_entry(found, line);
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
  return found;
}

/* ----------------------------------------------------------------------
   one material from rank 0 to every rank (name, then its record)
------------------------------------------------------------------------- */

void PairPeriShaleFiles::bcast_material(PeriShale::Material &m)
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
  double extra[5] = {m.strength, m.weibull_modulus, m.weibull_strength, m.poisson_given ? 1.0 : 0.0,
                     m.poisson};
  MPI_Bcast(extra, 5, MPI_DOUBLE, 0, world);
  m.strength = extra[0];
  m.weibull_modulus = extra[1];
  m.weibull_strength = extra[2];
  m.poisson_given = extra[3] > 0.5;
  m.poisson = extra[4];
}

/* ----------------------------------------------------------------------
   the record on rank 0 from a tagged record or a file of an old layout,
   then on every rank
------------------------------------------------------------------------- */

PeriShale::Record PairPeriShaleFiles::read_record(FILE *fp, bool settings_only, int ntypes)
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
        bytes = PeriShale::read_pair_layouts_1_to_3(head, ntypes, read).bytes();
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

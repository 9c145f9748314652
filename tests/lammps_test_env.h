// PERI_SHALE tests: a small harness around a LAMMPS instance.
#ifndef PERI_SHALE_LAMMPS_TEST_ENV_H
#define PERI_SHALE_LAMMPS_TEST_ENV_H

#include "lammps.h"
#include "lmptype.h"

#include <mpi.h>

#include <array>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS {
class PairPeriShale;
class FixPeriShaleBonds;
}    // namespace LAMMPS_NS

namespace PeriShaleTest {

// rank and size of MPI_COMM_WORLD, set by lammps_test_mpi_main.cpp (the
// main() of the programs started by mpirun)
extern int mpi_me, mpi_nprocs;

// the larger of a running maximum and a new difference, where a NaN wins
// and stays: std::max(worst, NaN) keeps worst, so a comparison of NaN
// positions would pass as a perfect match
inline double worst_of(double worst, double d)
{
  return (d > worst || d != d) && worst == worst ? d : worst;
}

// path of the package's material file
std::string potential_file();
// a writable scratch directory for the tests
std::string scratch_dir();

// One LAMMPS instance on a communicator, quiet unless PERI_SHALE_TEST_VERBOSE is set.
class Lammps {
 public:
  explicit Lammps(MPI_Comm comm = MPI_COMM_WORLD, const std::string &logfile = "none");
  ~Lammps();
  Lammps(const Lammps &) = delete;
  Lammps &operator=(const Lammps &) = delete;

  void cmd(const std::string &line);
  void cmds(const std::vector<std::string> &lines);
  // value of an equal-style expression, e.g. "c_nb[1]" or "pe"
  double eval(const std::string &expr);
  LAMMPS_NS::LAMMPS *lmp;
};

// The commands of a 2D square-lattice plate of nx x ny particles with
// spacing dx (m), horizon delta, thickness h = z box length in lattice units
// times dx; boundary "p p p" or "s s p".
std::vector<std::string> plate_2d(int nx, int ny, double dx, double delta,
                                  const std::string &boundary, int ntypes = 1,
                                  const std::string &pair_extra = "");

// The commands of a 3D simple cubic block of n x n x n particles with spacing
// dx (m), horizon delta; boundary e.g. "p p p" or "s s s".
std::vector<std::string> cube_3d(int n, double dx, double delta, const std::string &boundary,
                                 const std::string &pair_extra = "");

// A plate of nx x ny particles (dx = 0.5 mm, m = 4, Longmaxi shale,
// shrink-wrapped) whose left 12 columns start opening at +-v m/s about
// y = 8 spacings, so a crack runs into it: the commands up to fix nve.
std::vector<std::string> opening_plate(int nx, int ny, double v,
                                       const std::string &pair_extra = "");

// A row of collinear cracks for the fluid tests: half-length a = na dx,
// period 2b = 4a (periodic in x), centred in a plate of height 4b with free
// edges, dx = 0.5 mm, m = 4, Longmaxi shale, the crack's bonds created
// broken (its ends 1e-4 dx beyond -+a, off the points where bonds cross its
// line); pair_extra is appended to the pair_style line. The commands up to
// (not including) the fluid fix, and that fix's line for `control`
// ("pressure 1e6", "rate 4e-4") with the injection point at the centre.
std::vector<std::string> fluid_strip(int na, const std::string &pair_extra = "");
std::string fluid_fix(int na, const std::string &control, const std::string &id = "fl");

// The per-particle bond summary that the kernel keeps up to date (broken
// entries, intact entries with a present partner, their volume) against a
// recount of this rank's bond lists: the particles where a count differs or
// the volume differs by more than 1e-13 of the particle's own volume, the
// worst volume difference (in particle volumes), and the broken entries.
struct BondSummaryCheck {
  long mismatches = 0;
  double worst_volume = 0.0;
  long broken_entries = 0;
};
BondSummaryCheck check_bond_summary(LAMMPS_NS::LAMMPS *lmp);

// Gather the vectors of all ranks of `comm` on its rank 0 (in rank order);
// the other ranks get an empty vector.
template <class T>
std::vector<T> gather_to_root(const std::vector<T> &local, MPI_Datatype type, MPI_Comm comm)
{
  int rank, size;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  int n = static_cast<int>(local.size());
  std::vector<int> counts(size), displs(size);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  int total = 0;
  for (int r = 0; r < size; r++) {
    displs[r] = total;
    total += counts[r];
  }
  std::vector<T> all(rank == 0 ? total : 0);
  MPI_Gatherv(local.data(), n, type, all.data(), counts.data(), displs.data(), type, 0, comm);
  return all;
}

// The pair style and the bond fix of an instance (nullptr when absent).
LAMMPS_NS::PairPeriShale *pair_of(Lammps &l);
LAMMPS_NS::FixPeriShaleBonds *bonds_of(Lammps &l);

// Positions and velocities by atom ID, and the broken bonds as ID pairs, of
// this rank's particles: for bitwise comparisons of two runs in one process.
struct TaggedState {
  std::map<LAMMPS_NS::tagint, std::array<double, 6>> atoms;
  std::set<std::pair<LAMMPS_NS::tagint, LAMMPS_NS::tagint>> broken;
};
TaggedState tagged_snapshot(Lammps &l);

// The edge-notched 30 x 30 mm tension plate of the bedding tests (60 x 60
// particles, m = 4, notch from the left edge to x = 10 mm at y = 15.25 mm,
// step traction `load` on the top and bottom rows, 500 steps), with
// `materials` the pair_coeff lines and `before` commands after create_box
// (e.g. laying plies): it runs, and returns the mean slope |y - y_tip| /
// (x - x_tip) of the particles more than 2 mm ahead of the notch tip with
// grown damage above 0.35 (their number in *n).
double notched_plate_crack_slope(const std::vector<std::string> &before,
                                 const std::vector<std::string> &materials, double load, int ntypes,
                                 long *n);

// Run `setup`, then expect `bad` to fail with a LAMMPS error whose message
// contains every one of `needles`. Returns the message.
std::string expect_error(const std::vector<std::string> &setup, const std::string &bad,
                         const std::vector<std::string> &needles);

}    // namespace PeriShaleTest

#endif

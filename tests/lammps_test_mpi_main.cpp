// main() of the PERI_SHALE test programs started by mpirun: MPI around
// GoogleTest, results printed by rank 0 only, and a test fails on every
// rank if it failed on one.
#include "lammps_test_env.h"

#include "gtest/gtest.h"

#include <mpi.h>

namespace PeriShaleTest {
int mpi_me = 0, mpi_nprocs = 1;
}

int main(int argc, char **argv)
{
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &PeriShaleTest::mpi_me);
  MPI_Comm_size(MPI_COMM_WORLD, &PeriShaleTest::mpi_nprocs);
  ::testing::InitGoogleTest(&argc, argv);
  if (PeriShaleTest::mpi_me != 0) {
    auto &listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  int rc = RUN_ALL_TESTS();
  MPI_Allreduce(MPI_IN_PLACE, &rc, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return rc;
}

/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The bond blocks with AVX2 (four doubles per vector). CMakeLists.txt
   compiles this file with -mavx2 on x86-64; the dispatcher uses it only on
   CPUs that have AVX2. Without the flag it holds the generic code.
------------------------------------------------------------------------- */

#include "peri_shale_bond_blocks_impl.h"

#if defined(__AVX2__)
PERI_SHALE_BLOCK_VARIANTS(avx2, 4)
bool PeriShale::bond_block_avx2_compiled()
{
  return true;
}
#else
PERI_SHALE_BLOCK_VARIANTS(avx2, 2)
bool PeriShale::bond_block_avx2_compiled()
{
  return false;
}
#endif

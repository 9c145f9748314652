/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The bond blocks with AVX-512 (eight doubles per vector). CMakeLists.txt
   compiles this file with -mavx512f on x86-64; the dispatcher uses it only
   on CPUs that have AVX-512F. Without the flag it holds the generic code.
------------------------------------------------------------------------- */

#include "peri_shale_bond_blocks_impl.h"

#if defined(__AVX512F__)
PERI_SHALE_BLOCK_VARIANTS(avx512, 8)
bool PeriShale::bond_block_avx512_compiled()
{
  return true;
}
#else
PERI_SHALE_BLOCK_VARIANTS(avx512, 2)
bool PeriShale::bond_block_avx512_compiled()
{
  return false;
}
#endif

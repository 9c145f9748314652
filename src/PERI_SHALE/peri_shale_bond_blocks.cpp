/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.

   The bond blocks' baseline variant (two doubles per vector: SSE2 on
   x86-64, the generic vectors elsewhere) and the runtime dispatch.
------------------------------------------------------------------------- */

#include "peri_shale_bond_blocks_impl.h"

#include <cstring>

PERI_SHALE_BLOCK_VARIANTS(default, 2)

namespace PeriShale {

namespace {
  bool cpu_has(const char *isa)
  {
#if defined(__x86_64__) && defined(__GNUC__)
    if (!std::strcmp(isa, "avx512f")) return __builtin_cpu_supports("avx512f");
    if (!std::strcmp(isa, "avx2")) return __builtin_cpu_supports("avx2");
#endif
    return !std::strcmp(isa, "default");
  }
}    // namespace

BondBlockKernel bond_block_kernel(int dimension, const char *isa)
{
  if (!cpu_has(isa)) return nullptr;
  const bool two = (dimension == 2);
  if (!std::strcmp(isa, "avx512f"))
    return bond_block_avx512_compiled()
        ? (two ? bond_block_force_2d_avx512 : bond_block_force_3d_avx512)
        : nullptr;
  if (!std::strcmp(isa, "avx2"))
    return bond_block_avx2_compiled() ? (two ? bond_block_force_2d_avx2 : bond_block_force_3d_avx2)
                                      : nullptr;
  return two ? bond_block_force_2d_default : bond_block_force_3d_default;
}

const char *bond_block_isa()
{
  for (const char *isa : {"avx512f", "avx2"})
    if (bond_block_kernel(2, isa)) return isa;
  return "default";
}

BondBlockKernel bond_block_kernel(int dimension)
{
  return bond_block_kernel(dimension, bond_block_isa());
}

}    // namespace PeriShale

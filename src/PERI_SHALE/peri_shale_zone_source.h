/* -*- c++ -*- ----------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#ifndef LMP_PERI_SHALE_ZONE_SOURCE_H
#define LMP_PERI_SHALE_ZONE_SOURCE_H

namespace LAMMPS_NS {

// A fix that marks particles whose bonds never break (fix peri/shale/load's
// no-fail zone). The bond fix finds such fixes among all fixes and reads
// their zones through this interface only, so it depends on no fix style.
class PeriShaleZoneSource {
 public:
  // (noexcept(false) as LAMMPS's Fix destructor, which a load fix also overrides)
  virtual ~PeriShaleZoneSource() noexcept(false) = default;
  // called at every setup once the families exist: mark the zone from the
  // reference families if it is not marked yet (it is fixed from then on)
  virtual void mark_zone(class FixPeriShaleBonds *bonds) = 0;
  // per local atom: 1 inside the zone; nullptr when there is no zone
  virtual const int *zone_flags() const = 0;
};

}    // namespace LAMMPS_NS

#endif

/* ----------------------------------------------------------------------
   PERI_SHALE: bond-based peridynamics for layered rock, a LAMMPS package.
------------------------------------------------------------------------- */

#include "peri_shale_row_records.h"

#include "peri_shale_entry_constants.h"

using namespace LAMMPS_NS;

int PeriShaleRowRecords::size(int flag, int n) const
{
  return 2 + store.row_record_size(flag) + PeriShalePartnerLinks::id_words(n) +
      n * store.entry_record_size(flag);
}

int PeriShaleRowRecords::pack(const PeriShaleLinkRows &rows, int i, int flag, double *buf) const
{
  int m = 0;
  buf[m++] = rows.npartner[i];
  m += store.pack_row_fields(i, flag, buf + m);
  buf[m++] = ubuf(rows.tag0[i]).d;
  m += links.pack_ids(rows, i, buf + m);
  m += store.pack_entry_fields(i, flag, rows.npartner[i], buf + m);
  return m;
}

int PeriShaleRowRecords::unpack(const PeriShaleLinkRows &rows, int i, int flag, const double *buf,
                                int format)
{
  const int n = entries(buf);
  int m = 1;
  store.clear_row(i);
  rows.npartner[i] = n;
  m += store.unpack_row_fields(i, flag, buf + m);
  rows.tag0[i] = (tagint) ubuf(buf[m++]).i;
  if (format >= 5) {
    m += links.unpack_ids(rows, i, n, buf + m);
    return m + store.unpack_entry_fields(i, flag, n, buf + m);
  }
  for (int k = 0; k < n; k++) {
    rows.link[i][k] = static_cast<int>(ubuf(buf[m++]).i);
    rows.constants->set_xi(i, k, buf[m++]);
  }
  return m;
}

std::string PeriShaleRowRecords::field_names(int flag) const
{
  std::string names;
  for (const auto &n : store.row_record_names(flag)) names += (names.empty() ? "" : " ") + n;
  for (const auto &n : store.entry_record_names(flag)) names += (names.empty() ? "" : " ") + n;
  return names;
}

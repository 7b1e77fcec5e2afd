/* ----------------------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers
------------------------------------------------------------------------- */

#include "plantcell_stage_report.h"

#include <algorithm>

#include "fmt/format.h"

namespace PlantCell {

bool StageReport::open(const std::string &file, const std::string &fix_id)
{
  fp = fopen(file.c_str(), "w");
  if (!fp) return false;
  fmt::print(fp,
             "# fix plantcell/drying {}: one row per stage; ratios to the fresh state; "
             "turgor in pressure units; density in mass/volume; dmin/spacing = smallest group "
             "pair distance over sqrt(cell area per group particle); walltime in s\n",
             fix_id);
  for (int c = 0; c < StageCol::COUNT; c++)
    fmt::print(fp, "{}{}", c ? "," : "", STAGE_COLUMNS[c].name);
  fmt::print(fp, "\n");
  fflush(fp);
  return true;
}

void StageReport::close()
{
  if (fp) fclose(fp);
  fp = nullptr;
}

void StageReport::add(const Row &row)
{
  rows.insert(rows.end(), row, row + StageCol::COUNT);
  write(row);
}

void StageReport::write(const double *row)
{
  if (!fp) return;
  for (int c = 0; c < StageCol::COUNT; c++) fmt::print(fp, "{}{:.10g}", c ? "," : "", row[c]);
  fmt::print(fp, "\n");
  fflush(fp);
}

std::string StageReport::progress(const Row &row, int nstages) const
{
  using C = StageCol;
  // wall time of the stages finished so far (this row included if it was added); what is left
  // is estimated from their mean, stage for stage
  double elapsed = 0.0;
  int finished = 0;
  for (int s = 0; s < count(); s++) elapsed += value(s, C::WALL_TIME), finished++;
  if (finished == 0 || value(finished - 1, C::STAGE) != row[C::STAGE])
    elapsed += row[C::WALL_TIME], finished++;
  const int left = std::max(0, nstages - (int) row[C::STAGE]);
  return fmt::format("Drying stage {}/{} x = {}: {} after {} steps ({:.3g} s): A/A0 {:.5f} D/D0 "
                     "{:.5f} P/P0 {:.5f} R/R0 {:.5f} turgor {:.4g} consistency {:.4g} leaks {} "
                     "dmin/spacing {:.3f} A_t/A_t0 {:.5f} porosity {:.4f} broken {}; elapsed "
                     "{:.0f} s, about {:.0f} s to go\n",
                     row[C::STAGE], nstages, row[C::MOISTURE],
                     row[C::CONVERGED] != 0.0 ? "converged" : "step cap", row[C::STEPS],
                     row[C::WALL_TIME], row[C::AREA_RATIO], row[C::DIAMETER_RATIO],
                     row[C::PERIMETER_RATIO], row[C::ROUNDNESS_RATIO], row[C::TURGOR],
                     row[C::CONSISTENCY], row[C::LEAKS], row[C::MIN_DISTANCE],
                     row[C::TISSUE_AREA_RATIO], row[C::POROSITY], row[C::BROKEN], elapsed,
                     left * elapsed / finished);
}

void StageReport::pack(std::vector<double> &buf) const
{
  buf.push_back((double) StageCol::COUNT);
  buf.push_back((double) count());
  buf.insert(buf.end(), rows.begin(), rows.end());
}

bool StageReport::unpack(const double *buf, size_t &k)
{
  const int ncolumns = (int) buf[k++];
  const size_t nrows = (size_t) buf[k++];
  if (ncolumns != StageCol::COUNT) return false;
  rows.assign(buf + k, buf + k + nrows * StageCol::COUNT);
  k += nrows * StageCol::COUNT;
  for (size_t r = 0; r < rows.size(); r += StageCol::COUNT) write(&rows[r]);
  return true;
}

}    // namespace PlantCell

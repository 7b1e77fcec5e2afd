/* -*- c++ -*- ----------------------------------------------------------
   USER-PLANTCELL package for LAMMPS (https://www.lammps.org/): plant tissue drying with SPH + DEM.
   Distributed under the GNU General Public License, version 2 (as LAMMPS is).
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: USER-PLANTCELL developers

   The stage rows of fix plantcell/drying (columns: plantcell_columns.h, StageCol): kept for the
   global array, written to the CSV file (a comment line, the header of column names, one line
   per stage) and packed into restart records. No LAMMPS here.
------------------------------------------------------------------------- */

#ifndef LMP_PLANTCELL_STAGE_REPORT_H
#define LMP_PLANTCELL_STAGE_REPORT_H

#include "plantcell_columns.h"

#include <cstdio>
#include <string>
#include <vector>

namespace PlantCell {

class StageReport {
 public:
  using Row = double[StageCol::COUNT];

  ~StageReport() { close(); }
  // the CSV file of fix `fix_id` (written by one rank only: open it there)
  bool open(const std::string &file, const std::string &fix_id);
  void close();

  void add(const Row &row);
  int count() const { return (int) rows.size() / StageCol::COUNT; }
  // column c of stage s (0-based), 0 for stages not finished
  double value(int s, int c) const
  {
    const size_t k = (size_t) s * StageCol::COUNT + c;
    return k < rows.size() ? rows[k] : 0.0;
  }
  // column c of the last finished row (0 before the first)
  double last(int c) const { return rows.empty() ? 0.0 : rows[rows.size() - StageCol::COUNT + c]; }
  // the progress line of a finished row for the log
  std::string progress(const Row &row, int nstages) const;

  // restart record: the column count, the row count, the rows
  void pack(std::vector<double> &buf) const;
  // reads what pack() wrote at buf[k...], advancing k; the rows are written to the file again
  // (a continued run's file holds every stage); false if the column count differs
  bool unpack(const double *buf, size_t &k);

 private:
  std::vector<double> rows;    // StageCol::COUNT per finished stage
  FILE *fp = nullptr;
  void write(const double *row);
};

}    // namespace PlantCell

#endif

// The output columns of compute plantcell/cell and fix plantcell/drying are defined once
// (plantcell_columns.h); their doc pages list them from that table: every column, in order, as
// " k. ``name`` (unit): description" (the compute's with its cluster reduction). A column added
// to a table fails this test until the doc page lists it.
#include "plantcell_columns.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

using namespace PlantCell;

namespace {
std::string read(const std::string &page)
{
  std::ifstream in(std::string(PLANTCELL_SOURCE_DIR) + "/doc/src/" + page);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string item(int k, const ColumnInfo &c)
{
  std::string line = " " + std::to_string(k + 1) + ". ``" + c.name + "``";
  if (*c.unit) line += " (" + std::string(c.unit) + ")";
  return line + ": " + c.description;
}

const char *reduction_text(Reduction r)
{
  switch (r) {
    case Reduction::SUM: return "sum over the cells";
    case Reduction::MAX_FLUID: return "largest over the cells with fluid";
    case Reduction::MIN_FLUID: return "smallest over the cells with fluid";
    case Reduction::MEAN_FLUID: return "mean over the fluid particles";
    default: return "mean over the cells with a wall ring";
  }
}

// every line in order; on failure the expected block, ready to paste
void expect_listed(const std::string &page, const std::string &block)
{
  const std::string text = read(page);
  ASSERT_FALSE(text.empty()) << page;
  size_t at = 0;
  std::istringstream lines(block);
  std::string line;
  bool ok = true;
  while (std::getline(lines, line)) {
    const size_t found = text.find(line + "\n", at);
    if (found == std::string::npos) {
      ok = false;
      break;
    }
    at = found + line.size();
  }
  EXPECT_TRUE(ok) << page << " must list the columns as:\n" << block;
}
}    // namespace

TEST(ColumnsDoc, ComputeCellPageListsEveryColumn)
{
  std::string block;
  for (int k = 0; k < CellCol::COUNT; k++)
    block += item(k, CELL_COLUMNS[k].info) + "; cluster value: " +
        reduction_text(CELL_COLUMNS[k].reduction) + "\n";
  expect_listed("compute_plantcell_cell.rst", block);
}

TEST(ColumnsDoc, DryingFixPageListsEveryColumn)
{
  std::string block;
  for (int k = 0; k < StageCol::COUNT; k++) block += item(k, STAGE_COLUMNS[k]) + "\n";
  expect_listed("fix_plantcell_drying.rst", block);
}

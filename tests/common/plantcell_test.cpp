#include "plantcell_test.h"

#include "compute.h"
#include "fix.h"
#include "fmt/format.h"
#include "update.h"
#include "variable.h"

#include <cstdlib>
#include <cstring>

using namespace LAMMPS_NS;

namespace PlantCellTest {

int rank()
{
  int me;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me;
}

int nranks()
{
  int n;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

LAMMPS *LammpsTest::make_lammps(MPI_Comm comm)
{
  const bool verbose = std::getenv("PLANTCELL_TEST_VERBOSE") != nullptr;
  std::vector<std::string> args = {"plantcell_test", "-nocite", "-log", "none", "-echo", "screen"};
  if (!verbose) {
    args.emplace_back("-screen");
    args.emplace_back("none");
  }
  std::vector<char *> argv;
  for (auto &a : args) argv.push_back(&a[0]);
  return new LAMMPS((int) argv.size(), argv.data(), comm);
}

void LammpsTest::SetUp()
{
  lmp.reset(make_lammps(MPI_COMM_WORLD));
}

void LammpsTest::TearDown()
{
  lmp.reset();
}

void LammpsTest::command(const std::string &lines)
{
  run_commands(lmp.get(), lines);
}

std::map<long, double> LammpsTest::peratom_by_tag(const std::string &name, int column)
{
  return gather_by_tag(lmp.get(), name, column);
}

void run_commands(LAMMPS *lmp, const std::string &lines)
{
  size_t start = 0;
  while (start <= lines.size()) {
    size_t end = lines.find('\n', start);
    if (end == std::string::npos) end = lines.size();
    const std::string line = lines.substr(start, end - start);
    if (line.find_first_not_of(" \t") != std::string::npos) lmp->input->one(line);
    start = end + 1;
  }
}

std::map<long, double> gather_by_tag(LAMMPS *lmp, const std::string &name, int column)
{
  MPI_Comm world = lmp->world;
  int nprocs;
  MPI_Comm_size(world, &nprocs);
  Atom *atom = lmp->atom;
  const int nlocal = atom->nlocal;
  std::vector<double> local(nlocal);
  if (name.rfind("c_", 0) == 0) {
    Compute *c = lmp->modify->compute[lmp->modify->find_compute(name.substr(2))];
    if (c->invoked_peratom != lmp->update->ntimestep) c->compute_peratom();
    for (int i = 0; i < nlocal; i++)
      local[i] = c->size_peratom_cols ? c->array_atom[i][column] : c->vector_atom[i];
  } else if (name.rfind("f_", 0) == 0) {
    Fix *f = lmp->modify->fix[lmp->modify->find_fix(name.substr(2))];
    for (int i = 0; i < nlocal; i++)
      local[i] = f->size_peratom_cols ? f->array_atom[i][column] : f->vector_atom[i];
  } else if (name == "x" || name == "v" || name == "f") {
    double **a = name == "x" ? atom->x : (name == "v" ? atom->v : atom->f);
    for (int i = 0; i < nlocal; i++) local[i] = a[i][column];
  } else if (name == "rho") {
    for (int i = 0; i < nlocal; i++) local[i] = atom->rho[i];
  } else if (name == "rmass") {
    for (int i = 0; i < nlocal; i++) local[i] = atom->rmass[i];
  } else if (name == "drho") {
    for (int i = 0; i < nlocal; i++) local[i] = atom->drho[i];
  } else if (name == "mol") {
    for (int i = 0; i < nlocal; i++) local[i] = atom->molecule[i];
  } else if (name == "type") {
    for (int i = 0; i < nlocal; i++) local[i] = atom->type[i];
  } else {
    ADD_FAILURE() << "peratom_by_tag: unknown per-atom quantity " << name;
    return {};
  }
  // gather (tag, value) pairs from all ranks
  std::vector<double> mine(2 * nlocal);
  for (int i = 0; i < nlocal; i++) {
    mine[2 * i] = (double) atom->tag[i];
    mine[2 * i + 1] = local[i];
  }
  int n = (int) mine.size();
  std::vector<int> counts(nprocs), displs(nprocs);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  int total = 0;
  for (int r = 0; r < nprocs; r++) {
    displs[r] = total;
    total += counts[r];
  }
  std::vector<double> all(total);
  MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE,
                 world);
  std::map<long, double> result;
  for (int k = 0; k < total; k += 2) result[(long) all[k]] = all[k + 1];
  return result;
}

double LammpsTest::evaluate(const std::string &expression)
{
  command("variable plantcell_test_eval equal " + expression);
  return lmp->input->variable->compute_equal("v_plantcell_test_eval");
}

double LammpsTest::energy_force(long tag, int dim, double position, double h)
{
  const char *axis = dim == 0 ? "x" : (dim == 1 ? "y" : "z");
  auto energy_at = [&](double value) {
    command(fmt::format("set atom {} {} {:.17g}\nrun 0 post no", tag, axis, value));
    return evaluate("pe");
  };
  const double up = energy_at(position + h), down = energy_at(position - h);
  command(fmt::format("set atom {} {} {:.17g}", tag, axis, position));
  return -(up - down) / (2.0 * h);
}

std::string LammpsTest::error_of(const std::string &lines)
{
  try {
    command(lines);
  } catch (LAMMPSException &e) {
    return e.what();
  }
  return "";
}

}    // namespace PlantCellTest

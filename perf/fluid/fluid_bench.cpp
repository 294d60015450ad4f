// Fluid benchmarks: assembly throughput (elements/s, residual + Jacobian) and the
// Belos GMRES + Ifpack2 linear solve of the first Newton step of a Re = 100 cavity,
// against node count. CSV on stdout (rank 0) and in the file named by --csv=PATH.
//   mpirun -np R fluid_bench --kokkos-threads=T [--nodes=10000,50000] [--csv=out.csv]
//          [--prec=RILUK|SCHWARZ] [--fill=1]
#include <mpi.h>

#include <Kokkos_Core.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "scenes/fluid_cases.hpp"
#include "fluid/fluid_solver.hpp"

using namespace talus::fluid;

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  Kokkos::initialize(argc, argv);
  {
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    std::vector<long long> targets = {10000, 25000, 50000, 100000, 200000};
    std::string csv, prec = "RILUK";
    int fill = 1;
    for (int i = 1; i < argc; ++i) {
      std::string a = argv[i];
      if (a.rfind("--nodes=", 0) == 0) {
        targets.clear();
        std::stringstream ss(a.substr(8));
        std::string t;
        while (std::getline(ss, t, ',')) targets.push_back(std::stoll(t));
      } else if (a.rfind("--csv=", 0) == 0) {
        csv = a.substr(6);
      } else if (a.rfind("--prec=", 0) == 0) {
        prec = a.substr(7);
      } else if (a.rfind("--fill=", 0) == 0) {
        fill = std::stoi(a.substr(7));
      }
    }
    const int threads = Kokkos::DefaultExecutionSpace::concurrency();
    std::ostringstream out;
    out << "ranks,threads,nodes,elements,assembly_residual_s,assembly_full_s,elements_per_s,"
           "elements_per_s_per_core,prec,fill,prec_setup_s,krylov_its,krylov_solve_s,achieved_"
           "tol\n";
    for (long long target : targets) {
      // Structured unit square: nodes = (n + 1)^2.
      const int n = static_cast<int>(std::lround(std::sqrt(static_cast<double>(target)))) - 1;
      FluidConfig c = cases::cavity(n, 100, "belos");
      c.preconditioner = prec;
      c.ifpack2.set("fact: iluk level-of-fill", fill);
      if (prec == "SCHWARZ")
        c.ifpack2.sublist("schwarz: inner preconditioner parameters")
            .set("fact: iluk level-of-fill", fill);
      c.belos.set("Convergence Tolerance", 1e-8);
      c.belos.set("Maximum Iterations", 2000);
      c.nl_max_iterations = 1;  // one Newton step: one linear solve of the Stokes-like start
      FluidSolver s(c, MPI_COMM_WORLD);
      long long ne = s.num_elements_owned(), ne_all = 0;
      MPI_Allreduce(&ne, &ne_all, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
      s.time_assembly(true, 1);  // warm-up
      const double t_res = s.time_assembly(false, 5);
      const double t_full = s.time_assembly(true, 5);
      auto st = s.solve_steady();
      const double eps = ne_all / t_full;
      char line[512];
      std::snprintf(line, sizeof line,
                    "%d,%d,%lld,%lld,%.6f,%.6f,%.4g,%.4g,%s,%d,%.4f,%d,%.4f,%.3g\n", size, threads,
                    s.mesh().num_nodes(), ne_all, t_res, t_full, eps, eps / (size * threads),
                    prec.c_str(), fill, st.linear_setup_seconds, st.linear_iterations,
                    st.linear_solve_seconds, st.achieved_tol);
      out << line;
      if (rank == 0) {
        std::printf("%s", line);
        std::fflush(stdout);
      }
    }
    if (rank == 0 && !csv.empty()) std::ofstream(csv) << out.str();
  }
  Kokkos::finalize();
  MPI_Finalize();
  return 0;
}

// The command line: run, check, defaults, plot, sweep, --help, --version.
// Exit codes: 0 done, 1 run failed (numerical blow-up, I/O), 2 bad input,
// 3 interrupted by a signal with a checkpoint written (resume with `talus run`).
#include "app/cli.hpp"
#include "core/comm.hpp"
#include "core/exit_code.hpp"
#include "core/sections.hpp"

#include <mpi.h>

#include <unistd.h>

#include <Kokkos_Core.hpp>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <vector>

#include "core/deck.hpp"
#include "kernels/types.hpp"
#include "app/campaign.hpp"
#include "app/run.hpp"
#include "talus_version.hpp"

namespace talus {
namespace {

const char* kUsage =
    "usage: talus <command> [options]\n"
    "commands:\n"
    "  run DECK [--out DIR] [--set key/path=value ...] [--restart]\n"
    "                       run a deck; outputs in DIR (default out/<deck name>)\n"
    "  check DECK [--set ...] [--print]  validate a deck only (exit 2 and a message if bad);\n"
    "                       --print writes the deck as it would run (defaults and --set in) on stdout\n"
    "  defaults             print the complete deck schema with defaults (YAML)\n"
    "  plot DIR             make the figures of a finished run (PNG in DIR/figures)\n"
    "  sweep DECK --grid key/path=v1,v2,... [--grid ...] [--out DIR]\n"
    "                       run every combination and gather one table and plots\n"
    "  study FILE [--scale reduced|paper] [--seeds N] [--select key=v1,v2 ...] [--out DIR]\n"
    "                       run a study (inputs/study/paper.yaml): runs.csv, figures, claims.md\n"
    "sweep and study: [--ranks-per-run K] under mpirun splits the ranks into groups of K,\n"
    "  each running one job at a time, the most expensive first; --list prints one command a\n"
    "  job (--job J) and runs nothing; --table gathers the table of what has run; runs done are\n"
    "  skipped and checkpointed ones resumed\n"
    "options:\n"
    "  --kokkos-threads=N   threads (default: OMP_NUM_THREADS)\n"
    "  --help, --version\n";

int usage_error(const std::string& msg) {
  std::cerr << "talus: " << msg << "\n" << kUsage;
  return kExitBadInput;
}

}  // namespace

std::string version_text() {
  int ranks = 1, world = 1, init = 0;
  MPI_Initialized(&init);
  if (init) {
    ranks = run_size();
    MPI_Comm_size(MPI_COMM_WORLD, &world);
  }
  std::ostringstream os;
  os << "talus " << TALUS_VERSION << " (git " << TALUS_GIT_HASH << ")\n"
     << "Trilinos " << TALUS_TRILINOS_VERSION << ", Kokkos " << KOKKOS_VERSION / 10000 << "."
     << (KOKKOS_VERSION / 100) % 100 << "." << KOKKOS_VERSION % 100 << "\n"
     << "execution space: " << exec_t::name() << ", concurrency " << exec_t().concurrency() << "\n"
     << "MPI ranks: " << ranks;
  if (world != ranks) os << " (a group of " << world << ")";
  return os.str();
}

int cli_main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  // Kokkos takes only its own --kokkos-* options (it throws on some bare ones).
  std::vector<char*> kargs{argv[0]};
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--kokkos-", 9) == 0) kargs.push_back(argv[i]);
    else args.push_back(argv[i]);
  }
  int kargc = int(kargs.size());
  // Without OMP_PROC_BIND Kokkos warns on every command. talus wants unbound threads:
  // its cores are often shared (a pinned thread that is descheduled stalls every
  // barrier of the sweep) and the tests and benchmarks ran unbound. With neither
  // variable set the OpenMP runtime binds nothing (GNU's has read them at load time
  // anyway), so this changes no binding, only the warning; a user's choice stands.
  if (!std::getenv("OMP_PROC_BIND") && !std::getenv("OMP_PLACES")) setenv("OMP_PROC_BIND", "false", 0);
  // Kokkos prints its other warnings (oversubscription) with printf on stdout, which
  // carries talus' machine-readable output (defaults, check): send them to stderr.
  std::fflush(stdout);
  const int saved_stdout = dup(STDOUT_FILENO);
  if (saved_stdout >= 0) dup2(STDERR_FILENO, STDOUT_FILENO);
  Kokkos::initialize(kargc, kargs.data());
  std::fflush(stdout);
  if (saved_stdout >= 0) {
    dup2(saved_stdout, STDOUT_FILENO);
    close(saved_stdout);
  }
  int rc = 0;
  {
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    try {
      if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        if (rank == 0) std::cout << kUsage;
        rc = args.empty() ? 2 : 0;
      } else if (args[0] == "--version") {
        if (rank == 0) std::cout << version_text() << std::endl;
      } else if (args[0] == "defaults") {
        if (rank == 0) std::cout << schema_to_yaml();
      } else {
        std::string cmd = args[0];
        RunOptions opt;
        std::vector<std::string> grids;
        CampaignOptions co;
        StudyOptions so;
        bool print = false;
        co.argv.assign(argv, argv + argc);
        for (size_t i = 1; i < args.size(); ++i) {
          const std::string& a = args[i];
          auto value = [&](const std::string& flag) -> std::string {
            if (i + 1 >= args.size()) throw DeckError(flag + " needs a value");
            return args[++i];
          };
          if (a == "--out") opt.out = value(a);
          else if (a == "--set") opt.overrides.push_back(value(a));
          else if (a.rfind("--set=", 0) == 0) opt.overrides.push_back(a.substr(6));
          else if (a == "--grid") grids.push_back(value(a));
          else if (a == "--restart") opt.restart = true;
          else if (campaign_flag(a, args, i, co)) continue;
          else if (a == "--scale") so.scale = value(a);
          else if (a == "--seeds") {
            const std::string v = value(a);
            so.seeds = std::atoi(v.c_str());
            if (so.seeds < 1 || v.find_first_not_of("0123456789") != std::string::npos)
              throw DeckError("--seeds " + v + ": expected a whole number >= 1");
          } else if (a == "--select") parse_select(value(a), so);
          else if (a == "--quiet") opt.quiet = true;
          else if (a == "--print" && cmd == "check") print = true;
          else if (a.rfind("--", 0) == 0) throw DeckError("unknown option " + a);
          else if (opt.deck.empty()) opt.deck = a;
          else throw DeckError("unexpected argument " + a);
        }
        if (cmd == "run" || cmd == "check") {
          if (opt.deck.empty()) throw DeckError(cmd + " needs a deck file");
          Deck deck = load_deck(opt.deck, opt.overrides);
          if (cmd == "check") {
            if (rank == 0)
              for (const auto& w : unused_sections(deck)) std::cerr << "talus: warning: " << w << "\n";
            if (rank == 0) (print ? std::cerr : std::cout) << "deck " << opt.deck << ": ok\n";
            if (rank == 0 && print) std::cout << deck_to_yaml(deck);
          } else {
            rc = run_deck(deck, opt);
          }
        } else if (cmd == "plot") {
          if (opt.deck.empty()) throw DeckError("plot needs a run folder");
          rc = run_plot(opt.deck);
        } else if (cmd == "sweep") {
          if (opt.deck.empty()) throw DeckError("sweep needs a deck file");
          rc = run_sweep(opt, grids, co);
        } else if (cmd == "study") {
          if (opt.deck.empty()) throw DeckError("study needs a study file (inputs/study/paper.yaml)");
          rc = run_study(opt, so, co);
        } else {
          rc = usage_error("unknown command '" + cmd + "'");
        }
      }
    } catch (const DeckError& e) {
      if (rank == 0) std::cerr << "talus: " << e.what() << std::endl;
      rc = 2;
    } catch (const std::exception& e) {
      if (rank == 0) std::cerr << "talus: error: " << e.what() << std::endl;
      rc = 1;
    }
  }
  Kokkos::finalize();
  MPI_Finalize();
  return rc;
}

}  // namespace talus

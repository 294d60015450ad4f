// bench_window WINDOW [steps] [--header]: a run's window (grains/window.hpp, written by
// talus at run/export_window_step) stepped `steps` times (default 100) on this build's
// backend: ms per step, detection and solve ms, iterations and sub-steps per step, contact
// updates per second, and the state hash at the end (steps 0: the window as read, which is
// talus' state at the export). One CSV line; run with --kokkos-threads=T.

#include <Kokkos_Core.hpp>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bench_env.hpp"
#include "grains/state_hash.hpp"
#include "grains/window.hpp"

using namespace talus;

int main(int argc, char** argv) {
  int rc = 0;
  {
    BenchEnv env(argc, argv);
    std::vector<std::string> a;
    bool header = false;
    for (int i = 1; i < argc; ++i) {
      const std::string s = argv[i];
      if (s == "--header") header = true;
      else if (s.rfind("--kokkos", 0) != 0) a.push_back(s);
    }
    if (a.empty()) {
      std::fprintf(stderr, "usage: bench_window WINDOW [steps] [--header] [--kokkos-threads=T]\n");
      rc = 2;
    } else {
      std::ifstream f(a[0]);
      std::stringstream text;
      text << f.rdbuf();
      try {
        if (!f) throw std::runtime_error("cannot read " + a[0]);
        const Window w = parse_window(text.str());
        const int steps = a.size() > 1 ? std::atoi(a[1].c_str()) : 100;
        Engine e(w.settings);
        build_from(e, w);
        double iters = 0, subs = 0, contacts = 0;
        Kokkos::Timer t;
        for (int i = 0; i < steps; ++i) {
          const auto st = e.step(w.dt);
          iters += st.total_iterations;
          subs += st.substeps;
          contacts += st.nscd.contacts;
        }
        Kokkos::fence();
        const double total = t.seconds(), per = steps > 0 ? 1.0 / steps : 0.0;
        if (header)
          std::printf("window,bodies,threads,steps,contacts,substeps,iterations,step_ms,detect_ms,solve_ms,updates_per_s,state_hash\n");
        std::printf("%s,%d,%d,%d,%.0f,%.2f,%.1f,%.3f,%.3f,%.3f,%.4g,%s\n", a[0].c_str(), e.bodies.n,
                    int(exec_t().concurrency()), steps, contacts * per, subs * per, iters * per, 1e3 * total * per,
                    1e3 * e.timers.detect * per, 1e3 * e.timers.solve * per,
                    e.timers.solve > 0 ? e.timers.contact_updates / e.timers.solve : 0.0, state_hash(e).c_str());
      } catch (const std::exception& ex) {
        std::fprintf(stderr, "bench_window: %s: %s\n", a[0].c_str(), ex.what());
        rc = 2;
      }
    }
  }
  return rc;
}

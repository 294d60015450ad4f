// bench_grains N [steps] [solver]: step time, detection time and NSCD throughput
// (contact updates per second) on a dense packing of N 3-disk grains settling in a
// box. Prints one CSV line (header with --header), the final state's hash last: the same
// on every thread count and backend build (cmake/grains_only.sh compares). Run with
// --kokkos-threads=T.
#include <sys/resource.h>

#include <Kokkos_Core.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bench_env.hpp"
#include "grains/engine.hpp"
#include "grains/state_hash.hpp"

using namespace talus;

int main(int argc, char** argv) {
  int rc = 0;
  {
    BenchEnv env(argc, argv);
    std::vector<std::string> a;
    for (int i = 1; i < argc; ++i)
      if (std::string(argv[i]).rfind("--kokkos", 0) != 0) a.push_back(argv[i]);
    if (!a.empty() && a[0] == "--header") {
      std::printf("grains,threads,disks,contacts,colours,reused,iterations,detect_ms,solve_ms,step_ms,updates_per_s,rss_mb,state_hash\n");
      a.erase(a.begin());
    }
    const int n = a.size() > 0 ? std::atoi(a[0].c_str()) : 1000;
    const int steps = a.size() > 1 ? std::atoi(a[1].c_str()) : 50;
    EngineSettings s;
    s.solver = a.size() > 2 ? a[2] : "gauss_seidel";
    s.tol = 1e-6;
    s.max_iterations = 200;
    const double r = 1.075e-3, len = 6 * r;
    // Square column of horizontal grains in a staggered (brick) pattern, just apart.
    int cols = std::max(1, int(std::sqrt(n * 2 * r / len)));
    std::vector<BodySpec> b;
    for (int i = 0; i < n; ++i) {
      BodySpec g;
      g.radii.assign(3, r * (1.0 + 0.05 * ((i * 7919) % 101) / 100.0));
      int row = i / cols, c = i % cols;
      g.x = (c + 0.5 + 0.5 * (row % 2)) * (len * 1.06);
      g.y = (row + 0.5) * 2.2 * r * 1.05;
      g.angle = 0.05 * std::sin(1.0 * i);
      g.density = 1840;
      b.push_back(g);
    }
    double W = (cols + 1) * len * 1.06, H = (n / cols + 2) * 2.2 * r * 1.1;
    Engine e(s);
    e.build(b, {{0, 0, W, 0, 1, false}, {0, 0, 0, H, 1, false}, {W, 0, W, H, 1, false}});
    const double dt = 1e-4;
    for (int i = 0; i < 100; ++i) e.step(dt);  // settle into contact
    e.timers = Engine::Timers();
    double contacts = 0, colours = 0, iters = 0, reused = 0;
    Kokkos::Timer t;
    for (int i = 0; i < steps; ++i) {
      auto st = e.step(dt);
      contacts += st.nscd.contacts;
      colours += st.nscd.colours;
      reused += st.nscd.topology_reused;
      iters += st.total_iterations;
    }
    Kokkos::fence();
    double total = t.seconds();
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    std::printf("%d,%d,%d,%.0f,%.1f,%.2f,%.1f,%.3f,%.3f,%.3f,%.4g,%.1f,%s\n", n, int(exec_t().concurrency()), e.disks.n,
                contacts / steps, colours / steps, reused / steps, iters / steps, 1e3 * e.timers.detect / steps,
                1e3 * e.timers.solve / steps, 1e3 * total / steps, e.timers.contact_updates / e.timers.solve,
                ru.ru_maxrss / 1024.0, state_hash(e).c_str());
  }
  return rc;
}

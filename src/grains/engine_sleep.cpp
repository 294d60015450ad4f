// The grain engine's sleeping bodies (nscd/sleep_speed): the kernels are in
// kernels/grains/sleep.hpp, the rules beside them.
#include <cmath>

#include "grains/engine.hpp"

namespace talus {

double Engine::sleep_speed() const {
  return settings.sleep_speed * std::sqrt(std::hypot(settings.gx, settings.gy) * 2 * r_min);
}

int Engine::wake_all() { return bodies.n > 0 ? talus::wake_all(bodies) : 0; }

bool Engine::sleep_warm_start(double dt) {
  const bool woken = bodies.n > 0 && take_woken(bodies);
  talus::sleep_warm_start(contacts, last_solve.key, settings.warm_start ? last_solve.n : 0, held, dt, sleep_prev_);
  return woken;
}

int Engine::wake_pushed(double dt) {
  if (bodies.n == 0 || contacts.n == 0) return 0;
  const double weight = std::hypot(settings.gx, settings.gy) * dt;  // per unit mass
  return talus::wake_pushed(bodies, contacts, nscd_.inc, sleep_prev_, sleep_speed(), weight, sleep_next_);
}

void Engine::hold_static_contacts() {
  hold_static(bodies, disks, segments.n, last_solve.key, last_solve.impulse, last_solve.n, last_solve.dt, held);
}

void Engine::sleep_at_step_end(StepStats& st) {
  if (bodies.n == 0) return;
  const auto n = fall_asleep(bodies, contacts, nscd_.inc, sleep_speed(), settings.sleep_steps,
                             st.unconverged == 0 && st.nscd.converged);
  st.slept = n.slept;
  st.asleep = n.asleep;
}

}  // namespace talus

#pragma once
// Energies and a host copy of the state, on the host in body order (and the state hash).
#include <string>
#include <vector>

#include "grains/engine.hpp"
#include "grains/state_hash.hpp"  // state_hash, with the energies

namespace talus {

// Energies of the movable bodies, summed on the host in body order so that every
// decision taken from them (settled, at rest) is the same for any thread count.
struct Energies {
  double ep = 0, ekx = 0, eky = 0, ekr = 0, mass = 0;
  double ek() const { return ekx + eky + ekr; }
};
Energies energies(const Engine& e);  // E_p = -sum m g.x (zero at the origin)

struct HostState {
  std::vector<double> disk_x, disk_y, disk_r;
  std::vector<int> disk_body;
  std::vector<double> body_x, body_y, body_angle;
  std::vector<double> speed;  // body centre speed
};
HostState host_state(const Engine& e);

}  // namespace talus

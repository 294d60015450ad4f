#pragma once
// Diagnostics of a column collapse (paper sections III-V) on a host copy of the state.
#include <string>
#include <vector>

#include "grains/engine.hpp"

namespace talus {

// Energies of the movable bodies, summed on the host in body order so that every
// decision taken from them (settled, at rest) is the same for any thread count.
struct Energies {
  double ep = 0, ekx = 0, eky = 0, ekr = 0, mass = 0;
  double ek() const { return ekx + eky + ekr; }
};
Energies energies(const Engine& e);  // E_p = -sum m g.x (zero at the origin)

// FNV-1a of the bits of every body's pose and velocity: equal states, equal hashes.
std::string state_hash(const Engine& e);

struct HostState {
  std::vector<double> dx, dy, dr;   // disks
  std::vector<int> dbody;
  std::vector<double> bx, by, ang;  // bodies
  std::vector<double> speed;        // body centre speed
};
HostState host_state(const Engine& e);

// Front L(t): right edge of the released mass, measured from the left wall (x = 0).
// Robust to isolated grains: bodies are binned by centre in bins one grain length
// wide; the front bin is the rightmost bin holding at least two bodies whose left
// neighbour is not empty; L is the right edge of the disks of bodies up to that bin.
double front_position(const HostState& s, double bin_width);

// Height of the grains next to the left wall: max(y + r) over disks with x < width.
double wall_height(const HostState& s, double width);

struct Fabric {
  double theta_star = 0;  // principal direction, degrees in (-90, 90]
  double anisotropy = 0;  // a = 2 (S1 - S2)
  int count = 0;
  std::vector<double> histogram;  // P(theta) on [-90, 90), normalised to sum 1
};
// Fabric tensor S = <s s^T>, s = (cos theta, sin theta), over bodies with mask != 0.
Fabric fabric(const HostState& s, const std::vector<char>& mask, int bins);

// Deposit profile h(x): max(y + r) of disks in `bins` bins over [0, x1].
std::vector<double> profile(const HostState& s, double x1, int bins);

}  // namespace talus

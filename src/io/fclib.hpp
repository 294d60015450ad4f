#pragma once
// Export of the frictional contact problem of one step in FCLIB's local layout
// (space dimension 2): u = W r + q with, per contact, u = (u_n, u_t), r = (r_n, r_t),
// 0 <= u_n + ... complementary to r_n >= 0 and Coulomb |r_t| <= mu r_n. W is the full
// Delassus matrix (CSC), q the free local velocity including the gap prediction,
// and /solution holds talus' impulses r and the resulting u.
#include <string>

namespace talus {
class Engine;
void write_fclib(const std::string& path, const Engine& e, double dt);
}  // namespace talus

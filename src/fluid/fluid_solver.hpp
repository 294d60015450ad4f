#pragma once
// The fluid solver: stabilised P1-P1 volume-averaged Navier-Stokes on a gmsh mesh,
// distributed over MPI ranks by Tpetra (owned nodes, overlapped maps, FE graph built
// once), backward Euler in time, Newton or Picard per step.
//
// Coupling contract (grains <-> fluid, explicit, one fluid step per grain steps):
//   solver.set_porosity(phi_owned);           // P1 nodal porosity in (0, 1]
//   solver.set_momentum_source(f_owned);      // nodal force density (N/m^3), e.g. minus
//                                             // the drag of the grains projected with P1
//   solver.set_drag(K_owned, u_grain_owned);  // semi-implicit drag K (u_grain - v/phi)
//   solver.step(dt);
//   solver.sample(points);                    // u, p, grad p, phi at points (host probes)
// Nodal fields are given on the owned nodes of this rank, in owned_nodes() order.
#include <mpi.h>

#include <Teuchos_RCP.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fluid/assembly.hpp"
#include "fluid/fluid_config.hpp"
#include "kernels/fluid/tpetra_types.hpp"
#include "fluid/linear_solver.hpp"
#include "fluid/mesh.hpp"

namespace talus::fluid {

struct NonlinearStats {
  int iterations = 0;            // Newton / Picard iterations of the last solve
  int linear_iterations = 0;     // Krylov iterations summed over them
  double residual0 = 0;          // |R| before the first iteration
  double residual = 0;           // |R| after the last one
  double projection_change = 0;  // orthogonal subscales: |Pi_k - Pi_{k-1}| at the last one
  bool converged = false;
  double assembly_seconds = 0;
  double solve_seconds = 0;         // linear set-up + solve
  double linear_setup_seconds = 0;  // preconditioner / factorisation
  double linear_solve_seconds = 0;  // Krylov iterations / triangular solves
  double achieved_tol = 0;          // last linear solve
  int setups = 0;                   // factorisations / preconditioner set-ups
  long long elements_assembled = 0;
};

// Values at points (NaN outside the mesh).
struct PointValues {
  std::vector<double> u;       // 2 per point: superficial velocity v
  std::vector<double> p;       // 1 per point
  std::vector<double> grad_p;  // 2 per point
  std::vector<double> porosity;
};

class FluidSolver {
 public:
  FluidSolver(const FluidConfig& cfg, MPI_Comm comm);
  FluidSolver(const FluidConfig& cfg, Mesh mesh, MPI_Comm comm);  // mesh from elsewhere
  ~FluidSolver();

  const FluidConfig& config() const { return cfg_; }
  const Mesh& mesh() const { return mesh_; }
  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  long long num_owned_nodes() const { return owned_end_ - owned_begin_; }
  long long owned_begin() const { return owned_begin_; }  // owned node ids are contiguous
  double time() const { return time_; }

  // Nodal fields on owned nodes (size num_owned_nodes()), or as functions of x.
  void set_porosity(const std::vector<double>& phi);
  void set_porosity(const std::function<double(double, double)>& phi);
  void set_momentum_source(const std::vector<double>& f);  // 2 per owned node
  void set_momentum_source(const std::function<void(double, double, double*)>& f);
  // Semi-implicit drag of the grains on the fluid, f_d = K (u_grain - v / phi), with the
  // nodal coefficient K >= 0 (kg/m^3/s) and grain velocity (2 per node) on owned nodes.
  void set_drag(const std::vector<double>& K, const std::vector<double>& u_grain);
  void set_state(const std::function<void(double, double, double*)>& vp);  // initial (vx, vy, p)

  // One backward-Euler step of length dt (porosity set for t + dt beforehand).
  NonlinearStats step(double dt);
  // Steady solution (no time derivative), pseudo-transient continuation if configured.
  NonlinearStats solve_steady();

  // The full solution on every rank: 3 per node (vx, vy, p), node id order.
  std::vector<double> gather_solution() const;
  std::vector<double> gather_porosity() const;

  // What the next step reads besides the coupling fields (porosity, source and drag are
  // set again before every step), in node-id order: a checkpoint of it continues a run
  // bit for bit. Node ids do not depend on the rank count (partition_mesh sorts by x).
  struct State {
    double time = 0;                              // 0: the next porosity is also the old one
    std::vector<double> solution;                 // 3 per node (vx, vy, p)
    std::vector<double> porosity, porosity_old;   // 1 per node (d phi / dt uses both)
    std::vector<double> projection;               // orthogonal subscales: the last Pi_h, 3 per node
    // KLU2 on the rank that factors: the values its pivots were chosen for, and the
    // factorisations since (DirectSolver); empty otherwise.
    std::vector<double> pivot_values;
    int pivot_age = 0;
  };
  State gather_state() const;         // collective
  void restore_state(const State& s);  // this rank's owned slice of every field
  // KLU2's counts of fresh and kept pivots on the rank that factors; null otherwise.
  const DirectStats* direct_stats() const {
    return linear_->direct() ? &linear_->direct()->stats() : nullptr;
  }
  // Point evaluation (collective: gathers the solution).
  PointValues sample(const std::vector<double>& points) const;
  // Force of the fluid on the boundary group (sum of consistent reactions at its
  // Dirichlet nodes; needs a Dirichlet velocity condition on the group).
  void boundary_force(const std::string& group, double F[2]) const;

  const NonlinearStats& last_stats() const { return stats_; }
  long long num_elements_owned() const { return static_cast<long long>(elem_ids_.size()); }
  // Jacobian at the current state applied to a global vector (3 per node), gathered:
  // a check that assembly does not depend on the number of ranks.
  std::vector<double> apply_jacobian(const std::vector<double>& x, bool steady);
  // The residual at the current state (column 0: Dirichlet rows hold value - prescribed),
  // gathered: with apply_jacobian, a finite-difference check of the linearisation.
  std::vector<double> residual(bool steady);
  // One residual-only and one residual+matrix assembly, for benchmarks.
  double time_assembly(bool matrix, int repeats);

 private:
  void setup();
  void setup_boundary_conditions();
  void for_each_outward_edge(
      int g, const std::function<void(long long, long long, double, double, double)>& fn) const;
  void refresh_porosity_overlap();
  NonlinearStats nonlinear_solve(double inv_dt, bool steady);
  AssemblyParams assembly_params(double inv_dt, double inv_dt_pseudo, bool matrix) const;
  void assemble_system(double inv_dt, double inv_dt_pseudo, bool matrix);
  // Orthogonal subscales: Pi_h(r_M) at the current iterate into data_.projection;
  // returns |Pi_new - Pi_old| and sets |Pi_new| (owned 2-norms).
  double update_projection(double inv_dt, double* norm);
  double residual_norm() const;
  // Owned values (per_node per owned node) of every rank, gathered in node-id order.
  std::vector<double> gather_nodal(const std::vector<double>& mine, int per_node) const;

  FluidConfig cfg_;
  MPI_Comm comm_;
  int rank_ = 0, nranks_ = 1;
  Mesh mesh_;
  long long owned_begin_ = 0, owned_end_ = 0;
  std::vector<long long> elem_ids_;       // owned triangles, sorted by colour
  std::vector<int> colours_;              // colour c: elements [colours_[c], colours_[c + 1])
  std::vector<long long> overlap_nodes_;  // owned first, then ghosts (node ids)
  double time_ = 0.0;

  Teuchos::RCP<const Teuchos::Comm<int>> tcomm_;
  Teuchos::RCP<const map_t> owned_map_, overlap_map_;
  Teuchos::RCP<import_t> importer_;  // owned -> overlap
  Teuchos::RCP<graph_t> graph_;
  Teuchos::RCP<matrix_t> A_;
  // Plain CrsMatrix on the owned rows (same graph, values copied after each assembly):
  // what Belos, Ifpack2 and Amesos2 see. Amesos2's gather fails on the swapped
  // owned/overlap state of an FECrsMatrix on more than one rank.
  Teuchos::RCP<crs_t> Ac_;
  Teuchos::RCP<femv_t> R_;
  Teuchos::RCP<mv_t> x_, x_old_;    // owned solution (now, previous time level)
  Teuchos::RCP<mv_t> xo_, xo_old_;  // overlap copies
  Teuchos::RCP<mv_t> rhs_, dx_;
  Teuchos::RCP<femv_t> proj_;              // Pi_h(r_M), owned after assembly
  Teuchos::RCP<mv_t> proj_prev_, proj_o_;  // previous iterate's, overlap copy
  std::vector<double> porosity_owned_, porosity_old_owned_, source_owned_;
  std::vector<double> drag_owned_;  // 3 per owned node: K, u_grain x, u_grain y
  AssemblyData data_;
  std::vector<char> dirichlet_owned_;    // per owned dof
  std::vector<double> dirichlet_value_;  // per owned dof
  std::unique_ptr<LinearSolver> linear_;
  NonlinearStats stats_;
  bool has_pressure_level_ = false;
  long long pinned_node_ = -1;
};

// Exact Kovasznay solution at Re (u = 1 - e^{lx} cos 2 pi y, ...).
void kovasznay_exact(double re, double x, double y, double* vp);

}  // namespace talus::fluid

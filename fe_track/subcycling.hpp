#pragma once
// Multi-rate explicit integration (subcycling) by nodal partition (docs/PHYSICS.md 1.1,
// "Subcycling"; Belytschko, Yen & Mullen 1979, Smolinski, Belytschko & Neal 1988): every dof of
// the lumped-mass system gets its own stable step, and the dofs are grouped into classes
// k = 0, 1, ... whose steps are h_0·2^k, each class advanced at its own step by symplectic
// Euler. This file only forms the classes; ExplicitTrackSolver advances them.
//
// A dof's own step is the stable step of its row alone, bounded with Gershgorin's theorem on
// the symmetric D^{-1/2} K̃ D^{-1/2} (D = M_l):
//     ω_i² = Σ_j |K̃_ij| / sqrt(m_i m_j),   ξ_i = Σ_j |C̃_ij| / sqrt(m_i m_j) / (2 ω_i),
//     h_i  = margin·(2/ω_i)·(sqrt(1 + ξ_i²) − ξ_i)
// (the largest ω_i bounds ω_max of the whole system, so min_i h_i is a safe global step).
// The finest class step is h_0 = min(min_i h_i, the whole system's stable step); dof i goes to
// class floor(log2(h_i/h_0)), and classes are capped at the coarsest step max_step_s (the
// load update and the step at which every dof is synchronous).
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace vti::fe {

struct SubcyclingClass {
  double step_s = 0;
  int dofs = 0;
  int nodes = 0;            // distinct nodes with a dof in the class
  int interface_dofs = 0;   // dofs of the class coupled by K̃ to a dof of a finer class
};

struct SubcyclingPartition {
  double base_step_s = 0;             // h_0
  std::vector<int> class_of;          // per reduced dof
  std::vector<char> interface;        // per reduced dof: has a K̃ neighbour of a finer class
  std::vector<SubcyclingClass> classes;
  int levels() const { return static_cast<int>(classes.size()) - 1; }  // K: coarsest 2^K h_0
  double major_step_s() const { return classes.empty() ? 0 : classes.back().step_s; }
  // Row updates per major step against all rows at h_0: the work ratio of subcycling.
  double work_ratio() const;
};

// Each dof's own stable step h_i above (∞ for a dof without stiffness of its own).
std::vector<double> own_stable_steps(const Eigen::VectorXd& m, const Eigen::SparseMatrix<double>& K,
                                     const Eigen::SparseMatrix<double>& C, double margin);

// The own step of one row from its Gershgorin sums (ω² = wk, 2ξω = wc, see above).
double own_stable_step(double wk, double wc, double margin);

// `K`, `C` with every gapped support closed (the stiffest state), `m` the (scaled) lumped
// mass, `node_of` the node of each reduced dof (−1: none), `global_step_s` the whole system's
// stable step (stable_time_step.hpp).
SubcyclingPartition subcycling_partition(const Eigen::VectorXd& m, const Eigen::SparseMatrix<double>& K,
                                         const Eigen::SparseMatrix<double>& C,
                                         const Eigen::VectorXi& node_of, double global_step_s,
                                         double max_step_s, double margin);

}  // namespace vti::fe

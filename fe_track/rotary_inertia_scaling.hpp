#pragma once
// Selective rotary-inertia scaling (docs/PHYSICS.md 1.1, "Rotary-inertia scaling"): only the
// lumped inertia J of the bending rotations (ry, rz) of beam nodes is raised, the translational
// mass and torsion (rx) are untouched. On a short Euler–Bernoulli element the rotation's own
// stable step is sqrt(13) below its translation's (8EI/h against mh³/39 per interior node, 24EI/h³
// against mh), so the rotations set the step (or the finest subcycling classes) of a finely
// meshed rail. Raising J_i only as far as its row's own step reaches the target changes the
// bending physics by a Rayleigh rotary-inertia term: a bending wave of wavenumber k changes its
// frequency by at most ½k²r², r² = max_i ΔJ_i / m_t(i), the added radius of gyration over the
// partner translation's lumped mass (PHYSICS.md 1.1 derives it; Rayleigh 1877, Timoshenko 1921).
//
// The step measure is the row-wise Gershgorin step of subcycling.hpp (own_stable_steps): the
// one that sorts dofs into classes. Target of a bending rotation (ry bends with uz, rz with uy):
//  - target_step_s == 0: the own step of the translation bending with it at the same node, with
//    the scaled J (raising J also lowers the translation's Gershgorin sum); passes repeat until
//    no J grows by more than 0.1 % (a fixed point from below: both rows share the coupling term,
//    so it equalises them, ΔJ ≈ 8.75·mh³/39 on a uniform mesh);
//  - target_step_s > 0: that step, for every bending rotation below it.
// Either is capped at `ceiling_step_s`, above which no step pays: the coarsest subcycling
// class; 0 (single-rate): the shortest own step of the dofs that are not bending rotations,
// which bounds the whole system's step whatever the rotations get.
// Each rotation is solved in turn with its neighbours' current J (Gauss–Seidel): a neighbour
// raised later only lowers the row's sum further, so every target holds after the pass.
// max_added_radius_of_gyration_m > 0 caps ΔJ_i ≤ r_cap²·m_t(i), which caps the error bound.
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace vti::fe {

struct RotaryInertiaSettings {
  bool enabled = false;
  double target_step_s = 0;                    // 0: the translation's own step at the node
  double max_added_radius_of_gyration_m = 0;   // 0: no cap
};

struct RotaryInertiaScaling {
  Eigen::VectorXd added;             // ΔJ per dof (kg·m²; 0 on every other dof)
  double added_kgm2 = 0;             // Σ ΔJ
  int scaled_dofs = 0;               // bending rotations with ΔJ > 0
  int bending_rotations = 0;         // bending rotations considered (with a partner translation)
  int capped_dofs = 0;               // scaled dofs held at the radius cap (below their target)
  int passes = 0;
  double max_factor = 1;             // max (J + ΔJ)/J
  int max_factor_dof = -1;           // the dof that has it (reduced index)
  double max_added_radius_m = 0;     // max sqrt(ΔJ_i / m_t(i))
  double min_rotation_step_before_s = 0, min_rotation_step_after_s = 0;  // own steps, bending rotations
  double min_translation_step_after_s = 0;  // own steps of the partner translations, scaled J
};

// `m` lumped mass of the reduced dofs (unscaled), `K`, `C` every gapped support closed,
// `kind_of`/`node_of` per reduced dof (DofKind, node; −1: none), `margin` the subcycling one,
// `ceiling_step_s` as above.
RotaryInertiaScaling scale_rotary_inertia(const Eigen::VectorXd& m, const Eigen::SparseMatrix<double>& K,
                                          const Eigen::SparseMatrix<double>& C,
                                          const Eigen::VectorXi& kind_of, const Eigen::VectorXi& node_of,
                                          const RotaryInertiaSettings& settings, double margin,
                                          double ceiling_step_s);

}  // namespace vti::fe

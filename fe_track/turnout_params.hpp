#pragma once
// Parameters of a generated turnout (default: 60E1-R760-1:15, the paper's case, docs/PHYSICS.md 2)
// and of its FE model. Plain structs; scenario/turnout_config.cpp fills them from a scenario.
// Every length the layout derives from them is listed in fe_track/TURNOUT.md.
#include <vector>

#include "fe_track/beam_section.hpp"
#include "fe_track/track_params.hpp"

namespace vti::fe {

// Published figures (docs/PHYSICS.md 2) and the few choices the layout needs.
struct TurnoutGeometryParams {
  double radius_m = 760;              // diverging route, track centre line
  double crossing_tan_inverse = 15;   // tan α = 1/15
  double gauge_m = 1.435;
  // Rail head centre from the gauge face: TrackParams::rail_centre_y_m − gauge/2 = 0.0325 m,
  // the same rail position as the plain track.
  double rail_centre_from_gauge_face_m = 0.0325;
  double rail_head_width_m = 0.072;   // 60E1
  // Straight of the diverging route just before the crossing point. 0: the R760 curve runs to
  // the crossing point and the crossing (nose and legs) lies on the straight after it; the
  // entry angle at the switch follows (TURNOUT.md 2).
  double crossing_straight_m = 0;
  double blade_tip_m = 0.005;         // switch blade thickness at the toe (docs/PHYSICS.md 2)
  double switch_throw_m = 0.110;      // open switch toe to stock rail (docs/PHYSICS.md 2)
  double min_flangeway_m = 0.058;     // open switch, check and wing rail entries (docs/PHYSICS.md 2)
  // Check rail flangeway: nose protection = gauge − f_c must be 1391–1396 mm (EN 13232,
  // docs/PHYSICS.md 2): f_c = 41.5 mm gives 1393.5 mm, the middle of the band.
  double check_flangeway_m = 0.0415;
  // Wing rail flangeway at the nose: free wheel passage = gauge − f_c − f_w ≤ 1356 mm needs
  // f_w ≥ 37.5 mm; choose 44 mm (passage 1349.5 mm).
  double wing_flangeway_m = 0.044;
  double nose_tip_width_m = 0.010;    // choose: blunt nose point 10 mm wide
  // The nose block ends (its two legs become separate rails) where the V is two rail heads
  // wide: 2 × 72 mm.
  double nose_heel_width_m = 0.144;
  // Flared ends of check and wing rails: an arc over flare_length_m that opens the flangeway
  // to entry_flangeway_m (≥ min_flangeway_m).
  double flare_length_m = 0.6;
  double entry_flangeway_m = 0.060;
  // The wing rails start (joint with the closure rails) this far before their knuckles.
  double crossing_front_m = 1.2;
  bool set_for_diverging = false;     // false: through route set, the curved switch rail open
};

struct TurnoutMeshParams {
  // Away from the fine zones, at most (8 elements of 0.075 m per 0.6 m span): the model keeps
  // the paper's size (21,740 dofs) with fine elements only at the tips (TURNOUT.md 7).
  double element_length_m = 0.085;
  double fine_element_length_m = 0.013;   // docs/PHYSICS.md 1.1: ≈1.3 cm reproduces Table 3's Δt
  // Fine zones: ± this around every rail seat in the switch and crossing panels (0: none, the
  // default; 0.065 m was the earlier mesh: its 1,200 fine nodes under the wheels' path took
  // the mass scaling's whole cap each, TURNOUT.md 7) ...
  double seat_halfwidth_m = 0;
  // ... and this length from each blade tip and from the nose tip, where the section changes.
  double tip_length_m = 0.052;  // 4 fine elements of 1.3 cm: enough to set the unscaled step
  double bearer_element_length_m = 0.3;   // bearer beams: at most this long between seats
  // Seats on one bearer closer than this share one bearer node (a switch rail beside its stock
  // rail), so no bearer element is shorter than this.
  double bearer_min_node_spacing_m = 0.1;
};

struct BearerParams {
  // Beyond the outermost rail seats, as a plain sleeper: (2.6 − 1.5)/2 = 0.55 m.
  double overhang_m = 0.55;
  double max_length_m = 4.5;      // docs/PHYSICS.md 2: S&C bearers up to ≈ 4.5 m
  // Per metre, as the plain sleeper (280 kg / 2.6 m; 4.5 MN·m²; 1.9e9 N) — choose.
  double mass_per_m_kg = 280.0 / 2.6;
  double EI_vertical_Nm2 = 4.5e6;
  double EA_N = 1.9e9;
};

// Ties between rails that meet at an angle (knuckles, stock rail bend, nose heel): a penalty
// rigid link. Stiff against what loads the joint (130× the 12EI/h³ of a 0.12 m rail element,
// 1000× a rail pad; 100× the bending stiffness EI/L of a 0.6 m span), yet soft enough that
// its nodes do not set the stable step below the rails' own fine elements (docs/PHYSICS.md 1.1).
struct RailTieParams {
  double k_translation_N_per_m = 1e11;
  double k_rotation_Nm_per_rad = 1e9;
};

struct TurnoutParams {
  TurnoutGeometryParams geometry;
  double run_in_m = 10.0;     // plain track before the stock rail bend
  double run_out_m = 10.0;    // plain track on each route after the last long bearer
  double sleeper_spacing_m = 0.6;  // docs/PHYSICS.md 2 (plain track and S&C)
  RailSectionData rail;
  TurnoutMeshParams mesh;
  RailPadParams pad;
  SleeperParams sleeper;      // plain sleepers of the run-in and run-out
  BearerParams bearer;
  BallastParams ballast;      // per rail seat of a 2.6 m sleeper; bearers per metre alike
  SubgradeLayerParams subgrade;
  EndDampingParams end_damping;
  RailTieParams tie;
  double rayleigh_alpha_per_s = 0;
  double rayleigh_beta_s = 0;
  // Index: sleepers and bearers of the through route in order of x (run-in, turnout,
  // run-out), then the diverging route's run-out sleepers (TURNOUT.md 4).
  std::vector<VoidedSleeper> voided_sleepers;
};

}  // namespace vti::fe

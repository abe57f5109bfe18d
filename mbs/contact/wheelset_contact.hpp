#pragma once
// Contract between the vehicle and wheel/rail contact (docs/DESIGN.md, WheelRailContact).
// The vehicle gives the wheelset's motion relative to the track and the motion of the rails
// under its wheels; contact answers the forces of every patch and their resultant on the
// wheelset. One side (left, right) may have several rails that can touch its wheel (stock and
// switch rail, wing rail and nose): each side carries a list of rails.
//
// Axes: track frame at the wheelset's position along the route, x forward, y left, z up.
// Spin about the axle: positive for rolling forward (V ≈ spin · r0).
//
// Profiles (mbs/profiles/profile.hpp) are given as for the LEFT wheel / LEFT rail seen in the
// direction of travel: profile y grows towards the field side (outwards, to the left), z up.
// So an S1002 wheel has its flange at negative y (flange back at y = -70 mm, taping line at
// y = 0, z = -F(y) of docs/PHYSICS.md §4) and a rail has its gauge face at negative y. The right
// side uses the same profiles mirrored; the model does the mirroring.
//
// Lifecycle: build a WheelsetContactSetup once (profiles, placement, material, methods),
// construct a WheelsetContactModel from it (precomputes the sampled profiles and the rest
// position), then call evaluate() every step. evaluate() is const and allocation-light, so
// one model may serve every wheelset that shares the same profiles and rails.
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "mbs/profiles/profile.hpp"

namespace vti::mbs {

enum class Side : int { left = 0, right = 1 };

// The rail section under the wheel, displaced by the track (all zero on rigid track).
struct RailMotion {
  double uy_m = 0, uz_m = 0, roll_rad = 0;          // z up, roll right-handed about +x
  double vy_mps = 0, vz_mps = 0, roll_rate_rad_s = 0;
};

// The wheelset relative to the track frame, from the vehicle's state.
struct WheelsetKinematics {
  double y_m = 0;         // lateral displacement of the centre, + to the left
  double z_m = 0;         // vertical displacement from the centred rest position on undeformed
                          // rails at zero load (wheels just touching), + up
  double roll_rad = 0;    // right-handed about +x (left wheel up for positive roll)
  double yaw_rad = 0;     // right-handed about +z
  double speed_mps = 0;   // forward speed along the track
  double vy_mps = 0, vz_mps = 0, roll_rate_rad_s = 0, yaw_rate_rad_s = 0;
  double spin_rad_s = 0;  // rotation about the axle, V / r0 for pure rolling
};

struct ContactPatch {
  int rail = 0;                    // index in the side's rail list
  double x_m = 0;                  // patch centre ahead of the centre of its profile circle along
                                   // the track (yaw shifts it): the wheel's material point's lead,
                                   // = lead_m (first order r·tan(contact angle)·yaw, mirrored right)
  double y_rail_m = 0;             // patch centre, lateral coordinate in the rail profile
  double y_wheel_m = 0;            // patch centre, lateral coordinate in the wheel profile
  double y_track_m = 0;            // patch centre, lateral position in the track frame
  double z_track_m = 0;            // patch centre, height in the track frame
  // Angle of the contact normal from vertical, positive when the normal leans towards the
  // track centre (flange side) on either wheel, so left and right read alike.
  double contact_angle_rad = 0;
  double penetration_m = 0;        // largest normal interpenetration of the undeformed profiles
  double rolling_radius_m = 0;     // wheel radius at the patch centre
  double Fn_N = 0;                 // normal force
  Eigen::Vector3d force_on_rail_N = Eigen::Vector3d::Zero();  // track frame
  double semi_axis_a_m = 0, semi_axis_b_m = 0, p_max_Pa = 0;  // a: rolling, b: lateral
  // Exact contact kinematics (creepage_kinematics.hpp): the wheel's material point at the patch
  // centre (track frame), the contact normal into the wheel and the rolling direction t1 (the
  // patch frame's lateral axis is t2 = normal × t1), and how far the point lies ahead of the
  // centre of its profile circle (the same as x_m).
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d rolling_direction = Eigen::Vector3d::UnitX();
  double lead_m = 0;
  // Creepages of the wheel relative to the rail in the patch frame (t1, t2, normal), per unit
  // rolling distance:
  double creep_x = 0, creep_y = 0, spin_1_per_m = 0;
  // Exact tangential method only: the split of the contact elements (each element_area_m2).
  int adhesion_elements = 0, slip_elements = 0;
  double element_area_m2 = 0;
};

struct WheelContact {
  std::vector<ContactPatch> patches;
  Eigen::Vector3d force_on_rail_N = Eigen::Vector3d::Zero();  // sum over patches, track frame
  // Per rail of this side: resultant force on that rail and the lateral position on its
  // profile where it acts (what the track takes as a point load).
  std::vector<Eigen::Vector3d> force_on_each_rail_N;
  std::vector<double> y_on_each_rail_m;
};

struct WheelsetContactForces {
  std::array<WheelContact, 2> wheel;                          // by Side
  Eigen::Vector3d force_on_wheelset_N = Eigen::Vector3d::Zero();   // track frame
  Eigen::Vector3d moment_on_wheelset_Nm = Eigen::Vector3d::Zero(); // about its centre
};

// Elastic constants of wheel and rail (the same steel for both) and the friction coefficient.
struct WheelRailMaterial {
  double shear_modulus_Pa = 82e9;
  double poisson = 0.28;
  double friction = 0.3;
};

// exact: Kalker's variational theory on a grid (exact_contact.hpp), the reference; the two
// exact methods go together (the tangential one needs the pressure on its grid).
enum class NormalMethod { semi_hertz, hertz, exact };         // semi_hertz.cpp, hertz.cpp, exact_normal.cpp
// fastsim_strip, fastsim_3flex: fastsim_strip.cpp (one weighted flexibility, three flexibilities);
// strip_theory: strip_theory.cpp; she: shen_hedrick_elkins.cpp; exact: exact_tangential.cpp.
enum class TangentialMethod { fastsim_strip, fastsim_3flex, strip_theory, she, exact };

// One rail that can touch a wheel. Its profile (left-rail convention above) is first rotated
// about the profile origin by the inclination cant_rad (> 0 leans the head towards the track
// centre, 1:40 = 0.025 rad on most networks), then moved so the origin sits at lateral
// position y_origin_m (distance from the track centre line, outwards) and height z_origin_m
// in the track frame. For the right side the whole placement is mirrored about y = 0.
//
// face: which part of the wheel meets the rail. running (default): the tread and flange come
// down on the rail head (running, stock, switch, wing rails, nose); the gap is searched
// vertically. check: a check (guard) rail inboard of a running rail, its working face at the
// profile's +y side (facing outwards, towards the back of the wheel's flange); the gap is searched
// horizontally, against the wheel's flange back and its back face (docs/PHYSICS.md §4, "Check
// rails"). A check rail touches nothing when the wheel is above it: only its face side, from its
// highest point outwards, is used.
enum class RailFace { running, check };

// How finely each patch is cut (docs/PHYSICS.md §4, "Discretisation"). fine: every sample of the
// grid_step_m grid in contact is a strip (merged to at most 40 for FastSim, 20 cells per strip);
// standard: about strips_per_patch strips across each patch whatever its width, fastsim_cells
// cells per strip (a 22 mm tread patch and a 3 mm flange patch alike). Only the semi-Hertzian
// normal method is cut so; Hertz (one ellipse) and the exact methods keep the fine samples.
enum class ContactResolution { standard, fine };

struct RailPlacement {
  Profile profile;
  double cant_rad = 0;
  double y_origin_m = 0;
  double z_origin_m = 0;
  RailFace face = RailFace::running;

  // The usual placement: the canted profile's highest point at z = 0 and its gauge face,
  // gauge_height_m below that top, at gauge_m / 2 from the centre line.
  static RailPlacement at_gauge(Profile profile, double cant_rad, double gauge_m,
                                double gauge_height_m = 0.014);
};

struct WheelsetContactSetup {
  Profile wheel_profile;          // left-wheel convention; origin on the taping line
  double nominal_radius_m = 0.46; // wheel radius at the profile origin (taping line)
  double flange_back_pos_m = -0.070;  // lateral coordinate of the flange back in the profile
  // Height of the wheel's back face (the plane y = flange_back_pos_m) above the profile's point
  // there, searched against check rails (rim inner face; S1002: from 9.5 mm below the taping line).
  double back_face_height_m = 0.05;
  double back_to_back_m = 1.360;      // distance between the two flange backs
  std::array<std::vector<RailPlacement>, 2> rails;  // rails[Side]: every rail that can touch
  WheelRailMaterial material;
  NormalMethod normal = NormalMethod::semi_hertz;
  // The scenarios' and `vtisim contact`'s default (scenario/contact_config.cpp): exact in the linear
  // limit for any mix of creepages and spin (docs/PHYSICS.md §4).
  TangentialMethod tangential = TangentialMethod::fastsim_3flex;
  double grid_step_m = 1e-4;      // lateral sampling of both profiles for the contact search
  ContactResolution resolution = ContactResolution::standard;
  int strips_per_patch = 32;      // standard: strips across each patch (its interpenetration width)
  int fastsim_cells = 12;         // standard: FastSim cells along each strip
  // Two regions of interpenetration on the same rail are one patch when the gap between them is
  // narrower than this along the rail surface and shallower than the shallower region's depth
  // (docs/PHYSICS.md §4, "Several patches"); 0 keeps every region apart.
  double patch_merge_gap_m = 2e-3;
  int exact_elements = 24;        // exact methods: elements per direction of the potential area
  // Standard resolution, semi-Hertz: start each wheel's search on each rail from the window
  // around the regions the last call on this thread found there, when the bound proves the rest
  // of the wheel clear (contact_region_search.hpp, SearchWindow; docs/PHYSICS.md §4, "Warm
  // start"). Same regions, bit for bit, as without; false: the full scan every call.
  bool warm_start = true;
};

class WheelsetContactModel {
 public:
  // Throws std::invalid_argument if the setup is unusable (no rail on a side, profiles that
  // cannot touch, non-positive radius or material constants).
  explicit WheelsetContactModel(WheelsetContactSetup setup);
  ~WheelsetContactModel();
  WheelsetContactModel(WheelsetContactModel&&) noexcept;
  WheelsetContactModel& operator=(WheelsetContactModel&&) noexcept;

  // Penetration-driven (vehicle simulation): normal forces follow from the wheelset's
  // position relative to the displaced rails. rail_motion[side][k] belongs to
  // setup.rails[side][k]; an empty span means rigid, undisplaced rails on that side.
  WheelsetContactForces evaluate(const WheelsetKinematics& kinematics,
                                 const std::array<std::span<const RailMotion>, 2>& rail_motion) const;

  // S&C: the rails that can touch each wheel at this instant, placed in the track frame at the
  // wheelset (each with its profile at the wheel's position along that rail and its origin
  // relative to the route centre line, same conventions as RailPlacement). Replaces
  // setup().rails for this call; ContactPatch::rail and force_on_each_rail_N index these spans;
  // rail_motion[side][k] belongs to rails[side][k] (empty span: rigid). z_m stays relative to the
  // setup's rest position (rest_axle_height_m()).
  // Cost: a profile met before (same points and cant, wherever placed) is not sampled again (a
  // cache of 64 sampled shapes, least recently used out); a new one, e.g. a slice interpolation
  // at a new s, is sampled once in O(points + samples), a few µs (`vtisim bench contact`).
  WheelsetContactForces evaluate(const WheelsetKinematics& kinematics,
                                 const std::array<std::span<const RailMotion>, 2>& rail_motion,
                                 const std::array<std::span<const RailPlacement>, 2>& rails) const;

  // One wheel alone on the given rails of its side, rigid (`vtisim contact --wheel`): lowered
  // from the kinematics' position until the vertical force on its rails is load_N (relative
  // tolerance 1e-7), or pressed approach_m (>= 0) below the height where it first touches.
  WheelContact evaluate_wheel_for_load(Side side, const WheelsetKinematics& kinematics,
                                       std::span<const RailPlacement> rails, double load_N) const;
  WheelContact evaluate_wheel_for_approach(Side side, const WheelsetKinematics& kinematics,
                                           std::span<const RailPlacement> rails, double approach_m) const;

  // Load-driven (contact benchmarks): lowers each wheel independently from the kinematics'
  // position (z_m, roll_rad as given) until the vertical force on its rails is load_per_wheel_N
  // (relative tolerance 1e-6); rails rigid.
  WheelsetContactForces evaluate_for_load(const WheelsetKinematics& kinematics,
                                          double load_per_wheel_N) const;

  const WheelsetContactSetup& setup() const;
  // Height of the axle above the rail top plane in the centred rest position (z_m = 0).
  double rest_axle_height_m() const;
  // How many rail profiles the per-call evaluate() has sampled so far (cache misses).
  std::uint64_t rail_samplings() const;
  // How many searches (one wheel on one rail) have run in the warm start's window so far, and
  // how many have scanned the whole wheel (setup.warm_start; standard resolution, semi-Hertz).
  std::uint64_t windowed_searches() const;
  std::uint64_t full_searches() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vti::mbs

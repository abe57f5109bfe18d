#pragma once
// Contact search geometry (docs/PHYSICS.md §4): the wheel and the rails sampled once on a uniform
// lateral grid, and the undeformed interpenetration function of a displaced wheel against a
// displaced rail, cut into patches (connected regions of positive interpenetration).
//
// Everything is worked in the side frame of one wheel: η lateral, growing outwards from the
// track centre (η = y on the left, -y on the right), z up. A roll of the wheelset or rail by
// φ (right-handed about +x) is a rotation by φ_s = ±φ in the (η, z) plane.
#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "mbs/contact/range_max_table.hpp"
#include "mbs/contact/wheelset_contact.hpp"

namespace vti::mbs {

// The wheel profile in wheelset coordinates: e outwards from the wheelset centre, h from the
// axle (negative), sampled uniformly in the profile's y.
struct WheelSamples {
  std::vector<double> e_m, h_m, y_profile_m;
  // dh/de of the profile at each sample (the yawed wheel's silhouette, WheelOnRail), and the
  // largest |dh/de| and |h|: they bound how far yaw moves a sample. Zero for the back face
  // (searched against check rails without the silhouette).
  std::vector<double> slope;
  double max_abs_slope = 0, max_abs_h_m = 0;
  // Per block of kBlock consecutive samples (block b: samples [b·kBlock, (b+1)·kBlock)), the
  // range of h: with e increasing, it bounds where the block can lie (contact_region_search.hpp).
  static constexpr std::size_t kBlock = 16;
  std::vector<double> block_h_min_m, block_h_max_m;
  // And the largest |dh/de| of the block: how far yaw can move its samples onto the silhouette.
  // The profile's largest slope (the near-vertical flange back) would widen every block's bound
  // by a whole flange height under yaw and no block would be skipped (the flange and S&C cases
  // searched every sample).
  std::vector<double> block_max_abs_slope;
  // The same three over any range of blocks in O(1) (the lowest h as the largest -h).
  RangeMaxTable h_max_over_blocks, minus_h_min_over_blocks, abs_slope_over_blocks;
};
WheelSamples sample_wheel(const WheelsetContactSetup& setup);

// A rail's canted profile sampled on a uniform lateral grid, relative to the profile origin:
// what depends on the profile and the cant only, so one sampling serves every placement of the
// same profile (WheelsetContactModel caches these, keyed by the profile's points and the cant).
//
// A check rail (RailFace::check) is searched sideways: its shape is the profile turned by the cant
// and a further search_rotation = +90° (its working face, looking outwards, then looks up), from
// its highest point to its outer end; the wheel points are turned the same way (the pose's rail
// roll less search_rotation), so heights in that frame are lateral distances.
struct RailShape {
  double y0_m = 0, step_m = 0;        // turned-profile lateral coordinate of sample 0, spacing
  std::vector<double> z_m, slope;     // height and dz/dy at the grid points
  // Highest z_m of each block of kBlock grid points (block b: points [b·kBlock, (b+1)·kBlock)):
  // an upper bound of the rail over any lateral interval (contact_region_search.hpp).
  static constexpr std::size_t kBlock = 8;
  std::vector<double> block_max_z_m;
  RangeMaxTable max_z_over_blocks;  // the highest over any range of blocks in O(1)
  RangeMaxTable max_z_over_points;  // and over any range of grid points (the warm start's bound)
  double cant_rad = 0;                // total turn of the profile: cant + search rotation
  double search_rotation_rad = 0;     // 0 for running rails, π/2 for check rails
};
// Rotates the profile on the fly and walks it once (no Profile built, no search per sample):
// O(points + samples). Throws std::invalid_argument if the cant folds the curve back.
RailShape sample_rail_shape(const Profile& profile, double cant_rad, double step_m,
                            RailFace face = RailFace::running);
// The wheel's flange back and back face for check rails, ordered outwards along the check rail's
// turned frame (downwards): the plane y = flange_back_pos_m from back_face_height_m above the
// profile down to it, then the profile from there to its lowest point (the flange top), uniform in
// height.
WheelSamples sample_wheel_back(const WheelsetContactSetup& setup);

// A rail in the side frame at rest: a sampled shape placed with its origin at (origin_eta,
// origin_z). Non-owning: the shape must outlive the grid.
struct RailGrid {
  const RailShape* shape = nullptr;
  double eta0_m = 0, step_m = 0;      // η of sample 0 (origin_eta + shape->y0), spacing
  double origin_eta_m = 0, origin_z_m = 0, cant_rad = 0, search_rotation_rad = 0;
  int last() const { return static_cast<int>(shape->z_m.size()) - 1; }
  double z_at_sample(int k) const { return origin_z_m + shape->z_m[k]; }
  bool covers(double eta) const { return eta >= eta0_m && eta <= eta0_m + step_m * last(); }
};
RailGrid place_rail(const RailShape& shape, double origin_eta_m, double origin_z_m);

// One sample of the interpenetration function.
struct GapSample {
  double eta_m = 0, z_m = 0;   // wheel surface point, side frame, displaced rail's frame at rest
  double d_m = 0;              // vertical interpenetration (> 0: overlap)
  double cos_gamma = 1, sin_gamma = 0;  // rail surface slope angle at eta (rest frame of the rail) *
  double s_m = 0;              // arc length along the rail surface from the region start *
  int wheel_index = 0;
};

// Rigid placement of the wheel (side frame) and of the rail's displacement.
struct SidePose {
  double eta_m = 0, z_axle_m = 0, roll_rad = 0, yaw_rad = 0;  // wheelset centre, side frame
  double rail_u_eta_m = 0, rail_u_z_m = 0, rail_roll_rad = 0;
};

// The rigid map of wheel sample j into the displaced rail's rest frame for one pose, shared by the
// contact searches so that every sample comes out of the same arithmetic, bit for bit.
//
// Yaw: the rail is a prism along x, so what meets it is the wheel's silhouette seen along x, not
// the lowest points of its profile circles. The circle at axial e, radius ρ = -h, about the axle
// a = (-sin ψ, cos ψ, 0) has its surface normal ∝ r̂ - ρ'(e) a; it lies in the yz-plane (the
// silhouette) where the radial direction r̂ = sin θ (cos ψ, sin ψ, 0) - cos θ e_z has
// sin θ = -ρ' tan ψ = (dh/de) tan ψ. That point lies ρ sin θ cos ψ ahead of the circle's
// centre (the lead), at lateral e cos ψ + ρ sin θ sin ψ and height -ρ cos θ: the lowest point
// of the circle raised by ρ (1 - cos θ) ≈ ρ tan²γ ψ²/2, on a circle moved towards the flange.
// Net, the flange comes ρ tan²γ ψ²/2 lower than the lowest-point curve: 0.47 mm (vertical) on
// S1002's 70° flank at 16.8 mrad, against an approach of 0.04 mm at 10 kN; on the tread
// (tan γ ≈ 0.05) below 0.1 µm. (Exact for a rigid wheelset on a straight prismatic rail; the
// silhouette is the envelope the 3-D first contact of tests/support/first_contact.hpp finds.)
struct WheelOnRail {
  const WheelSamples* wheel;
  const RailGrid* rail;
  double cr, sr, cy, cq, sq, ox, oz, inv_step, pose_eta, pose_z;
  double tan_yaw, sin_yaw;
  int last;
  std::size_t j_begin, j_end;  // the wheel samples that can lie over the rail grid
  WheelOnRail(const WheelSamples& w, const RailGrid& g, const SidePose& pose);
  // Sample j; false when it lies beside the rail grid (or is NaN: it must never become an index).
  bool sample(std::size_t j, GapSample& q) const {
    // sin θ, clamped short of a flank the yaw would turn edge-on (|dh/de tan ψ| = 1).
    const double st = std::clamp(wheel->slope[j] * tan_yaw, -0.99, 0.99);
    const double rho = -wheel->h_m[j];
    // cos θ: its series where |sin θ| < 0.05 (the tread, every sample without yaw; next term
    // sin⁶θ/16 < 1e-9, 0.5 nm on the radius), which keeps the sqrt out of the hot loop there.
    const double st2 = st * st;
    const double ct = st2 < 2.5e-3 ? 1 - st2 * (0.5 + 0.125 * st2) : std::sqrt(1 - st2);
    const double e = wheel->e_m[j] * cy + rho * st * sin_yaw, h = -rho * ct;
    const double wx = pose_eta + cr * e - sr * h, wz = pose_z + sr * e + cr * h;
    const double dx = wx - ox, dz = wz - oz;
    const double eta = rail->origin_eta_m + cq * dx + sq * dz;
    const double z = rail->origin_z_m - sq * dx + cq * dz;
    const double u = (eta - rail->eta0_m) * inv_step;
    if (!(u >= 0 && u <= last)) return false;
    const int k = std::min(last - 1, static_cast<int>(u));
    const double t = u - k;
    const double* zs = rail->shape->z_m.data();
    const double zr = rail->origin_z_m + zs[k] + t * (zs[k + 1] - zs[k]);
    q = GapSample{eta, z, zr - z, 1.0, 0.0, 0.0, static_cast<int>(j)};
    return true;
  }
};

// Samples farther than this from the rail are kept in `interpenetration` only at the ends of their run.
constexpr double kFarGap_m = 1e-3;

// That rule, sample by sample: add() every sample in order, finish() after the last. A run of
// samples more than kFarGap_m clear of the rail keeps its first and its last; every other sample
// is kept: that still separates two regions and gives each region its true outer neighbours.
// Shared by the full search and the region search so both keep the same samples.
class FarGapThinning {
 public:
  void add(const GapSample& q, std::vector<GapSample>& out) {
    if (q.d_m < -kFarGap_m) {
      if (out.empty() || out.back().d_m >= -kFarGap_m) {
        out.push_back(q);
        have_pending_ = false;
      } else {
        pending_ = q;
        have_pending_ = true;
      }
      return;
    }
    finish(out);
    out.push_back(q);
  }
  void finish(std::vector<GapSample>& out) {
    if (have_pending_) out.push_back(pending_), have_pending_ = false;
  }

 private:
  GapSample pending_;
  bool have_pending_ = false;
};

// Fills `out` with the samples of the wheel that lie over the rail grid, in order; the fields
// marked * are left zero (the hot loop stays free of transcendental functions). Of a run of
// samples more than 1 mm clear of the rail only its first and last are kept.
void interpenetration(const WheelSamples& wheel, const RailGrid& rail, const SidePose& pose,
                      std::vector<GapSample>& out);
// Fills the * fields for the samples [j0, j1) of one region (arc length from gap[j0]); the
// neighbours used for the region's zero crossings need only their d and η.
void complete_region(const RailGrid& rail, std::span<GapSample> gap, std::size_t j0, std::size_t j1);

}  // namespace vti::mbs

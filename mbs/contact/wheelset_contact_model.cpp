// WheelsetContactModel (wheelset_contact.hpp): contact search, normal and tangential problem
// for both wheels of a wheelset, every rail of each side.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include <Eigen/Geometry>

#include "mbs/contact/contact_geometry.hpp"
#include "mbs/contact/contact_region_search.hpp"
#include "mbs/contact/creepage_kinematics.hpp"
#include "mbs/contact/exact_patch.hpp"
#include "mbs/contact/hertz.hpp"
#include "mbs/contact/patch_resampling.hpp"
#include "mbs/contact/semi_hertz.hpp"
#include "mbs/contact/tangential_contact.hpp"
#include "mbs/contact/wheelset_kinematics_check.hpp"

namespace vti::mbs {

struct WheelsetContactModel::Impl {
  WheelsetContactSetup setup;
  WheelSamples wheel;
  WheelSamples wheel_back;  // flange back and back face, for check rails
  std::array<std::vector<std::shared_ptr<const RailShape>>, 2> setup_shapes;
  std::array<std::vector<RailGrid>, 2> rails;  // setup.rails, sampled once
  double rest_axle_height = 0;
  double E_star = 0;
  // Identifies this model's entries in the threads' warm-start windows (never reused, unlike
  // the address).
  std::uint64_t serial = next_serial();
  static std::uint64_t next_serial() {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
  }
  // The search window for the next call on this thread of (this model, side, rail): each thread
  // keeps its own, so a model shared between threads needs no lock. A few dozen entries (every
  // rail of every side of the models a thread evaluates), the oldest overwritten first.
  SearchWindow* warm_window(Side side, std::size_t rail) const;
  mutable std::atomic<std::uint64_t> windowed_searches{0}, full_searches{0};

  // Sampled rail shapes of the rails given per call (S&C), keyed by the profile's points and
  // the cant: a profile met before (plain rail, or the same slice position) is not sampled
  // again. Least recently used entries go first; the mutex lets threads share one model.
  struct CachedShape {
    std::vector<ProfilePoint> points;
    double cant_rad = 0;
    RailFace face = RailFace::running;
    std::shared_ptr<const RailShape> shape;
    std::uint64_t used = 0;
  };
  static constexpr std::size_t kCacheEntries = 64;
  mutable std::mutex cache_mutex;
  mutable std::vector<CachedShape> cache;
  mutable std::uint64_t cache_clock = 0;
  mutable std::uint64_t cache_misses = 0;
  std::shared_ptr<const RailShape> shape_for(const RailPlacement& rail) const;
  // The grids of one side's rails for this call; `keep` holds their shapes alive.
  void place_rails(Side side, std::span<const RailPlacement> rails, std::vector<std::shared_ptr<const RailShape>>& keep,
                   std::vector<RailGrid>& grids) const;

  struct SideResult {
    WheelContact contact;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // about the wheelset centre
    double max_vertical_penetration = -1e9;           // over all rails of the side
  };
  // normal_only: skip the tangential problem (the load iteration of the exact method).
  // first_touch: also find max_vertical_penetration (the reference search, which looks at every
  // sample; contact_region_search.hpp), else it stays at its initial value.
  SideResult evaluate_side(Side side, const WheelsetKinematics& k, std::span<const RailMotion> motion,
                           std::span<const RailGrid> grids, double dz, bool normal_only = false,
                           bool first_touch = false) const;
  // Load-driven (rigid rails): the wheel lowered from first touch until the vertical force on its
  // rails is `load`; approach-driven: lowered by `approach_m` below first touch.
  SideResult side_for_load(Side side, const WheelsetKinematics& k, std::span<const RailGrid> grids, double load) const;
  SideResult side_for_approach(Side side, const WheelsetKinematics& k, std::span<const RailGrid> grids,
                               double approach_m) const;
  void patch(Side side, int rail_index, const RailGrid& grid, const WheelSamples& wheel, const RailMotion& m,
             std::span<GapSample> gap, std::size_t j0, std::size_t j1, const SidePose& pose,
             const WheelsetKinematics& k, bool normal_only, SideResult& out) const;
};

namespace {
double sign_of(Side s) { return s == Side::left ? 1.0 : -1.0; }

}  // namespace

WheelsetContactModel::WheelsetContactModel(WheelsetContactSetup setup) : impl_(std::make_unique<Impl>()) {
  auto& I = *impl_;
  if (!(setup.nominal_radius_m > 0)) throw std::invalid_argument("contact: wheel radius must be positive");
  if (!(setup.back_to_back_m > 0)) throw std::invalid_argument("contact: back-to-back must be positive");
  if (!(setup.grid_step_m > 0 && setup.grid_step_m <= 1e-3))
    throw std::invalid_argument("contact: grid step must lie in (0, 1 mm]");
  const auto& m = setup.material;
  if (!(m.shear_modulus_Pa > 0)) throw std::invalid_argument("contact: shear modulus must be positive");
  if (!(m.poisson >= 0 && m.poisson <= 0.5)) throw std::invalid_argument("contact: Poisson's ratio must lie in [0, 0.5]");
  if (!(m.friction >= 0)) throw std::invalid_argument("contact: friction coefficient must be >= 0");
  if ((setup.normal == NormalMethod::exact) != (setup.tangential == TangentialMethod::exact))
    throw std::invalid_argument("contact: the exact normal and tangential methods go together (the tangential one "
                                "solves on the normal one's grid)");
  if (setup.normal == NormalMethod::exact && !(setup.exact_elements >= 4 && setup.exact_elements <= 64))
    throw std::invalid_argument("contact: exact_elements must lie in [4, 64], got " + std::to_string(setup.exact_elements));
  if (setup.resolution == ContactResolution::standard &&
      !(setup.strips_per_patch >= 4 && setup.strips_per_patch <= 200 && setup.fastsim_cells >= 4 &&
        setup.fastsim_cells <= 64))
    throw std::invalid_argument("contact: strips_per_patch must lie in [4, 200] and fastsim_cells in [4, 64], got " +
                                std::to_string(setup.strips_per_patch) + " and " + std::to_string(setup.fastsim_cells));
  if (setup.wheel_profile.points().empty()) throw std::invalid_argument("contact: no wheel profile");
  I.setup = std::move(setup);
  I.E_star = contact_modulus_Pa(I.setup.material);
  if (!(I.setup.back_face_height_m >= 0)) throw std::invalid_argument("contact: back face height must be >= 0");
  if (!(I.setup.patch_merge_gap_m >= 0)) throw std::invalid_argument("contact: patch merge gap must be >= 0");
  I.wheel = sample_wheel(I.setup);
  I.wheel_back = sample_wheel_back(I.setup);
  double top = -1e9;
  for (int s = 0; s < 2; ++s) {
    if (I.setup.rails[s].empty())
      throw std::invalid_argument(std::string("contact: no rail on the ") + (s == 0 ? "left" : "right") + " side");
    for (const auto& r : I.setup.rails[s]) {
      if (r.profile.points().empty())
        throw std::invalid_argument(std::string("contact: a rail of the ") + (s == 0 ? "left" : "right") +
                                    " side has no profile");
      I.setup_shapes[s].push_back(std::make_shared<const RailShape>(
          sample_rail_shape(r.profile, r.cant_rad, I.setup.grid_step_m, r.face)));
      I.rails[s].push_back(place_rail(*I.setup_shapes[s].back(), r.y_origin_m, r.z_origin_m));
      if (r.face == RailFace::check) continue;  // the wheel rests on its running rails
      // Rest height: the axle height at which the centred wheel just touches this rail.
      const auto& g = I.rails[s].back();
      for (std::size_t j = 0; j < I.wheel.e_m.size(); ++j) {
        const double eta = I.wheel.e_m[j];
        if (!g.covers(eta)) continue;
        const double u = (eta - g.eta0_m) / g.step_m;
        const int k = std::min(g.last() - 1, static_cast<int>(u));
        const double zr = g.z_at_sample(k) + (u - k) * (g.z_at_sample(k + 1) - g.z_at_sample(k));
        top = std::max(top, zr - I.wheel.h_m[j]);
      }
    }
  }
  if (top < -1e8) throw std::invalid_argument("contact: the wheel profile lies over none of the rails (check gauge, back-to-back, flange-back position)");
  I.rest_axle_height = top;
  // The setup's own rails are in the cache from the start: passing them per call costs a compare.
  for (int s = 0; s < 2; ++s)
    for (std::size_t r = 0; r < I.setup.rails[s].size(); ++r)
      I.cache.push_back({I.setup.rails[s][r].profile.points(), I.setup.rails[s][r].cant_rad, I.setup.rails[s][r].face,
                         I.setup_shapes[s][r], 0});
}

std::shared_ptr<const RailShape> WheelsetContactModel::Impl::shape_for(const RailPlacement& rail) const {
  const auto& pts = rail.profile.points();
  if (pts.empty()) throw std::invalid_argument("contact: a rail given to evaluate() has no profile");
  std::lock_guard lock(cache_mutex);
  ++cache_clock;
  for (auto& c : cache) {
    // Cheap rejections first (size, cant, ends and middle), then every point.
    if (c.points.size() != pts.size() || c.cant_rad != rail.cant_rad || c.face != rail.face) continue;
    const std::size_t mid = pts.size() / 2;
    if (c.points.front().y_m != pts.front().y_m || c.points.back().z_m != pts.back().z_m ||
        c.points[mid].z_m != pts[mid].z_m)
      continue;
    if (std::memcmp(c.points.data(), pts.data(), pts.size() * sizeof(ProfilePoint)) != 0) continue;
    c.used = cache_clock;
    return c.shape;
  }
  ++cache_misses;
  auto shape =
      std::make_shared<const RailShape>(sample_rail_shape(rail.profile, rail.cant_rad, setup.grid_step_m, rail.face));
  CachedShape* slot = nullptr;
  if (cache.size() < kCacheEntries) {
    slot = &cache.emplace_back();
  } else {
    slot = &*std::min_element(cache.begin(), cache.end(),
                              [](const CachedShape& a, const CachedShape& b) { return a.used < b.used; });
  }
  slot->points.assign(pts.begin(), pts.end());
  slot->cant_rad = rail.cant_rad;
  slot->face = rail.face;
  slot->shape = shape;
  slot->used = cache_clock;
  return shape;
}

void WheelsetContactModel::Impl::place_rails(Side side, std::span<const RailPlacement> given,
                                             std::vector<std::shared_ptr<const RailShape>>& keep,
                                             std::vector<RailGrid>& grids) const {
  keep.clear();
  grids.clear();
  if (given.empty())
    throw std::invalid_argument(std::string("contact: no rail given for the ") +
                                (side == Side::left ? "left" : "right") + " wheel");
  for (const auto& r : given) {
    keep.push_back(shape_for(r));
    grids.push_back(place_rail(*keep.back(), r.y_origin_m, r.z_origin_m));
  }
}

SearchWindow* WheelsetContactModel::Impl::warm_window(Side side, std::size_t rail) const {
  struct Entry {
    std::uint64_t serial = 0;
    int side = 0;
    std::size_t rail = 0;
    SearchWindow window;
  };
  constexpr std::size_t kEntries = 64;
  thread_local std::array<Entry, kEntries> entries;
  thread_local std::size_t next_slot = 0;
  for (auto& e : entries)
    if (e.serial == serial && e.side == static_cast<int>(side) && e.rail == rail) return &e.window;
  Entry& e = entries[next_slot];
  next_slot = (next_slot + 1) % kEntries;
  e = Entry{serial, static_cast<int>(side), rail, SearchWindow{}};
  return &e.window;
}

WheelsetContactModel::~WheelsetContactModel() = default;
WheelsetContactModel::WheelsetContactModel(WheelsetContactModel&&) noexcept = default;
WheelsetContactModel& WheelsetContactModel::operator=(WheelsetContactModel&&) noexcept = default;
const WheelsetContactSetup& WheelsetContactModel::setup() const { return impl_->setup; }
double WheelsetContactModel::rest_axle_height_m() const { return impl_->rest_axle_height; }

WheelsetContactModel::Impl::SideResult WheelsetContactModel::Impl::evaluate_side(
    Side side, const WheelsetKinematics& k, std::span<const RailMotion> motion, std::span<const RailGrid> grids,
    double dz, bool normal_only, bool first_touch) const {
  const double sg = sign_of(side);
  SideResult out;
  out.contact.force_on_each_rail_N.assign(grids.size(), Eigen::Vector3d::Zero());
  out.contact.y_on_each_rail_m.assign(grids.size(), 0.0);
  // Per-call buffers kept per thread: an evaluation allocates only what it returns.
  thread_local std::vector<double> weight;
  weight.assign(grids.size(), 0.0);
  thread_local ContactRegions regions;
  for (std::size_t r = 0; r < grids.size(); ++r) {
    const RailMotion m = r < motion.size() ? motion[r] : RailMotion{};
    SidePose pose;
    pose.eta_m = sg * k.y_m;
    pose.z_axle_m = rest_axle_height + k.z_m + dz;
    pose.roll_rad = sg * k.roll_rad;
    pose.yaw_rad = k.yaw_rad;
    pose.rail_u_eta_m = sg * m.uy_m;
    pose.rail_u_z_m = m.uz_m;
    // A check rail is searched in its turned frame (contact_geometry.hpp, RailShape).
    const bool sideways = grids[r].search_rotation_rad != 0;
    pose.rail_roll_rad = sg * m.roll_rad - grids[r].search_rotation_rad;
    const WheelSamples& surface = sideways ? wheel_back : wheel;
    if (first_touch && !sideways) {
      find_contact_regions_reference(surface, grids[r], pose, setup.patch_merge_gap_m, regions);
      out.max_vertical_penetration = std::max(out.max_vertical_penetration, regions.deepest_m);
    } else if (setup.resolution == ContactResolution::standard && setup.normal == NormalMethod::semi_hertz) {
      if (setup.warm_start) {
        SearchWindow* window = warm_window(side, r);
        const SearchWindow last = *window;
        WarmStartUse use;
        find_contact_regions_resampled(surface, grids[r], pose, setup.patch_merge_gap_m, setup.strips_per_patch,
                                       regions, &last, window, &use);
        (use.windowed ? windowed_searches : full_searches).fetch_add(1, std::memory_order_relaxed);
      } else {
        find_contact_regions_resampled(surface, grids[r], pose, setup.patch_merge_gap_m, setup.strips_per_patch,
                                       regions);
      }
    } else {
      find_contact_regions(surface, grids[r], pose, setup.patch_merge_gap_m, regions);
    }
    for (const ContactRegion& region : regions.regions) {
      const std::span<GapSample> gap = std::span(regions.samples).subspan(region.begin, region.end - region.begin);
      const std::size_t before = out.contact.patches.size();
      patch(side, static_cast<int>(r), grids[r], surface, m, gap, region.j0 - region.begin, region.j1 - region.begin,
            pose, k, normal_only, out);
      for (std::size_t p = before; p < out.contact.patches.size(); ++p) {
        const auto& cp = out.contact.patches[p];
        out.contact.force_on_each_rail_N[r] += cp.force_on_rail_N;
        const double w = std::abs(cp.force_on_rail_N.z()) + 1e-30;
        out.contact.y_on_each_rail_m[r] += w * cp.y_rail_m;
        weight[r] += w;
      }
    }
  }
  for (std::size_t r = 0; r < grids.size(); ++r) {
    if (weight[r] > 0) out.contact.y_on_each_rail_m[r] /= weight[r];
    out.contact.force_on_rail_N += out.contact.force_on_each_rail_N[r];
  }
  return out;
}

void WheelsetContactModel::Impl::patch(Side side, int rail_index, const RailGrid& grid,
                                       const WheelSamples& wheel, const RailMotion& m, std::span<GapSample> gap,
                                       std::size_t j0, std::size_t j1, const SidePose& pose,
                                       const WheelsetKinematics& k, bool normal_only, SideResult& out) const {
  const double sg = sign_of(side);
  thread_local std::vector<InterpenetrationSample> smp;
  smp.clear();
  // The standard cut is the semi-Hertzian strips' (Hertz is one ellipse from the deepest sample
  // and the region's ends: it keeps the fine search, unchanged; the exact methods their grid).
  const bool standard = setup.resolution == ContactResolution::standard && setup.normal == NormalMethod::semi_hertz;
  // Meusnier: the rolling-direction curvature is cos γ / (2 r) with γ the normal's angle from the
  // wheel's radius (vertical); in a check rail's turned frame γ = γ_grid - search rotation. It is
  // floored at cos 89°: a normal along the axle (flat back face on a vertical rail face) would be
  // a line contact along the whole chord, which the patch methods cannot take.
  const double c_turn = std::cos(grid.search_rotation_rad), s_turn = std::sin(grid.search_rotation_rad);
  constexpr double kCosMin = 0.0174524064372835;  // cos 89°
  auto rolling_curvature = [&](const GapSample& g) {
    const double c_vertical = std::max(kCosMin, std::abs(g.cos_gamma * c_turn + g.sin_gamma * s_turn));
    return c_vertical / (2 * -wheel.h_m[g.wheel_index]);
  };
  const double half_step = 0.5 * setup.grid_step_m;
  double s_start = 0, s_end = 0;
  // Standard resolution: the region with its neighbours cut into strips_per_patch equal strips
  // (patch_resampling.hpp); fine: every sample a strip.
  thread_local ResampledPatch cut;
  // The semi-Hertzian strips are cut anew; Hertz needs only the deepest sample and the ends,
  // which the standard search keeps as the fine one has them.
  const bool cut_strips = standard && setup.normal == NormalMethod::semi_hertz;
  if (cut_strips) {
    complete_region(grid, gap, 0, gap.size());
    thread_local std::vector<PatchSample> points;
    points.clear();
    for (const auto& g : gap) points.push_back({g.s_m, g.d_m * g.cos_gamma, rolling_curvature(g), g.cos_gamma, g.sin_gamma});
    resample_patch(points, j0, j1, half_step, setup.strips_per_patch, cut);
    smp.assign(cut.samples.begin(), cut.samples.end());
    s_start = cut.s_start_m, s_end = cut.s_end_m;
  } else {
    complete_region(grid, gap, j0, j1);
    for (std::size_t j = j0; j < j1; ++j) {
      const auto& g = gap[j];
      smp.push_back({g.s_m, g.d_m * g.cos_gamma, rolling_curvature(g)});  // normal interpenetration, Meusnier
    }
    // Region ends where d crosses zero, from the neighbouring samples when there are any.
    // The neighbour outside lies one sample step away along the surface (arc length not
    // computed for it): measure it with the inside sample's slope.
    auto crossing = [&](std::size_t in, std::size_t outside) {
      const double a = gap[in].d_m, b = gap[outside].d_m;
      const double step = std::abs(gap[outside].eta_m - gap[in].eta_m) / gap[in].cos_gamma;
      return gap[in].s_m + (outside > in ? 1.0 : -1.0) * step * a / (a - b);
    };
    s_start = j0 > 0 ? crossing(j0, j0 - 1) : gap[j0].s_m - half_step;
    s_end = j1 < gap.size() ? crossing(j1 - 1, j1) : gap[j1 - 1].s_m + half_step;
  }
  // The rail's normal at strip sample i.
  auto sin_of = [&](std::size_t i) { return cut_strips ? cut.sin_gamma[i] : gap[j0 + i].sin_gamma; };
  auto cos_of = [&](std::size_t i) { return cut_strips ? cut.cos_gamma[i] : gap[j0 + i].cos_gamma; };

  // The strips reuse their buffer from call to call (patch() is not re-entered on a thread).
  thread_local PatchStrips strips;
  strips.strips.clear();
  strips.normal_force_N = strips.a_m = strips.b_m = 0;
  ExactPatch exact;
  double centre_s = 0;
  std::size_t imax = 0;
  for (std::size_t i = 1; i < smp.size(); ++i)
    if (smp[i].d_m > smp[imax].d_m) imax = i;
  double gamma_c = 0;
  double p_max = 0, a_max = 0;
  if (setup.normal == NormalMethod::semi_hertz) {
    semi_hertz_patch(smp, s_start, s_end, E_star, strips, &centre_s, standard);
    if (strips.strips.empty()) return;
    // Normal of the resultant: every strip pushes along its own local normal.
    double fy = 0, fz = 0;
    for (const auto& st : strips.strips) {
      const double f = 0.5 * M_PI * st.a_m * st.p0_Pa * st.width_m;
      fy += f * sin_of(st.sample);
      fz += f * cos_of(st.sample);
      p_max = std::max(p_max, st.p0_Pa);
      a_max = std::max(a_max, st.a_m);
    }
    gamma_c = std::atan2(fy, fz);
  } else if (setup.normal == NormalMethod::exact) {
    exact = exact_patch_normal(smp, s_start, s_end, setup.material, setup.exact_elements);
    if (!(exact.normal.load_N > 0)) return;
    strips.normal_force_N = exact.normal.load_N;
    centre_s = exact.centre_s_m;
    const ContactGrid& eg = exact.influence->grid();
    double fy = 0, fz = 0;
    std::size_t q = 0;
    for (int jc = 0; jc < eg.ny; ++jc) {  // every column pushes along the normal of its nearest sample
      while (q + 1 < smp.size() && std::abs(smp[q + 1].s_m - eg.y(jc)) < std::abs(smp[q].s_m - eg.y(jc))) ++q;
      fy += exact.column_load_N[jc] * gap[j0 + q].sin_gamma;
      fz += exact.column_load_N[jc] * gap[j0 + q].cos_gamma;
    }
    gamma_c = std::atan2(fy, fz);
    p_max = exact.p_max_Pa;
    a_max = exact.a_m;
  } else {
    const double half = 0.5 * (s_end - s_start);
    const double delta = smp[imax].d_m, A = smp[imax].A_1pm;
    // Lateral curvature from the width of the interpenetration region (exact for a quadratic
    // gap). A local fit of d'' at the maximum was tried: on measured or sampled profiles it
    // jumps as samples enter the fit window, and the load with it (0.6 % on the flange).
    const double B = delta / (half * half);
    const auto h = hertz_from_approach(A, B, delta, E_star);
    strips = hertz_patch_strips(h);
    centre_s = smp[imax].s_m;
    gamma_c = std::atan2(sin_of(imax), cos_of(imax));
    p_max = h.p_max_Pa;
    a_max = h.a_m;
  }
  if (!(strips.normal_force_N > 0)) return;
  gamma_c += pose.rail_roll_rad;  // rest frame of the rail -> side frame

  // Patch centre: the sample nearest the centre arc length.
  std::size_t ic = j0;
  for (std::size_t j = j0; j < j1; ++j)
    if (std::abs(gap[j].s_m - centre_s) < std::abs(gap[ic].s_m - centre_s)) ic = j;
  GapSample centre_sample = gap[ic];
  // The standard search keeps every n-th sample of a wide region: the grid's sample nearest the
  // centre is taken from the wheel samples between the two kept ones around it.
  if (cut_strips) {
    std::size_t lo = ic, hi = ic;
    if (gap[ic].s_m > centre_s && ic > 0) lo = ic - 1;
    if (gap[ic].s_m < centre_s && ic + 1 < gap.size()) hi = ic + 1;
    if (hi > lo && gap[hi].wheel_index - gap[lo].wheel_index > 1) {
      const double t = (centre_s - gap[lo].s_m) / (gap[hi].s_m - gap[lo].s_m);
      const auto jc = static_cast<std::size_t>(std::lround(gap[lo].wheel_index + t * (gap[hi].wheel_index - gap[lo].wheel_index)));
      GapSample q;
      if (WheelOnRail(wheel, grid, pose).sample(jc, q)) {
        complete_region(grid, std::span(&q, 1), 0, 1);
        centre_sample = q;
      }
    }
  }
  const auto& g = centre_sample;
  const double radius = -wheel.h_m[g.wheel_index];

  ContactPatch cp;
  cp.rail = rail_index;
  cp.contact_angle_rad = gamma_c;
  cp.penetration_m = smp[imax].d_m;
  if (cut_strips) {  // the deepest sample of the grid (the search keeps it), as the fine cut reports
    cp.penetration_m = 0;
    for (std::size_t j = j0; j < j1; ++j) cp.penetration_m = std::max(cp.penetration_m, gap[j].d_m * gap[j].cos_gamma);
  }
  cp.rolling_radius_m = radius;
  cp.y_wheel_m = wheel.y_profile_m[g.wheel_index];
  {  // rail profile coordinate: undo placement and cant of the rail at rest
    const double dx = g.eta_m - grid.origin_eta_m, dz = (g.z_m + 0.5 * g.d_m) - grid.origin_z_m;
    cp.y_rail_m = std::cos(grid.cant_rad) * dx + std::sin(grid.cant_rad) * dz;
  }
  // Contact point in the side frame (wheel and rail surfaces meet half-way), moved with the rail.
  const double cq = std::cos(pose.rail_roll_rad), sq = std::sin(pose.rail_roll_rad);
  const double px = g.eta_m - grid.origin_eta_m, pz = g.z_m + 0.5 * g.d_m - grid.origin_z_m;
  const double eta_c = grid.origin_eta_m + pose.rail_u_eta_m + cq * px - sq * pz;
  const double z_c = grid.origin_z_m + pose.rail_u_z_m + sq * px + cq * pz;
  cp.y_track_m = sg * eta_c;
  cp.z_track_m = z_c;
  cp.Fn_N = strips.normal_force_N;
  cp.semi_axis_a_m = setup.normal == NormalMethod::hertz ? strips.a_m : a_max;
  if (setup.normal == NormalMethod::exact) {
    cp.semi_axis_b_m = exact.b_m;
  } else if (setup.normal == NormalMethod::semi_hertz) {
    cp.semi_axis_b_m = 0.5 * strips.loaded_width_m;  // half the lateral extent of the loaded strips
  } else {
    cp.semi_axis_b_m = strips.b_m;
  }
  cp.p_max_Pa = p_max;

  // Contact frame and creepages from the rigid-body velocities of the wheel's and the rail's
  // material points at the contact (creepage_kinematics.hpp). The wheel centre is where the
  // search put it (pose: load-driven evaluation lowers it by dz).
  const Eigen::Vector3d n(0, -sg * std::sin(gamma_c), std::cos(gamma_c));
  const Eigen::Vector3d c(0, k.y_m, pose.z_axle_m);
  RailSectionMotion rail;
  rail.roll_centre_m = Eigen::Vector3d(0, sg * (grid.origin_eta_m + pose.rail_u_eta_m), grid.origin_z_m + pose.rail_u_z_m);
  rail.velocity_mps = Eigen::Vector3d(0, m.vy_mps, m.vz_mps);
  rail.roll_rate_rad_s = m.roll_rate_rad_s;
  const ContactKinematics kin = contact_kinematics(k, c, sg * wheel.e_m[g.wheel_index], radius, n, rail);
  const Eigen::Vector3d &t1 = kin.t1, &t2 = kin.t2, &p = kin.point_m;
  // Strip positions run outwards along the rail surface (side frame); the patch frame's
  // lateral axis is t2, so they change sign where t2 points inwards (the right wheel rolling
  // forwards, the left one rolling backwards).
  const Eigen::Vector3d outwards(0, sg * std::cos(gamma_c), std::sin(gamma_c));
  if (t2.dot(outwards) < 0)
    for (auto& st : strips.strips) st.y_m = -st.y_m;
  const Creepages cr = kin.creep;
  cp.point_m = p;
  cp.normal = n;
  cp.rolling_direction = t1;
  cp.lead_m = kin.lead_m;
  // The exact lead of the material point, a point of its profile circle (the first-order r·tan γ·ψ
  // differs by 0.12 % on the flange at 16.8 mrad and grows without bound as the normal nears the
  // horizontal, on a check rail).
  cp.x_m = kin.lead_m;
  cp.creep_x = cr.xi_x;
  cp.creep_y = cr.xi_y;
  cp.spin_1_per_m = cr.spin_1pm;
  TangentialForce tf;
  // Standard resolution: the strips are already the patch's discretisation, none merged.
  constexpr int kNoMerging = 1 << 20;
  if (normal_only) {
  } else if (setup.tangential == TangentialMethod::exact) {
    // The grid's lateral axis runs along s outwards; the solver wants it along t2 and centred
    // on the patch centre (the creepages' reference point).
    const ContactGrid& eg = exact.influence->grid();
    const bool mirror = t2.dot(outwards) < 0;
    ContactGrid tg = eg;
    tg.y0_m = mirror ? centre_s - eg.y0_m - eg.ny * eg.dy_m : eg.y0_m - centre_s;
    std::vector<double> pt(exact.normal.p_Pa.size());
    for (int jc = 0; jc < eg.ny; ++jc)
      for (int ic2 = 0; ic2 < eg.nx; ++ic2)
        pt[ic2 + eg.nx * (mirror ? eg.ny - 1 - jc : jc)] = exact.normal.p_Pa[ic2 + eg.nx * jc];
    const auto ts = exact_tangential(HalfSpaceInfluence(tg, setup.material), pt, cr, setup.material.friction);
    tf = ts.force;
    cp.adhesion_elements = ts.adhesion_elements;
    cp.slip_elements = ts.slip_elements;
    cp.element_area_m2 = eg.dx_m * eg.dy_m;
  } else if (setup.tangential == TangentialMethod::fastsim_strip) {
    tf = standard ? fastsim_strip(strips, cr, setup.material, setup.fastsim_cells, kNoMerging)
                  : fastsim_strip(strips, cr, setup.material);
  } else if (setup.tangential == TangentialMethod::fastsim_3flex) {
    tf = standard ? fastsim_three_flexibilities(strips, cr, setup.material, setup.fastsim_cells, kNoMerging)
                  : fastsim_three_flexibilities(strips, cr, setup.material);
  } else if (setup.tangential == TangentialMethod::strip_theory) {
    tf = strip_theory(strips, cr, setup.material);
  } else {
    tf = shen_hedrick_elkins(strips, cr, setup.material);
  }
  const Eigen::Vector3d on_wheel = tf.Fx_N * t1 + tf.Fy_N * t2 + cp.Fn_N * n;
  cp.force_on_rail_N = -on_wheel;
  out.moment += (p - c).cross(on_wheel);
  out.contact.patches.push_back(cp);
}

namespace {
WheelsetContactForces assemble(std::array<WheelContact, 2> wheels, const Eigen::Vector3d& moment) {
  WheelsetContactForces f;
  f.wheel = std::move(wheels);
  f.force_on_wheelset_N = -(f.wheel[0].force_on_rail_N + f.wheel[1].force_on_rail_N);
  f.moment_on_wheelset_Nm = moment;
  return f;
}
}  // namespace

WheelsetContactForces WheelsetContactModel::evaluate(
    const WheelsetKinematics& k, const std::array<std::span<const RailMotion>, 2>& motion) const {
  if (const std::string bad = non_finite_field(k); !bad.empty())
    throw std::invalid_argument("contact: the wheelset state is not finite (" + bad + ")");
  auto L = impl_->evaluate_side(Side::left, k, motion[0], impl_->rails[0], 0.0);
  auto R = impl_->evaluate_side(Side::right, k, motion[1], impl_->rails[1], 0.0);
  return assemble({std::move(L.contact), std::move(R.contact)}, L.moment + R.moment);
}

WheelsetContactForces WheelsetContactModel::evaluate(
    const WheelsetKinematics& k, const std::array<std::span<const RailMotion>, 2>& motion,
    const std::array<std::span<const RailPlacement>, 2>& rails) const {
  if (const std::string bad = non_finite_field(k); !bad.empty())
    throw std::invalid_argument("contact: the wheelset state is not finite (" + bad + ")");
  thread_local std::array<std::vector<std::shared_ptr<const RailShape>>, 2> keep;
  thread_local std::array<std::vector<RailGrid>, 2> grids;
  for (int s = 0; s < 2; ++s) impl_->place_rails(static_cast<Side>(s), rails[s], keep[s], grids[s]);
  auto L = impl_->evaluate_side(Side::left, k, motion[0], grids[0], 0.0);
  auto R = impl_->evaluate_side(Side::right, k, motion[1], grids[1], 0.0);
  return assemble({std::move(L.contact), std::move(R.contact)}, L.moment + R.moment);
}

WheelsetContactModel::Impl::SideResult WheelsetContactModel::Impl::side_for_load(
    Side side, const WheelsetKinematics& k, std::span<const RailGrid> grids, double load) const {
  if (!(load > 0) || !std::isfinite(load))
    throw std::invalid_argument("contact: load per wheel must be positive, got " + std::to_string(load));
  const auto start = evaluate_side(side, k, {}, grids, 0.0, false, true);
  if (start.max_vertical_penetration < -1e8)
    throw std::invalid_argument("contact: the wheel lies over no rail in this position");
  // Lower the wheel by δ from first touch (axle shift touch - δ). The load grows as δ^(3/2)
  // for Hertz, so the secant works on load^(2/3), almost linear in δ, inside a bracket.
  const double touch = start.max_vertical_penetration;
  SideResult r;
  // The exact tangential problem costs far more than the normal one: the load iteration runs
  // on the normal problem alone, with the vertical part of the tangential forces from the last
  // full solve taken as a fraction of the normal forces' vertical part, then one full solve
  // updates that fraction. A fraction, not a fixed force: in full slip (the flange under yaw)
  // the traction is μ p, proportional to the load, and its vertical part there is 0.7 of the
  // normal one; an additive correction then oscillates (10 → 3 → 7.9 kN of normal part) and
  // three passes left the wheel at 13.5 kN instead of 10 kN. The fraction barely moves with δ,
  // so this converges in two or three full solves.
  const bool deferred = setup.tangential == TangentialMethod::exact;
  double tangential_fraction = 0, delta_last = 0;
  constexpr int kMaxPasses = 8;
  for (int pass = 0; pass < (deferred ? kMaxPasses : 1); ++pass) {
    const double target = std::cbrt(load * load);
    auto vertical = [&] { return std::max(0.0, -r.contact.force_on_rail_N.z() * (1 + tangential_fraction)); };
    auto f = [&](double delta) {
      delta_last = delta;
      r = evaluate_side(side, k, {}, grids, touch - delta, deferred);
      const double v = vertical();
      return std::cbrt(v * v) - target;
    };
    double lo = 0, flo = -target, hi = 1e-4, fhi = f(hi);
    for (int i = 0; fhi < 0 && i < 40; ++i) {
      lo = hi, flo = fhi;
      hi *= 2;
      fhi = f(hi);
    }
    if (fhi < 0) throw std::runtime_error("contact: cannot reach the load (wheel sinks through the rail profile)");
    double x = hi;
    for (int it = 0; it < 100; ++it) {
      x = lo - flo * (hi - lo) / (fhi - flo);
      if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
      const double fx = f(x);
      if (std::abs(vertical() - load) <= 1e-7 * load) break;
      if (fx < 0) {
        lo = x, flo = fx;
      } else {
        hi = x, fhi = fx;
      }
    }
    if (!deferred) break;
    const double normal_part = -r.contact.force_on_rail_N.z();
    r = evaluate_side(side, k, {}, grids, touch - delta_last, false);
    const double total = -r.contact.force_on_rail_N.z();
    if (std::abs(total - load) <= 1e-6 * load) break;
    if (pass + 1 == kMaxPasses)
      throw std::runtime_error("contact: the exact solver's load iteration did not converge (vertical force " +
                               std::to_string(total) + " N for a load of " + std::to_string(load) + " N)");
    if (normal_part > 0) tangential_fraction = total / normal_part - 1;
  }
  return r;
}

WheelsetContactModel::Impl::SideResult WheelsetContactModel::Impl::side_for_approach(
    Side side, const WheelsetKinematics& k, std::span<const RailGrid> grids, double approach_m) const {
  if (!(approach_m >= 0) || !std::isfinite(approach_m))
    throw std::invalid_argument("contact: approach must be >= 0, got " + std::to_string(approach_m));
  const auto start = evaluate_side(side, k, {}, grids, 0.0, false, true);
  if (start.max_vertical_penetration < -1e8)
    throw std::invalid_argument("contact: the wheel lies over no rail in this position");
  return evaluate_side(side, k, {}, grids, start.max_vertical_penetration - approach_m);
}

WheelsetContactForces WheelsetContactModel::evaluate_for_load(const WheelsetKinematics& k,
                                                              double load) const {
  if (const std::string bad = non_finite_field(k); !bad.empty())
    throw std::invalid_argument("contact: the wheelset state is not finite (" + bad + ")");
  std::array<Impl::SideResult, 2> res;
  for (int s = 0; s < 2; ++s) res[s] = impl_->side_for_load(static_cast<Side>(s), k, impl_->rails[s], load);
  return assemble({std::move(res[0].contact), std::move(res[1].contact)}, res[0].moment + res[1].moment);
}

WheelContact WheelsetContactModel::evaluate_wheel_for_load(Side side, const WheelsetKinematics& k,
                                                           std::span<const RailPlacement> rails,
                                                           double load_N) const {
  std::vector<std::shared_ptr<const RailShape>> keep;
  std::vector<RailGrid> grids;
  impl_->place_rails(side, rails, keep, grids);
  return impl_->side_for_load(side, k, grids, load_N).contact;
}

WheelContact WheelsetContactModel::evaluate_wheel_for_approach(Side side, const WheelsetKinematics& k,
                                                               std::span<const RailPlacement> rails,
                                                               double approach_m) const {
  std::vector<std::shared_ptr<const RailShape>> keep;
  std::vector<RailGrid> grids;
  impl_->place_rails(side, rails, keep, grids);
  return impl_->side_for_approach(side, k, grids, approach_m).contact;
}

std::uint64_t WheelsetContactModel::rail_samplings() const {
  std::lock_guard lock(impl_->cache_mutex);
  return impl_->cache_misses;
}

std::uint64_t WheelsetContactModel::windowed_searches() const {
  return impl_->windowed_searches.load(std::memory_order_relaxed);
}
std::uint64_t WheelsetContactModel::full_searches() const { return impl_->full_searches.load(std::memory_order_relaxed); }

}  // namespace vti::mbs

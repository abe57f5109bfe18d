// The fast contact-region search (block bounds, contact_region_search.hpp) against the reference
// search over every sample: the same regions, sample for sample, bit for bit, over a sweep of
// lateral shift, yaw, roll, rail motion and approach on tread, flange, a second rail beside the
// first, two crowns that merge or not, a crossing's nose and wing rail, and a check rail.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "mbs/contact/contact_region_search.hpp"
#include "mbs/contact/wheelset_contact.hpp"
#include "mbs/profiles/rail_60e1.hpp"
#include "mbs/profiles/s1002_wheel.hpp"
#include "mbs/profiles/variable_profile.hpp"

using namespace vti::mbs;

namespace {

struct Coverage {
  int cases = 0, contacts = 0, flange = 0, several = 0, merged = 0, deep = 0;
};

// Equal bit for bit: both searches evaluate each sample with the same arithmetic (WheelOnRail),
// so any difference, even 1 ulp, means the fast search took or dropped a sample it should not.
void expect_same_regions(const ContactRegions& fast, const ContactRegions& ref, const std::string& what) {
  ASSERT_EQ(fast.regions.size(), ref.regions.size()) << what;
  for (std::size_t r = 0; r < ref.regions.size(); ++r) {
    const ContactRegion &a = fast.regions[r], &b = ref.regions[r];
    ASSERT_EQ(a.j0 - a.begin, b.j0 - b.begin) << what << " region " << r;
    ASSERT_EQ(a.j1 - a.j0, b.j1 - b.j0) << what << " region " << r;
    ASSERT_EQ(a.end - a.j1, b.end - b.j1) << what << " region " << r;
    for (std::size_t i = 0; i < b.end - b.begin; ++i) {
      const GapSample &p = fast.samples[a.begin + i], &q = ref.samples[b.begin + i];
      ASSERT_EQ(p.wheel_index, q.wheel_index) << what << " region " << r << " sample " << i;
      ASSERT_EQ(p.eta_m, q.eta_m) << what;
      ASSERT_EQ(p.z_m, q.z_m) << what;
      ASSERT_EQ(p.d_m, q.d_m) << what;
    }
  }
}

// Sweeps one wheel over one rail. The axle height is set from the reference search's deepest
// sample so that each approach in the list is met whatever the profiles (negative: clear by that
// much, within the 1 mm band the search keeps).
void sweep(const WheelSamples& wheel, const RailGrid& rail, const std::string& name, Coverage& cov,
           const std::vector<double>& lateral_m = {-0.008, -0.003, 0.0, 0.002, 0.005, 0.007, 0.0085, 0.010},
           double rest_axle_m = 0.46) {
  ContactRegions fast, ref;
  for (double eta : lateral_m)
    for (double yaw : {-0.006, 0.0, 0.001, 0.015})
      for (double roll : {-0.004, 0.0, 0.0025})
        for (int motion = 0; motion < 3; ++motion)
          for (double approach : {-0.4e-3, 1e-6, 30e-6, 0.15e-3, 0.6e-3, 2.5e-3}) {
            SidePose pose;
            pose.eta_m = eta;
            pose.yaw_rad = yaw;
            pose.roll_rad = roll;
            pose.z_axle_m = rest_axle_m;
            if (motion == 1) pose.rail_u_eta_m = 0.4e-3, pose.rail_u_z_m = -0.3e-3, pose.rail_roll_rad = 0.003;
            if (motion == 2) pose.rail_u_eta_m = -0.2e-3, pose.rail_u_z_m = 0.1e-3, pose.rail_roll_rad = -0.006;
            // First touch: lift by the deepest sample until it is within 1 nm of zero.
            for (int it = 0; it < 4; ++it) {
              find_contact_regions_reference(wheel, rail, pose, 2e-3, ref);
              if (!(ref.deepest_m > -1e8)) break;
              pose.z_axle_m += ref.deepest_m / std::cos(pose.rail_roll_rad);
            }
            if (!(ref.deepest_m > -1e8)) continue;  // not over this rail
            pose.z_axle_m -= approach;
            find_contact_regions_reference(wheel, rail, pose, 2e-3, ref);
            find_contact_regions(wheel, rail, pose, 2e-3, fast);
            const std::string what = name + ": eta " + std::to_string(eta) + " yaw " + std::to_string(yaw) +
                                     " roll " + std::to_string(roll) + " motion " + std::to_string(motion) +
                                     " approach " + std::to_string(approach);
            ASSERT_NO_FATAL_FAILURE(expect_same_regions(fast, ref, what));
            ++cov.cases;
            cov.contacts += !ref.regions.empty();
            cov.several += ref.regions.size() > 1;
            cov.deep += approach > 1e-3 && !ref.regions.empty();
            for (const auto& r : ref.regions) {
              double steepest = 0;
              for (std::size_t j = r.j0 + 1; j < r.j1; ++j) {
                const GapSample &a = ref.samples[j - 1], &b = ref.samples[j];
                steepest = std::max(steepest, std::abs((b.z_m + b.d_m - a.z_m - a.d_m) / (b.eta_m - a.eta_m)));
                cov.merged += b.d_m <= 0;  // a non-positive sample inside: two runs merged
              }
              cov.flange += steepest > 1.0;  // the rail's surface steeper than 45° inside the region
            }
          }
}

WheelsetContactSetup s1002() {
  WheelsetContactSetup s;
  s.wheel_profile = s1002_wheel_profile();
  return s;
}

}  // namespace

TEST(ContactRegionSearch, SameRegionsAsTheReferenceOnTreadFlangeAndASecondRail) {
  const WheelsetContactSetup s = s1002();
  const WheelSamples wheel = sample_wheel(s);
  const RailPlacement stock = RailPlacement::at_gauge(rail_60e1_profile(), std::atan(1.0 / 40), 1.435);
  const RailShape shape = sample_rail_shape(stock.profile, stock.cant_rad, s.grid_step_m);
  Coverage cov;
  sweep(wheel, place_rail(shape, stock.y_origin_m, stock.z_origin_m), "60E1 1:40", cov);
  // A switch rail beside the stock rail: 60E1 upright, 2.5 mm inboard (its gauge face under the
  // flange) and 0.2 mm lower, searched on its own as the model does for each rail of a side.
  const RailShape upright = sample_rail_shape(stock.profile, 0.0, s.grid_step_m);
  sweep(wheel, place_rail(upright, stock.y_origin_m - 2.5e-3, stock.z_origin_m - 0.2e-3), "switch rail", cov);
  // Measured: 3456 cases compared, 2880 in contact, 1165 regions steeper than 45° (flange), 576
  // pressed over 1 mm; the bounds only make sure the sweep reaches what it claims to cover.
  EXPECT_GT(cov.contacts, cov.cases / 2) << cov.cases;
  EXPECT_GT(cov.flange, 100);
  EXPECT_GT(cov.deep, 100);
}

TEST(ContactRegionSearch, SameRegionsAsTheReferenceWhereRegionsMergeOrStayApart) {
  // Two circular crowns on one rail head (test_sc_contact.cpp, merge rule): the gap between the
  // regions is narrower or wider than the 2 mm merge gap, shallower or deeper than the approach.
  Coverage cov;
  std::vector<ProfilePoint> flat;
  for (int i = 0; i <= 1300; ++i) flat.push_back({-0.070 + i * 1e-4, 0.0});
  WheelsetContactSetup s;
  s.wheel_profile = Profile(flat, "flat wheel");
  const WheelSamples wheel = sample_wheel(s);
  for (const auto& [R, c] : {std::pair{0.3, 0.006}, std::pair{0.05, 0.0015}, std::pair{0.3, 0.0025}}) {
    std::vector<ProfilePoint> r;
    for (int i = 0; i <= 700; ++i) {
      const double y = -0.035 + i * 1e-4, yc = y < 0 ? -c : c;
      const double u = std::min(std::abs(y - yc), 0.999 * R);
      r.push_back({y, std::sqrt(R * R - u * u) - R});
    }
    const RailShape shape = sample_rail_shape(Profile(r, "twin crown"), 0.0, s.grid_step_m);
    sweep(wheel, place_rail(shape, 0.75, 0.0), "twin crown R " + std::to_string(R), cov,
          {-0.001, 0.0, 0.0004, 0.002}, 0.46);
  }
  // A wheel with a groove 1.1 mm wide and 4 mm deep over a crown: the regions either side lie
  // closer than the merge gap; pressed 2.5 mm in, the groove (1.5 mm clear, shallower than the
  // regions) merges them, and its samples, more than 1 mm clear, are kept by the ends of their
  // run: the merged region holds just those.
  {
    std::vector<ProfilePoint> grooved;
    for (int i = 0; i <= 1300; ++i) {
      const double y = -0.070 + i * 1e-4;
      grooved.push_back({y, std::abs(y) < 0.55e-3 ? 4e-3 : 0.0});
    }
    WheelsetContactSetup g;
    g.wheel_profile = Profile(grooved, "grooved wheel");
    std::vector<ProfilePoint> r;
    for (int i = 0; i <= 700; ++i) {
      const double y = -0.035 + i * 1e-4;
      r.push_back({y, -y * y / 0.6});
    }
    const RailShape shape = sample_rail_shape(Profile(r, "crown"), 0.0, s.grid_step_m);
    const int merged_before = cov.merged;
    sweep(sample_wheel(g), place_rail(shape, 0.75, 0.0), "grooved wheel", cov, {-0.0005, 0.0, 0.0003}, 0.46);
    EXPECT_GT(cov.merged, merged_before);
  }
  // A crossing: nose and wing rail in one profile (CONTACT's cross+wing, s = 0), two heads 44 mm
  // apart: two regions that never merge.
  const VariableProfile cw = read_slcs(std::string(VTI_TEST_DATA_DIR) + "/profiles/cross+wing.slcs");
  const WheelSamples s1002_wheel = sample_wheel(s1002());
  const RailShape crossing = sample_rail_shape(cw.at(0), 0.0, s.grid_step_m);
  sweep(s1002_wheel, place_rail(crossing, 0.705, 0.0), "cross+wing", cov, {-0.02, -0.01, 0.0, 0.005, 0.01});
  // Measured: 4320 cases, 549 with two regions on one rail, 292 non-positive samples inside merged regions.
  EXPECT_GT(cov.several, 50) << cov.cases;  // two regions on one rail
  EXPECT_GT(cov.merged, 10) << cov.cases;   // and merged ones
}

TEST(ContactRegionSearch, CheckRailsTakeTheReferenceSearch) {
  // A check rail is searched sideways over every sample of the wheel's back: the fast search hands
  // it to the reference, so both give the same regions by construction; checked on a contact.
  const WheelsetContactSetup s = s1002();
  const WheelSamples back = sample_wheel_back(s);
  const Profile upright = rail_60e1_profile();
  std::vector<ProfilePoint> mirrored;
  for (auto it = upright.points().rbegin(); it != upright.points().rend(); ++it) mirrored.push_back({-it->y_m, it->z_m});
  const RailShape shape = sample_rail_shape(Profile(mirrored, "check"), 0.0, s.grid_step_m, RailFace::check);
  // Placed as in test_sc_contact.cpp (42 mm flangeway, 20 mm above the running rail), right wheel.
  double top = -1;
  for (const auto& p : mirrored) top = std::max(top, p.z_m);
  const RailGrid grid = place_rail(shape, 0.7175 - 0.042 - 0.0357, 0.020 - top);
  const double rest = WheelsetContactModel([] {
                        WheelsetContactSetup t = s1002();
                        for (auto& side : t.rails) side.push_back(RailPlacement::at_gauge(rail_60e1_profile(), std::atan(1.0 / 40), 1.435));
                        return t;
                      }()).rest_axle_height_m();
  int contacts = 0;
  ContactRegions fast, ref;
  for (double eta = -0.010; eta <= 0.010; eta += 0.5e-3) {
    SidePose pose;
    pose.z_axle_m = rest - 1e-4;
    pose.rail_roll_rad = -shape.search_rotation_rad;
    pose.eta_m = eta;
    find_contact_regions_reference(back, grid, pose, 2e-3, ref);
    find_contact_regions(back, grid, pose, 2e-3, fast);
    ASSERT_NO_FATAL_FAILURE(expect_same_regions(fast, ref, "check rail, eta " + std::to_string(eta)));
    contacts += !ref.regions.empty();
  }
  EXPECT_GT(contacts, 3);
}

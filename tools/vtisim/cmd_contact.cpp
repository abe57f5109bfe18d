// vtisim contact: one wheelset on two rails, or one wheel on the rails placed under it (S&C:
// stock + switch rail, wing rail + nose, profiles from .slcs slices at a position s), loaded by a
// force per wheel or pressed a given approach into the rails; prints the contact patches and
// forces (table, or JSON with --json).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <algorithm>
#include <array>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>
#include <utility>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "mbs/contact/wheelset_contact.hpp"
#include "mbs/profiles/profile_reader.hpp"
#include "mbs/profiles/profile_role.hpp"
#include "mbs/profiles/rail_60e1.hpp"
#include "mbs/profiles/s1002_wheel.hpp"
#include "mbs/profiles/variable_profile.hpp"
#include "vtisim/command_registry.hpp"

namespace vtisim {
namespace {

struct ContactArgs {
  std::string wheel_profile = "s1002";
  std::vector<std::string> rail_profiles{"60e1"};
  std::vector<double> rail_y_mm, rail_z_mm, s_mm;
  std::string wheel;  // "" (both wheels, rails at gauge), "left" or "right" (one wheel, rails placed)
  double rail_cant_rad = std::atan(1.0 / 40.0);
  double gauge_mm = 1435, gauge_height_mm = 14, flange_back_mm = 1360, wheel_radius_mm = 460;
  double flange_back_pos_mm = -70;
  double lateral_mm = 0, yaw_rad = 0, roll_rad = 0, load_N = 50e3, speed_mps = 20;
  double approach_mm = NAN;
  double pitch_rate_rad_s = 0;
  bool pitch_rate_given = false;  // else speed / nominal radius
  double friction = 0.3, shear_modulus_pa = 82e9, poisson = 0.28;
  int exact_elements = 24;
  std::string resolution = "standard";
  int strips_per_patch = 32, fastsim_cells = 12;
  double grid_step_mm = 0.1;
  bool json = false;
  std::string normal = "semi-hertz", tangential = "fastsim_3flex";
};

bool is_slices_file(const std::string& arg) {
  return std::filesystem::path(arg).extension() == ".slcs";
}

// Point spacing of the built-in profiles: the contact grid's (--grid-step-mm), so a finer grid
// sees a finer profile, not the 0.1 mm polygon.
double builtin_step_m = 1e-4;

vti::mbs::Profile load_profile(const std::string& arg, const char* option, const char* builtin,
                               vti::mbs::Profile (*make)(double), vti::mbs::ProfileRole role) {
  std::string lower = arg;
  for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == builtin) return make(builtin_step_m);
  if (!std::filesystem::exists(arg))
    throw std::invalid_argument(std::string(option) + " '" + arg + "': neither the built-in profile '" +
                                builtin + "' nor an existing profile file");
  return vti::mbs::read_profile_file(arg, role);
}

// Rail profile k of the command line: a fixed profile, or a .slcs variable profile taken at
// its --s-mm (one --s-mm for every .slcs rail, or one per rail in order).
vti::mbs::Profile rail_profile(const ContactArgs& a, std::size_t k) {
  const std::string& arg = a.rail_profiles[k];
  if (!is_slices_file(arg)) return load_profile(arg, "--rail-profile", "60e1", &vti::mbs::rail_60e1_profile,
                                                   vti::mbs::ProfileRole::rail);
  if (!std::filesystem::exists(arg))
    throw std::invalid_argument("--rail-profile '" + arg + "': no such slices file");
  if (a.s_mm.empty())
    throw std::invalid_argument("--rail-profile '" + arg + "' varies along the track: give its position with --s-mm");
  if (a.s_mm.size() != 1 && a.s_mm.size() != a.rail_profiles.size())
    throw std::invalid_argument("--s-mm given " + std::to_string(a.s_mm.size()) + " times for " +
                                std::to_string(a.rail_profiles.size()) + " rail profiles: give it once or once per rail");
  const double s_mm = a.s_mm.size() == 1 ? a.s_mm[0] : a.s_mm[k];
  const auto variable = vti::mbs::read_slcs(arg);
  const double first = variable.slices().front().s_m * 1e3, last = variable.slices().back().s_m * 1e3;
  if (!(s_mm >= first && s_mm <= last))
    throw std::invalid_argument(fmt::format("--s-mm {} outside the slices of '{}': they run from {} to {} mm", s_mm,
                                            arg, first, last));
  return variable.at(s_mm * 1e-3);
}

nlohmann::json patch_json(const vti::mbs::ContactPatch& p) {
  return {{"rail", p.rail},
          {"y_rail_mm", p.y_rail_m * 1e3},
          {"y_wheel_mm", p.y_wheel_m * 1e3},
          {"y_track_mm", p.y_track_m * 1e3},
          {"z_track_mm", p.z_track_m * 1e3},
          {"x_mm", p.x_m * 1e3},
          {"contact_angle_rad", p.contact_angle_rad},
          {"rolling_radius_mm", p.rolling_radius_m * 1e3},
          {"penetration_mm", p.penetration_m * 1e3},
          {"Fn_N", p.Fn_N},
          {"Fx_N", p.force_on_rail_N.x()},
          {"Fy_N", p.force_on_rail_N.y()},
          {"Fz_N", p.force_on_rail_N.z()},
          {"semi_axis_a_mm", p.semi_axis_a_m * 1e3},
          {"semi_axis_b_mm", p.semi_axis_b_m * 1e3},
          {"p_max_Pa", p.p_max_Pa},
          {"creep_x", p.creep_x},
          {"creep_y", p.creep_y},
          {"spin_1_per_m", p.spin_1_per_m},
          {"lead_mm", p.lead_m * 1e3},
          {"point_mm", {p.point_m.x() * 1e3, p.point_m.y() * 1e3, p.point_m.z() * 1e3}}};
}

int run_contact(const ContactArgs& a) {
  using namespace vti::mbs;
  const bool by_approach = !std::isnan(a.approach_mm);
  if (by_approach && !(a.approach_mm >= 0 && std::isfinite(a.approach_mm)))
    throw std::invalid_argument("--approach-mm must be >= 0, got " + fmt::format("{}", a.approach_mm));
  // Every number must be finite: a NaN would pass the range checks below and reach the
  // contact search (pitch rate: NaN is "not given", checked by its option).
  const std::pair<const char*, double> numbers[] = {
      {"--rail-cant", a.rail_cant_rad}, {"--gauge-mm", a.gauge_mm},
      {"--gauge-height-mm", a.gauge_height_mm}, {"--flange-back-mm", a.flange_back_mm},
      {"--wheel-radius-mm", a.wheel_radius_mm}, {"--flange-back-pos-mm", a.flange_back_pos_mm},
      {"--lateral-mm", a.lateral_mm}, {"--yaw-rad", a.yaw_rad}, {"--roll-rad", a.roll_rad},
      {"--load-N", a.load_N}, {"--speed-mps", a.speed_mps}, {"--friction", a.friction},
      {"--shear-modulus-pa", a.shear_modulus_pa}, {"--poisson", a.poisson}};
  for (const auto& [option, value] : numbers)
    if (!std::isfinite(value))
      throw std::invalid_argument(fmt::format("{} {}: expected a finite number", option, value));
  if (a.pitch_rate_given && !std::isfinite(a.pitch_rate_rad_s))
    throw std::invalid_argument(
        fmt::format("--pitch-rate-rad-s {}: expected a finite number", a.pitch_rate_rad_s));
  if (!by_approach && !(a.load_N > 0)) throw std::invalid_argument("--load-N must be positive, got " + fmt::format("{}", a.load_N));
  if (!(a.wheel_radius_mm > 0)) throw std::invalid_argument("--wheel-radius-mm must be positive");
  if (!a.wheel.empty() && a.wheel != "left" && a.wheel != "right")
    throw std::invalid_argument("--wheel '" + a.wheel + "': expected left or right");
  const bool single = !a.wheel.empty();
  const std::size_t n_rails = a.rail_profiles.size();
  if (!single) {
    if (n_rails != 1)
      throw std::invalid_argument("several --rail-profile options need --wheel left|right (one wheel, each rail "
                                  "placed by --rail-y-mm)");
    if (!a.rail_y_mm.empty() || !a.rail_z_mm.empty())
      throw std::invalid_argument("--rail-y-mm/--rail-z-mm place the rails of one wheel: give --wheel left|right "
                                  "(without it both rails are placed by --gauge-mm)");
  } else {
    if (a.rail_y_mm.size() != n_rails)
      throw std::invalid_argument("--wheel " + a.wheel + ": give one --rail-y-mm per --rail-profile (" +
                                  std::to_string(n_rails) + " rail profiles, " + std::to_string(a.rail_y_mm.size()) +
                                  " --rail-y-mm)");
    if (!a.rail_z_mm.empty() && a.rail_z_mm.size() != n_rails && a.rail_z_mm.size() != 1)
      throw std::invalid_argument("--rail-z-mm: give it once or once per --rail-profile");
  }
  if (!a.s_mm.empty() && std::none_of(a.rail_profiles.begin(), a.rail_profiles.end(), is_slices_file))
    throw std::invalid_argument("--s-mm is the position along a .slcs rail profile, and no --rail-profile is one");
  if (!(a.grid_step_mm >= 0.005 && a.grid_step_mm <= 1))
    throw std::invalid_argument(fmt::format("--grid-step-mm {}: expected 0.005 ... 1 mm", a.grid_step_mm));
  builtin_step_m = 1e-3 * a.grid_step_mm;
  WheelsetContactSetup s;
  s.grid_step_m = 1e-3 * a.grid_step_mm;
  s.wheel_profile = load_profile(a.wheel_profile, "--wheel-profile", "s1002", &s1002_wheel_profile,
                                 ProfileRole::wheel);
  s.nominal_radius_m = a.wheel_radius_mm * 1e-3;
  s.flange_back_pos_m = a.flange_back_pos_mm * 1e-3;
  s.back_to_back_m = a.flange_back_mm * 1e-3;
  const double sg = a.wheel == "right" ? -1.0 : 1.0;
  std::vector<RailPlacement> placed;
  for (std::size_t k = 0; k < n_rails; ++k) {
    const Profile rail = rail_profile(a, k);
    if (!single) {
      placed.push_back(RailPlacement::at_gauge(rail, a.rail_cant_rad, a.gauge_mm * 1e-3, a.gauge_height_mm * 1e-3));
      continue;
    }
    // Track frame y (left +) to the side frame's outward distance.
    const double y_out = sg * a.rail_y_mm[k] * 1e-3;
    if (!(y_out > 0))
      throw std::invalid_argument(fmt::format("--rail-y-mm {}: the {} wheel's rails lie at y {} 0 (track frame, y to the left)",
                                              a.rail_y_mm[k], a.wheel, sg > 0 ? ">" : "<"));
    RailPlacement r;
    r.profile = rail;
    r.cant_rad = a.rail_cant_rad;
    r.y_origin_m = y_out;
    r.z_origin_m = a.rail_z_mm.empty() ? 0.0 : 1e-3 * (a.rail_z_mm.size() == 1 ? a.rail_z_mm[0] : a.rail_z_mm[k]);
    placed.push_back(std::move(r));
  }
  for (auto& side : s.rails) side = placed;
  s.material = {a.shear_modulus_pa, a.poisson, a.friction};
  s.normal = a.normal == "hertz" ? NormalMethod::hertz : a.normal == "exact" ? NormalMethod::exact : NormalMethod::semi_hertz;
  s.tangential = a.tangential == "she"             ? TangentialMethod::she
                 : a.tangential == "exact"         ? TangentialMethod::exact
                 : a.tangential == "fastsim_3flex" ? TangentialMethod::fastsim_3flex
                 : a.tangential == "strip_theory"  ? TangentialMethod::strip_theory
                                                   : TangentialMethod::fastsim_strip;
  if ((a.normal == "exact") != (a.tangential == "exact"))
    throw std::invalid_argument("--normal exact and --tangential exact go together (got --normal " + a.normal +
                                " --tangential " + a.tangential + ")");
  if (!(a.exact_elements >= 4 && a.exact_elements <= 64))
    throw std::invalid_argument("--exact-elements must lie in [4, 64], got " + std::to_string(a.exact_elements));
  s.exact_elements = a.exact_elements;
  s.resolution = a.resolution == "fine" ? ContactResolution::fine : ContactResolution::standard;
  s.strips_per_patch = a.strips_per_patch;
  s.fastsim_cells = a.fastsim_cells;
  const WheelsetContactModel model(std::move(s));

  WheelsetKinematics k;
  k.y_m = a.lateral_mm * 1e-3;
  k.yaw_rad = a.yaw_rad;
  k.roll_rad = a.roll_rad;
  k.speed_mps = a.speed_mps;
  k.spin_rad_s = a.pitch_rate_given ? a.pitch_rate_rad_s : a.speed_mps / (a.wheel_radius_mm * 1e-3);
  // The wheels reported: both, or the one asked for.
  std::array<std::optional<WheelContact>, 2> wheels;
  for (int w = 0; w < 2; ++w) {
    if (single && w != (sg > 0 ? 0 : 1)) continue;
    const Side side = static_cast<Side>(w);
    const auto& rails = model.setup().rails[w];
    wheels[w] = by_approach ? model.evaluate_wheel_for_approach(side, k, rails, a.approach_mm * 1e-3)
                            : model.evaluate_wheel_for_load(side, k, rails, a.load_N);
  }

  const char* names[2] = {"left", "right"};
  if (a.json) {
    nlohmann::json out;
    for (int w = 0; w < 2; ++w) {
      if (!wheels[w]) continue;
      const auto& c = *wheels[w];
      nlohmann::json patches = nlohmann::json::array();
      for (const auto& p : c.patches) {
        auto j = patch_json(p);
        if (a.tangential == "exact")
          j["exact"] = {{"elements", a.exact_elements * a.exact_elements},
                        {"adhesion_elements", p.adhesion_elements},
                        {"slip_elements", p.slip_elements},
                        {"element_area_mm2", p.element_area_m2 * 1e6},
                        {"adhesion_area_mm2", p.adhesion_elements * p.element_area_m2 * 1e6},
                        {"slip_area_mm2", p.slip_elements * p.element_area_m2 * 1e6}};
        patches.push_back(j);
      }
      nlohmann::json rails = nlohmann::json::array();
      for (std::size_t r = 0; r < c.force_on_each_rail_N.size(); ++r)
        rails.push_back({{"profile", a.rail_profiles[r]},
                         {"Fx_N", c.force_on_each_rail_N[r].x()},
                         {"Fy_N", c.force_on_each_rail_N[r].y()},
                         {"Fz_N", c.force_on_each_rail_N[r].z()},
                         {"y_rail_mm", c.y_on_each_rail_m[r] * 1e3}});
      out[names[w]] = {{"Fx_N", c.force_on_rail_N.x()},
                       {"Fy_N", c.force_on_rail_N.y()},
                       {"Fz_N", c.force_on_rail_N.z()},
                       {"rails", rails},
                       {"patches", patches}};
    }
    out["normal"] = a.normal;
    out["tangential"] = a.tangential;
    if (by_approach) {
      out["approach_mm"] = a.approach_mm;
    } else {
      out["load_per_wheel_N"] = a.load_N;
    }
    out["rest_axle_height_mm"] = model.rest_axle_height_m() * 1e3;
    std::cout << out.dump(2) << "\n";
    return 0;
  }
  std::string rails_named;
  for (const auto& r : a.rail_profiles) rails_named += (rails_named.empty() ? "" : " + ") + r;
  fmt::print("vtisim contact: {} / {}, normal {}, tangential {}, {}\n", a.wheel_profile, rails_named, a.normal,
             a.tangential,
             by_approach ? fmt::format("approach {} mm", a.approach_mm) : fmt::format("load {:.0f} N per wheel", a.load_N));
  fmt::print("Forces on the rails, track frame (x forward, y left, z up)\n");
  for (int w = 0; w < 2; ++w) {
    if (!wheels[w]) continue;
    const auto& c = *wheels[w];
    fmt::print("{:<5}  Fx {:10.1f} N  Fy {:10.1f} N  Fz {:10.1f} N  ({} patch{})\n", names[w],
               c.force_on_rail_N.x(), c.force_on_rail_N.y(), c.force_on_rail_N.z(), c.patches.size(),
               c.patches.size() == 1 ? "" : "es");
  }
  fmt::print("\n{:<5} {:>4} {:>9} {:>9} {:>8} {:>10} {:>9} {:>9} {:>7} {:>7} {:>8} {:>7} {:>10} {:>10} {:>10}\n",
             "wheel", "rail", "y_rail", "y_wheel", "angle", "Fn", "Fx", "Fy", "a", "b", "p_max", "lead", "xi",
             "eta", "phi");
  fmt::print("{:<5} {:>4} {:>9} {:>9} {:>8} {:>10} {:>9} {:>9} {:>7} {:>7} {:>8} {:>7} {:>10} {:>10} {:>10}\n", "",
             "", "mm", "mm", "rad", "N", "N", "N", "mm", "mm", "MPa", "mm", "-", "-", "1/m");
  for (int w = 0; w < 2; ++w)
    for (const auto& p : wheels[w] ? wheels[w]->patches : std::vector<ContactPatch>{})
      fmt::print("{:<5} {:>4} {:9.2f} {:9.2f} {:8.4f} {:10.1f} {:9.1f} {:9.1f} {:7.2f} {:7.2f} {:8.0f} {:7.2f} {:10.3e} "
                 "{:10.3e} {:10.3e}\n",
                 names[w], p.rail, p.y_rail_m * 1e3, p.y_wheel_m * 1e3, p.contact_angle_rad, p.Fn_N,
                 p.force_on_rail_N.x(), p.force_on_rail_N.y(), p.semi_axis_a_m * 1e3, p.semi_axis_b_m * 1e3,
                 p.p_max_Pa * 1e-6, p.lead_m * 1e3, p.creep_x, p.creep_y, p.spin_1_per_m);
  return 0;
}

const CommandRegistration reg{CommandSpec{
    "", "contact",
    "Wheel/rail contact of one wheelset (or one wheel on S&C rails) under a load or approach: patches, pressures, forces", 40,
    [](CLI::App& cmd) -> std::function<int()> {
      auto a = std::make_shared<ContactArgs>();
      cmd.add_option("--wheel-profile", a->wheel_profile,
                     "Wheel profile: 's1002' (generated from EN 13715) or a .prw/.txt file "
                     "(left-wheel convention, flange at negative y)")->capture_default_str();
      cmd.add_option("--rail-profile", a->rail_profiles,
                     "Rail profile: '60e1' (generated from its arcs, upright), a .prr/.txt file, or a CONTACT .slcs "
                     "file of slices varying along the track (taken at --s-mm). Repeat it with --wheel to put "
                     "several rails under one wheel (stock + switch rail, wing rail + nose)")
          ->capture_default_str();
      cmd.add_option("--s-mm", a->s_mm,
                     "Position along a .slcs rail profile, mm in the file's slice positions (times U_SCALE); "
                     "linear between slices, pointwise in y; must lie within the slices. Once for every .slcs "
                     "rail or once per --rail-profile, in order");
      cmd.add_option("--wheel", a->wheel,
                     "One wheel only, 'left' or 'right', on the rails placed by --rail-y-mm/--rail-z-mm "
                     "(default: both wheels of the wheelset, one rail each placed by --gauge-mm)");
      cmd.add_option("--rail-y-mm", a->rail_y_mm,
                     "With --wheel: lateral position of each rail profile's origin in the track frame, mm, y to "
                     "the left (so > 0 for the left wheel, < 0 for the right); one per --rail-profile, in order");
      cmd.add_option("--rail-z-mm", a->rail_z_mm,
                     "With --wheel: height of each rail profile's origin in the track frame, mm, z up (default 0); "
                     "once, or once per --rail-profile");
      cmd.add_option("--rail-cant", a->rail_cant_rad,
                     "Rail inclination in rad, head leaning to the track centre (1:40 = 0.025; use 0 "
                     "for a profile file that is already canted)")->capture_default_str();
      cmd.add_option("--gauge-mm", a->gauge_mm, "Track gauge between the gauge faces, mm")->capture_default_str();
      cmd.add_option("--gauge-height-mm", a->gauge_height_mm,
                     "Depth below the rail top where the gauge is measured, mm")->capture_default_str();
      cmd.add_option("--flange-back-mm", a->flange_back_mm,
                     "Back-to-back distance between the two wheels' flange backs, mm")->capture_default_str();
      cmd.add_option("--wheel-radius-mm", a->wheel_radius_mm,
                     "Nominal rolling radius at the wheel profile's origin (taping line), mm")->capture_default_str();
      cmd.add_option("--flange-back-pos-mm", a->flange_back_pos_mm,
                     "Lateral coordinate of the flange back in the wheel profile, mm (S1002: -70, origin on "
                     "the taping line)")->capture_default_str();
      cmd.add_option("--lateral-mm", a->lateral_mm,
                     "Lateral displacement of the wheelset, mm, + towards the left rail")->capture_default_str();
      cmd.add_option("--yaw-rad", a->yaw_rad, "Yaw angle of the wheelset, rad (right-handed about z up)")
          ->capture_default_str();
      cmd.add_option("--roll-rad", a->roll_rad, "Roll angle of the wheelset, rad (+: left wheel up)")
          ->capture_default_str();
      auto* load = cmd.add_option("--load-N", a->load_N,
                                  "Vertical load per wheel, N; the wheel's height is solved for it")
                       ->capture_default_str();
      cmd.add_option("--approach-mm", a->approach_mm,
                     "Instead of --load-N: the wheel pressed this far (mm, >= 0) vertically into the undeformed "
                     "rails below the height where it first touches them; the load follows")
          ->excludes(load);
      cmd.add_option("--speed-mps", a->speed_mps, "Forward speed, m/s")->capture_default_str();
      auto* pitch = cmd.add_option("--pitch-rate-rad-s", a->pitch_rate_rad_s,
                                   "Wheelset rotation about its axle, rad/s (default: speed / "
                                   "nominal radius)");
      cmd.add_option("--friction", a->friction, "Coefficient of friction")->capture_default_str();
      cmd.add_option("--shear-modulus-pa", a->shear_modulus_pa, "Shear modulus of wheel and rail steel, Pa")
          ->capture_default_str();
      cmd.add_option("--poisson", a->poisson, "Poisson's ratio of wheel and rail steel")->capture_default_str();
      cmd.add_flag("--json", a->json, "Print the result as JSON (per wheel: forces on the rail and patches)");
      cmd.add_option("--normal", a->normal,
                     "Normal problem: semi-hertz (strips), hertz (one ellipse) or exact (Kalker's theory on a grid, "
                     "with --tangential exact)")
          ->check(CLI::IsMember({"semi-hertz", "hertz", "exact"}))->capture_default_str();
      cmd.add_option("--tangential", a->tangential,
                     "Tangential problem: fastsim (FastSim strip by strip, one weighted flexibility), fastsim_3flex "
                     "(FastSim with Kalker's three flexibilities), strip_theory (Carter per strip, Kalker-consistent "
                     "compliances), she (Shen-Hedrick-Elkins) or exact (Kalker's steady rolling on the exact normal "
                     "problem's grid; --json adds the adhesion/slip split)")
          ->check(CLI::IsMember({"fastsim", "fastsim_3flex", "strip_theory", "she", "exact"}))->capture_default_str();
      cmd.add_option("--resolution", a->resolution,
                     "Discretisation of each patch: standard (32 strips across every patch, 12 FastSim cells "
                     "each) or fine (every 0.1 mm sample a strip, 20 cells); docs/PHYSICS.md 4")
          ->check(CLI::IsMember({"standard", "fine"}))->capture_default_str();
      cmd.add_option("--grid-step-mm", a->grid_step_mm,
                     "Lateral sampling of both profiles (and point spacing of the built-in ones), mm; a finer one "
                     "with --resolution fine is the converged reference of the fast methods' discretisation")
          ->capture_default_str();
      cmd.add_option("--strips-per-patch", a->strips_per_patch, "Standard resolution: strips across each patch (4 ... 200)")
          ->capture_default_str();
      cmd.add_option("--fastsim-cells", a->fastsim_cells, "Standard resolution: FastSim cells along each strip (4 ... 64)")
          ->capture_default_str();
      cmd.add_option("--exact-elements", a->exact_elements,
                     "Exact methods: elements per direction of each patch's potential contact area (cost grows as "
                     "the 6th power)")->capture_default_str();
      cmd.footer(
          "Frames and signs. Track frame: x forward, y to the left, z up, origin on the track centre line at "
          "rail-top level; forces are those ON the rails, in the track frame. Profiles are read as for the LEFT "
          "wheel/rail seen in the direction of travel: y outwards (towards the field side), z up, so the flange "
          "and a rail's gauge face lie at negative profile y; the right side uses them mirrored. A rail profile's "
          "origin is placed at (--rail-y-mm, --rail-z-mm) with its y axis pointing outwards (+y on the left, "
          "-y on the right) after the cant (--rail-cant, head towards the track centre) has turned it about "
          "that origin. The wheel: the profile origin (taping line) sits at |y| = flange-back-mm/2 - "
          "flange-back-pos-mm (750 mm by default) from the wheelset centre, which is displaced by --lateral-mm "
          "(+ to the left). Contact angle: from vertical, + when the normal leans towards the track centre (the "
          "flange side) on either wheel. Approach: vertical, measured from first touch, + into the rail.");
      return [a, pitch] {
        a->pitch_rate_given = pitch->count() > 0;
        return run_contact(*a);
      };
    }}};

}  // namespace
}  // namespace vtisim

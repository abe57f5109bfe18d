// vtisim bench contact: wall time of one wheel/rail contact evaluation (contact search, normal
// and tangential problem) for one wheel, S1002 on 60E1 1:40 at 50 kN, for the two method pairs
// (semi-Hertz + FastSim strip, Hertz + SHE), on the tread (centred) and on the flange (7 mm).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <time.h>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "mbs/contact/contact_geometry.hpp"
#include "mbs/contact/exact_contact.hpp"
#include "mbs/contact/hertz.hpp"
#include "mbs/contact/kalker_coefficients.hpp"
#include "mbs/contact/tangential_contact.hpp"
#include "mbs/contact/wheelset_contact.hpp"
#include "mbs/profiles/rail_60e1.hpp"
#include "mbs/profiles/s1002_wheel.hpp"
#include "mbs/profiles/variable_profile.hpp"
#include "runs/run_output.hpp"
#include "vtisim/command_registry.hpp"

namespace vtisim {
namespace {

using namespace vti::mbs;

// CPU time of this thread: on a machine shared with other jobs the wall time counts the
// waiting too; both are reported.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

struct BenchArgs {
  std::string json_file;
  double seconds = 0.5;
  std::string resolution = "standard";
};

ContactResolution resolution_of(const std::string& r) {
  return r == "fine" ? ContactResolution::fine : ContactResolution::standard;
}

WheelsetContactModel make_model(NormalMethod n, TangentialMethod t, ContactResolution resolution,
                                bool warm_start = false) {
  WheelsetContactSetup s;
  s.wheel_profile = s1002_wheel_profile();
  const Profile rail = rail_60e1_profile();
  for (auto& side : s.rails) side.push_back(RailPlacement::at_gauge(rail, std::atan(1.0 / 40), 1.435));
  s.normal = n;
  s.tangential = t;
  s.resolution = resolution;
  s.warm_start = warm_start;
  return WheelsetContactModel(std::move(s));
}

// Penetration-driven position that loads the left wheel with `load`: bisection on z.
WheelsetKinematics loaded_position(const WheelsetContactModel& m, double y, double load) {
  WheelsetKinematics k;
  k.y_m = y;
  k.speed_mps = 30;
  k.spin_rad_s = 30 / 0.46;
  k.yaw_rad = 1e-3;
  // z_m from 5 mm below the rest position to 30 mm above (a shifted flange lifts the wheel).
  double lo = -5e-3, hi = 3e-2;
  for (int i = 0; i < 60; ++i) {
    k.z_m = 0.5 * (lo + hi);
    const double fz = -m.evaluate(k, {}).wheel[0].force_on_rail_N.z();
    (fz > load ? lo : hi) = k.z_m;
  }
  k.z_m = 0.5 * (lo + hi);
  return k;
}

// Whole-wheelset evaluations (two wheels each) in batches of 100 until `seconds` of wall time
// have passed: `evaluate(n)` makes evaluation n (0, 1, ...). Wall and thread CPU per wheel.
struct WheelTiming {
  long evaluations = 0;  // wheelset evaluations
  double seconds = 0, us_per_wheel = 0, cpu_us_per_wheel = 0;
};
template <class Evaluate>
WheelTiming time_wheelset_evaluations(double seconds, Evaluate&& evaluate) {
  WheelTiming t;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = thread_cpu_seconds();
  do {
    for (int i = 0; i < 100; ++i, ++t.evaluations) evaluate(t.evaluations);
    t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } while (t.seconds < seconds);
  t.us_per_wheel = t.seconds / (2.0 * t.evaluations) * 1e6;
  t.cpu_us_per_wheel = (thread_cpu_seconds() - c0) / (2.0 * t.evaluations) * 1e6;
  return t;
}

int run_bench(const BenchArgs& a) {
  if (!(a.seconds > 0)) throw std::invalid_argument("--seconds must be positive");
  struct Case { const char* normal; const char* tangential; NormalMethod n; TangentialMethod t; };
  const Case cases[] = {{"semi-hertz", "fastsim", NormalMethod::semi_hertz, TangentialMethod::fastsim_strip},
                        {"hertz", "she", NormalMethod::hertz, TangentialMethod::she}};
  const struct { const char* name; double y; } positions[] = {{"tread (centred)", 0.0}, {"flange (y = 7 mm)", 0.007}};
  nlohmann::json out;
  out["benchmark"] = "contact";
  out["what"] = "one wheel: contact search + normal + tangential problem, S1002 on 60E1 1:40, 50 kN, 0.1 mm grid";
  out["resolution"] = a.resolution;
  out["cases"] = nlohmann::json::array();
  fmt::print("{:<11} {:<11} {:<18} {:>8} {:>12} {:>10} {:>10}\n", "normal", "tangential", "position", "patches",
             "evaluations", "us/wheel", "cpu us");
  double checksum = 0;
  for (const auto& c : cases) {
    const auto model = make_model(c.n, c.t, resolution_of(a.resolution));
    for (const auto& p : positions) {
      const auto k = loaded_position(model, p.y, 50e3);
      const auto probe = model.evaluate(k, {});
      const WheelTiming t = time_wheelset_evaluations(
          a.seconds, [&](long) { checksum += model.evaluate(k, {}).force_on_wheelset_N.z(); });
      const long n = t.evaluations;
      const double elapsed = t.seconds, us_per_wheel = t.us_per_wheel;
      const double cpu_us_per_wheel = t.cpu_us_per_wheel;
      fmt::print("{:<11} {:<11} {:<18} {:>8} {:>12} {:>10.2f} {:>10.2f}\n", c.normal, c.tangential, p.name,
                 probe.wheel[0].patches.size(), 2 * n, us_per_wheel, cpu_us_per_wheel);
      out["cases"].push_back({{"normal", c.normal},
                              {"tangential", c.tangential},
                              {"position", p.name},
                              {"lateral_mm", p.y * 1e3},
                              {"patches_left", probe.wheel[0].patches.size()},
                              {"Fz_left_N", -probe.wheel[0].force_on_rail_N.z()},
                              {"wheel_evaluations", 2 * n},
                              {"seconds", elapsed},
                              {"time_per_wheel_us", us_per_wheel},
                              {"cpu_time_per_wheel_us", cpu_us_per_wheel}});
    }
  }
  // Warm start (docs/PHYSICS.md §4): the rows above are cold (every call scans the whole wheel,
  // setup.warm_start off). Here as in a time loop: semi-Hertz + FastSim, the wheelset moving
  // 2 µm across per call (sweeping ±0.1 mm about the position) with the warm start on, and the
  // same moving calls with it off (the cold cost of the same calls).
  out["warm_cases"] = nlohmann::json::array();
  fmt::print("\nwarm start, wheelset moving 2 um per call (semi-hertz + fastsim)\n{:<30} {:>10} {:>12} {:>10} {:>10} {:>9}\n",
             "position", "warm start", "evaluations", "us/wheel", "cpu us", "windowed");
  for (const auto& p : positions) {
    for (const bool warm : {false, true}) {
      const auto model = make_model(NormalMethod::semi_hertz, TangentialMethod::fastsim_strip,
                                    resolution_of(a.resolution), warm);
      auto k = loaded_position(model, p.y, 50e3);
      const double y0 = k.y_m;
      const auto w0 = model.windowed_searches(), f0 = model.full_searches();
      const WheelTiming t = time_wheelset_evaluations(a.seconds, [&](long n) {
        const long phase = n % 100;  // 0 .. 0.1 mm and back in 2 µm steps
        k.y_m = y0 + 2e-6 * (phase < 50 ? phase : 100 - phase);
        checksum += model.evaluate(k, {}).force_on_wheelset_N.z();
      });
      const long n = t.evaluations;
      const double elapsed = t.seconds, us = t.us_per_wheel, cpu_us = t.cpu_us_per_wheel;
      const auto windowed = model.windowed_searches() - w0, full = model.full_searches() - f0;
      const double share = windowed + full > 0 ? double(windowed) / double(windowed + full) : 0.0;
      fmt::print("{:<30} {:>10} {:>12} {:>10.2f} {:>10.2f} {:>8.1f}%\n", p.name, warm ? "on" : "off", 2 * n, us,
                 cpu_us, 100 * share);
      out["warm_cases"].push_back({{"position", p.name},
                                   {"warm_start", warm},
                                   {"step_um", 2.0},
                                   {"wheel_evaluations", 2 * n},
                                   {"windowed_share", share},
                                   {"seconds", elapsed},
                                   {"time_per_wheel_us", us},
                                   {"cpu_time_per_wheel_us", cpu_us}});
    }
  }

  // S&C: the rails given per call (WheelsetContactModel::evaluate with rails), semi-Hertz +
  // FastSim. Left wheel on two rails: the stock rail (60E1, constant: sampled once, then found in
  // the model's cache) and a switch rail whose profile varies along s (slices of 60E1 lowered
  // from 0.4 mm to 0 over 1 m, 2.5 mm inboard of the stock rail, as a blade rising against it),
  // taken at an s that advances 0.3 mm per call (30 m/s, 10 µs steps): a new profile every call.
  // Timed with the caller's VariableProfile::at in the loop, with the profiles prepared
  // beforehand (the model's cost: sampling the new profile, search, patches), and with both
  // rails constant (search and patches only).
  out["sc_cases"] = nlohmann::json::array();
  {
    const auto model = make_model(NormalMethod::semi_hertz, TangentialMethod::fastsim_strip, resolution_of(a.resolution));
    const RailPlacement stock = model.setup().rails[0][0];
    std::vector<ProfileSlice> slices;
    for (int i = 0; i <= 10; ++i) {
      std::vector<ProfilePoint> pts = stock.profile.points();
      for (auto& q : pts) q.z_m -= 0.4e-3 * (1 - 0.1 * i);
      slices.push_back({0.1 * i, Profile(std::move(pts), "switch rail slice " + std::to_string(i))});
    }
    const VariableProfile blade(std::move(slices));
    RailPlacement sw = stock;
    sw.y_origin_m -= 2.5e-3;
    constexpr int kPrepared = 512;
    std::vector<Profile> prepared;
    for (int i = 0; i < kPrepared; ++i) prepared.push_back(blade.at(0.5 + 3e-4 * i));
    std::vector<RailPlacement> left{stock, sw};
    const std::vector<RailPlacement> right{model.setup().rails[1][0]};
    auto k = loaded_position(model, 0.0, 50e3);
    k.z_m -= 2e-4;
    // 0: constant rail per call, 1: s-varying, 2: s-varying prepared, 3: the two rails constant
    // (so 2 - 3 is the cost of sampling a new profile, 1 - 2 that of VariableProfile::at).
    struct ScCase { const char* name; int mode; };
    const ScCase sc[] = {{"60E1 per call (cached)", 0},
                         {"stock + switch rail, s varies, profile_at in loop", 1},
                         {"stock + switch rail, s varies, profiles prepared", 2},
                         {"stock + switch rail, both constant (cached)", 3}};
    fmt::print("\nS&C, rails per call (semi-hertz + fastsim)\n{:<52} {:>8} {:>12} {:>10} {:>10} {:>10}\n", "case",
               "patches", "evaluations", "us/wheel", "cpu us", "samplings");
    for (const auto& c : sc) {
      left = {stock, sw};
      left[1].profile = prepared[0];
      if (c.mode == 0) left.resize(1);
      const auto probe = model.evaluate(k, {}, {left, right});
      const auto samplings0 = model.rail_samplings();
      const WheelTiming t = time_wheelset_evaluations(a.seconds, [&](long n) {
        if (c.mode == 1) left[1].profile = blade.at(0.5 + 3e-4 * ((n + 1) % 1500));  // n = 0 is the probe's
        if (c.mode == 2) left[1].profile = prepared[(n + 1) % kPrepared];
        checksum += model.evaluate(k, {}, {left, right}).force_on_wheelset_N.z();
      });
      const long n = t.evaluations;
      const double elapsed = t.seconds, us = t.us_per_wheel, cpu_us = t.cpu_us_per_wheel;
      const auto samplings = model.rail_samplings() - samplings0;
      fmt::print("{:<52} {:>8} {:>12} {:>10.2f} {:>10.2f} {:>10}\n", c.name, probe.wheel[0].patches.size(), 2 * n, us,
                 cpu_us, samplings);
      out["sc_cases"].push_back({{"case", c.name},
                                 {"rails_left", left.size()},
                                 {"patches_left", probe.wheel[0].patches.size()},
                                 {"wheel_evaluations", 2 * n},
                                 {"seconds", elapsed},
                                 {"rail_samplings", samplings},
                                 {"time_per_wheel_us", us},
                                 {"cpu_time_per_wheel_us", cpu_us}});
    }
    // The sampling alone (what a new profile costs the model, contact_geometry.hpp).
    long ns = 0;
    const double s0 = thread_cpu_seconds();
    do {
      for (int i = 0; i < 100; ++i, ++ns)
        checksum += sample_rail_shape(prepared[ns % kPrepared], stock.cant_rad, model.setup().grid_step_m).z_m[10];
    } while (thread_cpu_seconds() - s0 < 0.2 * a.seconds);
    const double sampling_us = (thread_cpu_seconds() - s0) / ns * 1e6;
    fmt::print("sampling one new rail profile ({} points, 0.1 mm grid): {:.2f} us cpu\n",
               prepared[0].points().size(), sampling_us);
    out["sc_sampling_cpu_us"] = sampling_us;
    out["sc_profile_points"] = prepared[0].points().size();
  }
  if (!std::isfinite(checksum)) throw std::runtime_error("non-finite contact forces during the benchmark");
  if (!a.json_file.empty()) {
    vti::runs::write_json_file(a.json_file, out);
    fmt::print("wrote {}\n", a.json_file);
  }
  return 0;
}

// vtisim bench contact-grid: FastSim (strip) and Shen-Hedrick-Elkins against the exact-theory
// solver on Hertzian patches of a/b = 0.1 ... 10 (wheel radius 0.46 m, 20 kN, G = 82 GPa,
// ν = 0.28, μ = 0.3), over creepages and spins scaled to each patch's saturation: ξ* = μN /
// (G a b C11) etc., so every patch sees the same mix of adhesion and slip. All three methods
// work on the same Hertz pressure, so only the tangential solutions are compared.
struct GridArgs {
  std::string json_file;
  int elements = 500;  // exact solver: elements in the potential area (about square elements)
};

int run_grid(const GridArgs& a) {
  if (a.elements < 64 || a.elements > 3600) throw std::invalid_argument("--elements must lie in [64, 3600]");
  const WheelRailMaterial m{82e9, 0.28, 0.3};
  const double Estar = m.shear_modulus_Pa / (1 - m.poisson), A = 1 / (2 * 0.46), N = 20e3;
  struct Mix { const char* name; double fx, fy, fs; };  // fractions of the saturating creepages
  const Mix mixes[] = {{"xi 0.3", 0.3, 0, 0},        {"xi 1.0", 1.0, 0, 0},          {"eta 0.3", 0, 0.3, 0},
                       {"eta 1.0", 0, 1.0, 0},       {"spin 0.5", 0, 0, 0.5},        {"spin 2", 0, 0, 2.0},
                       {"eta 0.5 + spin 0.5", 0, 0.5, 0.5}, {"xi 0.5 + eta 0.5", 0.5, 0.5, 0},
                       {"xi 0.3 + eta -0.3 + spin 1", 0.3, -0.3, 1.0}};
  // The fast methods compared, by their `contact.tangential` names.
  struct Method { const char* name; TangentialForce (*solve)(const PatchStrips&, const Creepages&, const WheelRailMaterial&); };
  const Method methods[] = {
      {"fastsim_strip", [](const PatchStrips& p, const Creepages& c, const WheelRailMaterial& mm) { return fastsim_strip(p, c, mm); }},
      {"fastsim_3flex", [](const PatchStrips& p, const Creepages& c, const WheelRailMaterial& mm) { return fastsim_three_flexibilities(p, c, mm); }},
      {"strip_theory", [](const PatchStrips& p, const Creepages& c, const WheelRailMaterial& mm) { return strip_theory(p, c, mm); }},
      {"she", [](const PatchStrips& p, const Creepages& c, const WheelRailMaterial& mm) { return shen_hedrick_elkins(p, c, mm); }}};
  constexpr int kMethods = sizeof(methods) / sizeof(methods[0]);
  nlohmann::json out;
  out["benchmark"] = "contact-grid";
  out["what"] = "fast tangential methods vs Kalker's exact theory (same Hertz pressure), force deviation |F - F_exact| / |F_exact|";
  out["cases"] = nlohmann::json::array();
  fmt::print("{:>5} {:<28} {:>9}", "a/b", "creepage (of saturation)", "|F| exact");
  for (const auto& me : methods) fmt::print(" {:>14}", me.name);
  fmt::print(" {:>9}\n", "exact ms");
  int flagged[kMethods] = {}, total = 0;
  double worst[kMethods] = {}, sum_dev[kMethods] = {};
  for (const double ratio : {0.1, 0.3, 1.0, 3.0, 10.0}) {
    double B = A / (ratio * ratio);
    for (int it = 0; it < 80; ++it) B *= std::pow(hertz_shape(A, B).b_over_a * ratio, 1.5);
    const auto hz = hertz_from_load(A, B, N, Estar);
    const auto strips = hertz_patch_strips(hz, 40);
    ContactGrid g;
    g.nx = std::clamp(static_cast<int>(std::lround(std::sqrt(a.elements * ratio))), 6, 80);
    g.ny = std::clamp(a.elements / g.nx, 6, 80);
    g.x0_m = -1.02 * hz.a_m, g.y0_m = -1.02 * hz.b_m;
    g.dx_m = 2.04 * hz.a_m / g.nx, g.dy_m = 2.04 * hz.b_m / g.ny;
    const HalfSpaceInfluence inf(g, m);
    std::vector<double> p(g.size());
    double load = 0;
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const double r = 1 - std::pow(g.x(i) / hz.a_m, 2) - std::pow(g.y(j) / hz.b_m, 2);
        p[i + g.nx * j] = r > 0 ? hz.p_max_Pa * std::sqrt(r) : 0.0;
        load += p[i + g.nx * j] * g.dx_m * g.dy_m;
      }
    for (auto& v : p) v *= N / load;  // the grid carries the same load as the strips
    const auto k = kalker_coefficients(ratio, m.poisson);
    const double G = m.shear_modulus_Pa, ab = hz.a_m * hz.b_m, muN = m.friction * N;
    const double xs = muN / (G * ab * k.c11), ys = muN / (G * ab * k.c22), ss = muN / (G * std::pow(ab, 1.5) * k.c23);
    for (const auto& mx : mixes) {
      const Creepages c{mx.fx * xs, mx.fy * ys, mx.fs * ss};
      const double c0 = thread_cpu_seconds();
      const auto ex = exact_tangential(inf, p, c, m.friction);
      const double ms = (thread_cpu_seconds() - c0) * 1e3;
      const double Fe = std::hypot(ex.force.Fx_N, ex.force.Fy_N);
      nlohmann::json row = {{"a_over_b", ratio}, {"a_mm", hz.a_m * 1e3}, {"b_mm", hz.b_m * 1e3},
                            {"creepage", mx.name}, {"xi", c.xi_x}, {"eta", c.xi_y}, {"spin_1pm", c.spin_1pm},
                            {"exact", {{"Fx_N", ex.force.Fx_N}, {"Fy_N", ex.force.Fy_N},
                                       {"adhesion_elements", ex.adhesion_elements}, {"slip_elements", ex.slip_elements},
                                       {"grid", {g.nx, g.ny}}, {"cpu_ms", ms}}}};
      fmt::print("{:>5.1f} {:<28} {:>9.1f}", ratio, mx.name, Fe);
      ++total;
      for (int im = 0; im < kMethods; ++im) {
        const auto f = methods[im].solve(strips, c, m);
        const double d = std::hypot(f.Fx_N - ex.force.Fx_N, f.Fy_N - ex.force.Fy_N) / Fe;
        flagged[im] += d > 0.1;
        worst[im] = std::max(worst[im], d);
        sum_dev[im] += d;
        fmt::print(" {:>8.1f} {:>4.1f}%{}", std::hypot(f.Fx_N, f.Fy_N), 100 * d, d > 0.1 ? '*' : ' ');
        row[methods[im].name] = {{"Fx_N", f.Fx_N}, {"Fy_N", f.Fy_N}, {"deviation", d}};
      }
      fmt::print(" {:>9.0f}\n", ms);
      out["cases"].push_back(row);
    }
  }
  fmt::print("deviation above 10 % (*), of {} cases:", total);
  for (int im = 0; im < kMethods; ++im) {
    fmt::print(" {} {} (worst {:.1f} %, mean {:.1f} %){}", methods[im].name, flagged[im], 100 * worst[im],
               100 * sum_dev[im] / total, im + 1 < kMethods ? "," : "\n");
    out["above_10_percent"][methods[im].name] = flagged[im];
    out["worst_deviation"][methods[im].name] = worst[im];
    out["mean_deviation"][methods[im].name] = sum_dev[im] / total;
  }
  out["above_10_percent"]["cases"] = total;
  if (!a.json_file.empty()) {
    vti::runs::write_json_file(a.json_file, out);
    fmt::print("wrote {}\n", a.json_file);
  }
  return 0;
}

const CommandRegistration reg_grid{CommandSpec{
    "bench", "contact-grid",
    "FastSim strip and Shen-Hedrick-Elkins against the exact-theory solver over a grid of patches and creepages", 21,
    [](CLI::App& cmd) -> std::function<int()> {
      auto a = std::make_shared<GridArgs>();
      cmd.add_option("--json", a->json_file, "Write the table as JSON to this file");
      cmd.add_option("--elements", a->elements, "Exact solver: elements in each potential contact area")
          ->capture_default_str();
      return [a] { return run_grid(*a); };
    }}};

const CommandRegistration reg{CommandSpec{
    "bench", "contact",
    "Time one wheel/rail contact evaluation per wheel (semi-Hertz+FastSim strip, Hertz+SHE)", 20,
    [](CLI::App& cmd) -> std::function<int()> {
      auto a = std::make_shared<BenchArgs>();
      cmd.add_option("--json", a->json_file, "Write the figures as JSON to this file");
      cmd.add_option("--seconds", a->seconds, "Wall time spent per case")->capture_default_str();
      cmd.add_option("--resolution", a->resolution, "Patch discretisation: standard or fine (docs/PHYSICS.md 4)")
          ->check(CLI::IsMember({"standard", "fine"}))->capture_default_str();
      return [a] { return run_bench(*a); };
    }}};

}  // namespace
}  // namespace vtisim

// vtisim bench contact-benchmark: the fast tangential methods against the exact-theory solver
// on the Manchester contact benchmark's wheelset case (Shackleton & Iwnicki, VSD 46, 2008; the
// case CONTACT's examples ship: S1002 wheels on UIC60 rails canted 1:40, 10 kN per wheel,
// lateral shift 0-10 mm with the yaw angle growing with it to 24 mrad, prescribed pitch rate).
// Every wheel case is solved load-driven by each fast method (semi-Hertz normal problem) and by
// the exact normal + tangential solver (Kalker's variational theory, exact_contact.hpp) as the
// exact-theory reference; reported per wheel: the creep forces Fx (track x) and Fy (lateral, in
// each patch's contact plane, summed over the wheel's patches) and their deviations.
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "mbs/contact/wheel_creep_forces.hpp"
#include "mbs/contact/wheelset_contact.hpp"
#include "mbs/profiles/profile_role.hpp"
#include "runs/run_output.hpp"
#include "vtisim/bench_clock.hpp"
#include "vtisim/command_registry.hpp"

namespace vtisim {
namespace {

using namespace vti::mbs;

struct BenchmarkArgs {
  std::string json_file;
  std::string wheel_profile = std::string(VTI_SOURCE_DIR) + "/tests/data/profiles/MBench_S1002_v3.prw";
  std::string rail_profile = std::string(VTI_SOURCE_DIR) + "/tests/data/profiles/MBench_UIC60_v3.prr";
  std::vector<double> lateral_mm;  // empty: 0, 0.5, ..., 10
  int exact_elements = 24;
  std::string resolution = "standard";
  double load_N = 10e3;
  double speed_mps = 2.0;
};

struct Method { const char* name; TangentialMethod t; };
constexpr Method kFastMethods[] = {{"fastsim_strip", TangentialMethod::fastsim_strip},
                                   {"fastsim_3flex", TangentialMethod::fastsim_3flex},
                                   {"strip_theory", TangentialMethod::strip_theory},
                                   {"she", TangentialMethod::she}};
constexpr int kMethods = sizeof(kFastMethods) / sizeof(kFastMethods[0]);

int run_benchmark(const BenchmarkArgs& a) {
  if (!(a.exact_elements >= 8 && a.exact_elements <= 64))
    throw std::invalid_argument("--exact-elements must lie in [8, 64], got " + std::to_string(a.exact_elements));
  if (!(a.load_N > 0)) throw std::invalid_argument("--load-N must be positive");
  std::vector<double> ys = a.lateral_mm;
  if (ys.empty())
    for (int i = 0; i <= 20; ++i) ys.push_back(0.5 * i);
  for (double y : ys)
    if (!(y >= 0 && y <= 12)) throw std::invalid_argument(fmt::format("--lateral-mm {}: expected 0 ... 12 mm", y));

  WheelsetContactSetup base;
  base.wheel_profile = read_profile_file(a.wheel_profile, ProfileRole::wheel);
  // The benchmark's UIC60 file is canted 1:40 already, its origin on the canted crown.
  const Profile rail = read_profile_file(a.rail_profile, ProfileRole::rail);
  for (auto& side : base.rails) side = {RailPlacement::at_gauge(rail, 0.0, 1.435)};
  base.exact_elements = a.exact_elements;
  base.resolution = a.resolution == "fine" ? ContactResolution::fine : ContactResolution::standard;
  auto model_with = [&](NormalMethod n, TangentialMethod t) {
    WheelsetContactSetup s = base;
    s.normal = n;
    s.tangential = t;
    return std::make_unique<WheelsetContactModel>(std::move(s));
  };
  std::vector<std::unique_ptr<WheelsetContactModel>> fast;
  for (const auto& m : kFastMethods) fast.push_back(model_with(NormalMethod::semi_hertz, m.t));
  const auto exact = model_with(NormalMethod::exact, TangentialMethod::exact);
  const double muN = base.material.friction * a.load_N;
  // Below 2 % of μN a force is as good as zero: deviations are taken relative to
  // max(|F_exact|, 0.02 μN) so a nearly force-free tread case does not count as 100 % off.
  const double floor_N = 0.02 * muN;

  nlohmann::json out;
  out["benchmark"] = "contact-benchmark";
  out["what"] = "Manchester contact benchmark wheelset case, fast tangential methods (semi-Hertz normal) vs the exact "
                "normal + tangential solver; creep forces per wheel: Fx along the track, Fy lateral in the contact "
                "plane, summed over patches; deviation |F - F_exact| / max(|F_exact|, 0.02 mu N)";
  out["wheel_profile"] = a.wheel_profile;
  out["rail_profile"] = a.rail_profile;
  out["load_per_wheel_N"] = a.load_N;
  out["speed_mps"] = a.speed_mps;
  out["exact_elements"] = a.exact_elements;
  out["resolution"] = a.resolution;
  out["cases"] = nlohmann::json::array();
  fmt::print("{:>5} {:>5} {:<5} {:>3} {:>8} {:>8}", "y mm", "yaw", "wheel", "np", "Fx ex", "Fy ex");
  for (const auto& m : kFastMethods) fmt::print(" {:>18}", m.name);
  fmt::print(" {:>9}\n", "exact ms");
  int within_x[kMethods] = {}, within_y[kMethods] = {}, total = 0;
  double exact_cpu = 0;
  int exact_patches = 0;
  const char* names[2] = {"left", "right"};
  for (const double y_mm : ys) {
    WheelsetKinematics k;
    k.y_m = y_mm * 1e-3;
    k.yaw_rad = 2.4e-3 * y_mm;  // 24 mrad at 10 mm
    k.speed_mps = a.speed_mps;
    k.spin_rad_s = a.speed_mps / base.nominal_radius_m;
    std::vector<WheelsetContactForces> fr;
    for (const auto& m : fast) fr.push_back(m->evaluate_for_load(k, a.load_N));
    const double c0 = cpu_now();
    const auto ex = exact->evaluate_for_load(k, a.load_N);
    const double ms = (cpu_now() - c0) * 1e3;
    exact_cpu += ms;
    for (int w = 0; w < 2; ++w) {
      const auto e = wheel_creep_forces(ex.wheel[w]);
      exact_patches += e.patches;
      nlohmann::json row = {{"lateral_mm", y_mm}, {"yaw_rad", k.yaw_rad}, {"wheel", names[w]},
                            {"exact", {{"Fx_N", e.Fx_N}, {"Fy_N", e.Fy_N}, {"patches", e.patches},
                                       {"Fz_N", -ex.wheel[w].force_on_rail_N.z()}}}};
      fmt::print("{:>5.1f} {:>5.1f} {:<5} {:>3} {:>8.1f} {:>8.1f}", y_mm, k.yaw_rad * 1e3, names[w], e.patches, e.Fx_N,
                 e.Fy_N);
      ++total;
      for (int im = 0; im < kMethods; ++im) {
        const auto f = wheel_creep_forces(fr[im].wheel[w]);
        const double dx = std::abs(f.Fx_N - e.Fx_N) / std::max(std::abs(e.Fx_N), floor_N);
        const double dy = std::abs(f.Fy_N - e.Fy_N) / std::max(std::abs(e.Fy_N), floor_N);
        within_x[im] += dx <= 0.1;
        within_y[im] += dy <= 0.1;
        fmt::print(" {:>7.1f}%{}{:>7.1f}%{}", 100 * dx, dx > 0.1 ? '*' : ' ', 100 * dy, dy > 0.1 ? '*' : ' ');
        row[kFastMethods[im].name] = {{"Fx_N", f.Fx_N}, {"Fy_N", f.Fy_N}, {"patches", f.patches},
                                      {"deviation_Fx", dx}, {"deviation_Fy", dy}};
      }
      fmt::print(" {:>9.0f}\n", w == 0 ? ms : 0.0);
      out["cases"].push_back(row);
    }
  }
  fmt::print("wheel cases within 10 % of the exact solver (of {}), Fx / Fy:", total);
  for (int im = 0; im < kMethods; ++im) {
    fmt::print(" {} {} / {}{}", kFastMethods[im].name, within_x[im], within_y[im], im + 1 < kMethods ? "," : "\n");
    out["within_10_percent"][kFastMethods[im].name] = {{"Fx", within_x[im]}, {"Fy", within_y[im]}};
  }
  out["within_10_percent"]["wheel_cases"] = total;
  // The exact solver's cost: a load-driven wheelset evaluation (both wheels; the load iteration
  // runs a dozen normal solves and two or three tangential ones per wheel), per patch.
  const double per_patch_ms = exact_cpu / std::max(1, exact_patches);
  fmt::print("exact solver: {:.0f} ms CPU per load-driven wheelset evaluation, {:.0f} ms per patch ({} elements per "
             "direction)\n",
             exact_cpu / ys.size(), per_patch_ms, a.exact_elements);
  out["exact_cpu_ms_per_wheelset"] = exact_cpu / ys.size();
  out["exact_cpu_ms_per_patch"] = per_patch_ms;
  if (!a.json_file.empty()) {
    vti::runs::write_json_file(a.json_file, out);
    fmt::print("wrote {}\n", a.json_file);
  }
  return 0;
}

const CommandRegistration reg{CommandSpec{
    "bench", "contact-benchmark",
    "Fast tangential methods against the exact-theory solver on the Manchester contact benchmark's wheelset case", 22,
    [](CLI::App& cmd) -> std::function<int()> {
      auto a = std::make_shared<BenchmarkArgs>();
      cmd.add_option("--json", a->json_file, "Write the table as JSON to this file");
      cmd.add_option("--wheel-profile", a->wheel_profile, "Wheel profile file (SIMPACK .prw or a profile table)")
          ->capture_default_str();
      cmd.add_option("--rail-profile", a->rail_profile, "Rail profile file, canted as laid (UIC60 1:40)")
          ->capture_default_str();
      cmd.add_option("--lateral-mm", a->lateral_mm,
                     "Lateral shifts of the wheelset, mm (yaw 2.4 mrad per mm); default 0, 0.5, ..., 10");
      cmd.add_option("--resolution", a->resolution, "Fast methods' patch discretisation: standard or fine (docs/PHYSICS.md 4)")
          ->check(CLI::IsMember({"standard", "fine"}))->capture_default_str();
      cmd.add_option("--exact-elements", a->exact_elements, "Exact solver: elements per direction of each patch")
          ->capture_default_str();
      cmd.add_option("--load-N", a->load_N, "Vertical load per wheel, N")->capture_default_str();
      return [a] { return run_benchmark(*a); };
    }}};

}  // namespace
}  // namespace vtisim

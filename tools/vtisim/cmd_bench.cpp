// vtisim bench: parent of the benchmark subcommands (bench contact, ...; each writes JSON), and
// on its own the fixed CI set (bench_suite.hpp):
//   vtisim bench --out FILE.json [--quick]
//   vtisim bench --compare BASE.json NEW.json [--threshold 1.25]   exit 1 if a case is slower
//                                                                  than threshold or missing
#include <cstdio>
#include <fstream>

#include <nlohmann/json.hpp>

#include "runs/run_output.hpp"
#include "vtisim/bench_suite.hpp"
#include "vtisim/command_registry.hpp"

namespace vtisim {
namespace {

struct BenchArgs {
  std::string out;
  bool quick = false;
  std::vector<std::string> compare;
  double threshold = 1.25;
  std::string scenario = VTI_SOURCE_DIR "/scenarios/vehicle_tangent_fe.yaml";
  std::string turnout_scenario = VTI_SOURCE_DIR "/scenarios/turnout_through.yaml";
};

nlohmann::json read_bench_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read '" + file + "'");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("'" + file + "' is not JSON: " + e.what());
  }
}

const CommandRegistration reg{CommandSpec{
    "", "bench",
    "Measure the speed of a component (subcommands; JSON with --json FILE), or the fixed CI set "
    "(--out FILE.json [--quick]) and its comparison (--compare BASE.json NEW.json)",
    90, [](CLI::App& cmd) -> std::function<int()> {
      auto a = std::make_shared<BenchArgs>();
      cmd.require_subcommand(0, 1);
      auto* out = cmd.add_option("--out", a->out, "Run the fixed CI set, write its JSON here");
      cmd.add_flag("--quick", a->quick, "The same set with fewer repeats (under two minutes)");
      auto* cmp = cmd.add_option("--compare", a->compare,
                                 "BASE.json NEW.json: ratios NEW/BASE of every case's median")
                      ->expected(2);
      cmd.add_option("--threshold", a->threshold,
                     "--compare: a ratio above this is a slower case (exit 1)")
          ->check(CLI::PositiveNumber)
          ->capture_default_str();
      cmd.add_option("--scenario", a->scenario, "--out: the coupling cases' scenario")
          ->capture_default_str();
      cmd.add_option("--turnout-scenario", a->turnout_scenario,
                     "--out: the turnout switch-window cases' scenario")
          ->capture_default_str();
      out->excludes(cmp);
      return [a, out, cmp]() -> int {
        if (cmp->count() > 0) {
          std::string table;
          const int bad = compare_bench_files(read_bench_file(a->compare[0]),
                                              read_bench_file(a->compare[1]), a->threshold, table);
          std::fputs(table.c_str(), stdout);
          if (bad > 0)
            std::fprintf(stderr, "vtisim bench: %d case(s) slower than %.3g x or missing\n", bad,
                         a->threshold);
          return bad > 0 ? 1 : 0;
        }
        if (out->count() == 0)
          throw std::runtime_error("give a subcommand (vtisim bench --help), --out FILE.json or "
                                   "--compare BASE.json NEW.json");
        const nlohmann::json result = run_bench_suite({a->quick, a->scenario, a->turnout_scenario});
        vti::runs::write_json_file(a->out, result);
        for (const auto& c : result["cases"])
          std::printf("%-34s median %10.4g us  (min %.4g, max %.4g; %s, %s, %d repeats)\n",
                      c["name"].get<std::string>().c_str(), 1e6 * c["median_s"].get<double>(),
                      1e6 * c["min_s"].get<double>(), 1e6 * c["max_s"].get<double>(),
                      c["measure"].get<std::string>().c_str(), c["unit"].get<std::string>().c_str(),
                      c["repeats"].get<int>());
        std::printf("vtisim bench: wrote %s\n", a->out.c_str());
        return 0;
      };
    }}};

}  // namespace
}  // namespace vtisim

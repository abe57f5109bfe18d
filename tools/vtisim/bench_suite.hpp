#pragma once
// `vtisim bench --out FILE.json [--quick]`: the fixed set of short timing cases CI watches.
//
//   case                          unit                     how
//   explicit_step                 per explicit step        Google Benchmark, in this process
//   ida_step                      per 10 µs coupling step  Google Benchmark (IDA + KLU)
//   newmark_step                  per 10 µs coupling step  Google Benchmark (Newmark + CHOLMOD)
//   contact_tread                 per wheelset evaluation  Google Benchmark (S1002 on 60E1,
//                                                          semi-Hertz + FastSim strip, 50 kN)
//   exchange_round_trip           per round trip           DDS, an `exchange-peer` child (8 wheels)
//   coupling_step_new             per coupling step        `vtisim run --mode new` children
//   coupling_step_standard_inprocess  per coupling step    `--mode standard --transport inprocess`
//   coupling_step_standard_dds    per coupling step        `--mode standard` (two processes)
//   contact_two_rails             per wheelset evaluation  Google Benchmark (the turnout's stock
//                                                          and switch rail under one wheel)
//   turnout_switch_{10,2}ms_new_mc20, _standard_ida_dds, _newmark_inprocess
//                                 per coupling step (CPU)  `vtisim run` of the turnout's switch
//                                                          window: 10 ms, 2 ms with --quick
// The track cases use the default tangent track (10,452 dofs) under a bogie's loads from
// static equilibrium; the coupling cases scenarios/vehicle_tangent_fe.yaml.
// Every case is repeated; each repeat gives one time per unit, and the file keeps their median,
// min and max (seconds) of the case's measure: CPU time for the in-process cases (stable on a
// shared machine), wall time for the cases that wait on another process.
// Google Benchmark is used for the micro cases (its repetitions and iteration control); the
// cases that start processes time themselves, since a Google Benchmark iteration cannot hold a
// child process's run.
//
// FILE.json (format "vtisim-bench-1", README "Benchmarks"):
//   {"format", "quick", "machine": {"cpu", "cores"}, "build_type", "commit", "date_utc",
//    "cases": [{"name", "unit", "measure": "cpu"|"wall", "repeats", "median_s", "min_s",
//               "max_s", "tool": "google-benchmark"|"vtisim"}]}
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace vtisim {

struct BenchSuiteOptions {
  bool quick = false;
  std::filesystem::path vehicle_scenario;  // for the coupling cases
  std::filesystem::path turnout_scenario;  // for the turnout window cases
};

nlohmann::json run_bench_suite(const BenchSuiteOptions& options);

// `bench --compare`: one line per case of `base` (and each case only in `now`), the ratio
// now/base of the medians; returns the number of cases slower than `threshold` or missing
// from `now`. Throws std::runtime_error for a file that is not this format.
int compare_bench_files(const nlohmann::json& base, const nlohmann::json& now, double threshold,
                        std::string& table);

}  // namespace vtisim

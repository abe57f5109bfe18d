// vtisim run: runs a scenario (moving loads, vehicle on rigid track, or coupled vehicle/track).
// For the standard approach over DDS it also spells the two peer processes' command lines
// (`vtisim track` and `vtisim mbs`, cmd_peer_processes.cpp): the runs library launches them
// as given and knows no subcommand names.
#include <filesystem>
#include <iomanip>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "coupling/dds_settings.hpp"
#include "coupling/input_error.hpp"
#include "runs/checkpoint.hpp"
#include "runs/output_lock.hpp"
#include "runs/process_launcher.hpp"
#include "runs/run_scenario.hpp"
#include "scenario/window_config.hpp"
#include "vtisim/command_registry.hpp"
#include "vtisim/scenario_args.hpp"

namespace vtisim {
namespace {

using vti::coupling::Approach;
using vti::coupling::Transport;

std::vector<std::string> peer_argv(const char* command, const ScenarioArgs& args,
                                   const vti::runs::RunOptions& opts, const std::string& run_id) {
  std::vector<std::string> a{vti::runs::this_executable().string(), command};
  if (!args.file.empty()) a.push_back(args.file);
  for (const auto& set : args.sets) a.insert(a.end(), {"--set", set});
  a.insert(a.end(), {"--run-id", run_id, "--out", opts.out_dir.string()});
  // The track process has no progress of its own to show; the vehicle's is the run's.
  if (opts.quiet || std::string(command) == "track") a.push_back("--quiet");
  // Checkpoints: both processes write their part after the same steps (docs/CHECKPOINT.md).
  if (opts.checkpoint.interval_s > 0) {
    std::ostringstream interval;
    interval << std::setprecision(17) << opts.checkpoint.interval_s;
    a.insert(a.end(), {"--checkpoint-interval-s", interval.str()});
  }
  if (opts.checkpoint.resume) a.push_back("--resume");
  if (opts.checkpoint.interrupt_after > 0 && std::string(command) == "mbs")
    a.insert(a.end(), {"--test-interrupt-after-checkpoints",
                       std::to_string(opts.checkpoint.interrupt_after)});
  return a;
}

const CommandRegistration reg{CommandSpec{
    "", "run", "Run a scenario and write OUT/report.json and OUT/wheels.csv", 10,
    [](CLI::App& cmd) -> std::function<int()> {
      auto args = std::make_shared<ScenarioArgs>();
      auto opts = std::make_shared<vti::runs::RunOptions>();
      auto approach = std::make_shared<Approach>(Approach::new_explicit);
      auto transport = std::make_shared<Transport>(Transport::dds);
      args->add_to(cmd);
      cmd.add_option("--out", opts->out_dir, "Output folder")->capture_default_str();
      auto* mode_opt =
          cmd.add_option("--mode", *approach,
                         "Coupling approach: new (explicit track in the vehicle's loop) or "
                         "standard (IDA+KLU track, exchange every coupling step); default from "
                         "the scenario")
              ->transform(CLI::CheckedTransformer(
                  std::map<std::string, Approach>{{"new", Approach::new_explicit},
                                                  {"standard", Approach::standard_implicit}}));
      auto* transport_opt =
          cmd.add_option("--transport", *transport,
                         "Standard approach exchange: dds (two processes) or inprocess")
              ->transform(CLI::CheckedTransformer(std::map<std::string, Transport>{
                  {"dds", Transport::dds}, {"inprocess", Transport::in_process}}));
      cmd.add_flag("--quiet,-q", opts->quiet, "No progress line");
      auto window = std::make_shared<std::string>();
      cmd.add_option("--window", *window,
                     "Run one of the scenario's windows (e.g. switch, crossing): the vehicle "
                     "starts window_run_in_m before it, the run ends when the last wheelset has "
                     "left it; a --set end_time_s=T shortens it to T s");
      auto* out_opt = cmd.get_option("--out");
      auto* interval_opt =
          cmd.add_option("--checkpoint-interval-s", opts->checkpoint.interval_s,
                         "Write a checkpoint under OUT/checkpoint/ after every coupling step "
                         "reaching a multiple of this much simulated time (a vehicle on the FE "
                         "track; docs/CHECKPOINT.md)")
              ->check(CLI::PositiveNumber);
      auto resume = std::make_shared<std::string>();
      cmd.add_option("--resume", *resume,
                     "Continue the checkpointed run in this folder from its last checkpoint, "
                     "with the scenario, --set and mode recorded in DIR/checkpoint/run.json "
                     "(a SCENARIO or --set given as well must be the same scenario)");
      // Tests only: SIGTERM to itself right after the N-th checkpoint (an interruption).
      cmd.add_option("--test-interrupt-after-checkpoints", opts->checkpoint.interrupt_after)
          ->group("");
      return [args, opts, approach, transport, mode_opt, transport_opt, window, out_opt,
              interval_opt, resume] {
        if (!resume->empty()) {
          if (out_opt->count() > 0 && opts->out_dir != *resume)
            throw vti::InputError("--resume " + *resume + " continues the run in that folder: "
                                  "--out " + opts->out_dir.string() + " differs (remove it)");
          opts->out_dir = *resume;
        }
        // Before anything can fail.
        const vti::runs::ClaimedOutputDir claimed(
            opts->out_dir, resume->empty() ? vti::runs::ClaimedOutputDir::Start::fresh
                                           : vti::runs::ClaimedOutputDir::Start::resume);
        if (!resume->empty()) {
          const nlohmann::json record = vti::runs::CheckpointDir(opts->out_dir).read_run_record();
          if (args->file.empty() && args->sets.empty()) {
            if (!window->empty())
              throw vti::InputError("--window with --resume: the recorded run's window applies");
            const auto& f = record.value("scenario_file", nlohmann::json());
            args->file = f.is_string() ? f.get<std::string>() : std::string();
            args->sets = record.value("sets", std::vector<std::string>{});
          }
          // The recorded --mode and --transport, unless given again (then compared below).
          const std::string mode = record.value("mode_option", "");
          const std::string via = record.value("transport_option", "");
          if (mode_opt->count() == 0 && !mode.empty())
            opts->approach = mode == "new" ? Approach::new_explicit : Approach::standard_implicit;
          if (transport_opt->count() == 0 && !via.empty())
            opts->transport = via == "dds" ? Transport::dds : Transport::in_process;
          if (interval_opt->count() == 0)
            opts->checkpoint.interval_s = record.value("checkpoint_interval_s", 0.0);
          opts->checkpoint.resume = true;
        }
        if (!window->empty()) {
          // The window's values first, so the user's --set (end_time_s) override them; the
          // peer processes get the same list.
          auto sets = vti::scenario::window_overrides(args->load(), *window);
          sets.insert(sets.end(), args->sets.begin(), args->sets.end());
          args->sets = std::move(sets);
        }
        auto scenario = args->load();
        if (mode_opt->count() > 0) opts->approach = *approach;
        if (transport_opt->count() > 0) opts->transport = *transport;
        if (opts->checkpoint.interval_s > 0 && !opts->checkpoint.resume) {
          nlohmann::json inv;
          inv["scenario_file"] = args->file.empty()
                                     ? nlohmann::json()
                                     : nlohmann::json(std::filesystem::absolute(args->file).string());
          inv["sets"] = args->sets;
          inv["mode_option"] = opts->approach ? vti::coupling::approach_name(*opts->approach) : "";
          inv["transport_option"] =
              opts->transport ? vti::coupling::transport_name(*opts->transport) : "";
          opts->checkpoint.invocation = inv;
        }
        opts->peers.run_id = vti::coupling::make_run_id();
        opts->peers.track_argv = peer_argv("track", *args, *opts, opts->peers.run_id);
        opts->peers.vehicle_argv = peer_argv("mbs", *args, *opts, opts->peers.run_id);
        return vti::runs::run_scenario(scenario, *opts);
      };
    }}};

}  // namespace
}  // namespace vtisim

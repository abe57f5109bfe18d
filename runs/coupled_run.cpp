#include "runs/coupled_run.hpp"

#include <unistd.h>

#include <cstdio>
#include <functional>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "coupling/coupler.hpp"
#include "coupling/dds_transport.hpp"
#include "coupling/in_process_transport.hpp"
#include "fe_track/solver_errors.hpp"
#include "runs/checkpoint.hpp"
#include "runs/checkpoint_observer.hpp"
#include "runs/figure_plotter.hpp"
#include "fe_track/step_count.hpp"
#include "runs/process_launcher.hpp"
#include "runs/run_output.hpp"
#include "runs/study_identity.hpp"
#include "runs/track_vtk_series.hpp"
#include "runs/wheel_record.hpp"
#include "scenario/coupling_config.hpp"
#include "scenario/track_config.hpp"
#include "scenario/turnout_config.hpp"

namespace vti::runs {

using namespace vti::coupling;
using namespace vti::scenario;
namespace {

// The coupling steps of a run, bounded before the loop starts (fe_track/step_count.hpp).
void check_step_count(const Scenario& s, double end_time_s, double dt_s, const char* step_key) {
  try {
    fe::whole_steps(end_time_s, dt_s);
  } catch (const fe::StepCountError& e) {
    throw InputError(s.where("end_time_s") + ": " + e.what() + " (shorten end_time_s or raise " +
                     step_key + ")");
  }
}

// The keys both processes of a run read the same way (coupled_run.hpp lists them).
struct CoupledSettings {
  std::string name;
  Approach approach = Approach::new_explicit;
  Transport transport = Transport::dds;
  // The standard approach's track integrator (solver.implicit.method, default ida): IDA + KLU
  // as the paper, or Newmark + CHOLMOD (one factorisation), in either transport.
  fe::Integrator implicit_integrator = fe::Integrator::ida;
  CouplerSettings coupler;
  CouplingSchedule schedule;
  bool vehicle_at_track_step = true;
  double wheels_interval_s = 1e-4;
  bool wheel_figure = false;  // output.figure: OUT/fig_wheels.png after the run
  double vtk_interval_s = 0;  // output.vtk_interval_s: ParaView files (0: none)
  ZoneOfInterest zone;
  DdsSettings dds;
  nlohmann::json window;  // null unless a window is run
};

CoupledSettings read_coupled_settings(const Scenario& s, const RunOptions* options) {
  CoupledSettings c;
  c.name = s.text("name", s.display_name());
  s.choice("track.type", {"fe"}, "fe");
  c.coupler.end_time_s = s.positive("end_time_s");
  c.coupler.static_preload = s.flag("coupling.static_preload", true);
  c.schedule.zones = read_time_step_zones(s);
  c.schedule.speed_mps = s.non_negative("speed_kmh", 100.0) / 3.6;
  c.schedule.start_position_m = s.number("vehicle.start_position_m", 30.0);
  c.vehicle_at_track_step =
      s.choice("coupling.vehicle_step", {"track", "coupling"}, "track") == "track";
  c.approach = s.choice("coupling.mode", {"new", "standard"}, "new") == "new"
                   ? Approach::new_explicit
                   : Approach::standard_implicit;
  c.transport = s.choice("coupling.transport", {"dds", "inprocess"}, "dds") == "dds"
                    ? Transport::dds
                    : Transport::in_process;
  if (options && options->approach) c.approach = *options->approach;
  if (options && options->transport) c.transport = *options->transport;
  if (c.approach == Approach::new_explicit) c.transport = Transport::in_process;
  if (c.approach == Approach::standard_implicit) c.vehicle_at_track_step = false;
  c.wheels_interval_s = s.non_negative("output.wheels_interval_s", 1e-4);
  c.wheel_figure = wants_wheel_figure(s);
  c.vtk_interval_s = s.non_negative("output.vtk_interval_s", 0.0);
  if (s.has("output.zone_of_interest_m")) {
    auto z = s.numbers("output.zone_of_interest_m");
    if (z.size() != 2 || !(z[1] > z[0]))
      s.fail("output.zone_of_interest_m", "[from_m, to_m] with to_m > from_m");
    c.zone = {z[0], z[1]};
  }
  read_dds_settings(s, c.dds);
  c.implicit_integrator = s.choice("solver.implicit.method", {"ida", "newmark"}, "ida") == "ida"
                              ? fe::Integrator::ida
                              : fe::Integrator::newmark;
  // Windows (scenario/window_config.hpp): the one being run, for the report.
  if (s.has("windows")) s.raw("windows");
  if (s.has("window_run_in_m")) s.non_negative("window_run_in_m");
  if (s.has("window")) {
    c.window = {{"name", s.text("window.name")},
                {"from_m", s.number("window.from_m")},
                {"to_m", s.number("window.to_m")},
                // Where the vehicle does start: a --set vehicle.start_position_m after
                // --window moves it from the window's own start (window.start_m).
                {"window_start_m", s.number("window.start_m")},
                {"leading_wheelset_start_m", c.schedule.start_position_m},
                {"last_wheelset_end_m", s.number("window.end_m")}};
  }
  check_step_count(s, c.coupler.end_time_s, c.schedule.zones.smallest_dt_s(), "coupling.dt_s");
  if (s.has("solver.method"))
    s.fail("solver.method",
           "no solver.method in a vehicle run on the FE track: --mode new uses the explicit "
           "solver, --mode standard solver.implicit.method (ida: IDA + KLU, newmark: Newmark + "
           "CHOLMOD) (remove the key)");
  return c;
}

nlohmann::json base_report(const Scenario& s, const CoupledSettings& c, const VehicleSide& v,
                           std::int64_t steps, double t_end) {
  nlohmann::json r;
  r["kind"] = "vehicle_on_fe_track";
  r["name"] = c.name;
  r["scenario"] = s.display_name();
  add_study_identity(r, s);
  r["version"] = VTISIM_VERSION;
  r["mode"] = approach_name(c.approach);
  r["transport"] = transport_name(c.transport);
  r["steps"] = steps;
  r["end_time_s"] = t_end;
  r["speed_mps"] = c.schedule.speed_mps;
  if (!c.window.is_null()) {
    r["window"] = c.window;
    // Where the run actually ended (a --set end_time_s after --window shortens it).
    r["window"]["leading_wheelset_end_m"] = c.schedule.start_position_m + c.schedule.speed_mps * t_end;
  }
  r["coupling"] = {{"dt_s", c.schedule.fixed_dt_s > 0 ? c.schedule.fixed_dt_s
                                                      : c.schedule.zones.base_dt_s()},
                   {"dt_smallest_s", c.schedule.fixed_dt_s > 0 ? c.schedule.fixed_dt_s
                                                               : c.schedule.zones.smallest_dt_s()},
                   {"zones", c.schedule.zones.zones().size()},
                   {"vehicle_step", c.vehicle_at_track_step ? "track" : "coupling"},
                   {"static_preload", c.coupler.static_preload},
                   {"scheme", "serial staggered: loads(t) -> track to t+dt -> rail states(t+dt) "
                              "-> vehicle to t+dt"}};
  r["vehicle"] = {{"name", v.vehicle().params().name},
                  {"total_mass_kg", v.vehicle().total_mass_kg()},
                  {"static_wheel_load_N", v.static_wheel_load_N()},
                  {"static_wheelset_z_on_rigid_rails_m", v.wheelset_z_static_m()}};
  r["contact"] = {{"creep_relaxation_length_m", v.creep_relaxation_length_m()}};
  return r;
}

// The track side of a coupled run; the track layer's refusals get the scenario's keys: an
// explicit step above the stable one names solver.dt_s, a model without the plain-track rails
// names track.
std::unique_ptr<TrackSide> make_track_side(const Scenario& s, const fe::TrackModel& model,
                                           fe::Integrator integrator, double speed_mps,
                                           const CouplingSchedule& schedule) {
  fe::TrackSolverSettings settings = read_track_solver_settings(s, integrator);
  // Newmark's factor belongs to one step: without solver.dt_s, the smallest coupling step
  // (every coupling step then takes a whole number of Newmark steps).
  if (integrator == fe::Integrator::newmark && !(settings.explicit_lumped.dt_s > 0))
    settings.newmark.dt_s = schedule.zones.smallest_dt_s();
  ContactRailMap rails;
  try {
    rails = is_turnout(s) ? read_turnout_route(s, 0.0)->rail_map(model)
                          : ContactRailMap::plain_track(model);
  } catch (const std::invalid_argument& e) {
    throw InputError(s.display_name() + ": track: " + e.what());
  }
  try {
    return std::make_unique<TrackSide>(model, settings, speed_mps, std::move(rails));
  } catch (const fe::UnstableStepError& e) {
    throw InputError(s.where("solver.dt_s") + ": " + e.what() +
                     " (solver.dt_s, solver.mass_scaling.max_added_mass_kg)");
  } catch (const std::invalid_argument& e) {
    if (integrator != fe::Integrator::newmark) throw;
    throw InputError(s.where("solver.implicit.method") + " = newmark: " + e.what());
  }
}

// The run's observer, and the track's ParaView files after every coupling step when due.
class TrackVtkObserver final : public CouplingObserver {
 public:
  TrackVtkObserver(CouplingObserver& inner, const TrackSide& track, TrackVtkSeries* vtk)
      : inner_(inner), track_(track), vtk_(vtk) {}
  void on_contact(double t_s, const VehicleSide& vehicle) override {
    inner_.on_contact(t_s, vehicle);
  }
  void on_step(double t_s, double position_m, std::int64_t steps) override {
    if (vtk_) vtk_->write_if_due(track_.solver(), track_.rail_loads());
    inner_.on_step(t_s, position_m, steps);
  }
  void on_finish() override { inner_.on_finish(); }

 private:
  CouplingObserver& inner_;
  const TrackSide& track_;
  TrackVtkSeries* vtk_;
};

void add_times(nlohmann::json& r, const PhaseTimes& times, const RunClock& clock) {
  r["wall_s"] = clock.wall_s();
  r["cpu_s"] = clock.cpu_s();
  r["peak_rss_mb"] = RunClock::peak_rss_mb();
  r["phases"] = times.to_json();
}

// OUT/NAME written as NAME.partial and renamed: never a half-written file under the real name.
void write_json_atomically(const std::filesystem::path& file, const nlohmann::json& j) {
  const auto partial = file.string() + ".partial";
  {
    std::ofstream out(partial);
    out << j.dump(2) << '\n';
    if (!out) throw std::runtime_error("cannot write '" + partial + "'");
  }
  std::filesystem::rename(partial, file);
}

// The checkpoint mode: how the case is solved, which a resumed run must repeat.
std::string checkpoint_mode(const CoupledSettings& c) {
  if (c.approach == Approach::new_explicit) return "new";
  return fmt::format("standard/{}/{}", transport_name(c.transport),
                     c.implicit_integrator == fe::Integrator::ida ? "ida" : "newmark");
}

// A coupled run's checkpoints (runs/checkpoint.hpp): at the start of a checkpointed run the
// old checkpoint folder goes and OUT/checkpoint/run.json records how the run was started; a
// resumed run reads the manifest (refused for another scenario, version or mode).
class RunCheckpoints {
 public:
  // `writes_run_record`: the run's own process (one process, or the launcher of two), not
  // one of the two peer processes.
  RunCheckpoints(const Scenario& s, const CoupledSettings& c, const std::filesystem::path& out_dir,
                 const CheckpointOptions& options, bool writes_run_record)
      : dir_(out_dir), options_(options), id_{s.hash_hex(), checkpoint_mode(c)} {
    if (options_.resume) {
      // Over DDS each process writes its own part; on two hosts into two folders, which
      // then have no manifest (find_resumable).
      const bool two_parts =
          c.approach == Approach::standard_implicit && c.transport == Transport::dds;
      resumed_ = dir_.find_resumable(id_, two_parts ? std::vector<std::string>{"vehicle", "track"}
                                                    : std::vector<std::string>{"whole"});
      resuming_ = true;
    } else if (options_.interval_s > 0 && writes_run_record) {
      std::error_code ec;
      std::filesystem::remove_all(dir_.dir(), ec);
      nlohmann::json record = options_.invocation;
      record["format_version"] = kCheckpointFormatVersion;
      record["scenario_hash"] = id_.scenario_hash;
      record["mode"] = id_.mode;
      record["checkpoint_interval_s"] = options_.interval_s;
      dir_.write_run_record(record);
    }
  }
  bool resuming() const { return resuming_; }
  std::int64_t resumed_step() const { return resumed_.step; }
  double start_time_s() const { return resuming_ ? resumed_.time_s : 0.0; }
  void write(const std::string& part, std::int64_t step, double t,
             const state_io::StateWriter& w) const {
    dir_.write_part({id_, step, t}, part, w);
  }
  // A process that writes its part but no manifest (the track process; the vehicle process
  // on another host than the track's) keeps its last two parts: the other process has
  // written at least the older one of them (the two are one coupling step apart at most).
  void keep_last_two(const std::string& part, std::int64_t step) {
    if (previous_own_step_ >= 0) dir_.remove_parts_before(part, previous_own_step_);
    previous_own_step_ = step;
  }
  void commit(std::int64_t step, double t, const std::vector<std::string>& parts) {
    dir_.commit({id_, step, t}, parts);
    ++written_;
  }
  bool has_part(std::int64_t step, const std::string& part) const {
    return std::filesystem::exists(dir_.part_file(step, part));
  }
  // Reads part `part` of the resumed checkpoint through `read`, which must take every record.
  void read(const std::string& part, const std::function<void(state_io::StateReader&)>& read) {
    const std::string bytes = dir_.read_part(resumed_, part);
    state_io::StateReader in = dir_.state_reader(bytes, resumed_, part);
    try {
      read(in);
    } catch (const state_io::StateError& e) {
      throw InputError(std::string("--resume: ") + e.what());
    }
    if (!in.at_end())
      throw InputError("--resume: " + in.where() + " holds more than this vtisim reads ('" +
                       in.peek_name() + "' ...)");
  }
  void add_to_report(nlohmann::json& r) const {
    if (!options_.active()) return;
    r["checkpoints"] = {{"interval_s", options_.interval_s},
                        {"written", written_},
                        {"format_version", kCheckpointFormatVersion},
                        {"resumed_from_step", resuming_ ? nlohmann::json(resumed_.step) : nlohmann::json()},
                        {"resumed_from_time_s", resuming_ ? nlohmann::json(resumed_.time_s) : nlohmann::json()}};
  }

 private:
  CheckpointDir dir_;
  CheckpointOptions options_;
  CheckpointIdentity id_;
  CheckpointHeader resumed_;
  bool resuming_ = false;
  int written_ = 0;
  std::int64_t previous_own_step_ = -1;
};

// A peer process's checkpoints; if it refuses to resume (its part missing, another run's),
// it says why in its DDS handshake before it exits, so that the other process, which may
// have all its parts, stops at once with this reason instead of waiting out
// coupling.dds.startup_timeout_s for a peer that is gone.
RunCheckpoints peer_checkpoints_or_tell_peer(const Scenario& s, const CoupledSettings& c,
                                             const PeerProcessOptions& options, PeerRole role,
                                             const DdsSettings& dds) {
  try {
    return RunCheckpoints(s, c, options.out_dir, options.checkpoint, false);
  } catch (const InputError& e) {
    HandshakeInfo refusing{s.hash_hex(), c.schedule.zones.base_dt_s()};
    refusing.refusal = e.what();
    try {
      DdsExchange tell(role, dds, refusing);
    } catch (const ExchangeError&) {
      // Expected: the handshake ends with this side's own refusal (or the peer's answer).
    }
    throw;
  }
}

int run_in_one_process(const Scenario& s, const CoupledSettings& c, const RunOptions& options) {
  RunClock clock;
  VehicleSide vehicle = make_vehicle_side(s);
  const fe::TrackModel model = load_track_model(s);
  const auto track_side = make_track_side(
      s, model,
      c.approach == Approach::new_explicit ? fe::Integrator::explicit_lumped
                                           : c.implicit_integrator,
      vehicle.speed_mps(), c.schedule);
  TrackSide& track = *track_side;
  s.check_all_keys_used();
  CouplingSchedule schedule = c.schedule;
  if (c.vehicle_at_track_step) schedule.fixed_dt_s = track.explicit_dt_s();
  if (schedule.fixed_dt_s > 0)
    check_step_count(s, c.coupler.end_time_s, schedule.fixed_dt_s, "solver.dt_s");

  OutputDir out(options.out_dir);
  PhaseTimes times;
  WheelRecorder recorder(c.wheels_interval_s, c.zone);
  ProgressLine progress(c.coupler.end_time_s, options.quiet);
  // Both ends in this process: the track answers each step from inside the vehicle's receive.
  InProcessChannel channel;
  TrackServer server(channel.track(), track, schedule, times);
  channel.connect_track([&server] { server.serve_one(); });
  RunObserver run_observer(recorder, progress);
  // Checkpoints (docs/CHECKPOINT.md): one part, `whole`, with the vehicle, the track, the
  // output rows and the ParaView series' position.
  RunCheckpoints ckpt(s, c, options.out_dir, options.checkpoint, true);
  std::optional<TrackVtkSeries> vtk;
  if (c.vtk_interval_s > 0)
    vtk.emplace(model, options.out_dir, c.vtk_interval_s,
                ckpt.resuming() ? TrackVtkSeries::Start::resumed : TrackVtkSeries::Start::fresh);
  // The ParaView file of a step is written before that step's checkpoint (the observer
  // below wraps this one), so a checkpoint's series includes its own step.
  TrackVtkObserver observer(run_observer, track, vtk ? &*vtk : nullptr);
  CheckpointObserver ck_observer(
      observer, options.checkpoint.interval_s, ckpt.start_time_s(),
      [&](std::int64_t step, double t) {
        state_io::StateWriter w;
        vehicle.write_state(w);
        track.write_state(w);
        recorder.write_state(w);
        if (vtk) vtk->write_state(w);
        ckpt.write("whole", step, t, w);
        ckpt.commit(step, t, {"whole"});
      },
      options.checkpoint.interrupt_after);
  Coupler coupler(vehicle, channel.vehicle(), schedule, c.coupler, times, ck_observer);
  std::int64_t steps = 0;
  if (ckpt.resuming()) {
    ckpt.read("whole", [&](state_io::StateReader& in) {
      vehicle.read_state(in);
      track.read_state(in);
      recorder.read_state(in);
      if (vtk) vtk->read_state(in);
    });
    channel.resume_at(ckpt.resumed_step());
    server.resume_at(ckpt.resumed_step() + 1);
    steps = coupler.resume(ckpt.resumed_step(), ckpt.start_time_s());
  } else {
    steps = coupler.run();
  }
  if (vtk) vtk->finish(track.solver(), track.rail_loads());

  recorder.write_csv(out);  // after the loop: no I/O inside it
  CoupledSettings shown = c;
  shown.schedule = schedule;
  nlohmann::json r = base_report(s, shown, vehicle, steps, coupler.time_s());
  r["processes"] = 1;
  ckpt.add_to_report(r);
  r["track"] = track.report();
  r["zone_of_interest"] = recorder.zone_report();
  add_times(r, times, clock);
  out.commit(r);
  if (c.wheel_figure) plot_run_wheels(options.out_dir);
  return 0;
}

// The launcher of a two-process standard run.
int run_standard_over_dds(const Scenario& s, const CoupledSettings& c, const RunOptions& options) {
  RunClock clock;
  std::filesystem::create_directories(options.out_dir);
  // A fresh checkpointed run: the old checkpoints go, run.json is written; a resumed one: its
  // manifest is checked here, before the processes start (both parts must be there).
  const RunCheckpoints ckpt(s, c, options.out_dir, options.checkpoint, true);
  const auto report_file = options.out_dir / "report.json";
  const auto track_report_file = options.out_dir / "track_report.json";
  std::error_code ec;
  std::filesystem::remove(report_file, ec);
  std::filesystem::remove(track_report_file, ec);

  const PeerCommands& peers = options.peers;
  if (peers.run_id.empty() || peers.track_argv.empty() || peers.vehicle_argv.empty())
    throw std::logic_error("standard run over DDS: no peer commands given (RunOptions::peers)");
  const std::string& run_id = peers.run_id;
  ProcessGroup group;
  ChildSpec track{"track", peers.track_argv, {}, options.out_dir / "track.log"};
  ChildSpec mbs{"vehicle", peers.vehicle_argv, {}, options.out_dir / "mbs.log"};
  const pid_t track_pid = group.start(track);
  const pid_t mbs_pid = group.start(mbs);
  std::fprintf(stderr,
               "vtisim run: standard approach over DDS, run id %s: track pid %d, vehicle (mbs) "
               "pid %d\n",
               run_id.c_str(), static_cast<int>(track_pid), static_cast<int>(mbs_pid));
  std::fflush(stderr);
  const LaunchReport launch = group.wait();
  if (!launch.ok()) {
    std::filesystem::remove(report_file, ec);  // the run as a whole failed
    std::fprintf(stderr, "vtisim run: standard run %s failed: %s\n", run_id.c_str(),
                 launch.summary().c_str());
    return launch.exit_code();
  }
  nlohmann::json r = nlohmann::json::parse(std::ifstream(report_file));
  const nlohmann::json tr = nlohmann::json::parse(std::ifstream(track_report_file));
  r["processes"] = 2;
  r["run_id"] = run_id;
  r["track"] = tr.at("track");
  // Both processes' peak memory: the vehicle's (this report's own) and the track's; their sum
  // bounds what the run held at once.
  const double rss_vehicle = r.at("peak_rss_mb").get<double>();
  const double rss_track = tr.at("peak_rss_mb").get<double>();
  r["peak_rss_mb"] = rss_vehicle + rss_track;
  r["peak_rss_mb_processes"] = {{"vehicle", rss_vehicle}, {"track", rss_track}};
  r["track_process"] = {{"wall_s", tr.at("wall_s")}, {"cpu_s", tr.at("cpu_s")},
                        {"peak_rss_mb", tr.at("peak_rss_mb")},
                        {"phases", tr.at("phases")}, {"pid", static_cast<int>(track_pid)}};
  // The vehicle's exchange time is its round trip; the track's solver work is inside it.
  auto& ph = r["phases"];
  const double rt_wall = ph["exchange"]["wall_s"].get<double>();
  const double track_wall = tr["phases"]["track"]["wall_s"].get<double>();
  ph["track"] = tr["phases"]["track"];
  ph["exchange"]["wall_s"] = std::max(0.0, rt_wall - track_wall);
  ph["exchange"]["cpu_s"] =
      ph["exchange"]["cpu_s"].get<double>() + tr["phases"]["exchange"]["cpu_s"].get<double>();
  ph["exchange"]["note"] =
      "wall: the vehicle's round trip minus the track's solver time; cpu: both processes' "
      "exchange code";
  r["launcher_wall_s"] = clock.wall_s();
  (void)ckpt;
  write_json_atomically(report_file, r);
  if (c.wheel_figure) plot_run_wheels(options.out_dir);
  return 0;
}

}  // namespace

int run_vehicle_on_fe_track(const Scenario& s, const RunOptions& options) {
  const CoupledSettings c = read_coupled_settings(s, &options);
  if (c.approach == Approach::standard_implicit && c.transport == Transport::dds) {
    // Both children read every key; here only check the scenario fully before starting them.
    make_vehicle_side(s);
    load_track_model(s);
    read_track_solver_settings(s, c.implicit_integrator);  // the track process's solver keys
    s.check_all_keys_used();
    return run_standard_over_dds(s, c, options);
  }
  return run_in_one_process(s, c, options);
}

int run_mbs_process(const Scenario& s, const PeerProcessOptions& options) {
  RunClock clock;
  CoupledSettings c = read_coupled_settings(s, nullptr);
  c.approach = Approach::standard_implicit;
  c.transport = Transport::dds;
  c.vehicle_at_track_step = false;
  VehicleSide vehicle = make_vehicle_side(s);
  // The track process reads these sections; the hash at the handshake proves it read the same.
  s.raw("track");
  if (s.has("solver")) s.raw("solver");
  s.check_all_keys_used();

  DdsSettings dds = c.dds;
  dds.run_id = options.dds.run_id;
  dds.peers = options.dds.peers;
  dds.domain_id = options.dds.domain_id;
  check_run_id(dds.run_id);
  OutputDir out(options.out_dir);
  PhaseTimes times;
  WheelRecorder recorder(c.wheels_interval_s, c.zone);
  ProgressLine progress(c.coupler.end_time_s, options.quiet);
  // Checkpoints: the vehicle's part (vehicle and output rows) after the track has written its
  // own for the same step (before answering it), then the manifest. A resume is checked
  // before the peer is waited for.
  RunCheckpoints ckpt = peer_checkpoints_or_tell_peer(s, c, options, PeerRole::vehicle, dds);
  DdsVehicleEndpoint endpoint(dds, {s.hash_hex(), c.schedule.zones.base_dt_s()});
  DdsExchange& exchange = endpoint.exchange();
  RunObserver observer(recorder, progress);
  bool warned = false;
  CheckpointObserver ck_observer(
      observer, options.checkpoint.interval_s, ckpt.start_time_s(),
      [&](std::int64_t step, double t) {
        state_io::StateWriter w;
        vehicle.write_state(w);
        recorder.write_state(w);
        ckpt.write("vehicle", step, t, w);
        if (ckpt.has_part(step, "track")) {
          ckpt.commit(step, t, {"vehicle", "track"});
        } else {
          ckpt.keep_last_two("vehicle", step);
          if (!warned) {
            warned = true;
            std::fprintf(stderr,
                         "vtisim mbs: no track part of the checkpoint after step %lld in %s: the "
                         "track process writes into another folder (another host?), so this "
                         "folder gets only the vehicle's parts and no manifest; to resume, copy "
                         "each host's OUT/checkpoint/step_*.bin to the other (README, two "
                         "machines)\n",
                         static_cast<long long>(step), options.out_dir.c_str());
          }
        }
      },
      options.checkpoint.interrupt_after);
  Coupler coupler(vehicle, endpoint, c.schedule, c.coupler, times, ck_observer);
  std::int64_t steps = 0;
  try {
    if (ckpt.resuming()) {
      ckpt.read("vehicle", [&](state_io::StateReader& in) {
        vehicle.read_state(in);
        recorder.read_state(in);
      });
      exchange.resume_at(ckpt.resumed_step());
      steps = coupler.resume(ckpt.resumed_step(), ckpt.start_time_s());
    } else {
      steps = coupler.run();
    }
  } catch (const ExchangeError&) {
    throw;  // the peer is gone or refused: nothing to tell it
  } catch (const std::exception& e) {
    exchange.fail(e.what());
    throw;
  }
  recorder.write_csv(out);
  nlohmann::json r = base_report(s, c, vehicle, steps, coupler.time_s());
  r["processes"] = 2;
  r["peer"] = exchange.peer_description();
  r["zone_of_interest"] = recorder.zone_report();
  ckpt.add_to_report(r);
  add_times(r, times, clock);
  out.commit(r);
  return 0;
}

int run_track_process(const Scenario& s, const PeerProcessOptions& options) {
  RunClock clock;
  CoupledSettings c = read_coupled_settings(s, nullptr);
  c.approach = Approach::standard_implicit;
  c.transport = Transport::dds;
  const fe::TrackModel model = load_track_model(s);
  const auto track_side =
      make_track_side(s, model, c.implicit_integrator, c.schedule.speed_mps, c.schedule);
  TrackSide& track = *track_side;
  // The vehicle process reads these sections (hash-checked at the handshake).
  for (const char* key : {"vehicle", "route", "contact", "output"})
    if (s.has(key)) s.raw(key);
  s.check_all_keys_used();

  DdsSettings dds = c.dds;
  dds.run_id = options.dds.run_id;
  dds.peers = options.dds.peers;
  dds.domain_id = options.dds.domain_id;
  check_run_id(dds.run_id);
  std::filesystem::create_directories(options.out_dir);
  const auto report_file = options.out_dir / "track_report.json";
  std::error_code ec;
  std::filesystem::remove(report_file, ec);
  PhaseTimes times;
  // Before the peer is waited for.
  RunCheckpoints ckpt = peer_checkpoints_or_tell_peer(s, c, options, PeerRole::track, dds);
  DdsTrackEndpoint endpoint(dds, {s.hash_hex(), c.schedule.zones.base_dt_s()});
  DdsExchange& exchange = endpoint.exchange();
  std::int64_t steps = 0;
  std::optional<TrackVtkSeries> vtk;
  if (c.vtk_interval_s > 0)
    vtk.emplace(model, options.out_dir, c.vtk_interval_s,
                ckpt.resuming() ? TrackVtkSeries::Start::resumed : TrackVtkSeries::Start::fresh);
  try {
    TrackServer server(endpoint, track, c.schedule, times);
    // Checkpoints: the track's part, written before the step's states are sent, so the
    // vehicle finds it when it writes its own part and the manifest. The step's ParaView
    // file comes first, so that the checkpoint's series includes it (as in one process).
    double t_prev = ckpt.start_time_s();
    server.set_after_step([&](std::int64_t step, double t) {
      if (vtk) vtk->write_if_due(track.solver(), track.rail_loads());
      if (checkpoint_due(t_prev, t, options.checkpoint.interval_s)) {
        state_io::StateWriter w;
        track.write_state(w);
        if (vtk) vtk->write_state(w);
        ckpt.write("track", step, t, w);
        ckpt.keep_last_two("track", step);
      }
      t_prev = t;
    });
    if (ckpt.resuming()) {
      ckpt.read("track", [&](state_io::StateReader& in) {
        track.read_state(in);
        if (vtk) vtk->read_state(in);
      });
      exchange.resume_at(ckpt.resumed_step());
      server.resume_at(ckpt.resumed_step() + 1);
    }
    // Here for the static pre-load (step 0, which after_step does not see); a no-op after
    // the steps after_step has written.
    while (server.serve_one())
      if (vtk) vtk->write_if_due(track.solver(), track.rail_loads());
    steps = server.steps_served();
    if (vtk) vtk->finish(track.solver(), track.rail_loads());
  } catch (const ExchangeError&) {
    throw;
  } catch (const std::exception& e) {
    exchange.fail(e.what());
    throw;
  }
  nlohmann::json r;
  r["kind"] = "track_process";
  add_study_identity(r, s);
  r["exchange_steps"] = steps;
  r["peer"] = exchange.peer_description();
  r["track"] = track.report();
  add_times(r, times, clock);
  write_json_atomically(report_file, r);
  if (!options.quiet)
    std::printf("vtisim track: %lld exchange steps answered for the %s\n",
                static_cast<long long>(steps), exchange.peer_description().c_str());
  return 0;
}

}  // namespace vti::runs

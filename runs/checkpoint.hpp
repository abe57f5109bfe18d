#pragma once
// Checkpoints of a coupled run (docs/CHECKPOINT.md): `vtisim run ... --checkpoint-interval-s X`
// writes, after every coupling step that reaches a multiple of X s of simulated time, the
// run's state under OUT/checkpoint/; `vtisim run --resume OUT` continues from the last one.
//
//   OUT/checkpoint/run.json            how the run was started (scenario file, --set, mode)
//   OUT/checkpoint/step_N.PART.bin     one part of the checkpoint after coupling step N:
//                                      `whole` (one process) or `vehicle` and `track` (the
//                                      standard approach's two processes, each its own)
//   OUT/checkpoint/manifest.json       the last complete checkpoint: written last, when every
//                                      part is there; older parts are removed after it
// Every file is written to NAME.tmp, fsync'ed and renamed (and the folder fsync'ed), so an
// interrupted run leaves the previous checkpoint intact.
//
// A part: the magic "VTICKPT\n", then named records (state_io/state_archive.hpp): the header
// (format_version, scenario_hash, mode, part, step, time_s) and the state lists of the
// vehicle, the track, the coupler and the output rows.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "state_io/state_archive.hpp"

namespace vti::runs {

// Raised with every change of a state list or of the file layout.
inline constexpr int kCheckpointFormatVersion = 1;

// What a checkpoint must match to be resumed: the scenario (scenario_hash, runs/
// study_identity.hpp) and the way it is solved ("new", "standard/inprocess/ida",
// "standard/dds/newmark", ...).
struct CheckpointIdentity {
  std::string scenario_hash;
  std::string mode;
};

struct CheckpointHeader {
  CheckpointIdentity id;
  std::int64_t step = 0;  // coupling steps done
  double time_s = 0;
};

// Deterministic schedule both processes of a standard run compute alike: a checkpoint after
// the step from t_prev to t when it reaches the next multiple of interval_s.
bool checkpoint_due(double t_prev_s, double t_s, double interval_s);

class CheckpointDir {
 public:
  explicit CheckpointDir(const std::filesystem::path& out_dir);
  const std::filesystem::path& dir() const { return dir_; }

  std::filesystem::path part_file(std::int64_t step, const std::string& part) const;
  // Writes one part (header + `state`) atomically.
  void write_part(const CheckpointHeader& header, const std::string& part,
                  const state_io::StateWriter& state) const;
  // The checkpoint after header.step is complete with `parts` (all must exist): the manifest
  // is written (atomically, last) and the parts of older checkpoints removed.
  void commit(const CheckpointHeader& header, const std::vector<std::string>& parts) const;

  // The last complete checkpoint; throws InputError naming the folder if there is none, or
  // if it was written by another format version, another scenario or another mode than
  // `expected` (both values named).
  CheckpointHeader read_manifest(const CheckpointIdentity& expected) const;
  // The checkpoint to resume from for a run whose checkpoints have `parts`: the manifest's
  // (read_manifest) if there is one. Without a manifest but with every part of some step in
  // the folder (a two-host run, whose processes write into their own folders and so never a
  // manifest, once each host's parts are copied to the other: README, "The standard approach
  // on two machines"), the newest such step, its parts' headers checked against `expected`.
  // Throws InputError naming the part that is missing when only some are there.
  CheckpointHeader find_resumable(const CheckpointIdentity& expected,
                                  const std::vector<std::string>& parts) const;
  // Removes this folder's files of part `part` older than `oldest_kept_step` (a process that
  // writes no manifest keeps its last two checkpoints this way).
  void remove_parts_before(const std::string& part, std::int64_t oldest_kept_step) const;
  // A part of the checkpoint `header`, its header checked against it; the returned bytes
  // hold the state records (read them with state_reader()).
  std::string read_part(const CheckpointHeader& header, const std::string& part) const;
  state_io::StateReader state_reader(const std::string& bytes, const CheckpointHeader& header,
                                     const std::string& part) const;

  void write_run_record(const nlohmann::json& record) const;
  // Throws InputError if OUT has no checkpointed run.
  nlohmann::json read_run_record() const;

 private:
  std::filesystem::path dir_;
};

// Writes `bytes` to `file` through file.tmp, fsync and rename, then fsyncs the folder.
void write_file_durably(const std::filesystem::path& file, const std::string& bytes);

}  // namespace vti::runs

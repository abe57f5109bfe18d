#pragma once
// ParaView output of the FE track (output.vtk_interval_s > 0): a series of VTK XML
// unstructured grids, written as plain text (VTK's file format 0.1, read back by VTK's own
// reader in tests/cli/test_vtk_output.cpp):
//   OUT/track/step_NNNNNN.vtu  one per interval of simulated time (and the run's last state)
//   OUT/track.pvd              the collection with each file's time; written last, so a
//                              failed run has none
// Each .vtu holds
//   points     every node of the model at its undeformed position, then one point per wheel
//              contact (on the rail's axis at the load's arc length);
//   cells      a line for every pair of nodes coupled in K (rail beam elements, rail pads and
//              fastenings, sleeper beams, subgrade springs) and a vertex per contact; cell data
//              `part`: 0 rail, 1 sleeper or support, 2 fastening (rail to sleeper), 3 contact;
//   point data displacement_m and velocity_m_per_s (global x, y, z; a node's dofs are in its
//              own frame, docs/PHYSICS.md 1.5), contact_force_N (on the rail; 0 at nodes).
// Deriving the lines from K's pattern shows any model, generated or imported, as its FE code
// connected it.
// In a checkpointed run (docs/CHECKPOINT.md) the series' position (the files written so far
// and the next file's time) is part of the checkpoint: a resumed run keeps the files up to the
// checkpoint, overwrites those the interrupted run wrote after it, and its track.pvd lists
// the whole series once.
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "fe_track/rail_load_vector.hpp"
#include "fe_track/track_solver.hpp"
#include "state_io/state_archive.hpp"

namespace vti::runs {

class TrackVtkSeries {
 public:
  enum class Start { fresh, resumed };
  // interval_s > 0. A fresh series removes an older OUT/track folder and OUT/track.pvd; a
  // resumed one keeps them until read_state.
  TrackVtkSeries(const fe::TrackModel& model, std::filesystem::path out_dir, double interval_s,
                 Start start = Start::fresh);

  // At every step: writes a file when t has reached the next multiple of the interval.
  void write_if_due(const fe::TrackSolver& solver, std::span<const fe::RailLoad> loads);
  // Writes the final state (if not just written) and track.pvd.
  void finish(const fe::TrackSolver& solver, std::span<const fe::RailLoad> loads);

  int files_written() const { return static_cast<int>(steps_.size()); }

  // Checkpoint state: the next file's time and the times of the files written so far (their
  // names follow from their index). read_state refuses a series whose files are not all in
  // OUT/track/ and removes the files and track.pvd the interrupted run wrote after the
  // checkpoint.
  void write_state(state_io::StateWriter& out) const;
  void read_state(state_io::StateReader& in);

 private:
  static std::string file_name(std::size_t index);  // OUT-relative, track/step_NNNNNN.vtu
  void write(const fe::TrackSolver& solver, std::span<const fe::RailLoad> loads);

  const fe::TrackModel& model_;
  std::filesystem::path out_dir_;
  double interval_s_;
  double next_t_ = 0;
  std::vector<std::pair<int, int>> lines_;  // node pairs
  std::vector<int> line_part_;
  std::vector<std::pair<double, std::string>> steps_;  // time, file relative to out_dir
};

}  // namespace vti::runs

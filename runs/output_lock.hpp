#pragma once
// One run per output folder: `vtisim run` holds an exclusive flock(2) on DIR/.vtisim.lock for
// its whole life (the kernel drops it when the process ends, however it ends, so a lock left
// by a killed run never blocks the next one). A second run into the same folder is refused,
// naming the folder and the pid written in the lock file.
#include <filesystem>
#include <vector>

namespace vti::runs {

class OutputLock {
 public:
  explicit OutputLock(const std::filesystem::path& dir);  // throws InputError if taken
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

// What `vtisim run` does first, before the scenario is even read: takes the folder's lock and
// removes an earlier run's report.json and track_report.json (a new-mode run writes no track
// report), so that a run failing in its set-up leaves nothing that could pass for its result.
// A fresh run (not a resume) also removes every other output an earlier run writes there
// (earlier_run_outputs()): its wheels.csv, contacts.csv, ParaView series, the peers' logs,
// its figure and its checkpoint, which belong to that run and would otherwise sit beside this
// one's; files the run does not write are left alone. A resume keeps them: it continues them.
class ClaimedOutputDir {
 public:
  enum class Start { fresh, resume };
  ClaimedOutputDir(const std::filesystem::path& dir, Start start);

 private:
  OutputLock lock_;
};

// The files and folders (relative to the output folder) a `vtisim run` writes.
const std::vector<std::filesystem::path>& earlier_run_outputs();

}  // namespace vti::runs

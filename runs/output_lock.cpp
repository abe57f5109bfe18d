#include "runs/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "coupling/input_error.hpp"

namespace vti::runs {

OutputLock::OutputLock(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("cannot create output folder '" + dir.string() + "': " + ec.message());
  const std::filesystem::path file = dir / ".vtisim.lock";
  // O_CLOEXEC: the lock is this process's; the peers it starts do not inherit it.
  fd_ = open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError("cannot open the lock file '" + file.string() + "': " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char pid[32] = {0};
    const ssize_t n = pread(fd_, pid, sizeof pid - 1, 0);
    close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw InputError("output folder '" + dir.string() + "' is in use by another run" +
                       (n > 0 ? " (pid " + std::string(pid, static_cast<std::size_t>(n)) + ")" : "") +
                       ": wait for it to end or choose another --out");
    throw InputError("cannot lock '" + file.string() + "': " + std::strerror(err));
  }
  // The pid is only for the message of a refused second run: a failed write is harmless.
  const std::string me = std::to_string(getpid());
  if (ftruncate(fd_, 0) == 0) (void)!pwrite(fd_, me.data(), me.size(), 0);
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) close(fd_);  // releases the lock
}

const std::vector<std::filesystem::path>& earlier_run_outputs() {
  // report.json first: it marks a complete run, so it goes before anything else.
  static const std::vector<std::filesystem::path> names = {
      "report.json", "track_report.json", "wheels.csv", "contacts.csv", "track.pvd", "track",
      "mbs.log",     "track.log",         "fig_wheels.png", "fig_wheels.svg", "checkpoint"};
  return names;
}

ClaimedOutputDir::ClaimedOutputDir(const std::filesystem::path& dir, Start start) : lock_(dir) {
  const auto& names = earlier_run_outputs();
  const std::size_t count = start == Start::fresh ? names.size() : 2;  // resume: the reports
  for (std::size_t i = 0; i < count; ++i) {
    std::error_code ec;
    std::filesystem::remove_all(dir / names[i], ec);
    if (ec)
      throw InputError("cannot remove the earlier run's '" + (dir / names[i]).string() +
                       "': " + ec.message());
  }
}

}  // namespace vti::runs

#include "runs/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "coupling/input_error.hpp"

namespace vti::runs {

namespace {

constexpr char kMagic[8] = {'V', 'T', 'I', 'C', 'K', 'P', 'T', '\n'};

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError("cannot read '" + file.string() + "'");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void fsync_path(const std::filesystem::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

bool checkpoint_due(double t_prev_s, double t_s, double interval_s) {
  if (!(interval_s > 0)) return false;
  // A relative margin of 1e-9 so that a step landing on k·X within round-off counts as
  // reaching it, the same in both processes (they see the same t).
  const double a = std::floor(t_prev_s / interval_s * (1 + 1e-9) + 1e-9);
  const double b = std::floor(t_s / interval_s * (1 + 1e-9) + 1e-9);
  return b > a;
}

void write_file_durably(const std::filesystem::path& file, const std::string& bytes) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error(fmt::format("checkpoint: cannot write '{}': {}", tmp.string(),
                                         std::strerror(errno)));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int e = errno;
      ::close(fd);
      throw std::runtime_error(fmt::format("checkpoint: writing '{}' failed: {}", tmp.string(),
                                           std::strerror(e)));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0)
    throw std::runtime_error(fmt::format("checkpoint: fsync of '{}' failed: {}", tmp.string(),
                                         std::strerror(errno)));
  std::filesystem::rename(tmp, file);
  fsync_path(file.parent_path(), O_RDONLY | O_DIRECTORY);  // the rename itself made durable
}

CheckpointDir::CheckpointDir(const std::filesystem::path& out_dir) : dir_(out_dir / "checkpoint") {}

std::filesystem::path CheckpointDir::part_file(std::int64_t step, const std::string& part) const {
  return dir_ / fmt::format("step_{:012d}.{}.bin", step, part);
}

void CheckpointDir::write_part(const CheckpointHeader& h, const std::string& part,
                               const state_io::StateWriter& state) const {
  std::filesystem::create_directories(dir_);
  state_io::StateWriter head;
  head.put("format_version", kCheckpointFormatVersion);
  head.put("scenario_hash", h.id.scenario_hash);
  head.put("mode", h.id.mode);
  head.put("part", part);
  head.put("step", h.step);
  head.put("time_s", h.time_s);
  std::string bytes(kMagic, sizeof kMagic);
  bytes += head.bytes();
  bytes += state.bytes();
  write_file_durably(part_file(h.step, part), bytes);
}

void CheckpointDir::commit(const CheckpointHeader& h, const std::vector<std::string>& parts) const {
  for (const std::string& p : parts)
    if (!std::filesystem::exists(part_file(h.step, p)))
      throw std::logic_error("checkpoint: commit without part " + part_file(h.step, p).string());
  const nlohmann::json manifest{{"format_version", kCheckpointFormatVersion},
                                {"scenario_hash", h.id.scenario_hash},
                                {"mode", h.id.mode},
                                {"step", h.step},
                                {"time_s", h.time_s},
                                {"parts", parts}};
  write_file_durably(dir_ / "manifest.json", manifest.dump(2) + "\n");
  // Older checkpoints' parts: the manifest no longer points at them.
  const std::string keep = fmt::format("step_{:012d}.", h.step);
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir_, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("step_", 0) == 0 && name.rfind(keep, 0) != 0 && name.size() > 4 &&
        name.compare(name.size() - 4, 4, ".bin") == 0) {
      std::filesystem::remove(e.path(), ec);
    }
  }
}

CheckpointHeader CheckpointDir::read_manifest(const CheckpointIdentity& expected) const {
  const auto file = dir_ / "manifest.json";
  if (!std::filesystem::exists(file))
    throw InputError(fmt::format("--resume: '{}' holds no complete checkpoint (no {}); a run "
                                 "writes them with --checkpoint-interval-s",
                                 dir_.parent_path().string(), file.string()));
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(slurp(file));
    CheckpointHeader h;
    const int version = m.at("format_version").get<int>();
    if (version != kCheckpointFormatVersion)
      throw InputError(fmt::format("--resume: checkpoint {} has format version {}, this vtisim "
                                   "reads version {}: resume it with the vtisim that wrote it",
                                   file.string(), version, kCheckpointFormatVersion));
    h.id.scenario_hash = m.at("scenario_hash").get<std::string>();
    h.id.mode = m.at("mode").get<std::string>();
    h.step = m.at("step").get<std::int64_t>();
    h.time_s = m.at("time_s").get<double>();
    if (h.id.scenario_hash != expected.scenario_hash)
      throw InputError(fmt::format("--resume: checkpoint {} is of scenario hash {}, this run's "
                                   "scenario (file and --set) has hash {}: another scenario",
                                   file.string(), h.id.scenario_hash, expected.scenario_hash));
    if (h.id.mode != expected.mode)
      throw InputError(fmt::format("--resume: checkpoint {} is of mode {}, this run is mode {}",
                                   file.string(), h.id.mode, expected.mode));
    return h;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("--resume: {} is not a checkpoint manifest: {}", file.string(),
                                 e.what()));
  }
}

namespace {

// The step of a part file step_N.PART.bin, or -1 if `name` is not one of `part`.
std::int64_t part_step(const std::string& name, const std::string& part) {
  const std::string tail = "." + part + ".bin";
  if (name.size() <= 5 + tail.size() || name.rfind("step_", 0) != 0 ||
      name.compare(name.size() - tail.size(), tail.size(), tail) != 0)
    return -1;
  const std::string digits = name.substr(5, name.size() - 5 - tail.size());
  if (digits.empty() || digits.size() > 18 ||
      digits.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  return std::stoll(digits);
}

}  // namespace

CheckpointHeader CheckpointDir::find_resumable(const CheckpointIdentity& expected,
                                               const std::vector<std::string>& parts) const {
  if (std::filesystem::exists(dir_ / "manifest.json") || parts.size() < 2)
    return read_manifest(expected);
  // The steps of each part in the folder.
  std::vector<std::set<std::int64_t>> steps(parts.size());
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir_, ec))
    for (std::size_t p = 0; p < parts.size(); ++p)
      if (const std::int64_t n = part_step(e.path().filename().string(), parts[p]); n >= 0)
        steps[p].insert(n);
  std::optional<std::int64_t> common;
  for (auto it = steps[0].rbegin(); it != steps[0].rend() && !common; ++it) {
    bool all = true;
    for (std::size_t p = 1; p < parts.size(); ++p) all = all && steps[p].count(*it) > 0;
    if (all) common = *it;
  }
  if (!common) {
    std::string have, missing;
    for (std::size_t p = 0; p < parts.size(); ++p) {
      if (steps[p].empty())
        missing += fmt::format("{}no {} part (step_*.{}.bin)", missing.empty() ? "" : ", ",
                               parts[p], parts[p]);
      else
        have += fmt::format("{}the {} part of step {} ({})", have.empty() ? "" : ", ", parts[p],
                            *steps[p].rbegin(),
                            part_file(*steps[p].rbegin(), parts[p]).filename().string());
    }
    if (have.empty()) return read_manifest(expected);  // no checkpoint at all
    throw InputError(fmt::format(
        "--resume: '{}' holds no complete checkpoint: it has {}, but {}. In a two-host run "
        "each process writes its own part into its own OUT/checkpoint/: copy the other host's "
        "OUT/checkpoint/step_*.bin files into this folder (and this host's into the other's), "
        "then start both processes again with --resume (README, \"The standard approach on two "
        "machines\")",
        dir_.string(), have,
        missing.empty() ? "no step with every part (" + fmt::format("{}", fmt::join(parts, ", ")) + ")"
                        : missing));
  }
  // The parts' own headers give the time and must be of this scenario and mode.
  CheckpointHeader h;
  for (const std::string& part : parts) {
    const auto file = part_file(*common, part);
    const std::string bytes = slurp(file);
    if (bytes.size() < sizeof kMagic || bytes.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0)
      throw InputError(fmt::format("--resume: {} is not a vtisim checkpoint", file.string()));
    state_io::StateReader in(std::string_view(bytes).substr(sizeof kMagic),
                             "checkpoint " + file.string());
    int version = 0;
    CheckpointHeader got;
    std::string got_part;
    try {
      in.get("format_version", version);
      in.get("scenario_hash", got.id.scenario_hash);
      in.get("mode", got.id.mode);
      in.get("part", got_part);
      in.get("step", got.step);
      in.get("time_s", got.time_s);
    } catch (const state_io::StateError& e) {
      throw InputError(std::string("--resume: ") + e.what());
    }
    if (version != kCheckpointFormatVersion)
      throw InputError(fmt::format("--resume: checkpoint {} has format version {}, this vtisim "
                                   "reads version {}: resume it with the vtisim that wrote it",
                                   file.string(), version, kCheckpointFormatVersion));
    if (got.id.scenario_hash != expected.scenario_hash)
      throw InputError(fmt::format("--resume: checkpoint {} is of scenario hash {}, this run's "
                                   "scenario (file and --set) has hash {}: another scenario",
                                   file.string(), got.id.scenario_hash, expected.scenario_hash));
    if (got.id.mode != expected.mode)
      throw InputError(fmt::format("--resume: checkpoint {} is of mode {}, this run is mode {}",
                                   file.string(), got.id.mode, expected.mode));
    if (part == parts.front()) h = got;
    if (got.step != *common || got_part != part || got.time_s != h.time_s)
      throw InputError(fmt::format("--resume: {} holds part {} of step {} at t = {} s, expected "
                                   "part {} of step {} at t = {} s",
                                   file.string(), got_part, got.step, got.time_s, part, *common,
                                   h.time_s));
  }
  return h;
}

void CheckpointDir::remove_parts_before(const std::string& part,
                                        std::int64_t oldest_kept_step) const {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir_, ec)) {
    const std::int64_t n = part_step(e.path().filename().string(), part);
    if (n >= 0 && n < oldest_kept_step) std::filesystem::remove(e.path(), ec);
  }
}

std::string CheckpointDir::read_part(const CheckpointHeader& h, const std::string& part) const {
  const auto file = part_file(h.step, part);
  if (!std::filesystem::exists(file))
    throw InputError(fmt::format("--resume: the manifest names {} (step {}), which is missing",
                                 file.string(), h.step));
  std::string bytes = slurp(file);
  if (bytes.size() < sizeof kMagic || bytes.compare(0, sizeof kMagic, kMagic, sizeof kMagic) != 0)
    throw InputError(fmt::format("--resume: {} is not a vtisim checkpoint", file.string()));
  // The header is checked here and again by state_reader (which skips it).
  state_reader(bytes, h, part);
  return bytes;
}

state_io::StateReader CheckpointDir::state_reader(const std::string& bytes,
                                                  const CheckpointHeader& h,
                                                  const std::string& part) const {
  const std::int64_t step = h.step;
  const auto file = part_file(step, part);
  state_io::StateReader in(std::string_view(bytes).substr(sizeof kMagic),
                           "checkpoint " + file.string());
  try {
    int version = 0;
    in.get("format_version", version);
    if (version != kCheckpointFormatVersion)
      throw InputError(fmt::format("--resume: checkpoint {} has format version {}, this vtisim "
                                   "reads version {}",
                                   file.string(), version, kCheckpointFormatVersion));
    std::string hash, mode, got_part;
    std::int64_t got_step = 0;
    double t = 0;
    in.get("scenario_hash", hash);
    in.get("mode", mode);
    in.get("part", got_part);
    in.get("step", got_step);
    in.get("time_s", t);
    if (got_part != part || got_step != step)
      throw InputError(fmt::format("--resume: {} holds part {} of step {}, expected part {} of "
                                   "step {}",
                                   file.string(), got_part, got_step, part, step));
    if (hash != h.id.scenario_hash)
      throw InputError(fmt::format("--resume: {} is of scenario hash {}, its manifest of {}",
                                   file.string(), hash, h.id.scenario_hash));
    if (mode != h.id.mode)
      throw InputError(fmt::format("--resume: {} is of mode {}, its manifest of mode {}",
                                   file.string(), mode, h.id.mode));
  } catch (const state_io::StateError& e) {
    throw InputError(std::string("--resume: ") + e.what());
  }
  return in;
}

void CheckpointDir::write_run_record(const nlohmann::json& record) const {
  std::filesystem::create_directories(dir_);
  write_file_durably(dir_ / "run.json", record.dump(2) + "\n");
}

nlohmann::json CheckpointDir::read_run_record() const {
  const auto file = dir_ / "run.json";
  if (!std::filesystem::exists(file))
    throw InputError(fmt::format("--resume: '{}' is not the folder of a checkpointed run (no {})",
                                 dir_.parent_path().string(), file.string()));
  try {
    return nlohmann::json::parse(slurp(file));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("--resume: {}: {}", file.string(), e.what()));
  }
}

}  // namespace vti::runs

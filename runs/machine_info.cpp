#include "runs/machine_info.hpp"

#include <fstream>
#include <thread>

namespace vti::runs {


std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) {
        auto v = line.substr(colon + 1);
        v.erase(0, v.find_first_not_of(' '));
        return v;
      }
    }
  }
  return "unknown";
}

int cpu_cores() { return static_cast<int>(std::thread::hardware_concurrency()); }

std::string build_type() { return VTI_BUILD_TYPE[0] ? VTI_BUILD_TYPE : "unspecified"; }

std::string source_commit() { return build_commit(); }

}  // namespace vti::runs

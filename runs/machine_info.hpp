#pragma once
// Where a timing was taken, for table.json of `vtisim compare` and the benchmark JSON.
#include <string>

namespace vti::runs {

std::string cpu_model();    // /proc/cpuinfo "model name", or "unknown"
int cpu_cores();            // logical cores (std::thread::hardware_concurrency)
std::string build_type();   // CMAKE_BUILD_TYPE of this binary
// The source tree's commit when this binary was built (`git rev-parse --short HEAD`,
// "-dirty" with uncommitted changes to tracked files), or "unknown" outside a git checkout
// (a CI copy): the commit of the code that made a study or a benchmark, even if the tree has
// moved on since. Defined in the generated build_commit.cpp (cmake/build_commit.cmake).
const char* build_commit();
std::string source_commit();  // build_commit()

}  // namespace vti::runs

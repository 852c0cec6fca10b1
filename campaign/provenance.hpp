#pragma once
// Where a report comes from: library versions (from their headers' version macros, i.e. what this binary
// was compiled against), the project version, and the git commit of the source tree.
#include <map>
#include <string>

namespace afsmc::campaign {

// Name -> version, e.g. {"Eigen", "3.4.0"}, {"Ipopt", "3.11.9"}, {"compiler", "GCC 12.2.0"}.
std::map<std::string, std::string> library_versions();
// The project version of CMake's project() call.
std::string afsmc_version();
// `git rev-parse HEAD` run in the source tree now (with " (uncommitted changes)" when `git status` lists
// modified tracked files); else the commit recorded when CMake configured the build; else "unknown".
std::string git_commit();

}  // namespace afsmc::campaign

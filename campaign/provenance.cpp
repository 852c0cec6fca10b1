#include "campaign/provenance.hpp"

#include <IpoptConfig.h>
#include <sundials/sundials_config.h>
#include <toml++/impl/version.h>

#include <Eigen/Core>
#include <array>
#include <boost/version.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace afsmc::campaign {
namespace {

#define AFSMC_STR2(x) #x
#define AFSMC_STR(x) AFSMC_STR2(x)

// stdout of a shell command, or nullopt-like empty string with ok = false when it failed.
bool run_command(const std::string& cmd, std::string& out) {
  out.clear();
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return false;
  std::array<char, 256> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  return pclose(p) == 0;
}

std::string trim(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

std::map<std::string, std::string> library_versions() {
  std::map<std::string, std::string> v;
  v["Eigen"] = AFSMC_STR(EIGEN_WORLD_VERSION) "." AFSMC_STR(EIGEN_MAJOR_VERSION) "." AFSMC_STR(EIGEN_MINOR_VERSION);
  v["Boost"] = BOOST_LIB_VERSION;
  v["SUNDIALS"] = SUNDIALS_VERSION;
  v["Ipopt"] = IPOPT_VERSION;
  v["toml++"] = AFSMC_STR(TOML_LIB_MAJOR) "." AFSMC_STR(TOML_LIB_MINOR) "." AFSMC_STR(TOML_LIB_PATCH);
  v["nlohmann_json"] = AFSMC_STR(NLOHMANN_JSON_VERSION_MAJOR) "." AFSMC_STR(NLOHMANN_JSON_VERSION_MINOR) "." AFSMC_STR(
      NLOHMANN_JSON_VERSION_PATCH);
  v["rapidcheck"] = "no version macro in its headers (Debian package librapidcheck-dev)";
#if defined(__clang__)
  v["compiler"] = "Clang " __clang_version__;
#elif defined(__GNUC__)
  v["compiler"] = "GCC " AFSMC_STR(__GNUC__) "." AFSMC_STR(__GNUC_MINOR__) "." AFSMC_STR(__GNUC_PATCHLEVEL__);
#else
  v["compiler"] = "unknown";
#endif
  v["C++ standard"] = AFSMC_STR(__cplusplus);
  return v;
}

std::string afsmc_version() {
#ifdef AFSMC_VERSION
  return AFSMC_VERSION;
#else
  return "unknown";
#endif
}

std::string git_commit() {
#ifdef AFSMC_SOURCE_DIR
  const std::string dir = AFSMC_SOURCE_DIR;
  std::string head;
  if (run_command("git -C '" + dir + "' rev-parse HEAD 2>/dev/null", head) && !trim(head).empty()) {
    std::string status;
    const bool dirty =
        run_command("git -C '" + dir + "' status --porcelain --untracked-files=no 2>/dev/null", status) &&
        !trim(status).empty();
    return trim(head) + (dirty ? " (with uncommitted changes to tracked files)" : "");
  }
#endif
#ifdef AFSMC_GIT_COMMIT_AT_CONFIGURE
  if (std::string(AFSMC_GIT_COMMIT_AT_CONFIGURE).size() > 0)
    return std::string(AFSMC_GIT_COMMIT_AT_CONFIGURE) + " (recorded when the build was configured)";
#endif
  return "unknown";
}

}  // namespace afsmc::campaign

#pragma once
// Small helpers shared by test executables: building long texts, a temporary directory per test process,
// and the afsmc binary built next to the test.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace afsmc::test {

inline std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

// Concatenation by append: GCC 12 warns (-Wrestrict, a false positive) on "literal" + huge temporary.
inline std::string cat(std::initializer_list<std::string> parts) {
  std::string out;
  for (const auto& p : parts) out += p;
  return out;
}

// Control bytes other than the line feed (what must not reach a terminal from a message).
inline bool has_control_bytes(const std::string& s) {
  for (const char c : s)
    if ((static_cast<unsigned char>(c) < 0x20 && c != '\n') || c == 0x7f) return true;
  return false;
}

// <tmp>/afsmc_<tag>_<pid>, created; removed with its contents when the test process exits (not when a
// forked child does: the directories belong to the process that made them).
inline std::filesystem::path temp_dir(const std::string& tag) {
  static struct Created {
    std::mutex mutex;
    std::set<std::filesystem::path> dirs;
    pid_t owner = getpid();
    ~Created() {
      if (getpid() != owner) return;
      std::error_code ignored;  // a directory already gone, or busy, is left as it is
      for (const auto& d : dirs) std::filesystem::remove_all(d, ignored);
    }
  } created;
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("afsmc_" + tag + "_" + std::to_string(getpid()));
  std::filesystem::create_directories(d);
  const std::lock_guard<std::mutex> lock(created.mutex);
  created.dirs.insert(d);
  return d;
}

inline std::filesystem::path temp_file(const std::string& tag, const std::string& name, const std::string& content) {
  const std::filesystem::path p = temp_dir(tag) / name;
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::filesystem::path afsmc_binary() {
  return std::filesystem::read_symlink("/proc/self/exe").parent_path() / "afsmc";
}

// The exit code of a shell command, -1 when it did not exit (killed by a signal).
inline int exit_code_of(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// `afsmc args` with its output discarded: the exit code.
inline int run_afsmc_quietly(const std::string& args) {
  return exit_code_of(afsmc_binary().string() + " " + args + " >/dev/null 2>&1");
}

// The arguments among `args` with which `afsmc <command> ARGS` does not exit with `code` (empty: all do).
inline std::vector<std::string> exiting_otherwise(int code, const std::string& command,
                                                  std::initializer_list<std::string> args) {
  std::vector<std::string> out;
  for (const std::string& a : args)
    if (run_afsmc_quietly(command + " " + a) != code) out.push_back(a);
  return out;
}

}  // namespace afsmc::test

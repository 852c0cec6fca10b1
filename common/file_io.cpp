#include "common/file_io.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "common/errors.hpp"

namespace afsmc {

std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes) {
  const std::string name = what + " '" + path + "'";
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IoError("cannot read " + name + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read " + name + ": " + std::strerror(errno));
  std::string text;
  char buf[65536];
  while (in && text.size() <= max_bytes) {
    in.read(buf, static_cast<std::streamsize>(std::min(sizeof buf, max_bytes + 1 - text.size())));
    text.append(buf, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) throw IoError("error while reading " + name);
  return text;
}

namespace {

std::string temp_name(const std::string& path, std::size_t k) {
  return path + ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(k);
}

void remove_all(const std::vector<std::string>& paths) {
  for (const auto& p : paths) std::remove(p.c_str());
}

}  // namespace

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::string> temps;
  for (std::size_t k = 0; k < files.size(); ++k) {
    const auto& [path, content] = files[k];
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
      remove_all(temps);
      throw IoError("cannot write '" + path + "': is a directory");
    }
    const std::string tmp = temp_name(path, k);
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    const int open_errno = errno;
    if (!out) {
      remove_all(temps);
      throw IoError("cannot write '" + path + "': " + std::strerror(open_errno));
    }
    temps.push_back(tmp);
    out << content;
    out.close();
    if (!out) {
      remove_all(temps);
      throw IoError("cannot write '" + path + "' (writing its temporary file failed)");
    }
  }
  for (std::size_t k = 0; k < files.size(); ++k) {
    if (std::rename(temps[k].c_str(), files[k].first.c_str()) != 0) {
      const int e = errno;
      remove_all(std::vector<std::string>(temps.begin() + static_cast<long>(k), temps.end()));
      throw IoError("cannot write '" + files[k].first + "': " + std::strerror(e) +
                    (k > 0 ? " (the files before it were written)" : ""));
    }
  }
}

void check_writable(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IoError("cannot write '" + path + "': is a directory");
  const std::string probe = temp_name(path, 999);
  std::ofstream out(probe, std::ios::binary | std::ios::trunc);
  const int e = errno;
  if (!out) throw IoError("cannot write '" + path + "': " + std::strerror(e));
  out.close();
  std::remove(probe.c_str());
}

}  // namespace afsmc

#include "common/file_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <system_error>

#include "common/errors.hpp"

namespace afsmc {

std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes, bool stop_at_nul) {
  const std::string name = what + " '" + path + "'";
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IoError("cannot read " + name + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read " + name + ": " + std::strerror(errno));
  std::string text;
  char buf[65536];
  while (in && text.size() <= max_bytes) {
    in.read(buf, static_cast<std::streamsize>(std::min(sizeof buf, max_bytes + 1 - text.size())));
    const auto n = static_cast<std::size_t>(in.gcount());
    text.append(buf, n);
    if (stop_at_nul && std::memchr(buf, 0, n)) break;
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

using Writer = std::function<void(std::ostream&)>;

// Every (path, writer) to its temporary file, then every temporary renamed over its path.
void write_all_atomically(const std::vector<std::pair<std::string, Writer>>& files) {
  std::vector<std::string> temps;
  for (std::size_t k = 0; k < files.size(); ++k) {
    const auto& [path, write] = files[k];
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
    write(out);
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

}  // namespace

void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::pair<std::string, Writer>> writers;
  for (const auto& [path, content] : files)
    writers.emplace_back(path, [&content = content](std::ostream& out) { out << content; });
  write_all_atomically(writers);
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  write_all_atomically({{path, write}});
}

DirectoryWrite::DirectoryWrite(const std::string& dir,
                               const std::function<bool(const std::string& existing)>& replaceable)
    : dir_(dir), replaceable_(replaceable) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target = fs::path(dir).lexically_normal();
  if (fs::exists(target, ec) && !fs::is_directory(target, ec))
    throw IoError("cannot write the directory '" + dir + "': a file is in its place");
  if (fs::is_directory(target, ec) && !replaceable(dir))
    throw IoError("cannot write the directory '" + dir + "': it exists and holds other files, which replacing it " +
                  "would delete: remove it or name another");
  // A sibling of the directory's own name ("a/b/" and "a/b/." are "a/b"), so that the rename stays on one file
  // system.
  target_ = target.string();
  if (target.filename().empty() || target.filename() == "." || target.filename() == "..")
    target_ = fs::weakly_canonical(fs::absolute(target, ec), ec).string();
  temp_ = target_ + ".tmp-" + std::to_string(getpid());
  fs::remove_all(temp_, ec);  // a leftover of a killed process with this pid
  fs::create_directories(temp_, ec);
  if (ec) throw IoError("cannot write the directory '" + dir + "': cannot create '" + temp_ + "': " + ec.message());
}

DirectoryWrite::~DirectoryWrite() {
  if (committed_) return;
  std::error_code ignored;
  std::filesystem::remove_all(temp_, ignored);
}

void DirectoryWrite::fill(const std::function<void(const std::string& temp)>& write) {
  try {
    write(temp_);
  } catch (const IoError& e) {
    throw IoError("cannot write the directory '" + dir_ + "', left as it was: " + e.what());
  }
}

void DirectoryWrite::commit() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target = target_;
  const auto fail = [&](const std::string& why) { throw IoError("cannot write the directory '" + dir_ + "': " + why); };
  if (!fs::exists(target, ec)) {
    if (std::rename(temp_.c_str(), target.c_str()) != 0) fail(std::strerror(errno));
    committed_ = true;
    return;
  }
  // Checked again: the directory may have appeared, or changed, since the constructor looked.
  if (!fs::is_directory(target, ec) || !replaceable_(target.string()))
    fail("it exists and holds other files, which replacing it would delete");
  // One atomic step where the file system can: the new directory and the old one exchanged.
  if (renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) != 0) {
    const std::string old = temp_ + "-old";
    fs::remove_all(old, ec);
    if (std::rename(target.c_str(), old.c_str()) != 0) fail(std::strerror(errno));
    if (std::rename(temp_.c_str(), target.c_str()) != 0) {
      const int e = errno;
      std::rename(old.c_str(), target.c_str());  // the old one back
      fail(std::strerror(e));
    }
    committed_ = true;
    fs::remove_all(old, ec);
    return;
  }
  committed_ = true;
  fs::remove_all(temp_, ec);  // now the old directory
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

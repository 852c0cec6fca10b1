#pragma once
// Reading and writing whole files, with every failure an IoError (exit code 4) naming the file.
#include <functional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace afsmc {

// The bytes of `path`, at most `max_bytes` + 1 of them: a longer result means the file is larger than
// `max_bytes`, which the caller refuses as bad input (a bound keeps a mistaken path such as /dev/zero from
// exhausting memory). IoError when it does not exist, is a directory, or cannot be opened or read.
// `what` names the file's role in the message: "configuration file". `stop_at_nul`: the bytes up to the first
// NUL only, for formats that cannot hold one (JSON): /dev/zero is refused at once, not after max_bytes.
std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes,
                           bool stop_at_nul = false);

// Writes every (path, content) pair, all or none as far as the file system allows: each content goes to a
// temporary file next to its target first, and only when every one of them is written completely are they
// renamed over their targets (rename is atomic within a directory). On failure the temporaries are removed,
// no target has been touched (unless a rename itself fails, which is reported), and IoError names the file.
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

// One file written as write_files_atomically() writes it, its content streamed by `write` (a CSV of a million
// samples is not built in memory first).
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// A directory written as a whole (a report folder): everything goes into a temporary sibling directory, which
// commit() renames into place, replacing the directory there; a directory never holds a partial result, whether
// the writing fails (a full disk) or the process is killed (the sibling `<dir>.tmp-<pid>` is left, `dir` as it
// was). Without commit() the destructor removes the temporary directory.
class DirectoryWrite {
 public:
  // IoError now, before any work, when `dir` is a file, or a directory `replaceable` refuses (its contents are
  // about to be deleted: a folder of user files given by mistake), or when the sibling cannot be created.
  DirectoryWrite(const std::string& dir, const std::function<bool(const std::string& existing)>& replaceable);
  ~DirectoryWrite();
  DirectoryWrite(const DirectoryWrite&) = delete;
  DirectoryWrite& operator=(const DirectoryWrite&) = delete;
  // The temporary directory to write into.
  const std::string& path() const { return temp_; }
  // Runs `write` on path(); an IoError it throws is rethrown naming `dir` (whose content is unchanged).
  void fill(const std::function<void(const std::string& temp)>& write);
  // Renames the temporary directory over `dir` (atomically exchanged with an existing one where the file
  // system can, else the old one moved aside first) and removes the old one. IoError when it cannot.
  void commit();

 private:
  std::string dir_, target_, temp_;  // as given, normalised, the sibling
  std::function<bool(const std::string&)> replaceable_;
  bool committed_ = false;
};

// IoError naming `path` when a file cannot be created next to it (missing or unwritable directory, a
// directory in its place): lets a command that computes for minutes refuse its output paths first.
void check_writable(const std::string& path);

}  // namespace afsmc

#pragma once
// Reading and writing whole files, with every failure an IoError (exit code 4) naming the file.
#include <string>
#include <utility>
#include <vector>

namespace afsmc {

// The bytes of `path`, at most `max_bytes` + 1 of them: a longer result means the file is larger than
// `max_bytes`, which the caller refuses as bad input (a bound keeps a mistaken path such as /dev/zero from
// exhausting memory). IoError when it does not exist, is a directory, or cannot be opened or read.
// `what` names the file's role in the message: "configuration file".
std::string read_text_file(const std::string& path, const std::string& what, std::size_t max_bytes);

// Writes every (path, content) pair, all or none as far as the file system allows: each content goes to a
// temporary file next to its target first, and only when every one of them is written completely are they
// renamed over their targets (rename is atomic within a directory). On failure the temporaries are removed,
// no target has been touched (unless a rename itself fails, which is reported), and IoError names the file.
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

// IoError naming `path` when a file cannot be created next to it (missing or unwritable directory, a
// directory in its place): lets a command that computes for minutes refuse its output paths first.
void check_writable(const std::string& path);

}  // namespace afsmc

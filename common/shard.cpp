#include "common/shard.hpp"

#include <cctype>

#include "common/errors.hpp"

namespace afsmc {
namespace {

// A whole number of 1 to 4 digits, or -1.
int whole(const std::string& s) {
  if (s.empty() || s.size() > 4) return -1;
  int v = 0;
  for (const char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return -1;
    v = v * 10 + (c - '0');
  }
  return v;
}

}  // namespace

ShardSpec parse_shard(const std::string& text, const std::string& field) {
  const std::size_t slash = text.find('/');
  const std::string expected = " (expected K/N with 1 <= K <= N <= " + std::to_string(kMaxShards) + ", e.g. 2/4)";
  if (slash == std::string::npos) throw InputError(field, "'" + text + "' is not K/N" + expected);
  const int k = whole(text.substr(0, slash)), n = whole(text.substr(slash + 1));
  if (k < 0 || n < 0) throw InputError(field, "'" + text + "' is not K/N" + expected);
  if (n < 1 || n > kMaxShards) throw InputError(field, "shard count " + std::to_string(n) + " out of range" + expected);
  if (k < 1 || k > n)
    throw InputError(field, "shard " + std::to_string(k) + " of " + std::to_string(n) + " out of range" + expected);
  return ShardSpec{k, n};
}

void check_shard_options(const std::string& shard, const std::string& out, const std::string& from) {
  if (!shard.empty() && !from.empty()) throw InputError("--from", "cannot be combined with --shard");
  if (!shard.empty() && out.empty()) throw InputError("--shard", "needs --out, the part file to write");
}

}  // namespace afsmc

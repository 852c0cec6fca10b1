#include "certify/proof_log_json.hpp"

#include <cmath>
#include <limits>

#include "common/errors.hpp"

namespace afsmc::certify {

namespace {

using nlohmann::json;

json number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}

[[noreturn]] void bad(const std::string& path, const std::string& reason) { throw InputError(path, reason); }

const json& member(const json& j, const char* key, const std::string& path) {
  if (!j.is_object()) bad(path, "expected an object");
  const auto it = j.find(key);
  if (it == j.end()) bad(path + "." + key, "missing");
  return *it;
}

double read_number(const json& j, const std::string& path) {
  if (j.is_number()) return j.get<double>();
  if (j.is_string()) {
    const std::string s = j.get<std::string>();
    if (s == "inf") return std::numeric_limits<double>::infinity();
    if (s == "-inf") return -std::numeric_limits<double>::infinity();
    if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  }
  bad(path, "expected a number (or \"inf\", \"-inf\", \"nan\")");
}

std::string read_string(const json& j, const std::string& path) {
  if (!j.is_string()) bad(path, "expected a string");
  return j.get<std::string>();
}

long read_integer(const json& j, const std::string& path, long lo, long hi) {
  if (!j.is_number_integer()) bad(path, "expected an integer");
  const long v = j.get<long>();
  if (v < lo || v > hi) bad(path, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

json numbers(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(number(x));
  return a;
}

std::vector<double> read_numbers(const json& j, const std::string& path) {
  if (!j.is_array()) bad(path, "expected an array of numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < j.size(); ++i) v.push_back(read_number(j[i], path + "[" + std::to_string(i) + "]"));
  return v;
}

// The tree in pre-order, each node an array: ["split", variable, at, face], ["closed", bound, face],
// ["outside", face], ["open", bound]; a split's two subtrees (left, then right) follow it.
json tree_json(const std::vector<TreeNode>& nodes) {
  json out = json::array();
  if (nodes.empty()) return out;
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const TreeNode& n = nodes[static_cast<std::size_t>(stack.back())];
    stack.pop_back();
    json face = json::array();
    for (int f : n.face) face.push_back(f);
    switch (n.kind) {
      case TreeNode::Kind::Split:
        out.push_back(json::array({"split", n.variable, number(n.at), face}));
        stack.push_back(n.right);
        stack.push_back(n.left);
        break;
      case TreeNode::Kind::Closed: out.push_back(json::array({"closed", number(n.bound), face})); break;
      case TreeNode::Kind::Outside: out.push_back(json::array({"outside", face})); break;
      case TreeNode::Kind::Open: out.push_back(json::array({"open", number(n.bound)})); break;
      case TreeNode::Kind::Missing: break;  // read from a damaged file only: nothing to write
    }
  }
  return out;
}

std::vector<int> read_face(const json& j, const std::string& path, std::size_t variables) {
  if (!j.is_array()) bad(path, "expected an array of signed variable numbers");
  std::vector<int> face;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const long v = read_integer(j[i], path + "[" + std::to_string(i) + "]", -static_cast<long>(variables),
                                static_cast<long>(variables));
    if (v == 0) bad(path + "[" + std::to_string(i) + "]", "0 names no variable (+j+1 upper end, -j-1 lower end)");
    face.push_back(static_cast<int>(v));
  }
  return face;
}

std::vector<TreeNode> read_tree(const json& j, const std::string& path, std::size_t variables) {
  if (!j.is_array() || j.empty()) bad(path, "expected a non-empty array of nodes");
  std::vector<TreeNode> nodes;
  // Pre-order: each split's children are read next; `pending` holds the splits still waiting for a child.
  struct Waiting {
    int node;
    bool left_done;
  };
  std::vector<Waiting> pending;
  // Appends `t` as the next child of the innermost waiting split.
  const auto append = [&](const TreeNode& t) {
    const int index = static_cast<int>(nodes.size());
    nodes.push_back(t);
    if (pending.empty()) return;
    Waiting& w = pending.back();
    TreeNode& parent = nodes[static_cast<std::size_t>(w.node)];
    if (!w.left_done) {
      parent.left = index;
      w.left_done = true;
    } else {
      parent.right = index;
      pending.pop_back();
    }
  };
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string at = path + "[" + std::to_string(i) + "]";
    if (i > 0 && pending.empty()) bad(at, "the tree is complete before this node (a node too many)");
    const json& n = j[i];
    if (!n.is_array() || n.empty() || !n[0].is_string()) bad(at, "expected [\"split\" | \"closed\" | ...]");
    const std::string kind = n[0].get<std::string>();
    TreeNode t;
    if (kind == "split" && n.size() == 4) {
      t.kind = TreeNode::Kind::Split;
      t.variable = static_cast<int>(read_integer(n[1], at + "[1]", 0, static_cast<long>(variables) - 1));
      t.at = read_number(n[2], at + "[2]");
      t.face = read_face(n[3], at + "[3]", variables);
    } else if (kind == "closed" && n.size() == 3) {
      t.kind = TreeNode::Kind::Closed;
      t.bound = read_number(n[1], at + "[1]");
      t.face = read_face(n[2], at + "[2]", variables);
    } else if (kind == "outside" && n.size() == 2) {
      t.kind = TreeNode::Kind::Outside;
      t.face = read_face(n[1], at + "[1]", variables);
    } else if (kind == "open" && n.size() == 2) {
      t.kind = TreeNode::Kind::Open;
      t.bound = read_number(n[1], at + "[1]");
    } else {
      bad(at, "unknown node " + n.dump());
    }
    append(t);
    if (t.kind == TreeNode::Kind::Split) pending.push_back({static_cast<int>(nodes.size()) - 1, false});
  }
  // A split whose subtree ends early leaves part of its box without a leaf: a gap in the cover, which the
  // checker reports (a proof that does not hold), not a malformed file.
  TreeNode gap;
  gap.kind = TreeNode::Kind::Missing;
  while (!pending.empty()) append(gap);
  return nodes;
}

}  // namespace

json run_json(const RunLog& r) {
  json j;
  j["role"] = r.role;
  j["problem"] = r.problem;
  j["kind"] = r.definition.kind;
  j["params"] = numbers(r.definition.params);
  j["mode"] = r.below ? "below" : "sup";
  if (r.below) j["threshold"] = number(r.threshold);
  else j["tolerance"] = number(r.tolerance);
  j["floor"] = number(r.floor);
  j["root"] = {{"lo", numbers(r.root.lo)}, {"hi", numbers(r.root.hi)}};
  j["covers"] = {{"lo", numbers(r.covers.lo)}, {"hi", numbers(r.covers.hi)}};
  j["slack"] = number(r.slack);
  j["tree"] = tree_json(r.nodes);
  json res;
  res["outcome"] = r.outcome;
  res["upper"] = number(r.upper);
  res["attained"] = number(r.attained);
  res["best_point"] = numbers(r.best_point);
  res["counterexample"] = numbers(r.counterexample);
  res["violation_lo"] = numbers(r.violation_lo);
  res["violation_hi"] = numbers(r.violation_hi);
  res["boxes"] = r.boxes;
  j["result"] = res;
  return j;
}

RunLog run_from_json(const json& j, const std::string& path) {
  RunLog r;
  r.role = read_string(member(j, "role", path), path + ".role");
  r.problem = read_string(member(j, "problem", path), path + ".problem");
  r.definition.kind = read_string(member(j, "kind", path), path + ".kind");
  r.definition.params = read_numbers(member(j, "params", path), path + ".params");
  const std::string mode = read_string(member(j, "mode", path), path + ".mode");
  if (mode != "below" && mode != "sup") bad(path + ".mode", "must be \"below\" or \"sup\"");
  r.below = mode == "below";
  if (r.below) r.threshold = read_number(member(j, "threshold", path), path + ".threshold");
  else r.tolerance = read_number(member(j, "tolerance", path), path + ".tolerance");
  r.floor = read_number(member(j, "floor", path), path + ".floor");
  const json& root = member(j, "root", path);
  r.root.lo = read_numbers(member(root, "lo", path + ".root"), path + ".root.lo");
  r.root.hi = read_numbers(member(root, "hi", path + ".root"), path + ".root.hi");
  if (r.root.lo.size() != r.root.hi.size() || r.root.lo.empty() || r.root.lo.size() > 32)
    bad(path + ".root", "lo and hi must have the same length, 1 to 32");
  for (std::size_t k = 0; k < r.root.lo.size(); ++k)
    if (!(r.root.lo[k] <= r.root.hi[k]) || !std::isfinite(r.root.lo[k]) || !std::isfinite(r.root.hi[k]))
      bad(path + ".root", "side " + std::to_string(k) + " is not a finite interval lo <= hi");
  const json& covers = member(j, "covers", path);
  r.covers.lo = read_numbers(member(covers, "lo", path + ".covers"), path + ".covers.lo");
  r.covers.hi = read_numbers(member(covers, "hi", path + ".covers"), path + ".covers.hi");
  if (r.covers.lo.size() != r.root.lo.size() || r.covers.hi.size() != r.root.lo.size())
    bad(path + ".covers", "must have the root's number of variables");
  r.slack = read_number(member(j, "slack", path), path + ".slack");
  if (!(r.slack >= 0) || !std::isfinite(r.slack)) bad(path + ".slack", "must be a finite number >= 0");
  r.nodes = read_tree(member(j, "tree", path), path + ".tree", r.root.lo.size());
  const json& res = member(j, "result", path);
  const std::string rp = path + ".result";
  r.outcome = read_string(member(res, "outcome", rp), rp + ".outcome");
  r.upper = read_number(member(res, "upper", rp), rp + ".upper");
  r.attained = read_number(member(res, "attained", rp), rp + ".attained");
  r.best_point = read_numbers(member(res, "best_point", rp), rp + ".best_point");
  r.counterexample = read_numbers(member(res, "counterexample", rp), rp + ".counterexample");
  r.violation_lo = read_numbers(member(res, "violation_lo", rp), rp + ".violation_lo");
  r.violation_hi = read_numbers(member(res, "violation_hi", rp), rp + ".violation_hi");
  r.boxes = static_cast<std::size_t>(read_integer(member(res, "boxes", rp), rp + ".boxes", 0, 1L << 50));
  return r;
}

json to_json(const CertificateFile& f) {
  json j;
  j["format"] = kProofLogFormat;
  j["version"] = f.version;
  j["certificate"] = f.certificate;
  j["afsmc_version"] = f.afsmc_version;
  j["config_hash"] = f.config_hash;
  j["study"] = f.study;
  j["evidence"] = f.evidence;
  j["uses"] = f.uses;
  j["runs"] = json::array();
  for (const RunLog& r : f.runs) j["runs"].push_back(run_json(r));
  return j;
}

CertificateFile certificate_file_from_json(const json& j) {
  CertificateFile f;
  if (read_string(member(j, "format", "file"), "format") != kProofLogFormat)
    bad("format", std::string("not a proof log (expected \"") + kProofLogFormat + "\")");
  f.version = static_cast<int>(read_integer(member(j, "version", "file"), "version", 0, 1 << 20));
  if (f.version != kProofLogVersion)
    bad("version", "version " + std::to_string(f.version) + " is not the one this checker reads (" +
                       std::to_string(kProofLogVersion) + ")");
  f.certificate = read_string(member(j, "certificate", "file"), "certificate");
  f.afsmc_version = read_string(member(j, "afsmc_version", "file"), "afsmc_version");
  f.config_hash = read_string(member(j, "config_hash", "file"), "config_hash");
  f.study = read_string(member(j, "study", "file"), "study");
  f.evidence = member(j, "evidence", "file");
  if (!f.evidence.is_object()) bad("evidence", "expected an object");
  const json& uses = member(j, "uses", "file");
  if (!uses.is_array()) bad("uses", "expected an array of certificate ids");
  for (std::size_t i = 0; i < uses.size(); ++i)
    f.uses.push_back(read_string(uses[i], "uses[" + std::to_string(i) + "]"));
  const json& runs = member(j, "runs", "file");
  if (!runs.is_array()) bad("runs", "expected an array");
  for (std::size_t i = 0; i < runs.size(); ++i)
    f.runs.push_back(run_from_json(runs[i], "runs[" + std::to_string(i) + "]"));
  return f;
}

}  // namespace afsmc::certify

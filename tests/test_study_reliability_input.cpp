// Hostile configuration input, in-process: TOML bounded before the parser sees it, sizes derived from
// the configuration bounded where it is read (naming the key), every floating-point key refusing NaN and
// infinity, messages that echo input safely, all-or-nothing output files. Each check is shown to refuse
// what it must and to accept its good twin.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "common/file_io.hpp"
#include "common/limits.hpp"
#include "common/text.hpp"
#include "study/load.hpp"
#include "study/schema.hpp"
#include "test_helpers.hpp"

using namespace afsmc;
namespace fs = std::filesystem;

namespace {

// The InputError of parsing `toml`, or a test failure when it is accepted.
InputError refusal(const std::string& toml) {
  try {
    study::parse_study(toml, "t.toml");
  } catch (const InputError& e) {
    return e;
  }
  FAIL("accepted:\n" << toml.substr(0, 400));
  return InputError("", "");
}

using test::cat;
using test::has_control_bytes;
using test::repeat;

// Every floating-point key of the schema, as (table header, key, element count): 1, 3 or 5 numbers.
struct DoubleKey {
  std::string table;  // "[controller.fuzzy]", "[[scenarios]]" or "" (top level)
  std::string key;
  int size = 1;
  std::string path() const {
    std::string t = table;
    t.erase(std::remove(t.begin(), t.end(), '['), t.end());
    t.erase(std::remove(t.begin(), t.end(), ']'), t.end());
    if (t == "scenarios") t = "scenarios[0]";
    else if (t.rfind("scenarios.", 0) == 0) t = "scenarios[0]" + t.substr(9);
    else if (t == "requirements.scenario") t = "requirements.scenario[0]";
    return t.empty() ? key : t + "." + key;
  }
};

class DoubleKeys {
 public:
  explicit DoubleKeys(std::vector<DoubleKey>& out, std::string table = "") : out_(out), table_(std::move(table)) {}
  void field(std::string_view key, double&) { out_.push_back({table_, std::string(key), 1}); }
  void field(std::string_view key, Vec3<double>&) { out_.push_back({table_, std::string(key), 3}); }
  void field(std::string_view key, std::array<double, 5>&) { out_.push_back({table_, std::string(key), 5}); }
  template <class X>
  void field(std::string_view, X&) {}
  template <class X>
  void required(std::string_view key, X& x) {
    field(key, x);
  }
  template <class Fn>
  void table(std::string_view key, Fn&& fn) {
    const std::string inner = table_.empty() ? std::string(key) : strip(table_) + "." + std::string(key);
    DoubleKeys sub(out_, "[" + inner + "]");
    fn(sub);
  }
  template <class T, class Fn>
  void array_of_tables(std::string_view key, std::vector<T>&, Fn&& fn) {
    const std::string inner = table_.empty() ? std::string(key) : strip(table_) + "." + std::string(key);
    DoubleKeys sub(out_, "[[" + inner + "]]");
    T item{};
    fn(sub, item);
  }

 private:
  static std::string strip(std::string t) {
    t.erase(std::remove(t.begin(), t.end(), '['), t.end());
    t.erase(std::remove(t.begin(), t.end(), ']'), t.end());
    return t;
  }
  std::vector<DoubleKey>& out_;
  std::string table_;
};

// A document that sets `k` to `value` (its first element for a vector), everything else default.
std::string with_value(const DoubleKey& k, const std::string& value) {
  std::string v = value;
  if (k.size > 1) {
    v = "[" + value;
    for (int i = 1; i < k.size; ++i) v += ", 1.0";
    v += "]";
  }
  const bool in_scenario = k.table.rfind("[[scenarios]]", 0) == 0 || k.table.rfind("[scenarios.", 0) == 0;
  std::string doc = in_scenario ? "[[scenarios]]\nname = \"constant\"\n" : "";
  if (k.table != "[[scenarios]]") doc += k.table + "\n";
  if (k.table == "[[requirements.scenario]]") doc += "name = \"constant\"\n";
  return doc + k.key + " = " + v + "\n";
}

fs::path input_temp_dir() { return test::temp_dir("test_study_reliability_input"); }

}  // namespace

TEST_CASE("TOML nested beyond the limits is bad input naming the position, not a stack overflow",
          "[reliability][study]") {
  // 40 000 parts made the TOML library recurse until the stack ran out (a segfault).
  const InputError header = refusal(cat({"[", repeat("a.", 40000), "a]\n"}));
  CHECK_THAT(header.field(), Catch::StartsWith("t.toml:1:"));
  CHECK_THAT(header.what(), Catch::Contains("more than 16 parts"));
  CHECK_THAT(refusal(cat({repeat("a.", 40000), "a = 1\n"})).what(), Catch::Contains("more than 16 parts"));
  CHECK_THAT(refusal(cat({"x = ", repeat("[", 40000), repeat("]", 40000), "\n"})).what(),
             Catch::Contains("nested deeper"));
  CHECK_THAT(refusal(cat({"x = ", repeat("{a = ", 40000), "1", repeat("}", 40000), "\n"})).what(),
             Catch::Contains("nested deeper"));
  CHECK_THAT(refusal(cat({"x = {", repeat("a.", 40), "a = 1}\n"})).what(), Catch::Contains("more than 16 parts"));
  // Found by the fuzz campaign: an array left open by a deleted "]" must not hide a deep key after it.
  CHECK_THAT(refusal(cat({"[controller.fuzzy]\nrules = [\n  [\"S\"],\n[controller.nominal]\ng = 9.8\n",
                          repeat("a.", 40000), "a = 1\n"}))
                 .what(),
             Catch::Contains("more than 16 parts"));
  CHECK_THAT(refusal(cat({"x = [1,\n", repeat("a . ", 40), "a = 1\n"})).what(), Catch::Contains("more than 16 parts"));
  // Just inside the limits the scanner lets the parser and the schema answer (unknown key, still exit 2).
  CHECK_THAT(refusal(cat({"[", repeat("a.", 15), "a]\n"})).what(), Catch::Contains("unknown key"));
  CHECK_THAT(refusal(cat({"x = ", repeat("[", 16), repeat("]", 16), "\n"})).what(), Catch::Contains("unknown key"));
}

TEST_CASE("the nesting scan ignores dots and brackets in strings, comments and numbers", "[reliability][study]") {
  const std::string dots = repeat("a.", 40);
  const std::string text = "name = \"" + dots + "\"  # [" + dots + "]\n" + "description = '''\n[" + dots + "]\n" +
                           repeat("[", 40) +
                           "\n'''\n"
                           "[plant]\nm1 = 36.367405\n\"m.2\".x = 1\n";
  // The quoted key is unknown, so a refusal names it: the scan itself did not object.
  const InputError e = refusal(text);
  CHECK_THAT(e.what(), Catch::Contains("unknown key"));
  const std::string fine = "name = \"" + dots + "\"  # [" + dots + "]\ndescription = \"\"\"\n[" + dots +
                           "]\n\"\"\"\n"
                           "[controller.fuzzy]\noutput = [4.0, 6.0, 8.0, 10.0, 12.0]\n";
  CHECK_NOTHROW(study::parse_study(fine, "fine.toml"));
}

TEST_CASE("a configuration larger than the limit is bad input", "[reliability][study]") {
  const std::string big = repeat("# a comment line that pads the file to more than one mebibyte .........\n", 16000);
  REQUIRE(big.size() > limits::kMaxInputFileBytes);
  CHECK_THAT(refusal(big).what(), Catch::Contains("larger than"));
  CHECK_NOTHROW(study::parse_study(big.substr(0, 100000), "small.toml"));
}

TEST_CASE("sizes derived from the configuration are bounded at load time, naming the key", "[reliability][study]") {
  // sample_time = 1e-8 reserved 5e8 samples (bad_alloc in simulate); 1e-19 and 1e-320 overflowed a cast
  // to long and ran "ok" with 2 samples.
  for (const char* ts : {"1e-8", "1e-19", "1e-320"}) {
    INFO(ts);
    const InputError e = refusal(std::string("[integrator]\nsample_time = ") + ts + "\n");
    CHECK(e.field() == "integrator.sample_time");
    CHECK_THAT(e.what(), Catch::Contains("samples per run"));
  }
  const InputError d = refusal("[[scenarios]]\nname = \"a\"\nduration = 1e6\n[monte_carlo]\nscenario = \"a\"\n");
  CHECK(d.field() == "scenarios[0].duration");
  CHECK(refusal("[monte_carlo]\nruns = 100000000\n").field() == "monte_carlo.runs");
  CHECK(refusal("[proof]\nsamples = 1000000000\n").field() == "proof.samples");
  // The good twins: the limits are far from real studies.
  CHECK_NOTHROW(study::parse_study("[integrator]\nsample_time = 1e-5\n", "ok.toml"));
  CHECK_NOTHROW(study::parse_study(
      "[[scenarios]]\nname = \"a\"\nduration = 1000\n[monte_carlo]\nscenario = \"a\"\nruns = 100000\n", "ok.toml"));
}

TEST_CASE("every floating-point key refuses nan, inf and -inf, naming itself", "[reliability][study]") {
  std::vector<DoubleKey> keys;
  DoubleKeys visitor(keys);
  study::Study s = study::default_study();
  study::schema::visit(visitor, s);
  REQUIRE(keys.size() > 50);
  for (const DoubleKey& k : keys) {
    // plant.torque_limit and the requirements: +inf is their documented "no limit" / "not required"; nan and
    // -inf must still be refused.
    const bool inf_means_none = k.path().rfind("plant.torque_limit", 0) == 0 || k.path().rfind("requirements.", 0) == 0;
    for (const char* bad : {"nan", "inf", "-inf"}) {
      const std::string doc = with_value(k, bad);
      INFO(doc);
      if (inf_means_none && std::string(bad) == "inf") {
        CHECK_NOTHROW(study::parse_study(doc, "inf.toml"));
        continue;
      }
      const InputError e = refusal(doc);
      CHECK_THAT(e.field(), Catch::StartsWith(k.path()));
    }
  }
}

TEST_CASE("a kd so small that the CTC's kp/kd overflows is refused", "[reliability][study]") {
  const InputError e = refusal("[controller]\nkd = [1e-320, 20.0, 20.0]\n");
  CHECK(e.field() == "controller.kd[0]");
  CHECK_NOTHROW(study::parse_study("[controller]\nkd = [1e-3, 20.0, 20.0]\n", "ok.toml"));
}

TEST_CASE("messages quote and cut echoed input, numbers print in shortest round-trip form", "[reliability][text]") {
  CHECK(quote_input("zigzag") == "\"zigzag\"");
  CHECK(quote_input(std::string("a\0b\x1b[2J\n", 8)) == "\"a\\x00b\\x1b[2J\\n\"");
  const std::string cut = quote_input(std::string(100000, 'x'));
  CHECK(cut.size() < 100);
  CHECK_THAT(cut, Catch::EndsWith("(100000 bytes)"));
  CHECK(format_number(-1e-300) == "-1e-300");
  CHECK(format_number(0.1) == "0.1");
  CHECK(printable_message("q\xcc\x87 \x07") == "q\xcc\x87 \\x07");  // UTF-8 kept, BEL escaped

  // An unknown key with a NUL, escape codes and 100 000 characters: the whole message survives what(),
  // has no control bytes and stays short.
  const std::string key = std::string("\"k\\u0000\\u001b[31m") + std::string(100000, 'y') + "\"";
  const InputError e = refusal(key + " = 1\n");
  const std::string what = e.what();
  CHECK_THAT(what, Catch::Contains("unknown key"));
  CHECK_FALSE(has_control_bytes(what));
  CHECK(what.size() < 2000);
  const InputError v = refusal(std::string("[plant]\nvariant = \"x\\u0007") + std::string(5000, 'z') + "\"\n");
  CHECK_FALSE(has_control_bytes(v.what()));
  CHECK(std::string(v.what()).size() < 600);
  // Tiny numbers: std::to_string printed -1e-300 as "-0.000000".
  CHECK_THAT(refusal("[plant]\nm2 = -1e-300\n").what(), Catch::Contains("-1e-300"));
}

TEST_CASE("output files are written all or none, an unreadable file is an i/o error", "[reliability][io]") {
  const fs::path d = input_temp_dir();
  const fs::path a = d / "a.xml";
  fs::remove(a);
  CHECK_THROWS_AS(write_files_atomically({{a.string(), "A"}, {(d / "missing-dir" / "b.md").string(), "B"}}), IoError);
  CHECK_FALSE(fs::exists(a));  // the first file was not written because the second could not be
  CHECK_THROWS_AS(write_files_atomically({{a.string(), "A"}, {d.string(), "B"}}), IoError);  // a directory
  CHECK_FALSE(fs::exists(a));
  for (const auto& entry : fs::directory_iterator(d))
    CHECK(entry.path().filename().string().find(".tmp-") == std::string::npos);
  write_files_atomically({{a.string(), "A"}, {(d / "b.md").string(), "B"}});
  CHECK(read_text_file(a.string(), "test file", 100) == "A");
  CHECK(read_text_file((d / "b.md").string(), "test file", 100) == "B");

  CHECK_THROWS_AS(read_text_file((d / "nonexistent").string(), "baseline file", 100), IoError);
  CHECK_THROWS_AS(read_text_file(d.string(), "baseline file", 100), IoError);
  CHECK(read_text_file("/dev/zero", "endless file", 1000).size() == 1001);  // bounded, then refused by the caller
  fs::remove_all(d);
}

TEST_CASE("scenario names are bounded and lists of names in messages stay short (found by the fuzz campaign)",
          "[reliability][study]") {
  // A 100 000-character name was a valid name, and every message listing the defined names echoed it whole.
  const std::string huge(100000, 'x');
  const InputError e = refusal(cat({"[[scenarios]]\nname = \"", huge, "\"\n[monte_carlo]\nscenario = \"constant\"\n"}));
  CHECK(e.field() == "scenarios[0].name");
  CHECK(std::string(e.what()).size() < 300);
  std::string many;
  for (int i = 0; i < 30; ++i) many += "[[scenarios]]\nname = \"s" + std::to_string(i) + "\"\n";
  const InputError list = refusal(many + "[monte_carlo]\nscenario = \"nope\"\n");
  CHECK(list.field() == "monte_carlo.scenario");
  CHECK_THAT(list.what(), Catch::Contains("s0, s1") && Catch::Contains("(30 in all)"));
  CHECK_THAT(refusal("[[scenarios]]\nname = \"a\"\n[monte_carlo]\nscenario = \"b\"\n").what(),
             Catch::Contains("(defined: a)"));
  CHECK_NOTHROW(study::parse_study(cat({"[[scenarios]]\nname = \"", std::string(64, 'n'),
                                        "\"\n[monte_carlo]\nscenario = \"", std::string(64, 'n'), "\"\n"}),
                                   "ok.toml"));
}

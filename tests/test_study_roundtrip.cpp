// parse_study(to_toml(s)) == s, for the default and for a study in which every key of the schema has been
// changed; the serialisation is exact and deterministic; the schema covers every field of the structs.
#include <toml++/toml.h>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>

#include "certify/certificate_registry.hpp"
#include "study/load.hpp"
#include "study/schema.hpp"
#include "study/toml_writer.hpp"
#include "test_study_toml_leaves.hpp"

using namespace afsmc;
using study::Study;

namespace {

// Changes every field the schema lists to a different valid value.
struct Perturb {
  int fields = 0;
  // A value that does not move under scaling (inf: "no limit") is replaced by a finite one.
  static void perturb(double& x) { x = std::isfinite(x) ? x * 1.1 + 0.01 : 123.0; }
  void field(std::string_view, double& x) { perturb(x), ++fields; }
  void field(std::string_view, int& x) { x += 1, ++fields; }
  void field(std::string_view, long& x) { x += 1, ++fields; }
  void field(std::string_view, unsigned long& x) { x += 1, ++fields; }
  void field(std::string_view, bool& x) { x = !x, ++fields; }
  void field(std::string_view, std::string& x) { x += "x", ++fields; }  // scenario names stay consistent
  // Lists of certificate ids: one id more (a valid one), or one less when all are there.
  void field(std::string_view key, std::vector<std::string>& x) {
    if (key == "vary") {  // tuning.vary: one parameter name more, or one less when all are there
      for (const auto& name : tuning::parameter_names())
        if (std::find(x.begin(), x.end(), name) == x.end()) {
          x.push_back(name), ++fields;
          return;
        }
      x.pop_back(), ++fields;
      return;
    }
    for (const auto& id : certify::all_certificate_ids())
      if (std::find(x.begin(), x.end(), id) == x.end()) {
        x.push_back(id), ++fields;
        return;
      }
    x.pop_back(), ++fields;
  }
  void field(std::string_view, Vec3<double>& v) {
    for (int i = 0; i < 3; ++i) perturb(v[i]);
    ++fields;
  }
  void field(std::string_view, std::array<double, 5>& a) {
    for (double& x : a) x = x * 1.1 + 0.01;
    ++fields;
  }
  void field(std::string_view, control::RuleTable& r) {
    for (auto& row : r)
      for (int& x : row) x = (x + 1) % 5;
    ++fields;
  }
  template <class E>
  requires std::is_enum_v<E>
  void field(std::string_view, E& e) {
    const auto names = study::enum_names(E{});
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i].first == e) {
        e = names[(i + 1) % names.size()].first;
        break;
      }
    ++fields;
  }
  template <class X>
  void required(std::string_view key, X& x) {
    field(key, x);
  }
  template <class Fn>
  void table(std::string_view, Fn&& fn) {
    fn(*this);
  }
  template <class T, class Fn>
  void array_of_tables(std::string_view, std::vector<T>& v, Fn&& fn) {
    for (auto& x : v) fn(*this, x);
  }
};

// Which bytes of an object the schema's fields occupy.
struct Coverage {
  const char* base;
  std::vector<std::pair<std::size_t, std::size_t>> ranges;
  template <class X>
  void mark(const X& x) {
    const auto off = static_cast<std::size_t>(reinterpret_cast<const char*>(&x) - base);
    ranges.emplace_back(off, off + sizeof(X));
  }
  template <class X>
  void field(std::string_view, X& x) {
    mark(x);
  }
  template <class X>
  void required(std::string_view, X& x) {
    mark(x);
  }
  template <class Fn>
  void table(std::string_view, Fn&& fn) {
    fn(*this);
  }
  template <class T, class Fn>
  void array_of_tables(std::string_view, std::vector<T>& v, Fn&&) {
    mark(v);
  }
  // The bytes no field covers, as [begin, end) runs.
  std::vector<std::pair<std::size_t, std::size_t>> gaps(std::size_t size) {
    std::sort(ranges.begin(), ranges.end());
    std::vector<std::pair<std::size_t, std::size_t>> out;
    std::size_t at = 0;
    for (const auto& [b, e] : ranges) {
      if (b > at) out.emplace_back(at, b);
      at = std::max(at, e);
    }
    if (size > at) out.emplace_back(at, size);
    return out;
  }
};

// The schema with [region] left out, for showing that the coverage guard fails.
struct WithoutRegion {
  Coverage c;
  template <class X>
  void field(std::string_view k, X& x) {
    c.field(k, x);
  }
  template <class X>
  void required(std::string_view k, X& x) {
    c.required(k, x);
  }
  template <class Fn>
  void table(std::string_view k, Fn&& fn) {
    if (k != "region") fn(*this);
  }
  template <class T, class Fn>
  void array_of_tables(std::string_view k, std::vector<T>& v, Fn&& fn) {
    c.array_of_tables(k, v, fn);
  }
};

template <class S>
std::vector<std::pair<std::size_t, std::size_t>> uncovered(S& s) {
  Coverage c{reinterpret_cast<const char*>(&s), {}};
  study::schema::visit(c, s);
  return c.gaps(sizeof(S));
}

}  // namespace

TEST_CASE("the default study round-trips through to_toml", "[study]") {
  const Study d = study::default_study();
  const std::string text = study::to_toml(d);
  const Study back = study::parse_study(text, "default-printed.toml");
  CHECK(back == d);
  CHECK(study::to_toml(back) == text);
}

TEST_CASE("a study with every key changed round-trips, key by key", "[study]") {
  // One [[requirements.scenario]] entry, so that the perturbation reaches its keys (the default has none).
  Study base = study::default_study();
  base.requirements.scenarios.push_back({"constant", base.requirements.all});
  Study p = base;
  Perturb perturb;
  study::schema::visit(perturb, p);
  CHECK(perturb.fields > 100);
  const std::string text = study::to_toml(p);
  const auto before = test::leaf_values(study::to_toml(base));
  const auto after = test::leaf_values(text);
  REQUIRE(before.size() == after.size());
  for (const auto& [key, value] : before) {
    INFO(key);
    REQUIRE(after.count(key) == 1);
    CHECK(after.at(key) != value);  // the perturbation reached this key, so the round trip below tests it
  }
  const Study back = study::parse_study(text, "perturbed.toml");
  CHECK(back == p);
  CHECK(study::to_toml(back) == text);
  // The reader set each key: reading the perturbed text over the default changes every value.
  CHECK_FALSE(back == study::default_study());
}

TEST_CASE("doubles are written exactly and as TOML floats", "[study]") {
  using study::detail::format_double;
  for (const double x :
       {0.1, 1.0 / 3.0, 1e-300, 5e-324, 1.7976931348623157e308, -0.0, 100.0, 1e22, 123456789.0, 1.0471975511965976}) {
    INFO(x);
    const std::string s = format_double(x);
    CHECK(s.find_first_of(".en") != std::string::npos);  // never an integer literal
    const toml::table t = toml::parse("x = " + s);
    const auto* f = t.get("x")->as_floating_point();
    REQUIRE(f != nullptr);
    CHECK(std::memcmp(&f->get(), &x, sizeof x) == 0);  // bit for bit, sign of zero included
  }
  CHECK(format_double(std::numeric_limits<double>::infinity()) == "inf");
  CHECK(format_double(-std::numeric_limits<double>::infinity()) == "-inf");
  CHECK(format_double(std::numeric_limits<double>::quiet_NaN()) == "nan");
  CHECK(format_double(100.0) == "100.0");
}

TEST_CASE("strings with quotes, backslashes, newlines and UTF-8 round-trip", "[study]") {
  Study s = study::default_study();
  s.description = "line 1\nline \"2\"\t\\ back\x01slash λ̇ ≤ β₂";
  CHECK(study::parse_study(study::to_toml(s), "s.toml").description == s.description);
}

TEST_CASE("to_toml is deterministic and equality sees one changed value", "[study]") {
  const Study a = study::default_study();
  Study b = study::default_study();
  CHECK(study::to_toml(a) == study::to_toml(b));
  CHECK(a == b);
  b.controller.fuzzy.rules[4][0] = control::M;
  CHECK_FALSE(a == b);
  b = a;
  b.region.q_hi[2] = std::nextafter(b.region.q_hi[2], 10.0);  // one ulp
  CHECK_FALSE(a == b);
}

// Guards against a field added to a component struct but not to study/schema.hpp: every run of bytes the
// schema does not cover must be padding (< 8 bytes here: no member is aligned to more than 8). A new
// double, long, Vec3, string or vector shows up as a gap; a new int or bool can hide in padding.
TEST_CASE("the schema covers every field of the study structs", "[study]") {
  Study s = study::default_study();
  sim::Scenario sc;
  const auto study_gaps = uncovered(s);
  const auto scenario_gaps = uncovered(sc);
  for (const auto* gaps : {&study_gaps, &scenario_gaps}) {
    for (const auto& [b, e] : *gaps) {
      INFO("bytes [" << b << ", " << e << ") of a study struct are not read or written by study/schema.hpp");
      CHECK(e - b < 8);
    }
  }
  // The guard can fail: a schema that forgot the region shows it.
  WithoutRegion partial{Coverage{reinterpret_cast<const char*>(&s), {}}};
  study::schema::visit(partial, s);
  std::size_t largest = 0;
  for (const auto& [b, e] : partial.c.gaps(sizeof s)) largest = std::max(largest, e - b);
  CHECK(largest >= sizeof(proofs::Region));
}

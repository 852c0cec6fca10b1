// The certificate registry (certify/certificate_registry.hpp): a consistent table (ids once, premises before
// their certificates), the evidence of every certificate under its entry's id and equation in registry order,
// a certificate asked for alone run on its premises, the systems each entry applies to, and the ids the gate
// accepts.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "campaign/study_systems.hpp"
#include "certify/certificate_registry.hpp"
#include "common/errors.hpp"
#include "study/load.hpp"

using namespace afsmc;
using namespace afsmc::certify;

namespace {

std::vector<Evidence> no_run(const Certificate&, CertifyContext&) { return {}; }

study::Study shipped_study(const std::string& name) {
  return study::load_study(std::string(AFSMC_SOURCE_DIR) + "/configs/" + name);
}

std::vector<std::string> applying(const proofs::ProofSystem& sys) {
  std::vector<std::string> ids;
  for (const Certificate& c : certificate_registry())
    if (c.family == CertificateFamily::Stability && (!c.applies || c.applies(sys))) ids.push_back(c.id);
  return ids;
}

std::vector<std::string> ids_of(const std::vector<Evidence>& evidence) {
  std::vector<std::string> ids;
  for (const Evidence& e : evidence) ids.push_back(e.id);
  return ids;
}

}  // namespace

TEST_CASE("the certificate registry is consistent, and a table that is not is caught", "[certify][registry]") {
  CHECK(registry_inconsistencies(certificate_registry()).empty());
  CHECK(certificate_registry().size() == 15);
  // Negative controls: each fault of a table is named.
  const CertificateFamily s = CertificateFamily::Stability;
  const std::vector<Certificate> late{{"B", "eq. (9)", s, {"A"}, no_run}, {"A", "eq. (5)", s, {}, no_run}};
  REQUIRE(registry_inconsistencies(late).size() == 1);
  CHECK(registry_inconsistencies(late)[0] == "B: premise A is not registered before it");
  const std::vector<Certificate> twice{{"A", "eq. (5)", s, {}, no_run}, {"A", "eq. (5)", s, {}, no_run}};
  CHECK(registry_inconsistencies(twice) == std::vector<std::string>{"A: registered twice"});
  const std::vector<Certificate> mixed{{"A", "eq. (5)", s, {}, no_run},
                                       {"R", "eq. (3)", CertificateFamily::Trajectory, {"A"}, no_run}};
  CHECK(registry_inconsistencies(mixed) == std::vector<std::string>{"R: premise A is of another family"});
  const std::vector<Certificate> empty{{"A", "", s, {}, nullptr}};
  CHECK(registry_inconsistencies(empty) == std::vector<std::string>{"entry 0: no id, equation or run"});
}

TEST_CASE("every certificate's evidence carries its entry's id and equation, in registry order",
          "[certify][registry]") {
  study::Study s = study::default_study();
  s.certify.max_boxes = 200;  // ids and equations do not depend on the budget; the verdicts here are not asked
  const proofs::ProofSystem sys = campaign::proof_system(s);
  std::vector<Evidence> all = certify_obligations(sys, s.certify, SearchedConstants{});
  for (Evidence& e : certify_trajectory_sets(sys, s.certify, {}, campaign::trajectory_options(s)).evidence)
    all.push_back(std::move(e));
  std::vector<std::string> expected;
  for (const Certificate& c : certificate_registry())
    if (!c.applies || c.applies(sys)) expected.push_back(c.id);
  CHECK(ids_of(all) == expected);  // the default region has no force: no (9'), (10')
  for (const Evidence& e : all) {
    INFO(e.id);
    const Certificate* c = find_certificate(e.id);
    REQUIRE(c != nullptr);
    CHECK(e.equation == c->equation);
  }
}

TEST_CASE("a certificate asked for alone runs on its premises and is returned alone", "[certify][registry]") {
  const study::Study s = study::default_study();
  const proofs::ProofSystem sys = campaign::proof_system(s);
  const std::vector<Evidence> decrease =
      certify_obligations(sys, s.certify, SearchedConstants{}, {}, {"C.O10.decrease"});
  REQUIRE(ids_of(decrease) == std::vector<std::string>{"C.O10.decrease"});
  // Certified by composition: C.O9.bound and C.O10.adequacy (on the three constants) ran before it.
  CHECK(decrease[0].verdict == Verdict::Pass);
  CHECK(decrease[0].strength == Strength::Certified);
  CHECK(decrease[0].figures.at("composition") == 1.0);
  // A trajectory id is not a stability certificate: bad input, not a silent empty run.
  CHECK_THROWS_AS(certify_obligations(sys, s.certify, SearchedConstants{}, {}, {"R.invariant"}), InputError);
}

TEST_CASE("each entry applies to its systems: the paper's argument, the corrected one, a law's own",
          "[certify][registry]") {
  const std::vector<std::string> paper{"C.O5.lambda_min", "C.O5.mu",        "C.O9.beta1",    "C.O9.beta2",
                                       "C.O9.bound",      "C.O10.adequacy", "C.O10.decrease"};
  CHECK(applying(campaign::proof_system(study::default_study())) == paper);
  const std::vector<std::string> robust{"C.O5.lambda_min", "C.O5.mu",           "C.O9.beta1",
                                        "C.O9.beta2",      "C.O9.bound",        "C.O10.adequacy",
                                        "C.O9.force",      "C.O9.bound.robust", "C.O10.adequacy.robust",
                                        "C.O10.decrease"};
  CHECK(applying(campaign::proof_system(shipped_study("robust.toml"))) == robust);
  CHECK(applying(campaign::proof_system(shipped_study("slotine-li.toml"))) ==
        std::vector<std::string>{"C.O5.lambda_min", "C.OA.decrease"});
}

TEST_CASE("the ids [gate] require_certified accepts are the registry's", "[certify][registry]") {
  CHECK_NOTHROW(validate_certificate_ids(all_certificate_ids(), "gate.require_certified"));
  CHECK(all_certificate_ids().size() == certificate_registry().size());
  try {
    validate_certificate_ids({"C.O5.mu", "R.reachng"}, "gate.require_certified");
    FAIL("an unknown id was accepted");
  } catch (const InputError& e) {
    CHECK(e.field() == "gate.require_certified[1]");
    CHECK_THAT(e.what(), Catch::Contains("R.reaching") && Catch::Contains("unknown certificate id"));
  }
  // Through the CLI's loading path, with the position in the file.
  const std::string toml = "[gate]\nrequire_certified = [\"C.O5.mu\", \"C.O5.mu\"]\n";
  const study::StudyCheck check = [](const study::Study& st) {
    validate_certificate_ids(st.gate.require_certified, "gate.require_certified");
  };
  CHECK_NOTHROW(study::parse_study(toml, "t.toml"));  // study/ alone does not know the registry
  try {
    study::parse_study(toml, "t.toml", check);
    FAIL("a duplicate id was accepted");
  } catch (const InputError& e) {
    CHECK(e.field() == "gate.require_certified[1]");
    CHECK_THAT(e.what(), Catch::Contains("duplicate") && Catch::Contains("t.toml"));
  }
}

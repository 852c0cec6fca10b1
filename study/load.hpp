#pragma once
// Reading, writing and the built-in default of a study (study.hpp). The TOML schema is study/schema.hpp;
// every key is documented in configs/default.toml, which equals default_study().
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "study/study.hpp"

namespace afsmc::study {

// A check beyond the study's own (validate.hpp) that its user adds, run where validate runs so that its
// error points at the value in the file: e.g. the certificate ids of [gate] against certify's registry.
using StudyCheck = std::function<void(const Study&)>;

// The built-in default (in code): Table 1 plant on the consistent "lagrangian" model, the derived law
// with sat switching, and the scenarios "constant" (Figures 3-4) and "uncertain" (Figures 5-6).
Study default_study();

// Parses a TOML document. Strict: an unknown key, a wrong type, a vector of the wrong length, an unknown
// name, an out-of-range value or a dangling scenario reference throws InputError whose field() is the
// full key path and whose message ends with the source position; a TOML syntax error throws InputError
// with field() = "<source_name>:<line>:<column>". Omitted keys keep the value of default_study();
// a [[scenarios]] list replaces the default scenarios, each entry starting from sim::Scenario{}.
Study parse_study(std::string_view toml_text, const std::string& source_name, const StudyCheck& also = {});

// Reads and parses a file; IoError when it cannot be read.
Study load_study(const std::string& path, const StudyCheck& also = {});

// load_study(path), or default_study() when path is empty (the CLI's optional --config).
Study load_study_or_default(const std::string& path, const StudyCheck& also = {});

// The canonical TOML form: every key in schema order, doubles in shortest round-trip form, so that
// parse_study(to_toml(s)) == s for every valid s. Deterministic: same study, same bytes.
std::string to_toml(const Study& s);

// The scenario named `name`; InputError on `field` (e.g. "--scenario") listing the defined names.
const sim::Scenario& find_scenario(const Study& s, const std::string& name, const std::string& field = "--scenario");

// The requirement a scenario's runs are judged against: its [[requirements.scenario]] entry, else
// [requirements] itself.
const Requirement& requirement_of(const Study& s, const std::string& scenario);

}  // namespace afsmc::study

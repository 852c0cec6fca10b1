#include "study/load.hpp"

#include <toml++/toml.h>

#include "common/errors.hpp"
#include "common/file_io.hpp"
#include "common/limits.hpp"
#include "common/text.hpp"
#include "study/schema.hpp"
#include "study/toml_limits.hpp"
#include "study/toml_reader.hpp"
#include "study/toml_writer.hpp"
#include "study/validate.hpp"

namespace afsmc::study {

namespace {

toml::table parse_toml(std::string_view text, const std::string& source_name) {
  try {
    return toml::parse(text, std::string_view(source_name));
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(source_name + ":" + std::to_string(b.line) + ":" + std::to_string(b.column),
                     "TOML syntax error: " + printable_message(e.description(), 300));
  }
}

}  // namespace

Study parse_study(std::string_view toml_text, const std::string& source_name, const StudyCheck& also) {
  detail::check_toml_limits(toml_text, source_name);
  const toml::table root = parse_toml(toml_text, source_name);
  Study s = default_study();
  detail::SourceMap where;
  detail::TomlReader reader(root, "", where);
  schema::visit(reader, s);
  reader.finish();
  try {
    validate(s);
    if (also) also(s);
  } catch (const InputError& e) {
    // Point at the offending value when the file set it (a default has no position).
    const auto it = where.find(e.field());
    if (it == where.end()) throw;
    const std::string reason = std::string(e.what()).substr(e.field().size() + 2);
    throw InputError(e.field(), reason + " (at " + it->second + ")");
  }
  return s;
}

Study load_study(const std::string& path, const StudyCheck& also) {
  return parse_study(read_text_file(path, "configuration file", limits::kMaxInputFileBytes), path, also);
}

Study load_study_or_default(const std::string& path, const StudyCheck& also) {
  if (!path.empty()) return load_study(path, also);
  Study s = default_study();
  if (also) also(s);
  return s;
}

std::string to_toml(const Study& s) {
  detail::TomlNode root;
  detail::TomlWriter writer(root);
  schema::visit(writer, s);
  return "# afsmc study configuration: every key, as in effect (omitted keys show their defaults).\n" +
         detail::render(root);
}

bool operator==(const Study& a, const Study& b) { return to_toml(a) == to_toml(b); }

const sim::Scenario& find_scenario(const Study& s, const std::string& name, const std::string& field) {
  std::vector<std::string> names;
  for (const auto& sc : s.scenarios) {
    if (sc.name == name) return sc;
    names.push_back(sc.name);
  }
  throw InputError(field, "unknown scenario " + quote_input(name) + " (defined in study " + quote_input(s.name) + ": " +
                              name_list(names) + ")");
}

const Requirement& requirement_of(const Study& s, const std::string& scenario) {
  for (const auto& entry : s.requirements.scenarios)
    if (entry.scenario == scenario) return entry.limits;
  return s.requirements.all;
}

}  // namespace afsmc::study

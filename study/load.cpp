#include "study/load.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "common/errors.hpp"
#include "study/schema.hpp"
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
                     "TOML syntax error: " + std::string(e.description()));
  }
}

}  // namespace

Study parse_study(std::string_view toml_text, const std::string& source_name) {
  const toml::table root = parse_toml(toml_text, source_name);
  Study s = default_study();
  detail::SourceMap where;
  detail::TomlReader reader(root, "", where);
  schema::visit(reader, s);
  reader.finish();
  try {
    validate(s);
  } catch (const InputError& e) {
    // Point at the offending value when the file set it (a default has no position).
    const auto it = where.find(e.field());
    if (it == where.end()) throw;
    const std::string reason = std::string(e.what()).substr(e.field().size() + 2);
    throw InputError(e.field(), reason + " (at " + it->second + ")");
  }
  return s;
}

Study load_study(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw IoError("cannot read configuration file '" + path + "': is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read configuration file '" + path + "': " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw IoError("error while reading configuration file '" + path + "'");
  return parse_study(text.str(), path);
}

Study load_study_or_default(const std::string& path) { return path.empty() ? default_study() : load_study(path); }

std::string to_toml(const Study& s) {
  detail::TomlNode root;
  detail::TomlWriter writer(root);
  schema::visit(writer, s);
  return "# afsmc study configuration: every key, as in effect (omitted keys show their defaults).\n" +
         detail::render(root);
}

bool operator==(const Study& a, const Study& b) { return to_toml(a) == to_toml(b); }

const sim::Scenario& find_scenario(const Study& s, const std::string& name, const std::string& field) {
  std::string names;
  for (const auto& sc : s.scenarios) {
    if (sc.name == name) return sc;
    names += (names.empty() ? "" : ", ") + sc.name;
  }
  throw InputError(field, "unknown scenario \"" + name + "\" (defined in study \"" + s.name + "\": " + names + ")");
}

}  // namespace afsmc::study

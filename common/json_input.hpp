#pragma once
// Reading the JSON files afsmc reads back (baselines, campaign parts, results.json, proof logs), bounded as the
// TOML reader is: a size limit at the read, a nesting limit at the parse, and every failure an InputError (exit 2)
// naming the file and the field where it happened, never a JSON library exception (a number outside the double
// range, 1e999, is nlohmann's out_of_range.406, which must not escape as exit 70).
#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>

namespace afsmc {

// Arrays and objects nested deeper than this are refused: the files afsmc writes nest below 10, and what reads or
// dumps them recurses once per level.
inline constexpr int kMaxJsonNesting = 64;

// The JSON value of `text`. InputError(field, reason) on a syntax error, a number outside the double range, nesting
// deeper than kMaxJsonNesting; `field` is `root` followed by the path of the value where parsing stopped
// (".units.x.worst", "[3]").
nlohmann::json parse_json_text(const std::string& text, const std::string& root);

// The JSON value of the file `path` (`what` names its role in messages: "campaign part"): IoError when it cannot be
// read (exit 4), InputError(root, ...) when it is larger than `max_bytes`, then parse_json_text(bytes, root).
nlohmann::json read_json_file(const std::string& path, const std::string& what, std::size_t max_bytes,
                              const std::string& root);

}  // namespace afsmc

#pragma once
// Bounds checked on the raw TOML text before the TOML library sees it (internal to study/).
#include <string>
#include <string_view>

namespace afsmc::study::detail {

// InputError (field "<source>:<line>:<column>", exit code 2) when the text is larger than
// limits::kMaxInputFileBytes, a dotted key or table header has more than limits::kMaxTomlKeyParts parts,
// or arrays and inline tables nest deeper than limits::kMaxTomlNesting. Strings and comments are skipped;
// everything else (syntax) is left to the parser.
void check_toml_limits(std::string_view text, const std::string& source_name);

}  // namespace afsmc::study::detail

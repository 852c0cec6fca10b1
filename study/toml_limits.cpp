#include "study/toml_limits.hpp"

#include "common/errors.hpp"
#include "common/limits.hpp"

namespace afsmc::study::detail {

namespace {

// Context-free on purpose: a malformed file (an array left open by a deleted line) must not put the
// scan out of step with the parser. Outside strings and comments, a dotted key or header is a run of
// dots not interrupted by = , [ ] { } or a line end (a number or date has at most one), and nesting is
// the count of open [ and { (a header [a] or [[a]] opens and closes at once).
class Scanner {
 public:
  Scanner(std::string_view text, const std::string& source) : s_(text), source_(source) {}

  void run() {
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '#') {
        while (i_ < s_.size() && s_[i_] != '\n') advance();
        continue;
      }
      if (c == '"' || c == '\'') {
        string(c);  // a quoted key part: dots around it still count
        continue;
      }
      switch (c) {
        case '.':
          if (++dots_ >= limits::kMaxTomlKeyParts)
            fail("a dotted key or table header with more than " + std::to_string(limits::kMaxTomlKeyParts) +
                 " parts (the schema has 3 levels)");
          break;
        case '[':
        case '{':
          dots_ = 0;
          if (++depth_ > limits::kMaxTomlNesting)
            fail("arrays, inline tables or headers nested deeper than " + std::to_string(limits::kMaxTomlNesting) +
                 " levels");
          break;
        case ']':
        case '}':
          dots_ = 0;
          if (depth_ > 0) --depth_;
          break;
        case '=':
        case ',':
        case '\n': dots_ = 0; break;
        default: break;
      }
      advance();
    }
  }

 private:
  // Skips a basic or literal string, single- or multi-line, from its opening quote.
  void string(char q) {
    const bool multi = i_ + 2 < s_.size() && s_[i_ + 1] == q && s_[i_ + 2] == q;
    const std::size_t n = multi ? 3 : 1;
    for (std::size_t k = 0; k < n; ++k) advance();
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '\\' && q == '"') {
        advance();
        if (i_ < s_.size()) advance();
        continue;
      }
      if (c == '\n' && !multi) return;  // unterminated: the parser reports it
      if (c == q && (!multi || (i_ + 2 < s_.size() && s_[i_ + 1] == q && s_[i_ + 2] == q))) {
        for (std::size_t k = 0; k < n; ++k) advance();
        return;
      }
      advance();
    }
  }

  void advance() {
    if (s_[i_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++i_;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_ + ":" + std::to_string(line_) + ":" + std::to_string(column_), "refused: " + what);
  }

  std::string_view s_;
  const std::string& source_;
  std::size_t i_ = 0;
  long line_ = 1, column_ = 1;
  int dots_ = 0;
  int depth_ = 0;
};

}  // namespace

void check_toml_limits(std::string_view text, const std::string& source_name) {
  if (text.size() > limits::kMaxInputFileBytes)
    throw InputError(source_name, "refused: larger than " + std::to_string(limits::kMaxInputFileBytes) +
                                      " bytes (a study file is a few kilobytes)");
  Scanner(text, source_name).run();
}

}  // namespace afsmc::study::detail

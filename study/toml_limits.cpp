#include "study/toml_limits.hpp"

#include <vector>

#include "common/errors.hpp"
#include "common/limits.hpp"

namespace afsmc::study::detail {

namespace {

class Scanner {
 public:
  Scanner(std::string_view text, const std::string& source) : s_(text), source_(source) {}

  void run() {
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == '\n') {
        newline();
        continue;
      }
      if (c == '#') {
        while (i_ < s_.size() && s_[i_] != '\n') advance();
        continue;
      }
      if (c == '"' || c == '\'') {
        string(c);
        continue;
      }
      if (key_context()) key_char(c);
      else value_char(c);
      advance();
    }
  }

 private:
  enum class Where { LineStart, Key, Header, Value };

  bool key_context() const { return where_ == Where::LineStart || where_ == Where::Key || where_ == Where::Header; }

  void key_char(char c) {
    if (c == ' ' || c == '\t' || c == '\r') return;
    if (where_ == Where::LineStart) {
      parts_ = 1;
      if (c == '[') {
        where_ = Where::Header;
        if (i_ + 1 < s_.size() && s_[i_ + 1] == '[') advance();
        return;
      }
      where_ = Where::Key;
    }
    if (c == '.') {
      if (++parts_ > limits::kMaxTomlKeyParts)
        fail("a dotted key or table header with more than " + std::to_string(limits::kMaxTomlKeyParts) +
             " parts (the schema has 3 levels)");
    } else if (c == '=' && where_ == Where::Key) {
      where_ = Where::Value;
    } else if (c == ']' && where_ == Where::Header) {
      where_ = Where::Value;  // the rest of the header line: only a comment may follow
    }
  }

  void value_char(char c) {
    if (c == '[' || c == '{') {
      stack_.push_back(c);
      if (static_cast<int>(stack_.size()) > limits::kMaxTomlNesting)
        fail("arrays or inline tables nested deeper than " + std::to_string(limits::kMaxTomlNesting) + " levels");
      if (c == '{') {
        where_ = Where::Key;
        parts_ = 1;
      }
    } else if (c == ']' || c == '}') {
      if (!stack_.empty()) stack_.pop_back();
    } else if (c == ',' && !stack_.empty() && stack_.back() == '{') {
      where_ = Where::Key;
      parts_ = 1;
    }
  }

  void newline() {
    advance();
    if (stack_.empty()) where_ = Where::LineStart;
  }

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
  Where where_ = Where::LineStart;
  int parts_ = 1;
  std::vector<char> stack_;
};

}  // namespace

void check_toml_limits(std::string_view text, const std::string& source_name) {
  if (text.size() > limits::kMaxInputFileBytes)
    throw InputError(source_name, "refused: larger than " + std::to_string(limits::kMaxInputFileBytes) +
                                      " bytes (a study file is a few kilobytes)");
  Scanner(text, source_name).run();
}

}  // namespace afsmc::study::detail

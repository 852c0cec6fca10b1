#include "common/json_input.hpp"

#include <filesystem>
#include <optional>
#include <system_error>
#include <vector>

#include "common/errors.hpp"
#include "common/file_io.hpp"
#include "common/text.hpp"

namespace afsmc {
namespace {

using json = nlohmann::json;

// Builds the value through nlohmann's own DOM builder and keeps the path of the value being read, so that an error
// can name its field (nlohmann reports only a byte position).
class PathTrackingSax {
 public:
  explicit PathTrackingSax(json& result) : dom_(result, false) {}

  bool null() { return value(dom_.null()); }
  bool boolean(bool b) { return value(dom_.boolean(b)); }
  bool number_integer(json::number_integer_t v) { return value(dom_.number_integer(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return value(dom_.number_unsigned(v)); }
  bool number_float(json::number_float_t v, const json::string_t& s) { return value(dom_.number_float(v, s)); }
  bool string(json::string_t& s) { return value(dom_.string(s)); }
  bool binary(json::binary_t& b) { return value(dom_.binary(b)); }
  bool start_object(std::size_t n) { return open(false) && dom_.start_object(n); }
  bool key(json::string_t& k) {
    frames_.back().key = k;
    return dom_.key(k);
  }
  bool end_object() { return close(dom_.end_object()); }
  bool start_array(std::size_t n) { return open(true) && dom_.start_array(n); }
  bool end_array() { return close(dom_.end_array()); }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& e) {
    // 406: a number the lexer read but a double cannot hold (1e999, -1e400).
    error_ = e.id == 406 ? "number " + quote_input(token) + " is outside the range of a double"
                         : "not JSON (truncated or damaged?) at byte " + std::to_string(position) + ": " + e.what();
    error_path_ = path();
    return false;
  }

  const std::optional<std::string>& error() const { return error_; }
  const std::string& error_path() const { return error_path_; }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;  // of the element being read (arrays)
    std::string key;        // of the member being read (objects)
  };

  std::string path() const {
    std::string p;
    // .append, not "[" + std::string: GCC 12 warns falsely (-Wrestrict) on the latter.
    for (const Frame& f : frames_) {
      if (f.array) p.append("[").append(std::to_string(f.index)).append("]");
      else p.append(".").append(f.key);
    }
    return p;
  }
  // A complete value: the next one of an array is its next element.
  bool value(bool ok) {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return ok;
  }
  bool open(bool array) {
    if (static_cast<int>(frames_.size()) >= kMaxJsonNesting) {
      error_ = "arrays and objects nested deeper than " + std::to_string(kMaxJsonNesting);
      error_path_ = path();
      return false;
    }
    frames_.push_back({array, 0, ""});
    return true;
  }
  bool close(bool ok) {
    frames_.pop_back();
    return value(ok);
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::vector<Frame> frames_;
  std::optional<std::string> error_;
  std::string error_path_;
};

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& root) {
  json result;
  PathTrackingSax sax(result);
  const bool ok = json::sax_parse(text, &sax);
  if (sax.error()) throw InputError(root + sax.error_path(), *sax.error());
  if (!ok) throw InputError(root, "not JSON");  // not reached: every stop above records its reason
  return result;
}

nlohmann::json read_json_file(const std::string& path, const std::string& what, std::size_t max_bytes,
                              const std::string& root) {
  const std::string too_large = "larger than " + std::to_string(max_bytes) + " bytes: not a " + what;
  // A regular file is refused by its size, before reading it; anything else (a device, a pipe) after
  // max_bytes + 1 bytes, or at its first NUL byte.
  std::error_code ec;
  if (std::filesystem::is_regular_file(path, ec) && std::filesystem::file_size(path, ec) > max_bytes && !ec)
    throw InputError(root, too_large);
  const std::string bytes = read_text_file(path, what, max_bytes, true);  // no JSON text holds a NUL
  if (bytes.size() > max_bytes) throw InputError(root, too_large);
  return parse_json_text(bytes, root);
}

}  // namespace afsmc

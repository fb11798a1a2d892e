#pragma once

// Parses JSON text into a document, or throws a ConfigError that says where the text broke:
// the JSON pointer of the field being read, the line and column, and nlohmann's reason.
// A first SAX pass tracks the path (nlohmann's own messages only give a byte offset) and
// also rejects duplicate keys, which nlohmann would silently resolve to the last one.

#include <algorithm>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rtplan/framework/errors.hpp"

namespace rtplan::detail {

class PathTrackingSax : public nlohmann::json_sax<nlohmann::json> {
 public:
  explicit PathTrackingSax(std::string_view text) : text_(text) {}

  bool null() override { return value(); }
  bool boolean(bool /*val*/) override { return value(); }
  bool number_integer(number_integer_t /*val*/) override { return value(); }
  bool number_unsigned(number_unsigned_t /*val*/) override { return value(); }
  bool number_float(number_float_t /*val*/, const string_t& /*s*/) override { return value(); }
  bool string(string_t& /*val*/) override { return value(); }
  bool binary(binary_t& /*val*/) override { return value(); }
  bool start_object(std::size_t /*elements*/) override {
    value();
    frames_.push_back(Frame{false, {}, 0, {}});
    return true;
  }
  bool key(string_t& val) override {
    Frame& top = frames_.back();
    top.key = val;
    if (!top.keys.insert(val).second) {
      problem_ = fmt::format("duplicate key '{}'", val);
      return false;
    }
    return true;
  }
  bool end_object() override {
    frames_.pop_back();
    return true;
  }
  bool start_array(std::size_t /*elements*/) override {
    value();
    frames_.push_back(Frame{true, {}, 0, {}});
    return true;
  }
  bool end_array() override {
    frames_.pop_back();
    return true;
  }
  bool parse_error(std::size_t position, const std::string& /*last_token*/,
                   const nlohmann::detail::exception& ex) override {
    std::string reason = ex.what();
    // Drop nlohmann's "[json.exception.parse_error.101] " tag; keep its explanation.
    if (const auto close = reason.find("] ");
        reason.rfind("[json.exception", 0) == 0 && close != std::string::npos) {
      reason.erase(0, close + 2);
    }
    // nlohmann's parse errors say where they are; its overflow error (a literal such as 1e999
    // that is infinite as a double) does not.
    problem_ = ex.id == 406 ? fmt::format("non-finite number at {}: {}", locate(position), reason)
                            : fmt::format("malformed JSON: {}", reason);
    return false;
  }

  /// The JSON pointer of the value being read when parsing stopped.
  std::string path() const {
    std::string out;
    for (const Frame& frame : frames_) {
      if (frame.isArray && frame.count > 0) {
        out += fmt::format("/{}", frame.count - 1);
      } else if (!frame.isArray && !frame.key.empty()) {
        out += "/" + frame.key;
      }
    }
    return out.empty() ? "/" : out;
  }
  const std::string& problem() const { return problem_; }

 private:
  struct Frame {
    bool isArray = false;
    std::string key;        // object: the last key read
    std::size_t count = 0;  // array: values started so far
    std::set<std::string> keys;
  };

  bool value() {
    if (!frames_.empty() && frames_.back().isArray) {
      ++frames_.back().count;
    }
    return true;
  }
  std::string locate(std::size_t position) const {
    // nlohmann reports the 1-based offset of the character after the failure.
    const std::size_t end = std::min(position, text_.size());
    std::size_t line = 1;
    std::size_t column = 1;
    for (std::size_t i = 0; i + 1 < end; ++i) {
      if (text_[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    return fmt::format("line {}, column {}", line, column);
  }

  std::string_view text_;
  std::vector<Frame> frames_;
  std::string problem_;
};

inline nlohmann::json parseDocument(std::string_view text, std::string_view source) {
  PathTrackingSax sax(text);
  if (!nlohmann::json::sax_parse(text, &sax)) {
    throw ConfigError(fmt::format("{}: {}: {}", source, sax.path(), sax.problem()));
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& ex) {
    // Unreachable after a successful SAX pass; kept so that no nlohmann error escapes.
    throw ConfigError(fmt::format("{}: /: malformed JSON: {}", source, ex.what()));
  }
}

}  // namespace rtplan::detail

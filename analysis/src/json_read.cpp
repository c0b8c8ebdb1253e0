#include "json_read.hpp"

#include <cstdlib>
#include <utility>

namespace hf::analysis {
namespace {

class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}

  JsonValue document() {
    JsonValue v = value(0);
    space();
    if (at_ < s_.size()) fail("the end of the text");
    return v;
  }

 private:
  const std::string& s_;
  std::size_t at_ = 0;

  [[noreturn]] void fail(const std::string& expected) const {
    throw std::invalid_argument("JSON: at byte " + std::to_string(at_) + ": expected " + expected);
  }
  void space() {
    while (at_ < s_.size() && (s_[at_] == ' ' || s_[at_] == '\n' || s_[at_] == '\r' || s_[at_] == '\t')) ++at_;
  }
  bool take(char c) {
    space();
    if (at_ < s_.size() && s_[at_] == c) return ++at_, true;
    return false;
  }
  void expect(char c) {
    if (!take(c)) fail(std::string("'") + c + "'");
  }

  JsonValue value(int depth) {
    if (depth > 64) fail("less nesting");
    space();
    if (at_ >= s_.size()) fail("a value");
    JsonValue v;
    const char c = s_[at_];
    if (c == '{') {
      v.kind = JsonValue::Kind::Object;
      ++at_;
      if (take('}')) return v;
      do {
        space();
        std::string key = string();
        expect(':');
        v.members.push_back({std::move(key), value(depth + 1)});
      } while (take(','));
      expect('}');
    } else if (c == '[') {
      v.kind = JsonValue::Kind::Array;
      ++at_;
      if (take(']')) return v;
      do v.items.push_back(value(depth + 1));
      while (take(','));
      expect(']');
    } else if (c == '"') {
      v.kind = JsonValue::Kind::String;
      v.text = string();
    } else if (literal("null")) {
      v.text = "null";
    } else if (literal("true")) {
      v.kind = JsonValue::Kind::Bool;
      v.text = "true";
    } else if (literal("false")) {
      v.kind = JsonValue::Kind::Bool;
      v.text = "false";
    } else {
      v.kind = JsonValue::Kind::Number;
      const char* begin = s_.c_str() + at_;
      char* end = nullptr;
      std::strtod(begin, &end);
      if (end == begin || !(c == '-' || (c >= '0' && c <= '9'))) fail("a value");
      v.text.assign(begin, static_cast<std::size_t>(end - begin));
      if (v.text.find_first_of("xXnN") != std::string::npos) fail("a decimal number");  // strtod's hex, nan
      at_ += static_cast<std::size_t>(end - begin);
    }
    return v;
  }

  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(at_, w.size(), w) != 0) return false;
    at_ += w.size();
    return true;
  }

  std::string string() {
    if (at_ >= s_.size() || s_[at_] != '"') fail("a string");
    ++at_;
    std::string out;
    while (at_ < s_.size() && s_[at_] != '"') {
      char c = s_[at_++];
      if (static_cast<unsigned char>(c) < 0x20) fail("no control character inside a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (at_ >= s_.size()) fail("an escape");
      c = s_[at_++];
      switch (c) {
        case '"': case '\\': case '/': out += c; break;
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case 'r': out += '\r'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'u': {
          if (at_ + 4 > s_.size()) fail("four hex digits");
          const std::string hex = s_.substr(at_, 4);
          char* end = nullptr;
          const long code = std::strtol(hex.c_str(), &end, 16);
          if (end != hex.c_str() + 4) fail("four hex digits");
          at_ += 4;
          // The analysis writes \u only for control characters; others as UTF-8 (no surrogate pairs).
          if (code < 0x80) {
            out += static_cast<char>(code);
          } else if (code < 0x800) {
            out += static_cast<char>(0xC0 | (code >> 6));
            out += static_cast<char>(0x80 | (code & 0x3F));
          } else {
            out += static_cast<char>(0xE0 | (code >> 12));
            out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (code & 0x3F));
          }
          break;
        }
        default: fail("an escape (\\\" \\\\ \\/ \\n \\t \\r \\b \\f \\u)");
      }
    }
    if (at_ >= s_.size()) fail("the closing '\"' of a string");
    ++at_;
    return out;
  }
};

}  // namespace

JsonValue parse_json(const std::string& text) { return Parser(text).document(); }

}  // namespace hf::analysis

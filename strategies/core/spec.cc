#include "strategies/core/spec.h"

#include <stdexcept>

namespace pitchlab {
namespace {

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool IsIdentStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool IsIdentChar(char c) { return IsIdentStart(c) || (c >= '0' && c <= '9'); }
// Characters that end a bare token.
bool IsDelimiter(char c) {
  return IsSpace(c) || c == ',' || c == '(' || c == ')' || c == '=' || c == '"' ||
         c == '\'';
}

// Describes the character at a position for messages: 'x', or "the end".
std::string Describe(std::string_view text, std::size_t pos) {
  if (pos >= text.size()) return "the end of the spec";
  // Built by appending: GCC 12 gives a false -Wrestrict for "'" + std::string(1, c).
  std::string out = "'";
  out += text[pos];
  out += '\'';
  return out;
}

class Parser {
 public:
  explicit Parser(std::string_view text) : text_(text) {}

  Spec ParseTop() {
    SkipSpace();
    Spec spec = ParseSpecAt();
    SkipSpace();
    if (pos_ < text_.size()) {
      Fail("unexpected " + Describe(text_, pos_) + " after the spec", pos_);
    }
    return spec;
  }

 private:
  [[noreturn]] void Fail(const std::string& what, std::size_t pos) const {
    throw std::invalid_argument("spec '" + std::string(text_) + "': " + what +
                                " at column " + std::to_string(pos + 1));
  }

  void SkipSpace() {
    while (pos_ < text_.size() && IsSpace(text_[pos_])) ++pos_;
  }
  bool At(char c) const { return pos_ < text_.size() && text_[pos_] == c; }

  // Reads an identifier at the current position, or returns "" without moving.
  std::string ReadIdentifier() {
    if (pos_ >= text_.size() || !IsIdentStart(text_[pos_])) return "";
    const std::size_t start = pos_;
    while (pos_ < text_.size() && IsIdentChar(text_[pos_])) ++pos_;
    return std::string(text_.substr(start, pos_ - start));
  }

  Spec ParseSpecAt() {
    Spec spec;
    spec.column = static_cast<int>(pos_ + 1);
    spec.name = ReadIdentifier();
    if (spec.name.empty()) {
      Fail(
          "expected a strategy name (letters, digits and '_', not starting with a digit)"
          ", found " +
              Describe(text_, pos_),
          pos_);
    }
    // An identifier glued to other token characters (`chaser2x-`) is not a name.
    if (pos_ < text_.size() && !IsDelimiter(text_[pos_])) {
      Fail("unexpected " + Describe(text_, pos_) + " in the name '" + spec.name + "'",
           pos_);
    }
    SkipSpace();
    if (!At('(')) return spec;
    ++pos_;  // '('
    SkipSpace();
    if (At(')')) {
      ++pos_;
      return spec;
    }
    while (true) {
      SkipSpace();
      spec.args.push_back(ParseArg(spec));
      SkipSpace();
      if (At(',')) {
        ++pos_;
        continue;
      }
      if (At(')')) {
        ++pos_;
        return spec;
      }
      Fail("expected ',' or ')' after the value of '" + spec.args.back().key +
               "', found " + Describe(text_, pos_),
           pos_);
    }
  }

  Spec::Arg ParseArg(const Spec& owner) {
    Spec::Arg arg;
    arg.key_column = static_cast<int>(pos_ + 1);
    arg.key = ReadIdentifier();
    if (arg.key.empty()) {
      Fail("expected a parameter name in '" + owner.name + "(...)', found " +
               Describe(text_, pos_),
           pos_);
    }
    for (const Spec::Arg& previous : owner.args) {
      if (previous.key == arg.key) {
        Fail("parameter '" + arg.key + "' given twice (first at column " +
                 std::to_string(previous.key_column) + ")",
             static_cast<std::size_t>(arg.key_column - 1));
      }
    }
    SkipSpace();
    if (!At('=')) {
      Fail("expected '=' after '" + arg.key + "', found " + Describe(text_, pos_), pos_);
    }
    ++pos_;
    SkipSpace();
    arg.value_column = static_cast<int>(pos_ + 1);
    if (At('"') || At('\'')) {
      arg.text = ReadQuoted();
      arg.quoted = true;
      return arg;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !IsDelimiter(text_[pos_])) ++pos_;
    if (pos_ == start) Fail("expected a value after '" + arg.key + "='", pos_);
    arg.text = std::string(text_.substr(start, pos_ - start));
    // `name(` starts a nested spec.
    std::size_t look = pos_;
    while (look < text_.size() && IsSpace(text_[look])) ++look;
    if (look < text_.size() && text_[look] == '(') {
      if (!IsIdentifier(arg.text)) {
        Fail("'" + arg.text + "' is not a strategy name, so it cannot take '('", look);
      }
      pos_ = start;
      arg.nested = ParseSpecAt();
      arg.text.clear();
    }
    return arg;
  }

  std::string ReadQuoted() {
    const char quote = text_[pos_];
    const std::size_t open = pos_++;
    std::string out;
    while (pos_ < text_.size()) {
      const char c = text_[pos_++];
      if (c == quote) return out;
      if (c == '\\') {
        if (pos_ >= text_.size()) break;
        const char e = text_[pos_];
        if (e != '"' && e != '\'' && e != '\\') {
          std::string escape = "unknown escape '\\";
          escape += e;
          Fail(escape + "' (allowed: \\\" \\' \\\\)", pos_ - 1);
        }
        out += e;
        ++pos_;
        continue;
      }
      out += c;
    }
    Fail("unterminated string (opened at column " + std::to_string(open + 1) + ")",
         text_.size());
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

}  // namespace

bool IsIdentifier(std::string_view s) {
  if (s.empty() || !IsIdentStart(s[0])) return false;
  for (char c : s) {
    if (!IsIdentChar(c)) return false;
  }
  return true;
}

std::string FormatSpecScalar(std::string_view value) {
  bool bare = !value.empty();
  for (char c : value) {
    if (IsDelimiter(c) || c == '\\') bare = false;
  }
  if (bare) return std::string(value);
  std::string out = "\"";
  for (char c : value) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

const Spec::Arg* Spec::Find(std::string_view key) const {
  for (const Arg& a : args) {
    if (a.key == key) return &a;
  }
  return nullptr;
}

std::string Spec::Arg::ValueText() const {
  return nested ? nested->ToString() : FormatSpecScalar(text);
}

std::string Spec::ToString() const {
  if (args.empty()) return name;
  std::string out = name + "(";
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (i > 0) out += ",";
    out += args[i].key + "=" + args[i].ValueText();
  }
  return out + ")";
}

bool Spec::Arg::operator==(const Arg& other) const {
  return key == other.key && text == other.text && nested == other.nested;
}

bool Spec::operator==(const Spec& other) const {
  return name == other.name && args == other.args;
}

Spec ParseSpec(std::string_view text) { return Parser(text).ParseTop(); }

}  // namespace pitchlab

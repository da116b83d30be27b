#include "base/toml_section.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "base/number_format.h"
#include "base/suggest.h"

namespace pitchlab {

std::string TomlWhere(const std::string& file, const toml::source_region& region) {
  // A value from the command line (`pitchlab run --set KEY=VALUE`, parsed with the
  // source name "--set KEY"; a shortcut command's flag, "--entrants") is named by its
  // flag: it has no line in the file.
  if (region.path != nullptr && region.path->starts_with("--")) return *region.path;
  // A table that is absent from the file has no position: point at its start.
  return fmt::format("{}:{}:{}", file, std::max<unsigned>(region.begin.line, 1),
                     std::max<unsigned>(region.begin.column, 1));
}

toml::table ParseTomlOrThrow(const std::string& text, const std::string& path) {
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(TomlWhere(path, e.source()) +
                                ": invalid TOML: " + std::string(e.description()));
  }
}

std::vector<std::pair<const toml::key*, const toml::node*>> KeysInFileOrder(
    const toml::table& table) {
  std::vector<std::pair<const toml::key*, const toml::node*>> items;
  for (const auto& [key, node] : table) items.emplace_back(&key, &node);
  std::sort(items.begin(), items.end(), [](const auto& a, const auto& b) {
    const auto &pa = a.first->source().begin, &pb = b.first->source().begin;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });
  return items;
}

std::string TomlString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        out += c;
    }
  }
  return out + "\"";
}

std::string TomlTypeDescription(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

TomlSection::TomlSection(std::string file, const toml::table& table, std::string prefix)
    : file_(std::move(file)), table_(table), prefix_(std::move(prefix)) {}

const toml::node* TomlSection::Node(const std::string& key) const {
  return table_.get(key);
}

std::string TomlSection::Path(const std::string& key) const {
  return prefix_.empty() ? key : prefix_ + "." + key;
}

std::string TomlSection::Where(const std::string& key) const {
  const toml::node* n = Node(key);
  return TomlWhere(file_, n != nullptr ? n->source() : table_.source());
}

std::string TomlSection::At(const std::string& key) const {
  return Where(key) + ": key '" + Path(key) + "': ";
}

void TomlSection::CheckNoUnknownKeys(const std::vector<std::string>& allowed) const {
  // File order, so the first error reported is the first one in the file.
  for (const auto& [key, node] : KeysInFileOrder(table_)) {
    const std::string name(key->str());
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    // A key set from the command line has no place in the file: its value names the flag.
    const toml::source_region& at =
        key->source().path != nullptr ? key->source() : node->source();
    throw std::invalid_argument(
        TomlWhere(file_, at) + ": unknown key '" + Path(name) + "'" +
        (prefix_.empty() ? std::string(" at the top level") : " in [" + prefix_ + "]") +
        "; allowed: " + JoinNames(allowed) + SuggestionSuffix(name, allowed));
  }
}

std::string TomlSection::String(const std::string& key,
                                const std::string& fallback) const {
  const toml::node* n = Node(key);
  if (n == nullptr) return fallback;
  if (const auto* s = n->as_string()) return s->get();
  throw std::invalid_argument(At(key) + "must be a string, got " +
                              TomlTypeDescription(*n));
}

std::string TomlSection::Choice(const std::string& key, const std::string& fallback,
                                const std::vector<std::string>& choices) const {
  const std::string v = String(key, fallback);
  if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
  throw std::invalid_argument(At(key) + "must be one of " + JoinNames(choices) +
                              "; got '" + v + "'" + SuggestionSuffix(v, choices));
}

std::string TomlSection::RequiredString(const std::string& key,
                                        const std::string& what) const {
  if (Node(key) == nullptr) {
    throw std::invalid_argument(Where(key) + ": missing required key '" + Path(key) +
                                "' (" + what + ")");
  }
  const std::string v = String(key, "");
  if (v.empty())
    throw std::invalid_argument(At(key) + "must not be empty (" + what + ")");
  return v;
}

std::int64_t TomlSection::Int(const std::string& key, std::int64_t fallback,
                              std::int64_t lo, std::int64_t hi) const {
  const toml::node* n = Node(key);
  if (n == nullptr) return fallback;
  const auto* i = n->as_integer();
  if (i == nullptr) {
    throw std::invalid_argument(
        At(key) + fmt::format("must be an integer in [{}, {}], got ", lo, hi) +
        TomlTypeDescription(*n));
  }
  const std::int64_t v = i->get();
  if (v < lo || v > hi) {
    throw std::invalid_argument(
        At(key) + fmt::format("must be an integer in [{}, {}], got {}", lo, hi, v));
  }
  return v;
}

double TomlSection::Double(const std::string& key, double fallback, double lo,
                           double hi) const {
  const toml::node* n = Node(key);
  if (n == nullptr) return fallback;
  double v = 0;
  if (const auto* d = n->as_floating_point()) {
    v = d->get();
  } else if (const auto* i = n->as_integer()) {
    v = static_cast<double>(i->get());
  } else {
    throw std::invalid_argument(At(key) + "must be a number in [" + FormatDouble(lo) +
                                ", " + FormatDouble(hi) + "], got " +
                                TomlTypeDescription(*n));
  }
  if (!std::isfinite(v) || v < lo || v > hi) {
    throw std::invalid_argument(At(key) + "must be a number in [" + FormatDouble(lo) +
                                ", " + FormatDouble(hi) + "], got " + FormatDouble(v));
  }
  return v;
}

bool TomlSection::Bool(const std::string& key, bool fallback) const {
  const toml::node* n = Node(key);
  if (n == nullptr) return fallback;
  if (const auto* b = n->as_boolean()) return b->get();
  throw std::invalid_argument(At(key) + "must be true or false, got " +
                              TomlTypeDescription(*n));
}

std::vector<std::string> TomlSection::Strings(const std::string& key,
                                              std::size_t min_size) const {
  const toml::node* n = Node(key);
  std::vector<std::string> out;
  if (n == nullptr) {
    if (min_size == 0) return out;
    throw std::invalid_argument(
        Where(key) + ": missing required key '" + Path(key) +
        fmt::format("' (an array of at least {} strategy spec strings)", min_size));
  }
  const auto* a = n->as_array();
  if (a == nullptr) {
    throw std::invalid_argument(At(key) + "must be an array of strings, got " +
                                TomlTypeDescription(*n));
  }
  for (std::size_t k = 0; k < a->size(); ++k) {
    const toml::node& e = *a->get(k);
    const auto* s = e.as_string();
    if (s == nullptr) {
      throw std::invalid_argument(TomlWhere(file_, e.source()) + ": key '" + Path(key) +
                                  fmt::format("[{}]': must be a string, got ", k) +
                                  TomlTypeDescription(e));
    }
    out.push_back(s->get());
  }
  if (out.size() < min_size) {
    throw std::invalid_argument(
        At(key) + fmt::format("needs at least {} entries, got {}", min_size, out.size()));
  }
  return out;
}

std::vector<double> TomlSection::Doubles(const std::string& key) const {
  const toml::node* n = Node(key);
  std::vector<double> out;
  if (n == nullptr) return out;
  const auto* a = n->as_array();
  if (a == nullptr) {
    throw std::invalid_argument(At(key) + "must be an array of numbers, got " +
                                TomlTypeDescription(*n));
  }
  for (std::size_t k = 0; k < a->size(); ++k) {
    const toml::node& e = *a->get(k);
    if (const auto* d = e.as_floating_point()) {
      out.push_back(d->get());
    } else if (const auto* i = e.as_integer()) {
      out.push_back(static_cast<double>(i->get()));
    } else {
      throw std::invalid_argument(TomlWhere(file_, e.source()) + ": key '" + Path(key) +
                                  fmt::format("[{}]': must be a number, got ", k) +
                                  TomlTypeDescription(e));
    }
    if (!std::isfinite(out.back())) {
      throw std::invalid_argument(TomlWhere(file_, e.source()) + ": key '" + Path(key) +
                                  fmt::format("[{}]': must be finite", k));
    }
  }
  return out;
}

const toml::table* TomlSection::Table(const std::string& key) const {
  const toml::node* n = Node(key);
  if (n == nullptr) return nullptr;
  if (const auto* t = n->as_table()) return t;
  throw std::invalid_argument(At(key) + "must be a table ([" + Path(key) + "]), got " +
                              TomlTypeDescription(*n));
}

std::vector<const toml::table*> TomlSection::Tables(const std::string& key) const {
  const toml::node* n = Node(key);
  std::vector<const toml::table*> out;
  if (n == nullptr) return out;
  const auto* a = n->as_array();
  if (a == nullptr) {
    throw std::invalid_argument(At(key) + "must be an array of tables ([[" + Path(key) +
                                "]]), got " + TomlTypeDescription(*n));
  }
  for (std::size_t k = 0; k < a->size(); ++k) {
    const auto* t = a->get(k)->as_table();
    if (t == nullptr) {
      throw std::invalid_argument(TomlWhere(file_, a->get(k)->source()) + ": key '" +
                                  Path(key) +
                                  fmt::format("[{}]': must be a table, got ", k) +
                                  TomlTypeDescription(*a->get(k)));
    }
    out.push_back(t);
  }
  return out;
}

}  // namespace pitchlab

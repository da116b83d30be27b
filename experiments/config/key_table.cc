#include "experiments/config/key_table.h"

#include <fmt/format.h>

#include <filesystem>
#include <limits>
#include <stdexcept>

#include "base/number_format.h"
#include "base/paths.h"
#include "base/suggest.h"
#include "strategies/core/registry.h"
#include "strategies/core/spec.h"

namespace pitchlab {

const char* KeyTypeName(KeyType type) {
  switch (type) {
    case KeyType::kInteger:
      return "integer";
    case KeyType::kNumber:
      return "number";
    case KeyType::kBool:
      return "boolean";
    case KeyType::kString:
      return "string";
    case KeyType::kChoice:
      return "choice";
    case KeyType::kSpec:
      return "spec";
    case KeyType::kSpecList:
      return "spec list";
    case KeyType::kStringList:
      return "string list";
    case KeyType::kNumberList:
      return "number list";
    case KeyType::kTable:
      return "table";
    case KeyType::kTableList:
      return "table list";
  }
  return "?";
}

std::string FormatDefaultNumber(double v) { return FormatDouble(v); }

std::string KeyInfo::Allowed() const {
  // Integers as integers (FormatDouble writes 1e+07).
  const auto number = [&](double v) {
    return type == KeyType::kInteger ? fmt::format("{:.0f}", v) : FormatDouble(v);
  };
  const std::string range = has_range ? std::string(" in ") + (lo_open ? "(" : "[") +
                                            number(lo) + ", " + number(hi) + "]"
                                      : "";
  switch (type) {
    case KeyType::kInteger:
      return "an integer" + range;
    case KeyType::kNumber:
      return "a number" + range;
    case KeyType::kBool:
      return "true or false";
    case KeyType::kString:
      return "a string";
    case KeyType::kChoice:
      return "one of " + JoinNames(choices);
    case KeyType::kSpec:
      return "a strategy spec";
    case KeyType::kSpecList:
      return min_items > 0
                 ? "an array of at least " + std::to_string(min_items) + " strategy specs"
                 : "an array of strategy specs";
    case KeyType::kStringList:
      return "an array of strings";
    case KeyType::kNumberList:
      return "an array of numbers" + range;
    case KeyType::kTable:
      return "a table";
    case KeyType::kTableList:
      return "an array of tables";
  }
  return "";
}

std::string KeyInfo::FlagName() const {
  if (!flag.empty()) return flag;
  std::string f = "--" + name;
  for (char& c : f) {
    if (c == '_') c = '-';
  }
  return f;
}

namespace {

// `text` split at `sep`, each item trimmed of spaces and tabs; empty items kept, so the
// reader can say which one is empty.
std::vector<std::string> SplitTrimmed(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t end = text.find(sep, start);
    std::string item = text.substr(start, end == std::string::npos ? end : end - start);
    const auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    out.push_back(b == std::string::npos ? "" : item.substr(b, e - b + 1));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return out;
}

}  // namespace

std::string EmptyItem(const std::string& text, std::size_t index, const char* what,
                      char sep) {
  return fmt::format("'{}' has an empty item, item {} ({} are separated by '{}')", text,
                     index + 1, what, sep);
}

std::vector<FlagAssignment> DefaultFlagForm(const KeyInfo& key, const std::string& text) {
  switch (key.type) {
    case KeyType::kInteger:
    case KeyType::kNumber:
    case KeyType::kBool:
      // As written: the reader says what a bad one is ("must be an integer ...").
      return {{key.name, text.empty() ? TomlString(text) : text}};
    case KeyType::kSpecList:
    case KeyType::kStringList: {
      std::string list = "[";
      const std::vector<std::string> items = SplitTrimmed(text, ';');
      for (std::size_t i = 0; i < items.size(); ++i) {
        if (items[i].empty())
          throw std::invalid_argument(EmptyItem(text, i, "specs", ';'));
        list += (list.size() > 1 ? ", " : "") + TomlString(items[i]);
      }
      return {{key.name, list + "]"}};
    }
    case KeyType::kNumberList: {
      std::string list = "[";
      const std::vector<std::string> items = SplitTrimmed(text, ',');
      for (std::size_t i = 0; i < items.size(); ++i) {
        if (items[i].empty()) {
          throw std::invalid_argument(EmptyItem(text, i, "numbers", ','));
        }
        list += (list.size() > 1 ? ", " : "") + items[i];
      }
      return {{key.name, list + "]"}};
    }
    default:
      return {{key.name, TomlString(text)}};
  }
}

namespace {

void ParamsFiles(const Spec& spec, std::vector<std::string>* out) {
  for (const Spec::Arg& a : spec.args) {
    if (a.nested) {
      ParamsFiles(*a.nested, out);
    } else if (a.key == kParamsFileKey) {
      out->push_back(a.text);
    }
  }
}

// For a spec whose params= file cannot be read (the message names the path as tried):
// that a relative path is read from the config's folder, and, when the file is found
// from a folder above it or from the current directory (where a path was read from
// before), the path to write instead.
std::string ParamsFileHint(const std::string& base_dir, const std::string& spec) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  try {
    ParamsFiles(ParseSpec(spec), &files);
  } catch (const std::invalid_argument&) {
    return "";
  }
  std::error_code ec;
  for (const std::string& f : files) {
    const fs::path p(f);
    if (p.is_absolute() || base_dir.empty() || fs::exists(PathInBase(base_dir, f), ec)) {
      continue;
    }
    std::string hint =
        "; a relative path in a config is read from the config's folder '" + base_dir +
        "'";
    std::vector<fs::path> places;
    for (fs::path dir = fs::path(base_dir).parent_path();
         places.size() < 4 && !dir.empty(); dir = dir.parent_path()) {
      places.push_back(dir);
      if (dir == dir.parent_path()) break;
    }
    places.push_back(fs::current_path(ec));
    for (const fs::path& dir : places) {
      if (!dir.empty() && fs::exists(dir / p, ec)) {
        const fs::path rel = (dir / p).lexically_normal().lexically_relative(base_dir);
        hint += "; the file is '" + (dir / p).lexically_normal().string() + "': write " +
                std::string(kParamsFileKey) + "=" + FormatSpecScalar(rel.string());
        break;
      }
    }
    return hint;
  }
  return "";
}

}  // namespace

double PositiveAt(const TomlSection& s, const std::string& key, double fallback,
                  double hi) {
  const std::string allowed = "(0, " + FormatDouble(hi) + "]";
  if (!s.Has(key)) return fallback;
  double v = 0.0;
  try {
    v = s.Double(key, fallback, -std::numeric_limits<double>::max(),
                 std::numeric_limits<double>::max());
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument(s.At(key) + "must be a number in " + allowed);
  }
  if (!(v > 0.0) || v > hi) {
    throw std::invalid_argument(s.At(key) + "must be in " + allowed + ", got " +
                                FormatDouble(v));
  }
  return v;
}

std::string CheckedSpecAt(const TomlSection& s, const std::string& key,
                          const std::string& spec, const std::string& base_dir) {
  try {
    ResolveSpec(spec, base_dir);
  } catch (const std::exception& e) {
    throw std::invalid_argument(s.At(key) + e.what() + ParamsFileHint(base_dir, spec));
  }
  return spec;
}

std::vector<std::string> CheckedSpecsAt(const TomlSection& s, const std::string& key,
                                        std::size_t min_items,
                                        const std::string& base_dir) {
  std::vector<std::string> specs = s.Strings(key, min_items);
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].find_first_not_of(" \t") == std::string::npos) {
      throw std::invalid_argument(s.At(key) +
                                  fmt::format("entry {} is an empty spec; every "
                                              "entry names a strategy",
                                              i + 1));
    }
    CheckedSpecAt(s, key, specs[i], base_dir);
  }
  return specs;
}

}  // namespace pitchlab

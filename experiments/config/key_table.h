// A config section declared as a table of keys, as strategies declare their parameters
// (strategies/core/params.h): each key's name, type, default, allowed values and
// meaning, bound to a field of the section's struct. The one table drives
//   - reading the TOML section: types, ranges, required keys, unknown keys with "did
//     you mean" (errors "FILE:LINE:COLUMN: key 'SECTION.KEY': ...", base/toml_section.h);
//   - the section's part of the resolved config, in table order (its hash is the run's
//     identity: a key that changes no game may be left out while it has its default);
//   - `--set SECTION.KEY=VALUE` (a text key takes the value as text);
//   - the help and docs (`pitchlab run --keys`, docs/config.md);
//   - the flags of the kind's shortcut command (`pitchlab tournament --entrants ...`):
//     each flag's text becomes TOML values of its key(s), read exactly as the file's.
//
//   KeyTable<SprtSection> t;
//   t.Spec("candidate", &SprtSection::candidate, "the candidate's strategy spec");
//   t.Number("elo0", &SprtSection::elo0, 0.0, -1000, 1000, "logistic Elo under H0");
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "base/toml_section.h"

namespace pitchlab {

enum class KeyType {
  kInteger,
  kNumber,
  kBool,
  kString,
  kChoice,    // a string of a fixed list
  kSpec,      // a strategy spec, checked against the registry when read
  kSpecList,  // an array of strategy specs
  kStringList,
  kNumberList,
  kTable,      // a table of values (e.g. name = value)
  kTableList,  // an array of tables ([[SECTION.KEY]])
};
// "integer", "number", "boolean", "string", "choice", "spec", "spec list", ...
const char* KeyTypeName(KeyType type);

// What reading a section may need besides its own keys.
struct KeyContext {
  std::string
      base_dir;  // relative paths in specs are read from here (the config's folder)
};

// One TOML assignment made from a command-line flag: `key` (relative to the section, or
// dotted from the root when it starts with '/') and its value as TOML text.
struct FlagAssignment {
  std::string key;
  std::string toml;
};
// How a flag's text becomes assignments. Throws std::invalid_argument saying what is
// wrong with the text (the caller names the flag).
using FlagForm = std::function<std::vector<FlagAssignment>(const std::string& text)>;

// The type-independent description of a key: what docs, help and flags show.
struct KeyInfo {
  std::string name;
  KeyType type = KeyType::kString;
  std::string help;
  std::string unit;          // "" = none
  std::string default_text;  // as shown ("" = no default: see `required`)
  bool required = false;
  bool has_range = false;
  double lo = 0.0, hi = 0.0;         // numbers, integers: inclusive (but lo_open)
  bool lo_open = false;              // the range is (lo, hi]
  std::vector<std::string> choices;  // kChoice
  std::size_t min_items = 0;         // lists
  // The shortcut command's flag: "--name" with '_' as '-' by default; none when
  // `flag_hidden` (a key only a config file sets).
  std::string flag;
  bool flag_hidden = false;
  bool flag_required = false;  // the shortcut command requires it (a file need not)
  std::string flag_help;       // "" = help
  std::string flag_type;       // the value's name in --help ("" = from the type)
  bool flag_repeatable = false;
  FlagForm form;  // null = the type's default form (DefaultFlagForm)

  // "an integer in [0, 10000000]", "one of grid, lhs, slices", ... for docs and help.
  std::string Allowed() const;
  std::string FlagName() const;  // "--" + name with '_' as '-', or `flag`
};

// The flag text of a key of `type` as TOML: numbers and booleans as they are (the
// reader checks them), text quoted, a spec list split at top-level ';' (a spec's own
// text never holds one), a number list split at ','.
std::vector<FlagAssignment> DefaultFlagForm(const KeyInfo& key, const std::string& text);
// "'chaser;;wall' has an empty item, item 2 (specs are separated by ';')": the message
// of every flag list that holds an empty item (`index` from 0).
std::string EmptyItem(const std::string& text, std::size_t index, const char* what,
                      char sep);

// The table of one section type S.
template <class S>
class KeyTable {
 public:
  struct Entry {
    KeyInfo info;
    // Reads the key into the section (absent: its default); null = read by another
    // key's reader (keys read together, e.g. opponents with weights and pool).
    std::function<void(const TomlSection&, const KeyContext&, S&)> read;
    // Its value in the resolved config; null = not in it.
    std::function<nlohmann::ordered_json(const S&)> json;
    // Left out of the resolved config when true (a key that changes no game while unset).
    std::function<bool(const S&)> omit;
  };

  const std::vector<Entry>& entries() const { return entries_; }
  std::vector<std::string> Names() const {
    std::vector<std::string> n;
    for (const Entry& e : entries_) n.push_back(e.info.name);
    return n;
  }

  // Every key of `s` read in table order, after a check that no other key is there.
  void Read(const TomlSection& s, const KeyContext& ctx, S& out) const {
    s.CheckNoUnknownKeys(Names());
    for (const Entry& e : entries_) {
      if (e.read) e.read(s, ctx, out);
    }
  }
  // The resolved config's object of the section, in table order.
  nlohmann::ordered_json Json(const S& s) const {
    nlohmann::ordered_json j = nlohmann::ordered_json::object();
    for (const Entry& e : entries_) {
      if (!e.json || (e.omit && e.omit(s))) continue;
      j[e.info.name] = e.json(s);
    }
    return j;
  }

  // ---- declaring keys (each returns the table, so modifiers apply to the last key)
  template <class T>
  KeyTable& Integer(std::string name, T S::*member, T fallback, std::int64_t lo,
                    std::int64_t hi, std::string help) {
    KeyInfo i = Info(std::move(name), KeyType::kInteger, std::move(help));
    i.default_text = std::to_string(fallback);
    i.has_range = true;
    i.lo = static_cast<double>(lo);
    i.hi = static_cast<double>(hi);
    const std::string key = i.name;
    return Add(
        std::move(i),
        [=](const TomlSection& s, const KeyContext&, S& out) {
          out.*member = static_cast<T>(s.Int(key, fallback, lo, hi));
        },
        [=](const S& s) { return nlohmann::ordered_json(s.*member); });
  }
  KeyTable& Number(std::string name, double S::*member, double fallback, double lo,
                   double hi, std::string help);
  // A number in (0, hi]: above zero, as a weight must be.
  KeyTable& Positive(std::string name, double S::*member, double fallback, double hi,
                     std::string help);
  KeyTable& Bool(std::string name, bool S::*member, bool fallback, std::string help);
  KeyTable& String(std::string name, std::string S::*member, std::string fallback,
                   std::string help);
  KeyTable& Choice(std::string name, std::string S::*member, std::string fallback,
                   std::vector<std::string> choices, std::string help);
  // A required strategy spec, checked against the registry when read.
  KeyTable& Spec(std::string name, std::string S::*member, std::string help);
  // An array of at least `min_items` strategy specs, each checked.
  KeyTable& SpecList(std::string name, std::vector<std::string> S::*member,
                     std::size_t min_items, std::string help);
  // A key with its own reader and resolved value (null json: not in the resolved config).
  KeyTable& Custom(std::string name, KeyType type, std::string help,
                   std::function<void(const TomlSection&, const KeyContext&, S&)> read,
                   std::function<nlohmann::ordered_json(const S&)> json) {
    return Add(Info(std::move(name), type, std::move(help)), std::move(read),
               std::move(json));
  }

  // ---- modifiers of the last key declared
  KeyTable& Required() {
    return Last([](KeyInfo& i) {
      i.required = true;
      i.default_text.clear();
    });
  }
  KeyTable& DefaultText(std::string text) {
    return Last([&](KeyInfo& i) { i.default_text = std::move(text); });
  }
  KeyTable& Unit(std::string unit) {
    return Last([&](KeyInfo& i) { i.unit = std::move(unit); });
  }
  KeyTable& Range(double lo, double hi) {
    return Last([=](KeyInfo& i) {
      i.has_range = true;
      i.lo = lo;
      i.hi = hi;
    });
  }
  KeyTable& Omit(std::function<bool(const S&)> when) {
    entries_.back().omit = std::move(when);
    return *this;
  }
  KeyTable& JsonAs(std::function<nlohmann::ordered_json(const S&)> json) {
    entries_.back().json = std::move(json);
    return *this;
  }
  KeyTable& ReadBy(std::string other) {  // read by `other`'s reader
    entries_.back().read = nullptr;
    return Last([&](KeyInfo& i) { i.help += " (read with " + other + ")"; });
  }
  KeyTable& Flag(std::string flag, std::string help = "") {
    return Last([&](KeyInfo& i) {
      i.flag = std::move(flag);
      i.flag_help = std::move(help);
    });
  }
  KeyTable& FlagRequired() {
    return Last([](KeyInfo& i) { i.flag_required = true; });
  }
  KeyTable& FlagHidden() {
    return Last([](KeyInfo& i) { i.flag_hidden = true; });
  }
  KeyTable& FlagForm(std::string type_name, FlagForm form, bool repeatable = false) {
    return Last([&](KeyInfo& i) {
      i.flag_type = std::move(type_name);
      i.form = std::move(form);
      i.flag_repeatable = repeatable;
    });
  }

 private:
  static KeyInfo Info(std::string name, KeyType type, std::string help) {
    KeyInfo i;
    i.name = std::move(name);
    i.type = type;
    i.help = std::move(help);
    return i;
  }
  KeyTable& Add(KeyInfo info,
                std::function<void(const TomlSection&, const KeyContext&, S&)> read,
                std::function<nlohmann::ordered_json(const S&)> json) {
    entries_.push_back({std::move(info), std::move(read), std::move(json), nullptr});
    return *this;
  }
  template <class F>
  KeyTable& Last(F&& f) {
    f(entries_.back().info);
    return *this;
  }

  std::vector<Entry> entries_;
};

// Reading helpers the templates use (key_table.cc).
std::string CheckedSpecAt(const TomlSection& s, const std::string& key,
                          const std::string& spec, const std::string& base_dir);
std::vector<std::string> CheckedSpecsAt(const TomlSection& s, const std::string& key,
                                        std::size_t min_items,
                                        const std::string& base_dir);
std::string FormatDefaultNumber(double v);

template <class S>
KeyTable<S>& KeyTable<S>::Number(std::string name, double S::*member, double fallback,
                                 double lo, double hi, std::string help) {
  KeyInfo i = Info(std::move(name), KeyType::kNumber, std::move(help));
  i.default_text = FormatDefaultNumber(fallback);
  i.has_range = true;
  i.lo = lo;
  i.hi = hi;
  const std::string key = i.name;
  return Add(
      std::move(i),
      [=](const TomlSection& s, const KeyContext&, S& out) {
        out.*member = s.Double(key, fallback, lo, hi);
      },
      [=](const S& s) { return nlohmann::ordered_json(s.*member); });
}

// Reads a number in (0, hi] (key_table.cc).
double PositiveAt(const TomlSection& s, const std::string& key, double fallback,
                  double hi);

template <class S>
KeyTable<S>& KeyTable<S>::Positive(std::string name, double S::*member, double fallback,
                                   double hi, std::string help) {
  KeyInfo i = Info(std::move(name), KeyType::kNumber, std::move(help));
  i.default_text = FormatDefaultNumber(fallback);
  i.has_range = true;
  i.lo_open = true;
  i.hi = hi;
  const std::string key = i.name;
  return Add(
      std::move(i),
      [=](const TomlSection& s, const KeyContext&, S& out) {
        out.*member = PositiveAt(s, key, fallback, hi);
      },
      [=](const S& s) { return nlohmann::ordered_json(s.*member); });
}

template <class S>
KeyTable<S>& KeyTable<S>::Bool(std::string name, bool S::*member, bool fallback,
                               std::string help) {
  KeyInfo i = Info(std::move(name), KeyType::kBool, std::move(help));
  i.default_text = fallback ? "true" : "false";
  const std::string key = i.name;
  return Add(
      std::move(i),
      [=](const TomlSection& s, const KeyContext&, S& out) {
        out.*member = s.Bool(key, fallback);
      },
      [=](const S& s) { return nlohmann::ordered_json(s.*member); });
}

template <class S>
KeyTable<S>& KeyTable<S>::String(std::string name, std::string S::*member,
                                 std::string fallback, std::string help) {
  KeyInfo i = Info(std::move(name), KeyType::kString, std::move(help));
  i.default_text = fallback.empty() ? "\"\"" : "\"" + fallback + "\"";
  const std::string key = i.name;
  return Add(
      std::move(i),
      [=](const TomlSection& s, const KeyContext&, S& out) {
        out.*member = s.String(key, fallback);
      },
      [=](const S& s) { return nlohmann::ordered_json(s.*member); });
}

template <class S>
KeyTable<S>& KeyTable<S>::Choice(std::string name, std::string S::*member,
                                 std::string fallback, std::vector<std::string> choices,
                                 std::string help) {
  KeyInfo i = Info(std::move(name), KeyType::kChoice, std::move(help));
  i.default_text = "\"" + fallback + "\"";
  i.choices = choices;
  const std::string key = i.name;
  return Add(
      std::move(i),
      [=](const TomlSection& s, const KeyContext&, S& out) {
        out.*member = s.Choice(key, fallback, choices);
      },
      [=](const S& s) { return nlohmann::ordered_json(s.*member); });
}

template <class S>
KeyTable<S>& KeyTable<S>::Spec(std::string name, std::string S::*member,
                               std::string help) {
  KeyInfo i = Info(std::move(name), KeyType::kSpec, help);
  i.required = true;
  const std::string key = i.name;
  return Add(
      std::move(i),
      [=](const TomlSection& s, const KeyContext& ctx, S& out) {
        out.*member = CheckedSpecAt(s, key, s.RequiredString(key, help), ctx.base_dir);
      },
      [=](const S& s) { return nlohmann::ordered_json(s.*member); });
}

template <class S>
KeyTable<S>& KeyTable<S>::SpecList(std::string name, std::vector<std::string> S::*member,
                                   std::size_t min_items, std::string help) {
  KeyInfo i = Info(std::move(name), KeyType::kSpecList, std::move(help));
  i.required = min_items > 0;
  i.min_items = min_items;
  const std::string key = i.name;
  return Add(
      std::move(i),
      [=](const TomlSection& s, const KeyContext& ctx, S& out) {
        out.*member = CheckedSpecsAt(s, key, min_items, ctx.base_dir);
      },
      [=](const S& s) { return nlohmann::ordered_json(s.*member); });
}

}  // namespace pitchlab

// TOML helpers for every file pitchlab reads: typed, validated reading of one TOML
// table of a config file, positions for messages, file order and string quoting.
//
// TomlSection: typed, validated reading of one TOML table of a config file. Every read
// names the key by its dotted path ("sweep.samples") and every error starts with
// "FILE:LINE:COLUMN: key '...'", says what is allowed and what was found. Keys nobody
// asked for are caught by CheckNoUnknownKeys (with a "did you mean").
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pitchlab {

class TomlSection {
 public:
  // `prefix` is the table's dotted path ("" for the root, "sweep", "sweep.params[0]").
  TomlSection(std::string file, const toml::table& table, std::string prefix);

  // Throws when the table has a key not in `allowed` (first in file order).
  void CheckNoUnknownKeys(const std::vector<std::string>& allowed) const;

  bool Has(const std::string& key) const { return table_.contains(key); }
  std::string String(const std::string& key, const std::string& fallback) const;
  // A string that must be one of `choices`.
  std::string Choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices) const;
  std::string RequiredString(const std::string& key, const std::string& what) const;
  // An integer in [lo, hi].
  std::int64_t Int(const std::string& key, std::int64_t fallback, std::int64_t lo,
                   std::int64_t hi) const;
  // A number (integer or float) in [lo, hi], finite.
  double Double(const std::string& key, double fallback, double lo, double hi) const;
  bool Bool(const std::string& key, bool fallback) const;
  // An array of strings; `min_size` elements at least.
  std::vector<std::string> Strings(const std::string& key, std::size_t min_size) const;
  std::vector<double> Doubles(const std::string& key) const;
  // A sub-table (nullptr when absent; throws when the key holds something else).
  const toml::table* Table(const std::string& key) const;
  // An array of tables ([[key]]); empty when absent.
  std::vector<const toml::table*> Tables(const std::string& key) const;

  // "FILE:LINE:COLUMN" of the key's value (of the table itself when the key is absent).
  std::string Where(const std::string& key) const;
  // "FILE:LINE:COLUMN: key 'prefix.key': " — the start of an error message.
  std::string At(const std::string& key) const;
  std::string Path(const std::string& key) const;
  const std::string& file() const { return file_; }

 private:
  const toml::node* Node(const std::string& key) const;

  std::string file_;
  const toml::table& table_;
  std::string prefix_;
};

// `text` parsed as TOML; a syntax error throws std::invalid_argument
// "FILE:LINE:COLUMN: invalid TOML: ..." with `path` as FILE.
toml::table ParseTomlOrThrow(const std::string& text, const std::string& path);
// "FILE:LINE:COLUMN" of a node.
std::string TomlWhere(const std::string& file, const toml::source_region& region);
// "a string", "an integer", "a float", "a table", ... for messages.
std::string TomlTypeDescription(const toml::node& node);
// The keys of `table` with their values in the order they appear in the file
// (toml::table iterates by key), so the first error reported is the first in the file.
std::vector<std::pair<const toml::key*, const toml::node*>> KeysInFileOrder(
    const toml::table& table);
// `s` as a TOML basic string: quoted, with the escapes TOML requires.
std::string TomlString(const std::string& s);

}  // namespace pitchlab

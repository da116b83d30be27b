// Strategy spec strings, OpenSpiel style: a name with optional arguments,
//
//   chaser
//   chaser()                                  (the same as `chaser`)
//   principle(k1=0.8,possession_distance=0.09)
//   wrapper(inner=chaser(speed=1.5),label="a b")
//   principle(params=results/tune/best.toml,k1=0.8)
//
// Grammar (whitespace between tokens is ignored):
//   spec  := name [ '(' [ arg { ',' arg } ] ')' ]
//   name  := [A-Za-z_][A-Za-z0-9_]*
//   arg   := name '=' value
//   value := name '(' ... ')'          a nested spec
//          | '"' chars '"' | "'" chars "'"   a quoted string (\" \' \\ escapes)
//          | bare                      any run of characters other than whitespace,
//                                      quotes and , ( ) = ; e.g. 0.8, -1e-3, true,
//                                      idle, path/to/file.toml
// The parser does not know types: a scalar is kept as text and typed later against the
// strategy's parameter table (strategies/core/params.h).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pitchlab {

struct Spec {
  struct Arg;

  std::string name;
  std::vector<Arg> args;  // in the order written
  int column = 0;  // 1-based column of `name` in the parsed text (0: built by hand)

  // The argument named `key`, or nullptr.
  const Arg* Find(std::string_view key) const;
  // Canonical text: no whitespace, arguments in their order, `name()` printed as `name`,
  // strings quoted only when they must be (see FormatSpecScalar).
  std::string ToString() const;
  // Structural equality of names, keys and values (columns and quoting are ignored).
  bool operator==(const Spec& other) const;
};

struct Spec::Arg {
  std::string key;
  std::string text;            // the scalar, quotes removed (when `nested` is empty)
  std::optional<Spec> nested;  // the value when it is a nested spec
  bool quoted = false;         // written in quotes (informational: types come from the
                               //   parameter table, so "1" and 1 read alike)
  int key_column = 0;          // 1-based columns in the parsed text
  int value_column = 0;

  bool operator==(const Arg& other) const;
  // The value as spec text: the nested spec's ToString() or the formatted scalar.
  std::string ValueText() const;
};

// Parses `text`. Throws std::invalid_argument of the form
//   spec 'principle(k1=)': expected a value after 'k1=' at column 14
// for any syntax error, an empty name or a parameter given twice.
Spec ParseSpec(std::string_view text);

// True for a non-empty [A-Za-z_][A-Za-z0-9_]* (strategy and parameter names).
bool IsIdentifier(std::string_view s);

// A scalar as spec text: bare when it reads back as the same bare token, otherwise in
// double quotes with " and \ escaped.
std::string FormatSpecScalar(std::string_view value);

}  // namespace pitchlab

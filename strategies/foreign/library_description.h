// What a foreign team library says about itself -- its kind, summary, parameter table
// and label names -- as text, the form in which it crosses from the library's process
// (pitchlab-team-host, or a private in-process copy) to pitchlab when a spec naming it
// is resolved. One line per item, fields separated by tabs:
//
//   kind     plugin | simurosot
//   summary  TEXT
//   param    NAME TYPE DEFAULT MIN MAX UNIT TUNABLE(0|1) SCALE(linear|log) HELP
//   mode     NAME            (a tactic label, in index order)
//   role     NAME            (a role label, in index order)
//
// The writers are header-only (the host links nothing of pitchlab); the reader, which
// checks every field against the rules of strategies/core/params.h, is
// library_description.cc. Values go the other way as "NAME=VALUE\n" lines in spec text
// (FormatParamValue).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "engine/team.h"
#include "strategies/core/params.h"

namespace pitchlab::simurosot {

enum class LibraryKind { kSimuroSot, kPlugin };

// "double" numbers written so that they read back bit for bit.
inline std::string ExactNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// Tabs and line ends would break the format: they become spaces.
inline std::string OneField(std::string text) {
  for (char& c : text) {
    if (c == '\t' || c == '\n' || c == '\r') c = ' ';
  }
  return text;
}

inline std::string ParamLine(const std::string& name, const std::string& type,
                             const std::string& default_text, double min, double max,
                             const std::string& unit, bool tunable, bool log,
                             const std::string& help) {
  return "param\t" + OneField(name) + "\t" + OneField(type) + "\t" +
         OneField(default_text) + "\t" + ExactNumber(min) + "\t" + ExactNumber(max) +
         "\t" + OneField(unit) + "\t" + (tunable ? "1" : "0") + "\t" +
         (log ? "log" : "linear") + "\t" + OneField(help) + "\n";
}

inline std::string LabelLines(const char* kind, const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += std::string(kind) + "\t" + OneField(n) + "\n";
  return out;
}

struct LibraryDescription {
  LibraryKind kind = LibraryKind::kSimuroSot;
  std::string summary;
  ParamTable params;  // the library's own parameters, declaration order
  LabelSet labels;
};

// Reads `text` (from the library `path`). Throws std::invalid_argument naming the
// library, the line and what is wrong (an unknown type, a default outside its range,
// a name used twice or reserved...).
LibraryDescription ReadLibraryDescription(const std::string& text,
                                          const std::string& path);

// The text of a table (a plugin's own, written by PITCHLAB_EXPORT_TEAM).
std::string DescribeTable(const std::string& summary, const ParamTable& table,
                          const LabelSet& labels);

// "NAME=VALUE\n" for every parameter of `table`, values from `values`.
std::string ValuesText(const ParamTable& table, const ParamValues& values);
// Parses ValuesText against `table` into `owner`'s values (defaults for names absent).
// Throws std::invalid_argument as ParseParamValue does.
ParamValues ReadValuesText(const std::string& owner, const ParamTable& table,
                           const std::string& text);

}  // namespace pitchlab::simurosot

#include "strategies/foreign/library_description.h"

#include <stdexcept>

#include "base/parse_number.h"

namespace pitchlab::simurosot {
namespace {

std::vector<std::string> Fields(const std::string& line) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (;;) {
    const std::size_t tab = line.find('\t', from);
    out.push_back(line.substr(from, tab - from));
    if (tab == std::string::npos) return out;
    from = tab + 1;
  }
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t from = 0;
  while (from < text.size()) {
    std::size_t end = text.find('\n', from);
    if (end == std::string::npos) end = text.size();
    if (end > from) out.push_back(text.substr(from, end - from));
    from = end + 1;
  }
  return out;
}

ParamType TypeNamed(const std::string& type, const std::string& where) {
  if (type == "double") return ParamType::kDouble;
  if (type == "int") return ParamType::kInt;
  if (type == "bool") return ParamType::kBool;
  if (type == "string") return ParamType::kString;
  throw std::invalid_argument(where + ": type '" + type +
                              "' is not allowed; allowed: double, int, bool, string");
}

ParamSpec ReadParam(const std::vector<std::string>& f, const std::string& where) {
  if (f.size() != 10) {
    throw std::invalid_argument(where +
                                ": a parameter has 9 fields (name, type, default, "
                                "min, max, unit, tunable, scale, help), got " +
                                std::to_string(f.size() - 1));
  }
  ParamSpec p;
  p.name = f[1];
  p.type = TypeNamed(f[2], where + " (parameter '" + f[1] + "')");
  // Non-finite accepted: a bool's or a string's bounds are ignored, and a SimuroSot
  // library may leave them at anything (ExactNumber writes inf and nan as such).
  p.min = ParseDoubleOrThrow(f[4], "parameter '" + f[1] + "': min", NonFinite::kAccept);
  p.max = ParseDoubleOrThrow(f[5], "parameter '" + f[1] + "': max", NonFinite::kAccept);
  p.unit = f[6];
  p.tunable = f[7] == "1" && p.type != ParamType::kString;
  p.scale = f[8] == "log" ? Scale::kLog : Scale::kLinear;
  p.help = f[9];
  p.default_value = ParseParamValue(where, p, f[3]);
  return p;
}

// Spec text, but a string as it is (the format needs no quoting: one value per line).
std::string PlainValue(const ParamSpec& p, const ParamValue& v) {
  return p.type == ParamType::kString ? OneField(std::get<std::string>(v))
                                      : FormatParamValue(p, v);
}

}  // namespace

LibraryDescription ReadLibraryDescription(const std::string& text,
                                          const std::string& path) {
  LibraryDescription d;
  int number = 0;
  for (const std::string& line : Lines(text)) {
    ++number;
    const std::string where =
        "the library '" + path + "', its description line " + std::to_string(number);
    const std::vector<std::string> f = Fields(line);
    if (f[0] == "kind" && f.size() == 2) {
      d.kind = f[1] == "plugin" ? LibraryKind::kPlugin : LibraryKind::kSimuroSot;
    } else if (f[0] == "summary" && f.size() == 2) {
      d.summary = f[1];
    } else if (f[0] == "param") {
      try {
        d.params.Add(ReadParam(f, where));
      } catch (const std::logic_error& e) {  // a bad name, a duplicate, a bad range
        throw std::invalid_argument(where + ": " + e.what());
      }
    } else if ((f[0] == "mode" || f[0] == "role") && f.size() == 2) {
      (f[0] == "mode" ? d.labels.modes : d.labels.roles).push_back(f[1]);
    } else {
      throw std::invalid_argument(where + ": '" + f[0] +
                                  "' is not allowed; allowed: kind, summary, param, "
                                  "mode, role (tab-separated)");
    }
  }
  if (d.labels.modes.size() >= kNoLabel || d.labels.roles.size() >= kNoLabel) {
    throw std::invalid_argument("the library '" + path + "' declares more than " +
                                std::to_string(kNoLabel - 1) + " modes or roles");
  }
  return d;
}

std::string DescribeTable(const std::string& summary, const ParamTable& table,
                          const LabelSet& labels) {
  std::string out = "kind\tplugin\nsummary\t" + OneField(summary) + "\n";
  for (const ParamSpec& p : table) {
    out += ParamLine(p.name, ParamTypeName(p.type), PlainValue(p, p.default_value), p.min,
                     p.max, p.unit, p.tunable, p.scale == Scale::kLog, p.help);
  }
  return out + LabelLines("mode", labels.modes) + LabelLines("role", labels.roles);
}

std::string ValuesText(const ParamTable& table, const ParamValues& values) {
  std::string out;
  for (const ParamSpec& p : table) {
    if (const ParamValue* v = values.Find(p.name)) {
      out += p.name + "=" + PlainValue(p, *v) + "\n";
    }
  }
  return out;
}

ParamValues ReadValuesText(const std::string& owner, const ParamTable& table,
                           const std::string& text) {
  ParamValues values = table.Defaults(owner);
  for (const std::string& line : Lines(text)) {
    const std::size_t eq = line.find('=');
    const ParamSpec* p = table.Find(line.substr(0, eq));
    if (eq == std::string::npos || p == nullptr) {
      throw std::invalid_argument(UnknownParamMessage(owner, table, line.substr(0, eq)));
    }
    values.Set(p->name, ParseParamValue(owner, *p, line.substr(eq + 1)));
  }
  return values;
}

}  // namespace pitchlab::simurosot

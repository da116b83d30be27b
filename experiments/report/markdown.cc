#include "experiments/report/markdown.h"

#include <fmt/format.h>

#include <cmath>

#include "base/interval_text.h"

namespace pitchlab {

std::string MarkdownTable(const std::vector<std::string>& header,
                          const std::vector<std::vector<std::string>>& rows) {
  auto cell = [](const std::string& s) {
    std::string out;
    for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
  };
  std::string out = "|";
  for (const auto& h : header) out += " " + cell(h) + " |";
  out += "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) out += i == 0 ? "---|" : "---:|";
  out += "\n";
  for (const auto& row : rows) {
    out += "|";
    for (const auto& c : row) out += " " + cell(c) + " |";
    out += "\n";
  }
  return out;
}

bool IsZeroSpread(const nlohmann::ordered_json& ci) {
  return ci.is_array() && ci.size() == 2 && ci[0].is_number() && ci[1].is_number() &&
         IsZeroWidth(ci[0].get<double>(), ci[1].get<double>());
}

std::string Fixed2(double v) {
  return std::isfinite(v) ? fmt::format("{:.2f}", v) : "n/a";
}

std::string Fixed2(const nlohmann::ordered_json& v) {
  return v.is_number() ? Fixed2(v.get<double>()) : "n/a";
}

namespace {
std::string End(const nlohmann::ordered_json& v, bool low) {
  if (v.is_number()) {
    const double d = v.get<double>();
    if (std::isfinite(d)) return fmt::format("{:.2f}", d);
    return d < 0 ? "-inf" : "inf";
  }
  return low ? "-inf" : "inf";  // null = unbounded (one sample, perfect score)
}
}  // namespace

std::string WithInterval(const nlohmann::ordered_json& value,
                         const nlohmann::ordered_json& ci) {
  if (!ci.is_array() || ci.size() != 2) return Fixed2(value);
  if (IsZeroSpread(ci)) return Fixed2(value) + " " + kNoSpreadText;
  return Fixed2(value) + " [" + End(ci[0], true) + ", " + End(ci[1], false) + "]";
}

std::string WithInterval(const nlohmann::ordered_json& m) {
  return WithInterval(m.value("mean", nlohmann::ordered_json()),
                      m.value("ci95", nlohmann::ordered_json()));
}

std::string WithIntervalOf(const nlohmann::ordered_json& obj, const std::string& key) {
  if (!obj.contains(key)) return "n/a";
  const nlohmann::ordered_json bound =
      obj.value(key + "_bound", nlohmann::ordered_json());
  if (bound.is_object() && bound.value("elo", nlohmann::ordered_json()).is_number()) {
    const double b = bound["elo"].get<double>();
    return fmt::format("{} {:+.0f} (one-sided {:.0f}%)",
                       bound.value("side", std::string(">=")) == ">=" ? "≥" : "≤", b,
                       100.0 * bound.value("level", 0.95));
  }
  return WithInterval(obj[key], obj.value(key + "_ci95", nlohmann::ordered_json()));
}

}  // namespace pitchlab

namespace pitchlab {

std::string Rounded(double v, int significant) {
  if (!std::isfinite(v)) return "n/a";
  if (v == 0.0) return "0";
  std::string out = fmt::format("{:.{}g}", v, significant);
  if (out.find('e') != std::string::npos) return out;
  return out == "-0" ? "0" : out;
}

}  // namespace pitchlab

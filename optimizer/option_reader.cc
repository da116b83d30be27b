#include "optimizer/option_reader.h"

#include <cstdint>
#include <optional>
#include <stdexcept>

#include "base/parse_number.h"

namespace pitchlab {

const std::string* OptionReader::Find(const std::string& key) {
  known_.insert(key);
  const auto it = options_.find(key);
  return it == options_.end() ? nullptr : &it->second;
}

void OptionReader::Fail(const std::string& key, const std::string& value,
                        const std::string& allowed) const {
  throw std::invalid_argument("optimizer " + algorithm_ + ": option '" + key + "' = '" +
                              value + "' is invalid (allowed: " + allowed + ")");
}

double OptionReader::Double(const std::string& key, double fallback, double lo,
                            double hi) {
  const std::string* text = Find(key);
  if (!text) return fallback;
  const std::string allowed =
      "a number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  const std::optional<double> v = ParseDouble(*text);
  if (!v || *v < lo || *v > hi) Fail(key, *text, allowed);
  return *v;
}

long long OptionReader::Int(const std::string& key, long long fallback, long long lo,
                            long long hi) {
  const std::string* text = Find(key);
  if (!text) return fallback;
  const std::string allowed =
      "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  const std::optional<std::int64_t> v = ParseInt64(*text);
  if (!v || *v < lo || *v > hi) Fail(key, *text, allowed);
  return *v;
}

std::string OptionReader::Choice(const std::string& key, const std::string& fallback,
                                 const std::vector<std::string>& allowed) {
  const std::string* text = Find(key);
  if (!text) return fallback;
  std::string list;
  for (const auto& a : allowed) {
    if (a == *text) return a;
    list += (list.empty() ? "" : ", ") + a;
  }
  Fail(key, *text, list);
}

void OptionReader::CheckAllUsed() const {
  std::string unknown;
  for (const auto& [key, value] : options_) {
    if (!known_.count(key)) unknown += (unknown.empty() ? "" : ", ") + key;
  }
  if (unknown.empty()) return;
  std::string known;
  for (const auto& k : known_) known += (known.empty() ? "" : ", ") + k;
  throw std::invalid_argument(
      "optimizer " + algorithm_ + ": unknown option(s) " + unknown +
      " (known options: " + (known.empty() ? "none" : known) + ")");
}

}  // namespace pitchlab

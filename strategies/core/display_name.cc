#include "strategies/core/display_name.h"

#include <stdexcept>

#include "strategies/core/spec.h"

namespace pitchlab {

std::string DisplayNameArg(const std::string& spec) {
  try {
    const Spec s = ParseSpec(spec);
    const Spec::Arg* a = s.Find(kDisplayNameKey);
    return a != nullptr && !a->nested ? a->text : "";
  } catch (const std::invalid_argument&) {
    return "";
  }
}

std::string DisplayName(const std::string& spec) {
  const std::string name = DisplayNameArg(spec);
  return name.empty() ? spec : name;
}

std::string WithoutDisplayName(const std::string& spec) {
  if (DisplayNameArg(spec).empty()) return spec;
  Spec s = ParseSpec(spec);
  std::erase_if(s.args, [](const Spec::Arg& a) { return a.key == kDisplayNameKey; });
  return s.ToString();
}

}  // namespace pitchlab

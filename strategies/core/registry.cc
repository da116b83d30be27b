#include "strategies/core/registry.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "base/paths.h"
#include "base/suggest.h"
#include "strategies/core/display_name.h"
#include "strategies/core/params_file.h"

namespace pitchlab {

namespace internal {
struct StrategyAccess {
  static void SetSpec(Strategy& s, std::string spec) { s.spec_ = std::move(spec); }
};
}  // namespace internal

namespace {

// Function-local, so it exists before the first registration whatever the order of
// static initialisation across files; ordered, so listings are sorted and stable.
std::map<std::string, StrategyInfo, std::less<>>& Registry() {
  static std::map<std::string, StrategyInfo, std::less<>> registry;
  return registry;
}

// Deep enough for any sensible wrapper chain, shallow enough to stop a strategy whose
// default nests itself.
constexpr int kMaxNesting = 16;

std::vector<std::string> RegisteredNames() {
  std::vector<std::string> names;
  for (const auto& [name, info] : Registry()) names.push_back(name);
  return names;
}

// The canonical form: the name, params= first, then the explicit arguments in
// declaration order ("name" alone when there are none).
std::string CanonicalText(const StrategyDef& d) {
  std::string args;
  auto append = [&args](const std::string& key, const std::string& value) {
    args += (args.empty() ? "" : ",") + key + "=" + value;
  };
  if (!d.params_file.empty())
    append(std::string(kParamsFileKey), FormatSpecScalar(d.params_file));
  for (const std::string& name : d.explicit_params) {
    append(name, FormatParamValue(*d.info->params->Find(name), *d.values.Find(name)));
  }
  return args.empty() ? d.info->name : d.info->name + "(" + args + ")";
}

// Every parameter with its value; a nested strategy fully resolved itself.
std::string ResolvedText(const StrategyDef& d) {
  std::string all;
  for (const ParamSpec& p : *d.info->params) {
    const ParamValue& v = *d.values.Find(p.name);
    all += (all.empty() ? "" : ",") + p.name + "=" +
           (p.type == ParamType::kStrategy
                ? ResolveStrategy(std::get<std::string>(v), d.base_dir).resolved
                : FormatParamValue(p, v));
  }
  return all.empty() ? d.info->name : d.info->name + "(" + all + ")";
}

class Resolver {
 public:
  Resolver(std::string_view text, const std::string& base_dir)
      : text_(text), base_dir_(base_dir) {}

  StrategyDef Resolve(const Spec& spec, int depth) {
    if (depth > kMaxNesting) {
      Fail(spec.column, "strategies nested more than " + std::to_string(kMaxNesting) +
                            " deep (does a default nest its own strategy?)");
    }
    const StrategyInfo* info = FindStrategy(spec.name);
    if (info == nullptr) {
      const std::vector<std::string> names = RegisteredNames();
      Fail(spec.column, "unknown strategy '" + spec.name + "'; registered: " +
                            JoinNames(names) + SuggestionSuffix(spec.name, names));
    }
    StrategyDef out;
    if (info->specialise) {
      try {
        out.specialised = info->specialise(*info, spec, base_dir_);
      } catch (const std::invalid_argument& e) {
        Fail(spec.column, e.what());
      } catch (const std::runtime_error& e) {
        throw std::runtime_error("spec '" + std::string(text_) + "': " + e.what());
      }
      if (out.specialised != nullptr) info = out.specialised.get();
    }
    out.info = info;
    out.base_dir = base_dir_;
    out.values = info->params->Defaults(info->name);  // layer 1: the defaults
    ApplyParamsFile(spec, out);                       // layer 2: the parameter file
    ApplyArguments(spec, out);                        // layer 3: explicit arguments
    ResolveNested(spec, depth, out);
    if (info->derive) {
      try {
        info->derive(out);
      } catch (const std::invalid_argument& e) {
        Fail(spec.column, e.what());
      } catch (const std::runtime_error& e) {
        throw std::runtime_error("spec '" + std::string(text_) + "': " + e.what());
      }
    }
    out.canonical = CanonicalText(out);
    out.resolved = ResolvedText(out);
    return out;
  }

 private:
  void ApplyParamsFile(const Spec& spec, StrategyDef& out) const {
    const Spec::Arg* file_arg = spec.Find(kParamsFileKey);
    if (file_arg == nullptr) return;
    if (file_arg->nested)
      Fail(file_arg->value_column, "'params' must be a file path, not a spec");
    try {
      // Read from the base folder; the spec keeps the path as written.
      for (auto& [name, value] : LoadParamsFile(PathInBase(base_dir_, file_arg->text),
                                                out.info->name, *out.info->params)) {
        out.values.Set(name, std::move(value));
      }
    } catch (const std::invalid_argument& e) {
      Fail(file_arg->value_column, e.what());
    } catch (const std::runtime_error& e) {  // unreadable: an I/O error, kept as such
      throw std::runtime_error("spec '" + std::string(text_) + "': " + e.what());
    }
    out.params_file = file_arg->text;
  }

  // Checked in the order written, so the first mistake reported is the leftmost;
  // recorded as explicit in declaration order.
  void ApplyArguments(const Spec& spec, StrategyDef& out) const {
    const ParamTable& table = *out.info->params;
    const std::string& owner = out.info->name;
    for (const Spec::Arg& arg : spec.args) {
      if (arg.key == kParamsFileKey) continue;
      if (arg.key == kDisplayNameKey) {  // a label, not a parameter (display_name.h)
        if (arg.nested || arg.text.empty()) {
          Fail(arg.value_column,
               "'name' must be a short text (what tables show), e.g. "
               "name=paper");
        }
        continue;
      }
      const ParamSpec* p = table.Find(arg.key);
      if (p == nullptr) Fail(arg.key_column, UnknownParamMessage(owner, table, arg.key));
      if (arg.nested && p->type != ParamType::kStrategy) {
        Fail(arg.value_column, "strategy '" + owner + "': parameter '" + arg.key +
                                   "' must be " + DescribeAllowed(*p) +
                                   ", got the spec '" + arg.nested->ToString() + "'");
      }
      if (arg.nested) continue;  // ResolveNested stores it
      try {
        out.values.Set(arg.key, ParseParamValue(owner, *p, arg.text));
      } catch (const std::invalid_argument& e) {
        Fail(arg.value_column, e.what());
      }
    }
    for (const ParamSpec& p : table) {
      if (p.name != kParamsFileKey && spec.Find(p.name) != nullptr) {
        out.explicit_params.push_back(p.name);
      }
    }
  }

  // Nested strategies, whichever layer they came from, are validated and stored in
  // their canonical form.
  void ResolveNested(const Spec& spec, int depth, StrategyDef& out) {
    for (const ParamSpec& p : *out.info->params) {
      if (p.type != ParamType::kStrategy) continue;
      const Spec::Arg* arg = spec.Find(p.name);
      const StrategyDef inner =
          arg != nullptr && arg->nested
              ? Resolve(*arg->nested, depth + 1)
              : ResolveText(out.values.GetString(p.name), depth + 1,
                            arg != nullptr ? arg->value_column : spec.column,
                            out.info->name, p.name);
      out.values.Set(p.name, inner.canonical);
    }
  }

  // A nested spec given as text (a default, a file value or a quoted argument): parsed
  // on its own, so its errors carry its own columns.
  StrategyDef ResolveText(const std::string& inner, int depth, int column,
                          const std::string& owner, const std::string& param) {
    try {
      Resolver nested(inner, base_dir_);
      return nested.Resolve(ParseSpec(inner), depth);
    } catch (const std::invalid_argument& e) {
      Fail(column, "strategy '" + owner + "': parameter '" + param + "': " + e.what());
    }
  }

  [[noreturn]] void Fail(int column, const std::string& what) const {
    throw std::invalid_argument("spec '" + std::string(text_) + "' at column " +
                                std::to_string(column) + ": " + what);
  }

  std::string_view text_;
  const std::string& base_dir_;
};

}  // namespace

bool RegisterStrategy(StrategyInfo info) {
  if (!IsIdentifier(info.name)) {
    throw std::logic_error("strategy name '" + info.name +
                           "' must be [A-Za-z_][A-Za-z0-9_]*");
  }
  if (info.params == nullptr || !info.factory) {
    throw std::logic_error("strategy '" + info.name +
                           "' needs a ParamTable and a factory");
  }
  const std::string name = info.name;
  if (!Registry().emplace(name, std::move(info)).second) {
    throw std::logic_error("strategy '" + name + "' registered twice");
  }
  return true;
}

std::vector<const StrategyInfo*> RegisteredStrategies() {
  std::vector<const StrategyInfo*> out;
  for (const auto& [name, info] : Registry()) out.push_back(&info);
  return out;
}

const StrategyInfo* FindStrategy(std::string_view name) {
  const auto it = Registry().find(name);
  return it == Registry().end() ? nullptr : &it->second;
}

StrategyDef ResolveStrategy(std::string_view spec, const std::string& base_dir) {
  const Spec parsed = ParseSpec(spec);
  return Resolver(spec, base_dir).Resolve(parsed, 0);
}

std::unique_ptr<Strategy> StrategyDef::Make() const {
  const bool has_files = std::any_of(info->params->begin(), info->params->end(),
                                     [](const ParamSpec& p) { return p.file_path; });
  std::unique_ptr<Strategy> s;
  if (has_files && !base_dir.empty()) {  // the team gets the files as read from base_dir
    ParamValues v = values;
    for (const ParamSpec& p : *info->params) {
      if (p.file_path) v.Set(p.name, PathInBase(base_dir, v.GetString(p.name)));
    }
    s = info->factory(v);
  } else {
    s = info->factory(values);
  }
  if (s == nullptr) {
    throw std::logic_error("the factory of strategy '" + info->name + "' returned null");
  }
  internal::StrategyAccess::SetSpec(*s, canonical);
  return s;
}

StrategyDefPtr DefineStrategy(std::string_view spec, const std::string& base_dir) {
  return std::make_shared<const StrategyDef>(ResolveStrategy(spec, base_dir));
}

StrategyDef WithValues(const StrategyDef& base,
                       const std::vector<std::pair<std::string, ParamValue>>& values) {
  StrategyDef out = base;
  const ParamTable& table = *base.info->params;
  for (const auto& [name, value] : values) {
    const ParamSpec* p = table.Find(name);
    if (p == nullptr)
      throw std::invalid_argument(UnknownParamMessage(base.info->name, table, name));
    if (p->type == ParamType::kStrategy) {
      throw std::invalid_argument("strategy '" + base.info->name + "': parameter '" +
                                  name +
                                  "' is a nested strategy; give it in the spec text");
    }
    out.values.Set(name, CheckParamValue(base.info->name, *p, value));
  }
  std::vector<std::string> explicit_params;
  for (const ParamSpec& p : table) {
    const bool given = std::any_of(values.begin(), values.end(),
                                   [&](const auto& v) { return v.first == p.name; });
    const bool before =
        std::find(base.explicit_params.begin(), base.explicit_params.end(), p.name) !=
        base.explicit_params.end();
    if (given || before) explicit_params.push_back(p.name);
  }
  out.explicit_params = std::move(explicit_params);
  if (out.info->derive) out.info->derive(out);
  out.canonical = CanonicalText(out);
  out.resolved = ResolvedText(out);
  return out;
}

std::unique_ptr<Strategy> MakeStrategy(const std::string& spec) {
  return ResolveStrategy(spec).Make();
}

std::string ResolveSpec(const std::string& spec, const std::string& base_dir) {
  return ResolveStrategy(spec, base_dir).resolved;
}

}  // namespace pitchlab

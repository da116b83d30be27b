#include "experiments/config/opponent_pool.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "base/number_format.h"
#include "base/paths.h"
#include "base/text_file.h"
#include "base/toml_section.h"
#include "experiments/config/key_table.h"
#include "strategies/core/display_name.h"
#include "strategies/core/registry.h"
#include "strategies/core/spec.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;

fs::path Folder(const std::string& dir) {
  return dir.empty() ? fs::current_path() : fs::path(dir);
}

// `text`, a path read from `from`, as read from `to` (both absolute folders).
std::string RebasedPath(const std::string& text, const fs::path& from,
                        const fs::path& to) {
  if (text.empty() || fs::path(text).is_absolute()) return text;
  const fs::path target = (from / text).lexically_normal();
  const fs::path relative = target.lexically_relative(to);
  return relative.empty() ? target.string() : relative.generic_string();
}

bool IsFilePathArg(const Spec& spec, const std::string& key) {
  if (key == "params") return true;
  const StrategyInfo* info = FindStrategy(spec.name);
  if (info == nullptr || info->params == nullptr) return false;
  const ParamSpec* p = info->params->Find(key);
  return p != nullptr && p->file_path;
}

}  // namespace

std::string RebaseSpecPaths(const std::string& spec, const std::string& from_dir,
                            const std::string& to_dir) {
  Spec parsed = ParseSpec(spec);
  const fs::path from = Folder(from_dir), to = Folder(to_dir);
  bool changed = false;
  for (Spec::Arg& a : parsed.args) {
    if (a.nested || !IsFilePathArg(parsed, a.key)) continue;
    const std::string rebased = RebasedPath(a.text, from, to);
    changed = changed || rebased != a.text;
    a.text = rebased;
  }
  // Unchanged specs keep the text as written (spacing, quoting).
  return changed ? parsed.ToString() : spec;
}

OpponentPool ReadOpponentPool(const std::string& path, const std::string& base_dir) {
  const std::string file = PathInBase(base_dir, path);
  std::string text;
  try {
    text = ReadTextFile(file, "pool file", kMaxPoolFileBytes);
  } catch (const std::exception& e) {
    throw std::invalid_argument("pool file '" + path + "': " + e.what());
  }
  const toml::table root = ParseTomlOrThrow(text, path);
  const TomlSection top(path, root, "");
  top.CheckNoUnknownKeys({"title", "opponent"});
  OpponentPool pool;
  pool.path = path;
  pool.title = top.String("title", "");
  const std::vector<const toml::table*> tables = top.Tables("opponent");
  if (tables.empty()) {
    throw std::invalid_argument(top.At("opponent") +
                                "a pool needs at least one [[opponent]] with a spec");
  }
  if (tables.size() > kMaxPoolOpponents) {
    throw std::invalid_argument(top.At("opponent") + "at most " +
                                std::to_string(kMaxPoolOpponents) + " opponents, got " +
                                std::to_string(tables.size()));
  }
  const std::string pool_dir = BaseDirOf(file);
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const TomlSection o(path, *tables[i], "opponent[" + std::to_string(i) + "]");
    o.CheckNoUnknownKeys({"spec", "weight"});
    const std::string written = o.RequiredString("spec", "the opponent's strategy spec");
    // Checked where it was written (the pool's folder), then rebased.
    CheckedSpecAt(o, "spec", written, pool_dir);
    PoolOpponent entry;
    try {
      entry.spec = RebaseSpecPaths(written, pool_dir, base_dir);
    } catch (const std::exception& e) {
      throw std::invalid_argument(o.At("spec") + e.what());
    }
    entry.weight = o.Double("weight", 1.0, 0.0, 1e9);
    if (!(entry.weight > 0)) {
      throw std::invalid_argument(o.At("weight") +
                                  "must be > 0 (a share of the pooled "
                                  "result), got 0");
    }
    for (std::size_t j = 0; j < pool.opponents.size(); ++j) {
      if (DisplayName(pool.opponents[j].spec) == DisplayName(entry.spec)) {
        throw std::invalid_argument(o.At("spec") + "opponents " + std::to_string(j + 1) +
                                    " and " + std::to_string(i + 1) +
                                    " have the same name '" + DisplayName(entry.spec) +
                                    "'; give one a name= of its own");
      }
    }
    pool.opponents.push_back(std::move(entry));
  }
  return pool;
}

OpponentList ReadOpponentList(const TomlSection& s, const std::string& base_dir) {
  OpponentList out;
  if (s.Has("pool")) {
    if (s.Has("opponents") || s.Has("weights")) {
      throw std::invalid_argument(
          s.At(s.Has("opponents") ? "opponents" : "weights") +
          "give the opponents either as a pool file (pool) or as opponents with weights, "
          "not both");
    }
    out.pool = s.RequiredString("pool", "the pool file");
    OpponentPool pool;
    try {
      pool = ReadOpponentPool(out.pool, base_dir);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(s.At("pool") + e.what());
    }
    for (const PoolOpponent& o : pool.opponents) {
      out.specs.push_back(o.spec);
      out.weights.push_back(o.weight);
    }
    return out;
  }
  out.specs = CheckedSpecsAt(s, "opponents", 1, base_dir);
  // As in a pool file: an opponent given twice would count twice in silence.
  for (std::size_t i = 0; i < out.specs.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (DisplayName(out.specs[j]) == DisplayName(out.specs[i])) {
        throw std::invalid_argument(
            s.At("opponents") + "opponents " + std::to_string(j + 1) + " and " +
            std::to_string(i + 1) + " have the same name '" + DisplayName(out.specs[i]) +
            "'; give each opponent once (a weight counts it more), or a name= of its "
            "own");
      }
    }
  }
  out.weights = s.Doubles("weights");
  if (out.weights.empty()) out.weights.assign(out.specs.size(), 1.0);
  if (out.weights.size() != out.specs.size()) {
    throw std::invalid_argument(s.At("weights") +
                                fmt::format("needs one weight per opponent ({}), got {}",
                                            out.specs.size(), out.weights.size()));
  }
  for (double v : out.weights) {
    if (!(v > 0) || !std::isfinite(v)) {
      throw std::invalid_argument(s.At("weights") +
                                  "every weight must be a finite number > 0, got " +
                                  FormatDouble(v));
    }
  }
  return out;
}

std::vector<double> NormalisedWeights(const std::vector<double>& weights) {
  if (weights.empty()) throw std::invalid_argument("weights: none given");
  double total = 0.0;
  for (double w : weights) {
    if (!(w > 0) || !std::isfinite(w)) {
      throw std::invalid_argument(
          "weights: every weight must be a finite number > 0, got " + FormatDouble(w));
    }
    total += w;
  }
  std::vector<double> out;
  for (double w : weights) out.push_back(w / total);
  return out;
}

}  // namespace pitchlab

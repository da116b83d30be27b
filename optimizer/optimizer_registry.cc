// The algorithms by name (optimizer.h): a function-local map filled by each algorithm's
// registration at static initialization, read-only afterwards.
#include <map>
#include <stdexcept>

#include "optimizer/optimizer.h"

namespace pitchlab {
namespace {

std::map<std::string, OptimizerFactory>& Registry() {
  static std::map<std::string, OptimizerFactory> algorithms;
  return algorithms;
}

}  // namespace

bool RegisterOptimizer(const std::string& name, OptimizerFactory make) {
  if (!Registry().emplace(name, make).second) {
    throw std::logic_error("optimizer '" + name + "' is registered twice");
  }
  return true;
}

std::vector<std::string> OptimizerNames() {
  std::vector<std::string> names;
  for (const auto& [name, make] : Registry()) names.push_back(name);
  return names;
}

std::unique_ptr<Optimizer> MakeOptimizer(const std::string& name,
                                         const OptimizerOptions& options) {
  const auto it = Registry().find(name);
  if (it == Registry().end()) {
    std::string list;
    for (const auto& n : OptimizerNames()) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument("unknown optimizer '" + name + "' (allowed: " + list +
                                ")");
  }
  return it->second(name, options);
}

}  // namespace pitchlab

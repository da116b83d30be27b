// The base of every registered strategy: a pitchlab::Team that holds its resolved
// parameter values and is named by its canonical spec. Create strategies through
// MakeStrategy (strategies/core/registry.h), which validates the spec against the
// strategy's ParamTable before the constructor runs; a constructor reads its values
// once, e.g.
//
//   class Chaser : public Strategy {
//    public:
//     explicit Chaser(const ParamValues& p)
//         : Strategy(p), keeper_line_(p.GetDouble("keeper_line")),
//           skills_(ReadSkillParams(p)) {}
//     ...
//   };
#pragma once

#include <string>
#include <utility>

#include "engine/team.h"
#include "strategies/core/params.h"

namespace pitchlab {

namespace internal {
struct StrategyAccess;  // lets the registry set the canonical spec
}  // namespace internal

class Strategy : public Team {
 public:
  explicit Strategy(ParamValues params) : params_(std::move(params)) {}

  // The canonical spec it was made from, e.g. "chaser(kick_speed=2.5)": the name, a
  // `params=` file if one was given, and the explicitly given arguments in declaration
  // order. (ResolveSpec gives the form with every parameter.) A strategy built without
  // the registry is named by its bare strategy name.
  std::string Name() const override { return spec_.empty() ? params_.owner() : spec_; }

  // Every declared parameter with its resolved value (defaults < file < spec).
  const ParamValues& params() const { return params_; }

 private:
  friend struct internal::StrategyAccess;
  ParamValues params_;
  std::string spec_;
};

}  // namespace pitchlab

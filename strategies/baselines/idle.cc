// `idle`: every robot stands still. The null opponent: a match against it shows what
// a strategy does when nobody resists.
#include "strategies/core/registry.h"

namespace pitchlab {
namespace {

const ParamTable& IdleParams() {
  static const ParamTable table;
  return table;
}

class Idle : public Strategy {
 public:
  explicit Idle(const ParamValues& values) : Strategy(values) {}
  void Reset(std::uint64_t /*seed*/) override {}
  TeamCommand Decide(const TeamView& /*view*/) override { return {}; }
};

}  // namespace

PITCHLAB_REGISTER_STRATEGY(Idle, "idle", "every robot stands still", IdleParams());

}  // namespace pitchlab

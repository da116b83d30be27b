// A strategy registered by the test suite only: it wraps another (a kStrategy
// parameter), so nesting can be tested end to end. It plays like its inner strategy.
#pragma once

#include <memory>

#include "strategies/core/registry.h"

namespace pitchlab::test {

const ParamTable& TestWrapperParams();

class TestWrapper : public Strategy {
 public:
  explicit TestWrapper(const ParamValues& values);
  void Reset(std::uint64_t seed) override { inner_->Reset(seed); }
  TeamCommand Decide(const TeamView& view) override { return inner_->Decide(view); }
  LabelSet Labels() const override { return inner_->Labels(); }
  const Strategy& inner() const { return *inner_; }

 private:
  std::unique_ptr<Strategy> inner_;
};

}  // namespace pitchlab::test

// Registers `test_wrapper` (see test_wrapper.h) and checks that it forwards.
#include "tests/strategies/core/test_wrapper.h"

#include <gtest/gtest.h>

#include "tests/strategies/test_views.h"

namespace pitchlab::test {

const ParamTable& TestWrapperParams() {
  static const ParamTable table =
      ParamTable()
          .NestedStrategy("inner", "idle", "the strategy that actually plays")
          .String("label", "wrapped", "a free text, to test strings")
          .Double("weight", 1.0, 0.0, 2.0, "", "unused, to test numbers next to a spec");
  return table;
}

TestWrapper::TestWrapper(const ParamValues& values)
    : Strategy(values), inner_(MakeStrategy(values.GetStrategy("inner"))) {}

PITCHLAB_REGISTER_STRATEGY(TestWrapper, "test_wrapper",
                           "(tests only) plays like the strategy it wraps",
                           TestWrapperParams());

namespace {

TEST(TestWrapperTest, PlaysLikeItsInnerStrategy) {
  auto wrapper = MakeStrategy("test_wrapper(inner=random(interval=3))");
  auto plain = MakeStrategy("random(interval=3)");
  wrapper->Reset(7);
  plain->Reset(7);
  for (const TeamView& view : SyntheticViews(1, 20)) {
    const TeamCommand a = wrapper->Decide(view);
    const TeamCommand b = plain->Decide(view);
    for (int i = 0; i < kRobotsPerTeam; ++i) {
      EXPECT_EQ(a.wheels[i].left, b.wheels[i].left);
      EXPECT_EQ(a.wheels[i].right, b.wheels[i].right);
    }
  }
  const auto& inner = dynamic_cast<const TestWrapper&>(*wrapper).inner();
  EXPECT_EQ(inner.Name(), "random(interval=3)");
}

}  // namespace
}  // namespace pitchlab::test

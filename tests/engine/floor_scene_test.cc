// The Box2D-only floor (engine/floor_scene.h) and Box2D's profiling switch
// (engine/box2d_profiling.h).
#include "engine/floor_scene.h"

#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include "engine/box2d_profiling.h"

namespace pitchlab {
namespace {

// A world of many touching boxes, whose step takes well over Box2D's timer resolution.
void StepCrowdedWorld(b2World& world, float* step_ms) {
  b2PolygonShape box;
  box.SetAsBox(0.5f, 0.5f);
  for (int i = 0; i < 200; ++i) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.position.Set(0.9f * static_cast<float>(i % 20),
                     0.9f * static_cast<float>(i / 20));
    world.CreateBody(&def)->CreateFixture(&box, 1.0f);
  }
  *step_ms = 0.0f;
  for (int s = 0; s < 20; ++s) {
    world.Step(1.0f / 60.0f, 8, 3);
    *step_ms += world.GetProfile().step;
  }
}

TEST(Box2dProfiling, OffByDefaultSoBox2dReadsNoClock) {
  ASSERT_FALSE(Box2dProfiling());
  b2World world(b2Vec2(0.0f, 0.0f));
  float step_ms = -1.0f;
  StepCrowdedWorld(world, &step_ms);
  // Box2D's own timer would have measured these steps; the engine's reports nothing.
  EXPECT_EQ(step_ms, 0.0f);
}

TEST(Box2dProfiling, OnTimesStepsAsStockBox2dDoes) {
  SetBox2dProfiling(true);
  b2World world(b2Vec2(0.0f, 0.0f));
  float step_ms = 0.0f;
  StepCrowdedWorld(world, &step_ms);
  SetBox2dProfiling(false);
  EXPECT_GT(step_ms, 0.0f);
}

TEST(FloorScene, IsDeterministicAndLeavesProfilingAsItWas) {
  const FloorResult a = RunFloorMatch(20.0, 1);
  const FloorResult b = RunFloorMatch(20.0, 1);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.steps, 20 * 60);
  EXPECT_NE(RunFloorMatch(20.0, 2).hash, a.hash);  // the seed moves the kick-off
  EXPECT_FALSE(Box2dProfiling());
}

TEST(FloorScene, PlaysAGame) {
  // Five minutes: the go-to-ball teams score, or the ball goes still and is restarted.
  const FloorResult r = RunFloorMatch(300.0, 1);
  EXPECT_GT(r.goals_a + r.goals_b + r.free_balls, 0);
}

}  // namespace
}  // namespace pitchlab

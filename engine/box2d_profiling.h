// Box2D's step profiling, off by default.
//
// Box2D 2.4.1 times every b2World::Step and each of its phases into b2World::GetProfile()
// with its b2Timer, which reads the wall clock (gettimeofday) about ten times a step.
// In a match that was about a fifth of all the time spent, and nothing reads b2Profile.
// The engine therefore defines b2Timer itself (box2d_profiling.cc): the dynamic linker
// binds Box2D's calls to these definitions instead of the library's own, and they read
// no clock unless profiling is switched on. Timing never feeds an outcome either way.
#pragma once

namespace pitchlab {

// Switches b2Timer back to the wall clock (as Box2D ships it), e.g. for a floor that
// must pay what stock Box2D pays (`pitchlab bench`). Set it before any world steps.
void SetBox2dProfiling(bool on);
bool Box2dProfiling();

}  // namespace pitchlab

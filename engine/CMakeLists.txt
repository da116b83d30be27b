# engine: the headless match engine. Knows the base, Box2D and the standard library only.
pitchlab_layer(pitchlab_engine DIRS engine engine/referee LAYERS pitchlab_base
               LIBS box2d::box2d nlohmann_json::nlohmann_json)
# Box2D's profiling timer is defined by the engine (engine/box2d_profiling.h); naming one
# of its symbols makes the linker take that object into every program using the engine.
target_link_options(pitchlab_engine INTERFACE "LINKER:--undefined=_ZN7b2Timer5ResetEv")

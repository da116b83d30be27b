# skills: the control kit every team shares (driving, ball play, guarding, the field).
pitchlab_layer(pitchlab_skills DIRS strategies/skills LAYERS pitchlab_strategy_core)

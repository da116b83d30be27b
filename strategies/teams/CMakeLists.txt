# teams: counter, zone and assign, opponents of other styles on principle's behaviours.
pitchlab_layer(pitchlab_teams WHOLE_ARCHIVE DIRS strategies/teams
               LAYERS pitchlab_principle pitchlab_skills pitchlab_strategy_core)

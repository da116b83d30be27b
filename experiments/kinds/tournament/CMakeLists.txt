# kind = "tournament" (tournament_kind.cc): its layer, linked whole (it registers itself).
pitchlab_kind(tournament)

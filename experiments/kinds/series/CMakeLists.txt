# kind = "series" (series_kind.cc): its layer, linked whole (it registers itself).
pitchlab_kind(series)

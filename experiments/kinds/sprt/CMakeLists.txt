# kind = "sprt" (sprt_kind.cc): its layer, linked whole (it registers itself).
pitchlab_kind(sprt)

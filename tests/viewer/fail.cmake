# Fails a ctest test with the message in -DMESSAGE=... (used when a test's tools are
# missing: such a test must fail and say how to install them, never skip).
message(FATAL_ERROR "${MESSAGE}")

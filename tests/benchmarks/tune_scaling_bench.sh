#!/usr/bin/env bash
# Tuning's parallel efficiency (prints figures; not a timed test): the same CMA-ES run
# of principle against two opponents with 5-minute games, racing off and on, played on
# 1 and on 2 threads, repetitions interleaved (1, 2, 1, 2, ...) because the machine is
# shared and noisy. Efficiency = t(1 thread) / (2 x t(2 threads)), the median over
# repetitions of each adjacent pair's ratio, and from the fastest run at each thread
# count (interference from other work only ever adds time, so the minimums are the
# least disturbed figures). Beside it the machine's own efficiency at the same moments: the same fixed games played as one process, then as two at once
# (two processes share nothing, so anything below 1.0 there is the machine, not us).
# Each run's games.jsonl must be byte-identical across thread counts (determinism).
#   tests/benchmarks/tune_scaling_bench.sh [BUILD_DIR] [REPS] [BUDGET_GAMES]
# defaults: build/release 3 320 (racing off: 5 generations of 8 candidates x 2 pairs x 2
# opponents x 2 games; on: up to 4 pairs a candidate, raced in rounds of 2).
set -euo pipefail
build="${1:-build/release}" reps="${2:-3}" budget="${3:-320}"
pitchlab="$(cd "$build" && pwd)/pitchlab"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
args=(tune --strategy principle --tune k1,halfway_x --against "simurosot_default;counter"
      --population 8 --budget-games "$budget" --minutes 5
      --validation-pairs 0 --seed 7 --quiet)
probe=(match --home principle --away simurosot_default --games 8 --minutes 5 --seed 3 --quiet
       --threads 1)
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { print b - a }'; }
median() { sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

echo "pitchlab tuning scaling: ${budget}-game CMA-ES runs, 5-minute games, $reps repetitions ($(nproc) cores here)"
for mode in off on; do
  extra=(--pairs-per-candidate 2)
  [[ $mode == on ]] && extra=(--racing --pairs-per-candidate 4 --race-round-pairs 2)
  : >"$work/eff_$mode"
  : >"$work/machine_$mode"
  : >"$work/t1_$mode"
  : >"$work/t2_$mode"
  for rep in $(seq 1 "$reps"); do
    declare -A t=()
    for threads in 1 2; do
      out="$work/$mode-$rep-$threads"
      a=$(now)
      "$pitchlab" "${args[@]}" "${extra[@]}" --threads "$threads" --out "$out" >/dev/null
      b=$(now)
      t[$threads]=$(elapsed "$a" "$b")
    done
    cmp -s "$work/$mode-$rep-1/games.jsonl" "$work/$mode-$rep-2/games.jsonl" ||
      { echo "racing $mode: games.jsonl differs between 1 and 2 threads" >&2; exit 1; }
    awk -v a="${t[1]}" -v b="${t[2]}" 'BEGIN { print a / (2 * b) }' >>"$work/eff_$mode"
    echo "${t[1]}" >>"$work/t1_$mode"
    echo "${t[2]}" >>"$work/t2_$mode"
    # The machine right now: one process alone, then two at once.
    a=$(now); "$pitchlab" "${probe[@]}" >/dev/null; b=$(now)
    one=$(elapsed "$a" "$b")
    a=$(now)
    "$pitchlab" "${probe[@]}" >/dev/null & p1=$!
    "$pitchlab" "${probe[@]}" >/dev/null & p2=$!
    wait "$p1" "$p2"
    b=$(now)
    two=$(elapsed "$a" "$b")
    awk -v a="$one" -v b="$two" 'BEGIN { print a / b }' >>"$work/machine_$mode"
    games=$(wc -l <"$work/$mode-$rep-1/games.jsonl")
    printf '  racing %-3s rep %d: %d games, 1 thread %.2f s, 2 threads %.2f s, efficiency %.3f (machine %.3f)\n' \
      "$mode" "$rep" "$games" "${t[1]}" "${t[2]}" "$(tail -1 "$work/eff_$mode")" \
      "$(tail -1 "$work/machine_$mode")"
    unset t
  done
  t1_min=$(sort -g "$work/t1_$mode" | head -1)
  t2_min=$(sort -g "$work/t2_$mode" | head -1)
  printf 'racing %-3s: parallel efficiency %.3f (median of %d), %.3f from the fastest runs (%.2f s / 2 x %.2f s); the machine %.3f\n' \
    "$mode" "$(median <"$work/eff_$mode")" "$reps" \
    "$(awk -v a="$t1_min" -v b="$t2_min" 'BEGIN { print a / (2 * b) }')" "$t1_min" "$t2_min" \
    "$(median <"$work/machine_$mode")"
done

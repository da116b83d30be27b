#!/usr/bin/env bash
# An MPI run gives every output byte for byte as one process does (tests/experiments/run/mpi/).
#   mpi_identity.sh PITCHLAB MPIRUN WORK CASE NP [SAMPLE_TEAM_SO]
# CASE: tournament | sweep | tune | kill_resume. Each runs one process at --threads 2
# (in WORK/one) and `mpirun -np NP` at --threads 1 (in WORK/many), each into its out/
# folder, then compares every file
# (manifest.json without its run-specific lines: wall time, command, threads) and
# what each printed on stdout. kill_resume kills rank 1 of an NP-rank run mid-run,
# checks the failure is reported, resumes with NP - 1 ranks and compares.
set -euo pipefail
pitchlab="$1" mpirun="$2" work="$3" case="$4" np="$5" so="${6:-}"
rm -rf "$work"
mkdir -p "$work"
cd "$work"
mpi=("$mpirun" --allow-run-as-root --oversubscribe)

fail() { echo "FAIL: $*" >&2; exit 1; }

compare() {  # compare DIR_A DIR_B
  local a="$1" b="$2" f n=0
  for f in $(cd "$a" && find . -type f ! -name '*.lock' | sort); do
    [ -f "$b/$f" ] || fail "$b/$f missing"
    if [[ "$f" == *.md ]]; then
      # A report quotes the command that made it (its --threads differs).
      diff <(grep -v '^Command `' "$a/$f") <(grep -v '^Command `' "$b/$f") >/dev/null ||
        fail "$f differs: $(diff "$a/$f" "$b/$f" | head -5)"
    elif [ "$(basename "$f")" = manifest.json ]; then
      # Legitimately run-specific: how long it took, how it was invoked, how many
      # threads it used (run_reproducible_test compares everything else the same way).
      local drop='"(wall_seconds|games_per_second|command|requested|used|seconds|started|finished'"$resumed_keys"')"'
      diff <(grep -Ev "$drop" "$a/$f") <(grep -Ev "$drop" "$b/$f") >/dev/null ||
        fail "$f differs: $(diff <(grep -Ev "$drop" "$a/$f") <(grep -Ev "$drop" "$b/$f") | head -5)"
    else
      cmp -s "$a/$f" "$b/$f" || fail "$f differs between $a and $b"
    fi
    n=$((n + 1))
  done
  [ "$(cd "$b" && find . -type f ! -name '*.lock' | wc -l)" -eq "$n" ] ||
    fail "$b has files $a has not"
  echo "identical: $n files ($a vs $b)"
}

resumed_keys=""  # a resumed run's manifest also says how many games it took from the stream

lines() { [ -f "$1" ] && wc -l <"$1" || echo 0; }

entrants="chaser;wall;idle"
[ -n "$so" ] && entrants="chaser;wall;simurosot(lib=$so)"
case "$case" in
  tournament)
    args=(tournament --entrants "$entrants" --pairs 2 --minutes 0.1 --seed 3 --quiet)
    ;;
  sweep)
    cat >sweep.toml <<'TOML'
kind = "sweep"
seed = 9
pairs = 2
minutes = 0.1
[sweep]
strategy = "principle"
opponents = ["simurosot_default"]
[[sweep.params]]
name = "k1"
min = 0.0
max = 1.0
count = 3
TOML
    args=(run sweep.toml --quiet)
    ;;
  tune)
    # --tune=..., not --tune ...: mpirun takes a separate `--tune` word for its own option.
    args=(tune --strategy principle --tune=k1,swap_margin --against 'simurosot_default;chaser'
          --algorithm cmaes --population 3 --budget-games 60 --pairs-per-candidate 2
          --racing --race-round-pairs 1 --minutes 0.1 --seed 5 --validation-pairs 2 --quiet)
    ;;
  kill_resume)
    args=(tournament --entrants "chaser;wall;idle;principle" --pairs 4 --minutes 1 --seed 4
          --quiet)
    ;;
  *) fail "unknown case $case" ;;
esac

mkdir one many
if [ -f sweep.toml ]; then cp sweep.toml one/ && cp sweep.toml many/; fi
(cd one && "$pitchlab" "${args[@]}" --threads 2 --out out >../one.stdout) ||
  fail "single process failed"

if [ "$case" != kill_resume ]; then
  (cd many && "${mpi[@]}" -np "$np" "$pitchlab" "${args[@]}" --threads 1 --out out \
     >../many.stdout) || fail "mpirun -np $np failed"
  cmp -s one.stdout many.stdout || fail "stdout differs: $(diff one.stdout many.stdout | head -5)"
  compare one/out many/out
  exit 0
fi
cd many

# Kill rank 1 once some games are in the stream.
total=$(($(lines ../one/out/games.jsonl) - 1))
set +e
"${mpi[@]}" -np "$np" "$pitchlab" "${args[@]}" --threads 1 --out out >../many.stdout 2>killed.err &
launcher=$!
set -e
victim=""
for _ in $(seq 1 600); do
  if [ "$(lines out/games.jsonl)" -ge 4 ]; then
    for p in $(pgrep -P "$launcher" || true); do
      if tr '\0' '\n' <"/proc/$p/environ" 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1'; then
        victim=$p
      fi
    done
    [ -n "$victim" ] && break
  fi
  sleep 0.05
done
[ -n "$victim" ] || { kill "$launcher" 2>/dev/null; fail "found no rank 1 to kill"; }
kill -9 "$victim"
set +e
wait "$launcher"
code=$?
set -e
[ "$code" -ne 0 ] || fail "the run with a killed rank exited 0"
grep -Eq "rank 1 .*(signal 9|Killed)|exited on signal 9" killed.err ||
  fail "no message names the killed rank: $(cat killed.err)"
left=$(($(lines out/games.jsonl) - 1))
echo "killed rank 1 (pid $victim): mpirun exit $code, $left of $total games in the stream"
[ "$left" -lt "$total" ] || fail "the run had finished before the kill; nothing to resume"
resume_np=$((np - 1))
"${mpi[@]}" -np "$resume_np" "$pitchlab" "${args[@]}" --threads 1 --out out >../many.stdout ||
  fail "resume with $resume_np ranks failed"
cd ..
# The report line says how many games were resumed; everything else is the same.
diff <(grep -v '^report: ' one.stdout) <(grep -v '^report: ' many.stdout) >/dev/null ||
  fail "stdout differs after resume: $(diff one.stdout many.stdout | head -5)"
resumed_keys="|played|resumed"
compare one/out many/out

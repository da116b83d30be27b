#!/usr/bin/env bash
# MPI benchmark (prints figures; not a timed test): the same tournament at
#   1 rank x 2 threads   and   2 ranks x 1 thread (mpirun -np 2, batches of 1 and 4),
# games/s and the efficiency of the MPI run against the threaded one, rank 0's CPU time
# spent coordinating (messages, the in-order sink, the stream) and messages per game,
# and from those a projection for a cluster: at what size rank 0 becomes the bottleneck
# and what batch size keeps it mostly idle.
#   tests/benchmarks/cluster_bench.sh [BUILD_DIR] [PAIRS] [MINUTES] [NODES] [CORES]
# defaults: build/release 6 2 64 32. Needs a build with MPI (pitchlab --version).
set -euo pipefail
build="${1:-build/release}" pairs="${2:-6}" minutes="${3:-2}" nodes="${4:-64}" cores="${5:-32}"
pitchlab="$(cd "$build" && pwd)/pitchlab"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mpirun=(mpirun --allow-run-as-root --oversubscribe)
args=(tournament --entrants "principle;simurosot_default;chaser" --pairs "$pairs"
      --minutes "$minutes" --seed 11 --quiet)
games=$((pairs * 2 * 3))
now() { date +%s.%N; }

echo "pitchlab cluster benchmark: $games games of $minutes min ($(nproc) cores here)"
"$pitchlab" --version | sed 's/^/  /'

TIMEFORMAT='%R %U %S'
times=$( { time "$pitchlab" "${args[@]}" --threads 2 --out "$work/threads" >/dev/null; } 2>&1 )
threaded=$(echo "$times" | awk -v g=$games '{print g / $1}')
game_cpu=$(echo "$times" | awk -v g=$games '{print ($2 + $3) / g}')  # core-seconds a game

run_mpi() {  # run_mpi BATCH -> "wall stats-line"
  local batch="$1" a b
  a=$(now)
  PITCHLAB_MPI_STATS=1 PITCHLAB_MPI_BATCH="$batch" "${mpirun[@]}" -np 2 "$pitchlab" \
    "${args[@]}" --threads 1 --out "$work/mpi$batch" 2>"$work/stats$batch" >/dev/null
  b=$(now)
  cmp -s "$work/threads/games.jsonl" "$work/mpi$batch/games.jsonl" ||
    { echo "games.jsonl differs from the threaded run" >&2; exit 1; }
  echo "$a $b $(grep 'pitchlab: cluster:' "$work/stats$batch")"
}
field() { echo "$2" | awk -v k="$1" '{for (i = 1; i < NF; ++i) if ($i == k) print $(i + 1)}'; }

m1=$(run_mpi 1)
m4=$(run_mpi 4)
awk -v g=$games -v thr="$threaded" -v nodes="$nodes" -v cores="$cores" \
    -v w1="$(echo "$m1" | awk '{print $2 - $1}')" -v w4="$(echo "$m4" | awk '{print $2 - $1}')" \
    -v c1="$(field rank0_busy_cpu_s "$m1")" -v c4="$(field rank0_busy_cpu_s "$m4")" \
    -v i1="$(field rank0_coordinator_cpu_s "$m1")" -v tgame="$game_cpu" \
    -v s1="$(field messages_sent "$m1")" -v r1="$(field messages_received "$m1")" \
    -v s4="$(field messages_sent "$m4")" -v r4="$(field messages_received "$m4")" \
    -v by1="$(echo "$m1" | sed 's/.*by_rank \[\([^]]*\)\].*/\1/')" '
BEGIN {
  mpi = g / w1
  printf "1 rank  x 2 threads: %.3f games/s\n", thr
  printf "2 ranks x 1 thread : %.3f games/s (batch 1; games by rank: %s), efficiency %.3f\n", mpi, by1, mpi / thr
  printf "2 ranks x 1 thread : %.3f games/s (batch 4), efficiency %.3f\n", g / w4, g / w4 / thr
  m1 = (s1 + r1) / g; m4 = (s4 + r4) / g
  printf "rank 0 coordinating (messages, sink, stream): %.3f ms CPU/game, %.2f messages/game (batch 1); %.3f ms, %.2f (batch 4)\n", 1000 * c1 / g, m1, 1000 * c4 / g, m4
  printf "rank 0 looking for messages while idle: %.2f%% of a core (drops as it gets busier)\n", 100 * (i1 - c1) / w1
  # rank 0 CPU per game = fixed (sink, stream line) + per message x messages per game
  cmsg = (m1 > m4 && c1 > c4) ? (c1 - c4) / g / (m1 - m4) : 0
  cfix = c1 / g - cmsg * m1; if (cfix < 0) cfix = 0
  printf "model: rank 0 = %.4f ms/game + %.4f ms/message; a game costs %.3f core-s\n", 1000 * cfix, 1000 * cmsg, tgame
  P = nodes * cores
  for (b = 1; b <= 64; b *= 4) {
    c0 = cfix + cmsg * 2 / b
    printf "  batch %2d: rank 0 saturates at %.0f cores; at %d x %d = %d cores it is %.1f%% busy\n", b, tgame / c0, nodes, cores, P, 100 * P / tgame * c0
  }
  need = cfix * P / tgame
  printf "at %d cores the per-game work (sink, stream) alone keeps rank 0 %.0f%% busy; it is the bottleneck from %.0f cores on, whatever the batch\n", P, 100 * need, (cfix > 0 ? tgame / cfix : 1e12)
  if (need >= 0.5) {
    printf "no batch size keeps rank 0 half idle at %d cores: longer games or fewer games per second do\n", P
  } else {
    bmin = 2 * cmsg / (0.5 * tgame / P - cfix)
    printf "batch >= %.1f keeps rank 0 at most half busy at %d cores (the default batch is one game per worker thread: %d at %d threads a node, %.0f%% busy)\n", bmin, P, cores, cores, 100 * P / tgame * (cfix + cmsg * 2 / cores)
  }
}'

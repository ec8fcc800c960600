#!/usr/bin/env bash
# OMPL's own ompl_benchmark_statistics (Debian's ompl-demos) reads `bench frontends` logs, of an
# unsharded run and of a merged 2-shard run, into an SQLite database and draws its plot PDF; the
# database holds the runs per planner and the planner names of the bench (queried with sqlite3).
#   ompl_statistics.sh MORPHPLAN SCRATCH
set -euo pipefail
cli=$1 scratch=$2
here=$(cd "$(dirname "$0")" && pwd)
. "$here/bench_args.sh"
stats=$(command -v ompl_benchmark_statistics || true)
[ -n "$stats" ] || { echo "error: ompl_benchmark_statistics: not installed (Debian's ompl-demos)" >&2; exit 1; }
command -v sqlite3 >/dev/null || { echo "error: sqlite3: not installed (Debian's sqlite3)" >&2; exit 1; }
mapfile -t args < <(bench_args frontends)
rm -rf "$scratch" && mkdir -p "$scratch"
"$cli" bench frontends "${args[@]}" --out "$scratch/whole" >/dev/null 2>&1
for i in 1 2; do
  "$cli" bench frontends "${args[@]}" --shard "$i/2" --out "$scratch/shard$i" >/dev/null 2>&1
done
"$cli" bench merge "$scratch/shard1" "$scratch/shard2" --out "$scratch/merged" >/dev/null
runs=4 planners="kinodynamic_astar,ompl_rrtconnect"
check() {  # check DIR: build DIR/frontends.db and DIR/frontends.pdf and query them
  local dir=$1 db=$1/frontends.db
  # The script runs under Debian's interpreter (its shebang); matplotlib's cache goes to scratch.
  MPLCONFIGDIR="$scratch/mpl" "$stats" "$dir/frontends.log" -d "$db" -p >"$dir/stats.out" 2>&1 ||
    { cat "$dir/stats.out" >&2; echo "error: $dir/frontends.log: ompl_benchmark_statistics failed" >&2; exit 1; }
  local names total per experiment
  names=$(sqlite3 "$db" "SELECT group_concat(name, ',') FROM (SELECT name FROM plannerConfigs ORDER BY name);")
  total=$(sqlite3 "$db" "SELECT count(*) FROM runs;")
  per=$(sqlite3 "$db" "SELECT group_concat(n, ',') FROM (SELECT count(*) AS n FROM runs GROUP BY plannerid);")
  experiment=$(sqlite3 "$db" "SELECT name || ' ' || runcount FROM experiments;")
  solved=$(sqlite3 "$db" "SELECT count(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id
                          WHERE p.name = 'kinodynamic_astar' AND r.solved = 1 AND r.correct_solution = 1;")
  echo "$dir: planners $names; runs $total ($per per planner); experiment $experiment; A* solved $solved"
  [ "$names" = "$planners" ] || { echo "error: $db: planners '$names', expected '$planners'" >&2; exit 1; }
  [ "$total" = $((2 * runs)) ] && [ "$per" = "$runs,$runs" ] ||
    { echo "error: $db: $total runs ($per per planner), expected $runs per planner" >&2; exit 1; }
  [ "$experiment" = "morphplan_frontends_pillars $runs" ] || { echo "error: $db: experiment '$experiment'" >&2; exit 1; }
  [ "$solved" -ge 1 ] || { echo "error: $db: no verified A* run" >&2; exit 1; }
  [ "$(head -c 4 "$dir/frontends.pdf")" = "%PDF" ] && [ "$(stat -c %s "$dir/frontends.pdf")" -gt 1000 ] ||
    { echo "error: $dir/frontends.pdf: not a PDF of plots" >&2; exit 1; }
}
check "$scratch/whole"
check "$scratch/merged"
# The merged database holds the unsharded run's data (times aside).
q="SELECT p.name, r.solved, r.status, r.solution_length, r.graph_states FROM runs r
   JOIN plannerConfigs p ON r.plannerid = p.id ORDER BY p.name, r.id;"
diff <(sqlite3 "$scratch/whole/frontends.db" "$q") <(sqlite3 "$scratch/merged/frontends.db" "$q") ||
  { echo "error: the merged database differs from the unsharded one" >&2; exit 1; }

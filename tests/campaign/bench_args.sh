# Small settings of every bench for the campaign tests (a few seconds each); sourced.
# bench_args BENCH -> the arguments after `morphplan bench BENCH`, one per line. Time budgets are
# generous, so that no run's outcome depends on the machine's load (a timeout would make two
# runs differ for a reason that is not the sharding); table1 takes its pipelines from
# $CAMPAIGN_PIPELINES when set (see generous_pipelines).
bench_args() {
  case "$1" in
    table1) printf '%s\n' --runs 3 --seed 5 ${CAMPAIGN_PIPELINES:+--pipelines "$CAMPAIGN_PIPELINES"} ;;
    frontends) printf '%s\n' --runs 4 --seed 3 --preset pillars --length 12 \
      --frontends kinodynamic_astar,ompl_rrtconnect --budget-s 5 ;;
    # geometric only: the NMPC's per-step solver budget is wall time, so its results follow the load.
    figure8) printf '%s\n' --speeds 1.0,1.5,2.0,2.5 --laps 1 --controllers geometric ;;
    collision) printf '%s\n' --samples 300 --n-theta 8,16 --n-l 1,2 --seed 2 ;;
    *) echo "error: $1: unknown bench" >&2; return 2 ;;
  esac
}

# generous_pipelines SRC DIR: the three Table I pipelines with 30/20/60 s budgets, into DIR.
generous_pipelines() {
  mkdir -p "$2"
  for p in shape_adaptive max_size min_size; do
    sed 's|^time_budget_s:.*|time_budget_s: {frontend: 30.0, optimizer: 20.0, total: 60.0}|' \
      "$1/configs/pipelines/$p.yaml" >"$2/$p.yaml"
    grep -q '^time_budget_s: {frontend: 30.0' "$2/$p.yaml" || { echo "error: $p.yaml: no time_budget_s line" >&2; return 1; }
  done
}

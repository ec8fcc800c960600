# Small settings of every bench for the campaign tests (a few seconds each); sourced.
# bench_args BENCH -> the arguments after `morphplan bench BENCH`, one per line.
bench_args() {
  case "$1" in
    table1) printf '%s\n' --runs 3 --seed 5 ;;
    frontends) printf '%s\n' --runs 4 --seed 3 --preset pillars --length 12 \
      --frontends kinodynamic_astar,ompl_rrtconnect --budget-s 5 ;;
    figure8) printf '%s\n' --speeds 1.5,2.0 --laps 1 --controllers geometric,nmpc ;;
    collision) printf '%s\n' --samples 300 --n-theta 8,16 --n-l 1,2 --seed 2 ;;
    *) echo "error: $1: unknown bench" >&2; return 2 ;;
  esac
}

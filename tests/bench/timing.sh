# Timing helpers of the whole-process benchmarks (validate_bench.sh, convert_bench.sh), sourced:
# now (wall clock in seconds), median (of numbers on stdin), time_runs N CMD... (N wall times).
now() { if [ -n "${EPOCHREALTIME:-}" ]; then echo "$EPOCHREALTIME"; else date +%s.%N; fi; }
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
# time_runs N CMD...: prints N wall times (s), one per line; exits 1 if a run fails.
time_runs() {
  local n=$1 i t0 t1; shift
  for ((i = 0; i < n; i++)); do
    t0=$(now)
    "$@" >/dev/null 2>&1 || { echo "bench: '$*' failed" >&2; return 1; }
    t1=$(now)
    echo "$t1 - $t0" | bc -l
  done
}

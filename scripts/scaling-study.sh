#!/usr/bin/env bash
# Scaling study: compute time per strategy and solver versus samples per knot span and versus K (control
# points), on a subset of the kitchen tasks with the default guess. Writes docs/bench/scaling/{scaling.md,
# samples.png,K.png}.
# Usage: scripts/scaling-study.sh [tasks] [methods] [solvers] [runs]
#   (defaults: 0-63:8 subset, spdup3,analytic, slsqp,sqp, 3 runs per task: medians of 24 plans)
set -euo pipefail
cd "$(dirname "$0")/.."
tasks="${1:-0,9,18,27,36,45,54,63}"
methods="${2:-spdup3,analytic}"
solvers="${3:-slsqp,sqp}"
runs="${4:-3}"
out=docs/bench/scaling
bin="${KNOTSPAN_BIN:-./build/apps/knotspan}"
[ -n "${KNOTSPAN_BIN:-}" ] || bash scripts/build.sh >/dev/null
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
row() {  # $1 position in the table, $2 label, $3 extra bench args, $4 solver
  "$bin" bench --methods "$methods" --solver "$4" --tasks "$tasks" --runs "$runs" --guess default $3 \
    --out "$tmp/$2.$4" >/dev/null
  # median compute, gradient, QP and SQP seconds per method and solver from runs.csv (columns by name)
  awk -F, -v label="$2" -v pos="$1" '
     NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
     { key = $col["method"] "/" $col["solver"]; c[key] = c[key] " " $col["compute_s"];
       g[key] = g[key] " " $col["gradient_s"]; q[key] = q[key] " " $col["qp_s"]; s[key] = s[key] " " $col["solver_s"];
       ok[key] += $col["success"]; n[key]++ }
     function med(list,   a, k, i, j, t) { k = split(list, a, " ");
       for (i = 1; i <= k; i++) for (j = i + 1; j <= k; j++) if (a[j] + 0 < a[i] + 0) { t = a[i]; a[i] = a[j]; a[j] = t }
       return k % 2 ? a[(k + 1) / 2] : (a[k / 2] + a[k / 2 + 1]) / 2 }
     END { for (m in c) printf "%d %s %s %.4f %.4f %.4f %.4f %d/%d\n", pos, label, m, med(c[m]), med(g[m]),
                                med(q[m]), med(s[m]), ok[m], n[m] }' \
    "$tmp/$2.$4/runs.csv" >> "$tmp/rows.txt"
}
# One solver at a time over every setting, the quick one first: its K = 16 and K = 32 rows then run minutes,
# not a quarter of an hour, apart (this machine's cores change speed by ~40 % within minutes).
for solver in $(tr ',' '\n' <<< "$solvers" | grep -x sqp; tr ',' '\n' <<< "$solvers" | grep -vx sqp); do
  i=0
  for s in 5 10 20 40; do echo "$solver: samples per span $s" >&2; row $((i++)) "samples=$s" "--samples-per-span $s" "$solver"; done
  for k in 12 16 24 32; do echo "$solver: K $k" >&2; row $((i++)) "K=$k" "-K $k" "$solver"; done
done
sort -k1,1n -k3,3 "$tmp/rows.txt" | cut -d' ' -f2- > "$tmp/table.txt"
ratio() {  # median compute at K=32 over K=16 for method/solver $1
  awk -v m="$1" '$2 == m && $1 == "K=16" { a = $3 } $2 == m && $1 == "K=32" { b = $3 }
                 END { if (a > 0) printf "%.1f", b / a }' "$tmp/table.txt"
}
{
  echo "# Scaling study"
  echo
  echo "Tasks $tasks, $runs runs each, default guess, one thread, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs),"
  echo "$(date -u +%Y-%m-%d), load average before $(cut -d' ' -f1-3 /proc/loadavg) (made by scripts/scaling-study.sh)."
  echo "Median seconds per plan: total compute, gradients, QP subproblems (sqp only; SLSQP's QP is inside"
  echo "NLopt), SQP and the rest; successes."
  echo
  echo "| setting | method/solver | compute | gradients | QP | SQP and the rest | success |"
  echo "|---|---|---|---|---|---|---|"
  awk '{ printf "| %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7 }' "$tmp/table.txt"
  echo
  echo "K = 32 over K = 16 (median compute):"
  for m in ${methods//,/ }; do
    for s in ${solvers//,/ }; do echo "- $m/$s: $(ratio "$m/$s")x"; done
  done
} > "$out/scaling.md"
for axis in samples K; do
  plot="set terminal pngcairo size 800,480 font 'DejaVu Sans,11'; set output '$out/$axis.png'; set logscale xy;"
  plot+="set xlabel '$( [ $axis = samples ] && echo 'samples per knot span' || echo 'control points K')';"
  plot+="set ylabel 'median compute time per plan [s]'; set grid; set key left top; plot "
  first=1
  for m in ${methods//,/ }; do
    for s in ${solvers//,/ }; do
      grep "^$axis=" "$tmp/table.txt" | awk -v m="$m/$s" '$2 == m { split($1, a, "="); print a[2], $3 }' \
        > "$tmp/$axis.$m.$s"
      [ $first = 1 ] || plot+=", "
      plot+="'$tmp/$axis.$m.$s' using 1:2 with linespoints lw 2 title '$m ($s)'"
      first=0
    done
  done
  echo "$plot" | gnuplot
done
cat "$out/scaling.md"

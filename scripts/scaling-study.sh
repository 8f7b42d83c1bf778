#!/usr/bin/env bash
# Scaling study: compute time per strategy versus samples per knot span and versus K (control points), on a
# subset of the kitchen tasks with the default guess. Writes docs/bench/scaling/{scaling.md,samples.png,K.png}.
# Usage: scripts/scaling-study.sh [tasks] [methods]   (defaults: 0-63:8 subset, spdup2,spdup3,analytic)
set -euo pipefail
cd "$(dirname "$0")/.."
tasks="${1:-0,9,18,27,36,45,54,63}"
methods="${2:-spdup2,spdup3,analytic}"
out=docs/bench/scaling
bin="${KNOTSPAN_BIN:-./build/apps/knotspan}"
[ -n "${KNOTSPAN_BIN:-}" ] || bash scripts/build.sh >/dev/null
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
row() {  # $1 label, $2 extra bench args
  "$bin" bench --methods "$methods" --tasks "$tasks" --runs 1 --guess default $2 --out "$tmp/$1" >/dev/null
  # median compute, gradient and SQP seconds per method from runs.csv
  awk -F, -v label="$1" 'NR > 1 { key = $1; c[key] = c[key] " " $7; g[key] = g[key] " " $8; s[key] = s[key] " " $10;
       ok[key] += $5; n[key]++ }
     function med(list,   a, k, i, j, t) { k = split(list, a, " ");
       for (i = 1; i <= k; i++) for (j = i + 1; j <= k; j++) if (a[j] + 0 < a[i] + 0) { t = a[i]; a[i] = a[j]; a[j] = t }
       return k % 2 ? a[(k + 1) / 2] : (a[k / 2] + a[k / 2 + 1]) / 2 }
     END { for (m in c) printf "%s %s %.4f %.4f %.4f %d/%d\n", label, m, med(c[m]), med(g[m]), med(s[m]), ok[m], n[m] }' \
    "$tmp/$1/runs.csv" | sort -k2 >> "$tmp/table.txt"
}
for s in 5 10 20 40; do echo "samples per span $s" >&2; row "samples=$s" "--samples-per-span $s"; done
for k in 12 16 24 32; do echo "K $k" >&2; row "K=$k" "-K $k"; done
{
  echo "# Scaling study"
  echo
  echo "Tasks $tasks, default guess, one thread, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)."
  echo "Median seconds per plan: total compute, gradients, SQP (and the rest); successes."
  echo
  echo "| setting | method | compute | gradients | SQP | success |"
  echo "|---|---|---|---|---|---|"
  awk '{ printf "| %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $5, $6 }' "$tmp/table.txt"
} > "$out/scaling.md"
for axis in samples K; do
  plot="set terminal pngcairo size 800,480 font 'DejaVu Sans,11'; set output '$out/$axis.png'; set logscale xy;"
  plot+="set xlabel '$( [ $axis = samples ] && echo 'samples per knot span' || echo 'control points K')';"
  plot+="set ylabel 'median gradient time per plan [s]'; set grid; set key left top; plot "
  first=1
  for m in ${methods//,/ }; do
    grep "^$axis=" "$tmp/table.txt" | awk -v m="$m" '$2 == m { split($1, a, "="); print a[2], $4 }' > "$tmp/$axis.$m"
    [ $first = 1 ] || plot+=", "
    plot+="'$tmp/$axis.$m' using 1:2 with linespoints lw 2 title '$m'"
    first=0
  done
  echo "$plot" | gnuplot
done
cat "$out/scaling.md"

#!/usr/bin/env bash
# Plots a `simloc coag table --dump-beams` CSV (docs/coag.md, "Diagnosing the prediction errors"):
#   OUT_scatter.png  measured against predicted range per beam, by class (CO, PCO, NCO, UN, unclassified)
#   OUT_top.png      top view of pose POSE: each beam's measured end (dot) joined to its predicted end (line)
# Usage: scripts/experiments/coag_beams_plot.sh BEAMS.csv OUT_PREFIX [POSE]
set -euo pipefail
csv=$1 out=$2 pose=${3:-0}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for c in CO PCO NCO UN unclassified; do
  awk -F, -v c="$c" 'NR > 1 && $2 == c {print $4, $5}' "$csv" > "$tmp/$c.dat"
  # pose POSE: measured end, predicted end (x y), world frame
  awk -F, -v c="$c" -v p="$pose" 'NR > 1 && $2 == c && $1 == p {
      mx = $6 + $4 * $9; my = $7 + $4 * $10; px = $6 + $5 * $9; py = $7 + $5 * $10;
      print mx, my, px - mx, py - my }' "$csv" > "$tmp/$c.top"
  [ -s "$tmp/$c.dat" ] || echo "nan nan" > "$tmp/$c.dat"
  [ -s "$tmp/$c.top" ] || echo "nan nan 0 0" > "$tmp/$c.top"
done
origin=$(awk -F, -v p="$pose" 'NR > 1 && $1 == p {print $6, $7; exit}' "$csv")
gnuplot <<GP
set terminal pngcairo size 900,800
set output "${out}_scatter.png"
set title "measured vs predicted range per beam ($(basename "$csv"))"
set xlabel "measured [m]"; set ylabel "predicted from the true pose [m]"
set xrange [0:31]; set yrange [0:31]; set key left top; set grid
plot x notitle lc rgb "black", \
  "$tmp/unclassified.dat" u 1:2 w p pt 7 ps 0.3 lc rgb "#999999" t "unclassified 0 deg", \
  "$tmp/NCO.dat" u 1:2 w p pt 7 ps 0.5 lc rgb "red" t "NCO", \
  "$tmp/UN.dat" u 1:2 w p pt 7 ps 0.5 lc rgb "orange" t "UN", \
  "$tmp/PCO.dat" u 1:2 w p pt 7 ps 0.5 lc rgb "blue" t "PCO", \
  "$tmp/CO.dat" u 1:2 w p pt 7 ps 0.5 lc rgb "#00aa00" t "CO"
set output "${out}_top.png"
set title "pose $pose: measured end (dot) -> predicted end (line end); robot at +"
set xlabel "x [m]"; set ylabel "y [m]"; set size ratio -1; unset xrange; unset yrange
plot "$tmp/CO.top" u 1:2:3:4 w vectors nohead lc rgb "#00aa00" t "CO", \
  "$tmp/CO.top" u 1:2 w p pt 7 ps 0.6 lc rgb "#00aa00" notitle, \
  "$tmp/PCO.top" u 1:2:3:4 w vectors nohead lc rgb "blue" t "PCO", \
  "$tmp/PCO.top" u 1:2 w p pt 7 ps 0.6 lc rgb "blue" notitle, \
  "$tmp/NCO.top" u 1:2:3:4 w vectors nohead lc rgb "red" t "NCO", \
  "$tmp/NCO.top" u 1:2 w p pt 7 ps 0.6 lc rgb "red" notitle, \
  "$tmp/unclassified.top" u 1:2 w p pt 7 ps 0.3 lc rgb "#999999" t "unclassified (measured)", \
  "< echo '$origin'" u 1:2 w p pt 1 ps 3 lw 2 lc rgb "black" notitle
GP
echo "wrote ${out}_scatter.png ${out}_top.png"

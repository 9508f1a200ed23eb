# Escape time vs desired speed in Helbing, Farkas & Vicsek's escape-panic room ("faster is slower").
# Paths and the published minimum come from workflow/rules/helbing.smk with -e:
#   gnuplot -e 'datafile="data/helbing.csv"; runsfile="data/helbing_runs.csv"; fitfile="data/helbing_fit.csv";
#               minfile="data/helbing_minimum.csv"; published_v0="1.5"; level="95";
#               plottitle="..."; pdf="figures/out/helbing.pdf"; png="figures/out/helbing.png"' figures/helbing.gp
# Filled points: the mean over the runs that got that far, with the 95 % t-interval of the mean
# (data/helbing.csv; no bar with one run); small open points: the runs (data/helbing_runs.csv).
# T_k (the ceil(0.9 N)-th exit, T_180 for N = 200) and T_all (the last exit) are drawn a little
# apart in v0 so that their bars do not overlap. Dashed vertical line: Helbing's minimum
# (config/published.yaml, helbing_escape_panic.v0_min). Thick lines: the parabolas in ln v0 fitted
# over the window around each minimum (data/helbing_fit.csv); the bars at the bottom: the fitted minimum's
# position with its bootstrap interval (data/helbing_minimum.csv, row 1 T_k, row 2 T_all; none where the
# fit has no minimum in its window); both apart in v0 as their escape time's points are.
set datafile separator comma
set datafile missing ""
set datafile columnheaders
stats datafile using "k" nooutput
k = int(STATS_max)
pv = published_v0 + 0
stats runsfile using "last_exit" nooutput
ybar = 0.05 * STATS_max  # the interval bars' height: T_k at ybar, T_all at 2 ybar

set logscale x
set xlabel "desired speed v_0 (m/s)"
set ylabel "escape time (s after the exit opened)"
set key top center box opaque
set grid xtics ytics mxtics lc rgb "#dddddd"
set xtics (0.5, 0.8, 1, 1.5, 2, 3, 4, 5, 7, 10)
set autoscale fix
set offsets graph 0.06, graph 0.06, graph 0.08, 0
set yrange [0:*]
set title plottitle noenhanced font ",11"
set arrow 1 from pv, graph 0 to pv, graph 1 nohead dt 2 lw 1.5 lc rgb "#555555" back
set label 1 sprintf("Helbing et al. 2000: minimum near v_0 ≈ %g m/s", pv) at pv, graph 0.16 \
    offset 0.6, 0 left font ",9" tc rgb "#555555" front
left = 0.975
right = 1.025
tk_title = sprintf("T_{%d} (the %dth exit)", k, k)

do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo enhanced color size 5in,3.6in font "Helvetica,10"
    set output pdf
  } else {
    set terminal pngcairo enhanced color size 900,650 font "Helvetica,12"
    set output png
  }
  plot runsfile using (column("v0") * left):"Tk" with points pt 6 ps 0.7 lc rgb "#6baed6" notitle, \
       runsfile using (column("v0") * right):"Tall" with points pt 4 ps 0.7 lc rgb "#fd8d3c" notitle, \
       datafile using (column("v0") * left):"Tk_mean":"Tk_lo":"Tk_hi" \
         with yerrorbars pt 7 ps 0 lw 1.2 lc rgb "#1f77b4" notitle, \
       datafile using (column("v0") * right):"Tall_mean":"Tall_lo":"Tall_hi" \
         with yerrorbars pt 5 ps 0 lw 1.2 lc rgb "#d62728" notitle, \
       datafile using (column("v0") * left):"Tk_mean" with linespoints pt 7 ps 0.9 lw 1.2 \
         lc rgb "#1f77b4" title tk_title, \
       datafile using (column("v0") * right):"Tall_mean" with linespoints pt 5 ps 0.9 lw 1.2 \
         lc rgb "#d62728" title "T_{all} (the last exit)", \
       fitfile using (column("v0") * left):"Tk" with lines lw 3 lc rgb "#1f77b4" \
         title "parabolas in ln v_0 near the minimum", \
       fitfile using (column("v0") * right):"Tall" with lines lw 3 lc rgb "#d62728" notitle, \
       minfile every ::0::0 using (column("v0_min") * left):(ybar):(column("v0_lo") * left):(column("v0_hi") * left) with xerrorbars pt 7 ps 0.9 lw 2 \
         lc rgb "#1f77b4" title sprintf("their minimum, %g %% bootstrap interval", level + 0), \
       minfile every ::1::1 using (column("v0_min") * right):(2 * ybar):(column("v0_lo") * right):(column("v0_hi") * right) with xerrorbars pt 5 ps 0.9 lw 2 \
         lc rgb "#d62728" notitle
  set output
}

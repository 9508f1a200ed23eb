# Result-level work-precision (issue 5): for each Table 1 aspect-1.1 scene, |bias| of the flow rate
# against the fine-dt reference (Verlet, points with the stderr of the difference) and the statistical
# stderr of Q (dt varied: filled; window varied at the default dt: open), against run time, log-log.
#   gnuplot -e 'datafile="data/numerics_result.csv"; profile="quick"; pdf="..."; png="..."' figures/numerics_result.gp
set datafile separator comma
set logscale xy
set grid xtics ytics lc rgb "#dddddd"
set key top right font ",8"
set xlabel "run time (s, wall clock, one run)"
set ylabel "error of Q (1/s)"
models = "granular pedestrian"
do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo enhanced color size 7in,3in font "Helvetica,9"
    set output pdf
  } else {
    set terminal pngcairo enhanced color size 1400,600 font "Helvetica,11"
    set output png
  }
  set multiplot layout 1, 2 title sprintf("flow-rate error vs run time, Verlet [%s profile]", profile) noenhanced
  do for [m = 1:2] {
    M = word(models, m)
    set title M
    plot datafile using (strcol("kind") eq "dt" && strcol("model") eq M && column("bias") != 0 ? column("wall") : NaN):(abs(column("bias")) > 0 ? abs(column("bias")) : NaN):"bias_err" \
           with yerrorbars pt 7 lc rgb "#d62728" title "|bias| vs reference dt (dt varied)", \
         datafile using (strcol("kind") eq "dt" && strcol("model") eq M ? column("wall") : NaN):"se" \
           with linespoints pt 5 lc rgb "#1f77b4" title "stderr (dt varied)", \
         datafile using (strcol("kind") eq "window" && strcol("model") eq M ? column("wall") : NaN):"se" \
           with linespoints pt 4 dt 2 lc rgb "#1f77b4" title "stderr (window varied)"
  }
  unset multiplot
  set output
}

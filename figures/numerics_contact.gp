# Contact-level work-precision (issue 5): error of one collision against steps per contact time
# (xaxis="steps") or against the median wall-clock time per collision (xaxis="wall"), log-log, one
# line per integrator; six panels: e and t_c of the head-on collisions, rebound angle of the oblique.
#   gnuplot -e 'datafile="data/numerics_collisions.csv"; xaxis="steps"; profile="quick"; pdf="..."; png="..."' figures/numerics_contact.gp
set datafile separator comma
set logscale xy
set format y "10^{%L}"
set format x "10^{%L}"
set grid xtics ytics lc rgb "#dddddd"
set key top right font ",7"
schemes = "verlet euler gear5"
cases = "headon_undamped headon_damped headon_undamped headon_damped oblique_stick oblique_slide"
metrics = "err_e err_e err_tc err_tc err_angle err_angle"
titles = "'e, head-on, {/Symbol g}_n = 0' 'e, head-on, {/Symbol g}_n = 40 1/s' 't_c (relative), head-on, {/Symbol g}_n = 0' 't_c (relative), head-on, {/Symbol g}_n = 40 1/s' 'rebound angle (deg), oblique 20° (sticks)' 'rebound angle (deg), oblique 60° (slides)'"
xcol = xaxis eq "wall" ? "wall_per_collision_s" : "steps_per_tc"
set xlabel (xaxis eq "wall" ? "wall-clock time per collision (s)" : "steps per contact time t_c/dt")
set ylabel "mean |error|"
do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo enhanced color size 7in,4.6in font "Helvetica,8"
    set output pdf
  } else {
    set terminal pngcairo enhanced color size 1400,920 font "Helvetica,11"
    set output png
  }
  set multiplot layout 2, 3 title sprintf("collision error vs %s [%s profile]", xaxis eq "wall" ? "run time" : "steps per t_c", profile) noenhanced
  do for [p = 1:6] {
    C = word(cases, p)
    M = word(metrics, p)
    set title word(titles, p)
    plot for [s = 1:3] datafile using (strcol("case") eq C && strcol("scheme") eq word(schemes, s) ? column(xcol) : NaN):(column(M) > 0 ? column(M) : NaN) \
      with linespoints pt s ps 0.6 lw 1.5 title word(schemes, s)
  }
  unset multiplot
  set output
}

# Fig. 1: snapshot of the pedestrian model in the bunker; contact forces as black lines between
# the centres of the particles in contact, the line width growing linearly with the force.
#   gnuplot -e 'shapes="data/fig1_shapes.dat"; forces="data/fig1_forces.dat"; walls="data/fig1_walls.dat";
#               info="data/fig1_info.gp"; pdf="figures/out/fig1.pdf"; png="figures/out/fig1.png"' figures/fig1.gp
load info                     # fig1title, fig1fmax (N), fig1classes
set size ratio -1
set xlabel "x (m)"
set ylabel "y (m)"
set title fig1title noenhanced font ",10"
set key off
# Frame the particles (the empty upper part of the bunker is left out); walls are clipped.
stats shapes using 1:2 nooutput
set xrange [STATS_min_x - 0.4 : STATS_max_x + 0.4]
set yrange [STATS_min_y - 0.4 : STATS_max_y + 0.8]
lw(c) = 0.4 + 0.75 * c        # line width of force class c = floor(classes * f / f_max)
set label 1 sprintf("line width ∝ contact force, thickest: %.3g N", fig1fmax) \
    at graph 0.02, graph 0.97 front font ",9" noenhanced
do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo enhanced color size 5in,5in font "Helvetica,10"
    set output pdf
  } else {
    set terminal pngcairo enhanced color size 900,900 font "Helvetica,12"
    set output png
  }
  plot shapes using 1:2 with filledcurves closed fc rgb "#f6dcb4" fs solid 1.0 border lc rgb "#b08850", \
       walls using 1:2:3:4 with vectors nohead lw 3 lc rgb "#555555", \
       for [c = 0:fig1classes - 1] forces using 1:($6 == c ? $2 : NaN):3:4 \
         with vectors nohead lw lw(c) lc rgb "black"
  set output
}

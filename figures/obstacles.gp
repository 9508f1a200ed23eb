# Obstacles before the exit (workflow/studies/obstacles/): two figures, one per `panel`.
#   gnuplot -e 'panel="q"; pointsfile="data/obstacles.csv"; clogfile="data/obstacles_clogging.csv";
#               series="granular:3:0.5 ..."; zuriguel=100; plottitle="..."; pdf="..."; png="..."' figures/obstacles.gp
# q:        Q/Q0 (error bars: the propagated SE), phi_c/phi_c0 and v_c/v_c0 against h/D, one line per series
#           (model:D/d:size); the obstacle-free point is 1 (h = infinity, not drawn).
# clogging: the mean avalanche size <s> (exits per clog) and the reduction factor R of the clog rate with its
#           interval against h/D at the clogging width, every size; Zuriguel's ~100 dashed.
# loads:    (loadsfile="data/obstacles_loads.csv", one row per scene) the largest load at the door and the share
#           of people at risk (in danger or worse, Fig. 2d's bands) without and with the column, +- SE.
set datafile separator comma
set datafile missing ""
set datafile columnheaders
set grid lc rgb "#dddddd"
set key outside right top font ",7" noenhanced
zuriguel = exists("zuriguel") ? real(zuriguel) : 100   # given as a string by the rule
n = words(series)
sel(i) = strcol("series") eq word(series, i)
colour(i) = word("#1f77b4 #d62728 #2ca02c #ff7f0e #9467bd #8c564b #e377c2 #7f7f7f #bcbd22 #17becf", (i - 1) % 10 + 1)
finite(x) = (x == x && abs(x) < 1e300) ? x : NaN

do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo enhanced color size 6.5in,2.8in font "Helvetica,9"
    set output pdf
  } else {
    set terminal pngcairo enhanced color size 1300,560 font "Helvetica,11"
    set output png
  }
  if (panel eq "loads") {
    set multiplot layout 1, 2 title plottitle noenhanced
    unset xlabel
    set xrange [-0.5:*]
    set offsets 0, 0.5, 0, 0
    set xtics rotate by 20 right font ",8" noenhanced
    set key top right font ",7"
    set boxwidth 0.35
    set style fill solid 0.6 border -1
    set ylabel "largest load at the door (kN)"
    set yrange [0:*]
    plot loadsfile using (column(0) - 0.18):(column("door_max_none") / 1e3):(column("door_max_none_se") / 1e3):xtic(strcol("label")) \
           with boxerrorbars lc rgb "#1f77b4" title "no column", \
         loadsfile using (column(0) + 0.18):(column("door_max_column") / 1e3):(column("door_max_column_se") / 1e3) \
           with boxerrorbars lc rgb "#d62728" title "column"
    set ylabel "people at risk (%): in danger or worse"
    plot loadsfile using (column(0) - 0.18):(100 * column("share_risk_none")):(100 * column("share_risk_none_se")):xtic(strcol("label")) \
           with boxerrorbars lc rgb "#1f77b4" title "no column", \
         loadsfile using (column(0) + 0.18):(100 * column("share_risk_column")):(100 * column("share_risk_column_se")) \
           with boxerrorbars lc rgb "#d62728" title "column"
    unset multiplot
    set output
    continue
  }
  set xlabel "h/D"
  set xrange [0.5:3.5]
  if (panel eq "q") {
    # three panels of one width, the series' key to their right (outside the last panel it narrowed that panel)
    set multiplot layout 1, 3 title plottitle noenhanced margins 0.07, 0.84, 0.16, 0.86 spacing 0.07
    set key at screen 0.995, 0.86 right top font ",7" noenhanced
    set ylabel "Q / Q_0"
    plot for [i = 1:n] pointsfile using (sel(i) ? column("h") : NaN):"ratio":"ratio_se" \
           with yerrorlines pt 7 ps 0.5 lc rgb colour(i) notitle, 1 with lines dt 2 lc rgb "#555555" notitle
    set ylabel "φ_c / φ_{c0}"
    plot for [i = 1:n] pointsfile using (sel(i) ? column("h") : NaN):"phi_ratio" \
           with linespoints pt 7 ps 0.5 lc rgb colour(i) notitle, 1 with lines dt 2 lc rgb "#555555" notitle
    set ylabel "v_c / v_{c0}"
    plot for [i = 1:n] pointsfile using (sel(i) ? column("h") : NaN):"v_ratio" \
           with linespoints pt 7 ps 0.5 lc rgb colour(i) title word(series, i), \
         1 with lines dt 2 lc rgb "#555555" notitle
    unset multiplot
  } else {
    set multiplot layout 1, 2 title plottitle noenhanced
    set ylabel "<s> (exits per clog)"
    set logscale y
    # the sizes side by side: h/D shifted by 0.1 (size - 0.75)
    plot clogfile using (strcol("size") eq "" ? NaN : column("h") + 0.1 * (column("size") - 0.75)):(finite(column("s_mean"))) \
           with points pt 7 ps 0.6 lc rgb "#1f77b4" title "with an obstacle", \
         clogfile using (strcol("size") eq "" ? 0.6 : NaN):(finite(column("s_mean"))) \
           with points pt 5 ps 0.8 lc rgb "black" title "none (drawn at h/D = 0.6)"
    set ylabel "R (clog rate none / obstacle)"
    set yrange [0.01:1000]
    plot clogfile using (strcol("size") eq "" ? NaN : column("h") + 0.1 * (column("size") - 0.75)):(finite(column("R"))):(finite(column("R_lo"))):(finite(column("R_hi"))) \
           with yerrorbars pt 7 ps 0.6 lc rgb "#d62728" title "R [interval]", \
         zuriguel + 0 * x with lines dt 2 lc rgb "#555555" title "Zuriguel et al. (~100)", \
         1 with lines lc rgb "#aaaaaa" notitle
    unset logscale y
    set autoscale y
    unset multiplot
  }
  set output
}

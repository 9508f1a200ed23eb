# Why the flow rates are what they are (workflow/studies/flowrates.py): three figures, one per `panel`.
#   gnuplot -e 'panel="profiles"; profilesfile="data/flowrates_profiles.csv"; centrefile="data/flowrates_centre.csv";
#               collapsefile="data/flowrates_collapse.csv"; series="fig2a:0 fig2a:0.5 ..."; plottitle="...";
#               pdf="figures/out/flowrates_profiles.pdf"; png="figures/out/flowrates_profiles.png"' figures/flowrates.gp
# profiles: v/v_c and phi/phi_c against x/R along the exit line, every width of every series (points), with
#           Janda's sqrt(1 - (x/R)^2) (line).
# centre:   v_c / sqrt(2 g R) (granular) or v_c / v0 (pedestrian), and phi_c, against D/d.
# collapse: Q / (Janda's fitted form C (1 - a1 e^{-D/2 a2 d}) (D/d)^{3/2}) against D/d, error bars from Q's.
set datafile separator comma
set datafile missing ""
set datafile columnheaders
set grid lc rgb "#dddddd"
set key outside right top font ",8" noenhanced
n = words(series)
sel(i) = (strcol("experiment") . ":" . strcol("value")) eq word(series, i)
colour(i) = word("#1f77b4 #d62728 #2ca02c #ff7f0e #9467bd #8c564b #e377c2 #7f7f7f #bcbd22 #17becf", (i - 1) % 10 + 1)

do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo enhanced color size 6.5in,3in font "Helvetica,9"
    set output pdf
  } else {
    set terminal pngcairo enhanced color size 1200,550 font "Helvetica,11"
    set output png
  }
  if (panel eq "collapse") {
    set title plottitle noenhanced
    set xlabel "D/d"
    set ylabel "Q / Janda's fitted form"
    # fixed ranges: a profile whose series have no converged Janda fit (it needs 4 exit widths) has none
    set logscale x
    set xrange [2:16]
    set yrange [0.7:1.3]
    plot for [i = 1:n] collapsefile using (sel(i) ? column("D_over_d") : NaN):"ratio":"err" \
           with yerrorbars pt 7 ps 0.6 lc rgb colour(i) title word(series, i), \
         1 with lines dt 2 lc rgb "#555555" title "1"
  } else {
    set multiplot layout 1, 2 title plottitle noenhanced
    if (panel eq "profiles") {
      set xlabel "x/R"
      set xrange [-1.5:1.5]
      set yrange [0:1.4]
      set ylabel "v_y / v_c"
      plot for [i = 1:n] profilesfile using (sel(i) ? column("x_over_R") : NaN):"v_over_v_c" \
             with points pt 7 ps 0.3 lc rgb colour(i) notitle, \
           (abs(x) < 1 ? sqrt(1 - x * x) : 0) with lines lw 2 lc rgb "black" title "√(1 - (x/R)^2)"
      set ylabel "φ / φ_c"
      plot for [i = 1:n] profilesfile using (sel(i) ? column("x_over_R") : NaN):"phi_over_phi_c" \
             with points pt 7 ps 0.3 lc rgb colour(i) title word(series, i), \
           (abs(x) < 1 ? sqrt(1 - x * x) : 0) with lines lw 2 lc rgb "black" notitle
    } else {
      set xlabel "D/d"
      set logscale x
      set xrange [2:16]
      set ylabel "v_c / √(2gR) (granular), v_c / v_0 (pedestrian)"
      plot for [i = 1:n] centrefile using (sel(i) ? column("D_over_d") : NaN):\
             (strcol("model") eq "granular" ? column("v_c_over_free_fall") : column("v_c_over_v0")) \
             with linespoints pt 7 ps 0.6 lc rgb colour(i) notitle
      set ylabel "φ_c"
      plot for [i = 1:n] centrefile using (sel(i) ? column("D_over_d") : NaN):"phi_c" \
             with linespoints pt 7 ps 0.6 lc rgb colour(i) title word(series, i)
    }
    unset multiplot
  }
  set output
}

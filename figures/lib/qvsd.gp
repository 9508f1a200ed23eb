# Shared body of the Q vs D/d figures (fig2a.gp, fig2b.gp, fig2c.gp, sweep.gp), loaded by them.
# Needs (strings, from gnuplot -e): datafile (data/<exp>.csv), curvefile (data/<exp>_fitcurves.csv),
# series (the values of the swept parameter, space separated), label, plottitle, pdf, png.
# Points: mean flow rate over seeds with error bars Q_err (the larger of the standard error across
# seeds and within runs); dashed: the weighted plain power-law fit Q = C (D/d)^beta; dotted: the
# Beverloo form Q = C (D/d - k)^beta.
set datafile separator comma
set datafile missing ""
set logscale xy
set xlabel "normalised exit width D/d"
set ylabel "flow rate Q (particles/s)"
set key top left box opaque
set grid xtics ytics mxtics mytics lc rgb "#dddddd"
set xtics (2, 3, 4, 5, 6, 7, 8, 10, 12, 15, 20)
set ytics (0.5, 1, 2, 3, 5, 7, 10, 15, 20, 30, 50, 70, 100, 150, 200, 300, 500)
set mytics 10
set autoscale fix
set offsets graph 0.05, graph 0.05, graph 0.08, graph 0.08
set title plottitle noenhanced font ",11"
n = words(series)
keytitle(i) = sprintf("%s = %s", label, word(series, i))
array pt_[8] = [7, 5, 9, 11, 13, 15, 4, 6]

do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo enhanced color size 5in,3.6in font "Helvetica,10"
    set output pdf
  } else {
    set terminal pngcairo enhanced color size 900,650 font "Helvetica,12"
    set output png
  }
  plot for [i = 1:n] datafile \
         using (strcol("value") eq word(series, i) ? column("D_over_d") : NaN):"Q_mean":"Q_err" \
         with yerrorbars lc i pt pt_[(i - 1) % 8 + 1] ps 0.8 lw 1.2 title keytitle(i) noenhanced, \
       for [i = 1:n] curvefile \
         using (strcol("group") eq word(series, i) && strcol("model") eq "power" ? column("x") : NaN):"y" \
         with lines lc i dt 2 lw 1.2 notitle, \
       for [i = 1:n] curvefile \
         using (strcol("group") eq word(series, i) && strcol("model") eq "beverloo" ? column("x") : NaN):"y" \
         with lines lc i dt 3 lw 1.0 notitle, \
       NaN with lines lc "black" dt 2 lw 1.2 title "fit C (D/d)^β", \
       NaN with lines lc "black" dt 3 lw 1.0 title "fit C (D/d - k)^β"
  set output
}

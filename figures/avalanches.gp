# Avalanches between clogs (workflow/studies/avalanches.py): the mean avalanche size <s> against D/d per model
# (points with their intervals; lines Janda's ln <s> = ln A + C (D/d)^2 fitted to them), and per model the CCDF
# P(s' >= s) of the sizes against s/<s>, one colour per width, beside exp(-s/<s>).
#   gnuplot -e 'pointsfile="data/avalanches.csv"; ccdffile="data/avalanches_ccdf.csv"; fitsfile="data/avalanches_fits.csv";
#               models="granular-mu0 ..."; labels="disks_μ_=_0 ..."; series="granular-mu0:2.5 ...";
#               plottitle="..."; pdf="figures/out/avalanches.pdf"; png="figures/out/avalanches.png"' figures/avalanches.gp
set datafile separator comma
set datafile missing ""
set datafile columnheaders
set grid lc rgb "#dddddd"
set key noenhanced font ",8"
n = words(models)
label(i) = system(sprintf("echo '%s' | tr _ ' '", word(labels, i)))
colour(i) = word("#1f77b4 #d62728 #2ca02c #ff7f0e #9467bd #8c564b #e377c2 #7f7f7f", (i - 1) % 8 + 1)
widths_of(m) = system(sprintf("echo '%s' | tr ' ' '\\n' | grep '^%s:' | cut -d: -f2 | tr '\\n' ' '", series, m))

do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo enhanced color size 6.5in,5in font "Helvetica,9"
    set output pdf
  } else {
    set terminal pngcairo enhanced color size 1200,920 font "Helvetica,11"
    set output png
  }
  set multiplot layout 2, 2 title plottitle noenhanced
  set title "mean avalanche size" noenhanced
  set xlabel "D/d"
  set ylabel "<s> (exits between clogs)" noenhanced
  set logscale y
  set xrange [2:5]
  set yrange [0.5:*]
  set key top left
  plot for [i = 1:n] pointsfile using (strcol("model") eq word(models, i) ? column("D_over_d") : NaN):"s_mean":"s_lo":"s_hi" \
         with yerrorbars pt 7 ps 0.7 lc rgb colour(i) title label(i), \
       for [i = 1:n] fitsfile using (strcol("model") eq word(models, i) ? column("D_over_d") : NaN):"s_fit" \
         with lines lw 1.5 lc rgb colour(i) notitle, \
       1 with lines dt 2 lc rgb "#888888" title "s = 1"
  set xlabel "s / <s>" noenhanced
  set ylabel "P(s' >= s)" noenhanced
  # fixed ranges: a model without complete avalanches has only the reference line (and 100 exponential sizes
  # reach s/<s> of about ln 100 = 4.6, P = 0.01)
  set xrange [0:7]
  set yrange [1e-3:1.5]
  set format y "10^{%L}"
  set key top right
  do for [i = 1:n] {
    set title sprintf("sizes: %s", label(i)) noenhanced
    ws = widths_of(word(models, i))
    plot for [j = 1:words(ws)] ccdffile \
           using ((strcol("series") eq word(models, i) . ":" . word(ws, j)) ? column("s_over_mean") : NaN):"ccdf" \
           with points pt 7 ps 0.5 lc rgb colour(j) title sprintf("D/d = %s", word(ws, j)), \
         exp(-x) with lines lw 1.5 lc rgb "black" title "exp(-s/<s>)"
  }
  unset multiplot
  set output
}

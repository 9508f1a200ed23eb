# The local slope d ln Q / d ln (D/d) of every fitted series against D/d (workflow/scripts/local_slopes.py):
#   gnuplot -e 'datafile="data/local_slopes.csv"; series="fig2a:0 fig2a:0.5 ..."; profile="quick"; pdf="..."; png="..."'
# points: between neighbouring widths, with their 95 % interval; lines: the Beverloo fit's slope beta x / (x - k)
# at the same x (a plain power law is a constant); dashed: Beverloo's 3/2 and the paper's pedestrian 1.9.
set datafile separator comma
set datafile missing ""
set datafile columnheaders
set grid lc rgb "#dddddd"
set key outside right top font ",7" noenhanced
n = words(series)
sel(i) = strcol("series") eq word(series, i)
colour(i) = word("#1f77b4 #d62728 #2ca02c #ff7f0e #9467bd #8c564b #e377c2 #7f7f7f #bcbd22 #17becf", (i - 1) % 10 + 1)
do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo enhanced color size 6.5in,3.0in font "Helvetica,9"
    set output pdf
  } else {
    set terminal pngcairo enhanced color size 1300,600 font "Helvetica,11"
    set output png
  }
  set title sprintf("Local exponent d ln Q / d ln (D/d) between neighbouring widths [%s profile]", profile) noenhanced
  set xlabel "D/d (geometric mean of the two widths)"
  set ylabel "local slope"
  set yrange [-1:5]
  plot for [i = 1:n] datafile using (sel(i) ? column("x") * (1 + 0.01 * (i - n / 2.0)) : NaN):"slope":"lo":"hi" \
         with yerrorbars pt 7 ps 0.5 lc rgb colour(i) title word(series, i), \
       for [i = 1:n] datafile using (sel(i) ? column("x") : NaN):"beverloo_slope" with lines lc rgb colour(i) notitle, \
       1.5 with lines dt 2 lc rgb "#555555" title "3/2 (Beverloo)", \
       1.9 with lines dt 3 lc rgb "#000000" title "1.9 (paper, pedestrians)"
  set output
}

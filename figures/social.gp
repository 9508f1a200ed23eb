# The paper's model with and without social repulsion: the flow rate Q (what = "q", steady runs with
# re-injection) or the escape time T_k of a finite crowd (what = "evac") against the desired speed v0,
# one panel per way of raising the desire (paper: g fixed, drag g/v0; helbing: tau fixed, g = v0/tau).
# Paths and the design come from workflow/rules/social.smk with -e:
#   gnuplot -e 'datafile="data/social.csv"; what="q"; aspects="2"; mus="0.3 0"; reps="none social";
#               desires="paper helbing"; widths="3"; plottitle="..."; pdf="..."; png="..."' figures/social.gp
# Series: red = with repulsion, blue = without; solid = first mu of the config, dashed = the others;
# point type by aspect ratio, shade by exit width. Error bars: Q_err (data/social.csv; the larger of the
# seed scatter and the block error), T_k: the 95 % t-interval (none with one run).
set datafile separator comma
set datafile missing ""
set datafile columnheaders
set logscale x
set xlabel "desired speed v_0 (m/s)"
if (what eq "q") { set ylabel "flow rate Q (1/s)"; ycol = "Q_mean" } else { set ylabel "escape time T_k (s after the exit opened)"; ycol = "Tk_mean" }
set yrange [0:*]
set offsets graph 0.06, graph 0.06, graph 0.08, 0
set grid xtics ytics lc rgb "#dddddd"
set xtics (1, 1.5, 2, 3, 4, 6, 8, 10)
set key top left font ",8" spacing 0.9

match(a, m, r, d, w) = strcol("aspect") eq a && strcol("mu") eq m && strcol("rep") eq r && strcol("desire") eq d && strcol("D") eq w
dash(i) = i == 1 ? 1 : 2
ptype(i) = i == 1 ? 7 : 5
colour(r, iw) = r eq "social" ? (iw == 1 ? "#d62728" : "#ff9896") : (iw == 1 ? "#1f77b4" : "#9ecae1")

do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo enhanced color size 7.5in,3.4in font "Helvetica,10"
    set output pdf
  } else {
    set terminal pngcairo enhanced color size 1300,600 font "Helvetica,12"
    set output png
  }
  set multiplot layout 1, words(desires) title plottitle noenhanced font ",11"
  do for [id = 1:words(desires)] {
    d = word(desires, id)
    set title (d eq "paper" ? "desire: paper (g fixed, drag g/v_0)" : "desire: Helbing ({/Symbol t} fixed, g = v_0/{/Symbol t})")
    plot for [ia = 1:words(aspects)] for [im = 1:words(mus)] for [ir = 1:words(reps)] for [iw = 1:words(widths)] \
           datafile using (match(word(aspects, ia), word(mus, im), word(reps, ir), d, word(widths, iw)) ? column("v0") : NaN) \
           :(column(ycol)) with linespoints lw 1.3 dt dash(im) pt ptype(ia) ps 0.8 \
           lc rgb colour(word(reps, ir), iw) \
           title sprintf("%s, {/Symbol m}=%s, a=%s, D/d=%s", word(reps, ir) eq "social" ? "repulsion" : "contacts only", \
                         word(mus, im), word(aspects, ia), word(widths, iw)), \
         for [ia = 1:words(aspects)] for [im = 1:words(mus)] for [ir = 1:words(reps)] for [iw = 1:words(widths)] \
           datafile using (match(word(aspects, ia), word(mus, im), word(reps, ir), d, word(widths, iw)) ? column("v0") : NaN) \
           :(column(ycol)) \
           :(what eq "q" ? column("Q_mean") - column("Q_err") : column("Tk_lo")) \
           :(what eq "q" ? column("Q_mean") + column("Q_err") : column("Tk_hi")) \
           with yerrorbars pt 0 lw 1 lc rgb colour(word(reps, ir), iw) notitle
  }
  unset multiplot
  set output
}

# Time lapses between consecutive exits: their complementary CDF P(Delta t >= x) (Kaplan-Meier, the
# censored last lapses of stopped runs included) on log-log axes, with the fitted power-law tail
# (dashed, from Delta t_min on) and its exponent alpha in the key. Three panels: Helbing's room, the
# paper's model, the granular silo. Data: workflow/scripts/clogging.py; the sets of each panel, their
# labels (no spaces) and the paths come from workflow/rules/social.smk with -e:
#   gnuplot -e 'datafile="data/clogging.csv"; ccdffile="data/clogging_ccdf.csv";
#               sets1="helbing/v0~1.5 ..."; labels1="v_0=1.5 ..."; title1="..."; (2, 3 alike)
#               plottitle="..."; pdf="..."; png="..."' figures/clogging.gp
set datafile separator comma
set datafile missing ""
set datafile columnheaders
# alpha and its interval of every set from data/clogging.csv, before the axes become logarithmic
# (stats honours the axis ranges); STATS_* stay undefined when no row has a value
array atext[30]
do for [panel = 1:3] {
  sets = value(sprintf("sets%d", panel))
  do for [i = 1:words(sets)] {
    s = word(sets, i)
    atext[10 * (panel - 1) + i] = "no tail fit"
    undefine STATS_*
    stats datafile using (strcol("set") eq s ? column("alpha") : NaN) nooutput
    if (exists("STATS_records")) {
      if (STATS_records > 0) {
        a = STATS_max
        stats datafile using (strcol("set") eq s ? column("alpha_lo") : NaN):(strcol("set") eq s ? column("alpha_hi") : NaN) nooutput
        atext[10 * (panel - 1) + i] = sprintf("{/Symbol a} = %.2g [%.2g, %.2g]", a, STATS_max_x, STATS_max_y)
      }
    }
  }
}

set logscale xy
set format y "10^{%L}"
set xlabel "lapse {/Symbol D}t (s)"
set ylabel "P({/Symbol D}t' >= {/Symbol D}t)"
set grid xtics ytics lc rgb "#dddddd"
set key bottom left font ",8" spacing 0.9
set yrange [*:1.5]

array colours[8] = ["#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"]

do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo enhanced color size 7.5in,3.0in font "Helvetica,9"
    set output pdf
  } else {
    set terminal pngcairo enhanced color size 1500,600 font "Helvetica,11"
    set output png
  }
  set multiplot layout 1, 3 title plottitle noenhanced font ",11"
  do for [panel = 1:3] {
    sets = value(sprintf("sets%d", panel))
    labels = value(sprintf("labels%d", panel))
    set title value(sprintf("title%d", panel)) font ",10"
    n = words(sets) < 10 ? words(sets) : 10
    if (n > 0) {
      plot for [i = 1:n] ccdffile using (strcol("set") eq word(sets, i) ? column("dt") : NaN):"ccdf" \
             with points pt 7 ps 0.35 lc rgb colours[(i - 1) % 8 + 1] \
             title sprintf("%s, %s", word(labels, i), atext[10 * (panel - 1) + i]), \
           for [i = 1:n] ccdffile using (strcol("set") eq word(sets, i) ? column("dt") : NaN):"fit" \
             with lines dt 2 lw 1.2 lc rgb colours[(i - 1) % 8 + 1] notitle
    } else {
      plot 1/0 title "no sets"
    }
  }
  unset multiplot
  set output
}

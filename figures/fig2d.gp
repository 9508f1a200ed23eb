# Fig. 2d: cumulative distributions of the contact forces between particles, at the ten force
# times superimposed, for the four Table 1 models (one panel each), with the paper's force bands
# (published.yaml force_categories, via data/forces_bands.csv) and the fraction of particles whose
# summed contact force lies in each band (mean over times and seeds).
#   gnuplot -e 'cdffile="data/forces_cdf.csv"; bandfile="data/forces_bands.csv"; variants="...";
#               times="9 10.5 ..."; profile="quick"; pdf="..."; png="..."' figures/fig2d.gp
set datafile separator comma
set logscale x
set format x "10^{%L}"
set xlabel "contact force f (N)"
set ylabel "P(F < f)"
set yrange [0:1.32]
set ytics 0, 0.2, 1
set grid xtics ytics lc rgb "#dddddd"
set key at graph 0.02, graph 0.76 left Left reverse font ",7" spacing 0.8 samplen 2
unset colorbox
# ten distinguishable colours, one per force time
array tc_[10] = ["#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e", "#e6ab02", "#a6761d", "#666666", "#1f78b4", "#b15928"]
nv = words(variants)
nt = words(times)
pct(fr) = sprintf("%.0f%%", 100 * fr)   # fraction of particles in a band
do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo enhanced color size 6.5in,5in font "Helvetica,9"
    set output pdf
  } else {
    set terminal pngcairo enhanced color size 1200,920 font "Helvetica,11"
    set output png
  }
  set multiplot layout 2, 2 title sprintf("contact-force distributions, %d times superimposed [%s profile]", nt, profile) noenhanced
  do for [v = 1:nv] {
    V = word(variants, v)
    set title V noenhanced
    plot bandfile using (strcol("variant") eq V && column("lo") > 0 ? column("lo") : NaN):(0):(0):(1.32) \
           with vectors nohead dt 3 lw 1.5 lc rgb "#aa0000" notitle, \
         bandfile using (strcol("variant") eq V ? column("x_label") : NaN):(1.27):(word(strcol("label"), 1)) \
           with labels font ",8" tc rgb "#aa0000" notitle noenhanced, \
         bandfile using (strcol("variant") eq V ? column("x_label") : NaN):(1.2):(word(strcol("label"), 2)) \
           with labels font ",8" tc rgb "#aa0000" notitle noenhanced, \
         bandfile using (strcol("variant") eq V ? column("x_label") : NaN):(1.12):(pct(column("frac_mean"))) \
           with labels font ",9" tc rgb "#aa0000" notitle noenhanced, \
         for [k = 0:nt - 1] cdffile using (strcol("variant") eq V && column("K") == k ? column("f") : NaN):"cdf" \
           with lines lc rgb tc_[k % 10 + 1] lw 1 \
           title (v == 1 ? sprintf("t = %s s", word(times, k + 1)) : "")
  }
  unset multiplot
  set output
}

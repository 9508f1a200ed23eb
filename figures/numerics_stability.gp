# Stability map (issue 5): largest stable omega0 dt against the damping ratio zeta = gamma_n/(2 omega0),
# one line per integrator from the spectral radius of its step (one contact), points from the closed
# box of disks (bisection on dt, one point type per k_n). omega0 dt = pi dt/t_c0, t_c0 = pi/omega0.
#   gnuplot -e 'datafile="data/numerics_stability.csv"; profile="quick"; pdf="..."; png="..."' figures/numerics_stability.gp
set datafile separator comma
set logscale y
set grid xtics ytics lc rgb "#dddddd"
set key outside right top font ",8"   # inside, it covered the box runs at small damping
set xlabel "damping ratio {/Symbol z} = {/Symbol g}_n / (2 {/Symbol w}_0)"
set ylabel "largest stable {/Symbol w}_0 dt"
schemes = "verlet euler gear5"
kns = "1e+05 1e+06 1e+07 1e+08 1e+09"
colour(s) = (s == 1 ? "#1f77b4" : (s == 2 ? "#ff7f0e" : "#2ca02c"))
do for [term = 1:2] {
  if (term == 1) {
    set terminal pdfcairo enhanced color size 6.2in,3.4in font "Helvetica,9"
    set output pdf
  } else {
    set terminal pngcairo enhanced color size 1240,680 font "Helvetica,11"
    set output png
  }
  set title sprintf("stability map: one contact (lines) and a settling box of disks (points) [%s profile]", profile) noenhanced
  plot for [s = 1:3] datafile using (strcol("method") eq "linear" && strcol("scheme") eq word(schemes, s) ? column("zeta") : NaN):(column("omega_dt_max")) \
         with lines lw 2 lc s title (word(schemes, s) . " (one contact)"), \
       for [q = 0:14] datafile using ((strcol("method") eq "box") && (strcol("scheme") eq word(schemes, q / 5 + 1)) && (floor(log10(column("k_n")) + 0.5) == q % 5 + 5) ? column("zeta") : NaN):(column("omega_dt_max")) \
         with points pt (q % 5 + 4) ps 0.9 lc (q / 5 + 1) title (q < 5 ? "box, k_n = " . word(kns, q % 5 + 1) . " N/m" : "")
  set output
}

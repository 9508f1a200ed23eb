# The paper's pedestrian model with Helbing's social repulsion (issue 11, item 5;
# workflow/rules/social.smk, paper/sections/social.tex): stadia of aspect ratio 2 with the area of a
# 0.36 m disk (m = rho A = 101.8 kg), the paper's spring-dashpot-Coulomb contacts and shoulder
# torque, a narrow exit (D/d = 3) where the crowd can clog. Keys and units: sim/include/exitflow/params.hpp.
#
# A and B are Helbing, Farkas & Vicsek's (2000: A = 2000 N, B = 0.08 m for 80 kg pedestrians of mean
# diameter 0.6 m) scaled to these particles, keeping the two dimensionless numbers of the repulsion:
#   A / m = 2000 / 80 = 25 m/s^2  ->  A = 25 * 101.8 = 2545 N: at any desired acceleration g the ratio
#           A / (m g) of repulsion to driving is Helbing's at the same g (his room: g = v0/tau);
#   B / d = 0.08 / 0.6            ->  B = 0.048 m: the range of the repulsion in particle diameters.
# The cut-off range 0.48 m = 10 B (truncation exp(-10) = 4.5e-5 of A). The surface gap s of the
# repulsion is measured between the stadia's skeletons, as for contacts.
# The workflow switches the repulsion off with `forces: []` and sets mu, the aspect ratio, v0 and g.
kind: bunker
model: pedestrian
contact: {k_n: 1.0e6, k_t: 1.0e5, mu: 0.3, gamma_n: 40.0, gamma_t: 0.0}
forces: [social]
social: {A: 2545.0, B: 0.048, range: 0.48, walls: true}
driving: {g: 1.0, v0: 6.0}
particles: {count: 150, diameter: 0.36, aspect_ratio: 2, size_rule: equal_area, density: 1000.0}
bunker: {width: 6.0, height: 12.0, exit_width: 1.08}
measure: {transient: 5.0, window: 20.0, blocks: 4, clog_time: 15.0}

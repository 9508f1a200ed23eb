# Fig. 2b: flow rate vs normalised exit width, monodisperse (d = 0.36 m) vs polydisperse particles
# (granular model). D/d uses the monodisperse d for both. Arguments as in fig2a.gp.
load "figures/lib/qvsd.gp"

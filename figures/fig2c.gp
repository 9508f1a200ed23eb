# Fig. 2c: flow rate vs normalised exit width for several desired (terminal) speeds v0, the drag
# gamma = g/v0 changing with v0 as in the paper (granular model, monodisperse). Arguments as in fig2a.gp.
load "figures/lib/qvsd.gp"

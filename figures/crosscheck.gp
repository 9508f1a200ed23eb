# The Box2D cross-check: flow rate Q vs D/d of the disk silo in both engines (same scene, same seeds),
# with the weighted power-law fits. Arguments as in figures/sweep.gp (series = "exitflow box2d").
load "figures/lib/qvsd.gp"

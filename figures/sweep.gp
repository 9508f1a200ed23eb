# Any other sweep (an experiment with `figure: sweep` in the config, e.g. the pedestrian exponent
# sweep or a hopper angle): flow rate vs normalised exit width, one series per value of the swept
# parameter. Arguments as in fig2a.gp.
load "figures/lib/qvsd.gp"

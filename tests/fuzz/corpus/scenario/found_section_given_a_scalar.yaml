sim.type: rig
hydraulics: trajectory
_r# row at 1.0 m/s, abomut 20 m, as is_mmn:
# A small hand-made map_server map: two walls with gaps, a patch occupied only by the
# occupied threshold, a patch left unknown between the thresholds and an unexplored room.
image: office.pgm
resolution: 0.25
origin: [-5.0, -3.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary

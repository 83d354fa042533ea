# A ROS map (map_server's YAML): 40 x 30 cells of 5 cm, the grey patch unknown.
image: lab.pgm
resolution: 0.05
origin: [-1.0, -0.5, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary

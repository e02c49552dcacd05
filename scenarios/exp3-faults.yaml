# Experiment 3 of the thesis (section 5.2.3, figure 5.1c) with faults: a
# 12 m x 8 m (96 m^2) arena whose inner walls, 0.6 m high, take 10 m^2 and leave an
# 86 m^2 single-track (unicursal) path: three vertical runs joined by two
# horizontal runs, one at the top and one at the bottom. Home is at the
# bottom of the first vertical run, the 2 kg object at the top of the third.
# 16 robots, 2 of which die at random times in the first hour (drawn from
# the seed: --seed N gives other robots and times). Schema: docs/scenarios.md.
#
#   y=8 +---------------+----+--------+
#       |    top run    |####|    (O) |
#   y=5 |     +----+    |####|        |
#       |     |####|    |####|        |
#       | V1  |####| V2 |####|   V3   |
#   y=3 |     |####|    +----+        |
#       |[st.]|####|     bottom run   |
#       | (H) |####|                  |
#   y=0 +-----+----+------------------+
#      x=0   3.5  4.5  7.5  8.5      x=12
name: exp3-faults
arena:
  width: 12.0
  height: 8.0
  wall_height: 0.6
  wall_thickness: 0.05
walls:
  # Two thick walls, 1 m x 5 m each (10 m^2 together).
  - { from: [4.0, 0.0], to: [4.0, 5.0], thickness: 1.0, height: 0.6 }
  - { from: [8.0, 8.0], to: [8.0, 3.0], thickness: 1.0, height: 0.6 }
home:
  position: [1.75, 0.5]
  radius: 0.25
  height: 0.1
object:
  position: [10.25, 7.3]
  radius: 0.225
  height: 0.2
  mass: 2.0
  friction: 0.4
robots:
  count: 16
  start_area:           # 3.2 m x 1.6 m just above Home
    min: [0.15, 1.0]
    max: [3.35, 2.6]
sensors:
  ir_noise: 0.05
  sonar_noise_cm: 1.0
  camera:
    width_px: 128
    fov_deg: 60
    frame_rate_hz: 10
    range_m: 8.0        # a vertical run is 8 m long
sim:
  physics_step_s: 0.01
  time_limit_s: 10800   # 3 h: the thesis's best run took 2:40:00
  seed: 1
faults:
  # Two robots die (wheels stop, shell keeps its colour, the body stays
  # where it is) at times uniform in [120, 3600] s.
  - {kind: random_deaths, count: 2, between: [120, 3600]}

# The object starts next to Home: a run that succeeds within a few steps.
name: near_home
arena: {width: 2, height: 2}
home: {position: [0.5, 0.5], radius: 0.25}
object: {position: [0.5, 0.98], radius: 0.225}
robots: {count: 1, start_area: {min: [1.4, 1.4], max: [1.9, 1.9]}}
sim: {time_limit_s: 60}

# The Manchester benchmark vehicle on rigid tangent track: the wheelsets start 3 mm to the
# left of the track centre and their lateral oscillation (kinematic, ~3 Hz at 100 km/h)
# decays below the critical speed. SI units; a key in another unit names it.
# Keys, with unit and default (coupling/rigid_track_run.hpp lists them all):
name: vehicle_rigid_tangent
end_time_s: 2.0            # simulated time, s (required)
speed_kmh: 100             # constant forward speed, km/h [100]
track:
  type: rigid              # rails do not move: the vehicle alone
vehicle:
  model: manchester_benchmark   # compiled in; or `file: my_vehicle.yaml` [manchester_benchmark]
  start_position_m: 30          # route position of the leading wheelset at t = 0, m [30]
  initial:
    wheelset_lateral_m: 0.003   # lateral offset of every wheelset at t = 0, + left, m [0]
contact:
  normal: semi_hertz       # semi_hertz | hertz [semi_hertz]
  tangential: fastsim_3flex  # fastsim_strip | fastsim_3flex | strip_theory | she [fastsim_3flex]
  resolution: standard     # standard (32 strips per patch) | fine (every 0.1 mm sample) [standard]
  friction: 0.3            # friction coefficient [0.3]
  rail_inclination: 0.025  # rail cant, rad (1:40) [0.025]
  gauge_m: 1.435           # track gauge, m [1.435]
coupling:
  dt_s: 1.0e-5             # vehicle and contact step, s [1e-5]
output:
  wheels_interval_s: 1.0e-3  # time between rows of wheels.csv, s [1e-3]
# route: straight when absent; see coupling/route_config.hpp for curves and clothoids.

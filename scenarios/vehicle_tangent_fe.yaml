# The Manchester benchmark vehicle on the generated ballasted tangent FE track (60E1 rails,
# concrete sleepers), coupled every step: `vtisim run scenarios/vehicle_tangent_fe.yaml
# --mode new` (explicit track inside the vehicle's loop) or `--mode standard` (IDA + KLU track in
# its own process, exchange over Cyclone DDS; `--transport inprocess` for one process).
# SI units everywhere; a key in another unit names it (speed_kmh). Short by design (tests
# shorten it further with --set end_time_s=...).
name: vehicle_tangent_fe
end_time_s: 0.2            # s of simulated time
speed_kmh: 100             # constant forward speed of the vehicle
vehicle:
  model: manchester_benchmark
  start_position_m: 30     # leading wheelset at t = 0 (the rear one 21.56 m behind it)
track:
  type: fe
  source: generated
  length_m: 60             # 100 sleepers; ends 6 m damped (track_params.hpp), vehicle stays inside
  mesh:
    element_length_m: 0.1  # 6 elements per 0.6 m sleeper span
contact:
  normal: semi_hertz
  tangential: fastsim_3flex
  creep_relaxation_length_m: 0.005  # creepages through a lag l/V against the coupling's creep chatter (docs/PHYSICS.md 4); 0: none [0.005]
coupling:
  mode: new                # new | standard (overridden by --mode)
  transport: dds           # dds | inprocess: standard approach only (overridden by --transport)
  dt_s: 1.0e-5             # coupling step, s (paper: 0.01 ms)
  dt_zones: []             # e.g. [{from_m: 40, to_m: 45, dt_s: 5.0e-6}] (paper: 0.005 ms)
  vehicle_step: track      # new approach: vehicle at every explicit track step (paper), or
                           # `coupling`: at dt_s with the explicit track sub-cycled
  static_preload: true     # start from static equilibrium of vehicle and track (docs/PHYSICS.md 1.4)
solver:
  dt_s: 0                  # explicit track step; 0 = its stable step
  mass_scaling:
    max_added_mass_kg: 0   # m_c per node (docs/PHYSICS.md 1.1); 0 = no mass scaling
  explicit:
    subcycling: false         # true: multi-rate classes instead of mass scaling (docs/PHYSICS.md 1.1); dt_s caps the major step (0: 1e-5 s)
    threads: 1                # 1 | 2: two pay from 20,000 dofs, on two free cores only (docs/PHYSICS.md 1.1)
  implicit:                # the standard approach's track solver; the defaults
    method: ida            # ida (IDA, as in the paper) | newmark (CHOLMOD, one factor)
    linear_solver: cholmod_reduced  # IDA's Newton system by CHOLMOD on K + c_j C + c_j^2 M
                           # (default) | klu (the 2n x 2n Newton matrix, as in the paper)
    mass: consistent       # consistent (default) | lumped: Newmark with the explicit solver's
                           # diagonal mass (docs/PHYSICS.md 1.2)
    rtol: 1.0e-4           # IDA
    atol_m: 1.0e-8         # IDA
    ida_step: coupling     # IDA: step held at coupling.dt_s where its error test allows
                           # (default) | adaptive (IDA's own choice, as in the paper)
output:
  wheels_interval_s: 1.0e-4     # a wheels.csv row per wheel every 0.1 ms
  zone_of_interest_m: [32, 60]  # peaks in report.json from wheels in this stretch only

# vtisim default scenario: ballasted tangent track with 60E1 rails.
# SI units everywhere; a key in another unit names it (speed_kmh).
name: tangent_track
end_time_s: 0.1               # simulated time
# --- moving loads (coupling/moving_load_run.hpp): no `vehicle` section, so `vtisim run` moves
# constant wheel loads over the FE track. One bogie of the Manchester benchmark vehicle
# (docs/PHYSICS.md 3): wheelbase 2.56 m, static wheel load (32000 + 2·2615 + 4·1813 kg)·g/8 = 54.5 kN.
speed_kmh: 100
start_position_m: 30.0        # s of the leading wheelset at t = 0 (track: 0 .. 72 m)
initial_state: static         # static: start from K x = F (docs/PHYSICS.md 1.4) | ramp (load_ramp_s)
loads:
  - {offset_m: 0.0, Q_N: 54.5e3, rail: both}
  - {offset_m: -2.56, Q_N: 54.5e3, rail: both}
solver:
  method: explicit            # explicit (new approach) | implicit (IDA + KLU) | newmark (CHOLMOD)
  dt_s: 0                     # explicit: 0 = the stable step; implicit/newmark: step, e.g. 1.0e-5
  mass_scaling:
    max_added_mass_kg: 0      # cap m_c per node (docs/PHYSICS.md 1.1); 0 = no mass scaling
  explicit:
    subcycling: false         # true: multi-rate classes instead of mass scaling (docs/PHYSICS.md 1.1); dt_s caps the major step (0: 1e-5 s)
    rotary_inertia_scaling: false   # true: the bending rotations' inertia raised to their translations' own steps, translations untouched (docs/PHYSICS.md 1.1)
    rotary_inertia_target_step_s: 0 # 0: that translation's step; else raise every bending rotation to this step
    rotary_inertia_max_radius_m: 0  # cap on the added radius of gyration sqrt(ΔJ/m) (the error bound's r); 0: none
    threads: 1                # 1 | 2: two pay from 20,000 dofs, on two free cores only (docs/PHYSICS.md 1.1)
    active_set:               # rows at rest left out of the loop (docs/PHYSICS.md 1.1)
      enabled: false
      threshold: 1.0e-6       # motion per 0.01 ms relative to the run's largest displacement
  implicit:
    rtol: 1.0e-4              # IDA relative tolerance
    atol_m: 1.0e-8            # IDA absolute tolerance on displacements (velocities: ×1e4 /s, solver.implicit.atol_m_per_s)
    ida_step: coupling        # coupling: IDA's step held at the coupling step (dt_s) while its
                              # error test passes, one Newton matrix while c_j holds (default);
                              # adaptive: IDA's own step choice, as in the paper (same peaks to
                              # 1e-6 of Newmark, about 2x the cost; docs/PHYSICS.md 1.2)
    linear_solver: cholmod_reduced  # Newton system as K + c_j C + c_j^2 M by CHOLMOD (default)
                              # | klu: the 2n x 2n Newton matrix by KLU, as in the paper
    mass: consistent          # the implicit track's M: consistent (default) | lumped (Newmark only:
                              # the explicit solver's diagonal, to tell the mass matrix's share of
                              # a difference between the approaches; docs/PHYSICS.md 1.2)
output:
  dt_s: 1.0e-4                # time between rows of wheels.csv (or every_n_steps: N)
# --- track: the generated FE track (fe_track/track_params.hpp; values docs/PHYSICS.md section 2).
# Every key is written with its default. `vtisim model` prints the model, `--export DIR`
# writes it as Matrix Market; `track.source: matrix_market` with `track.dir: DIR` reads it.
# Default size: 120 sleepers, 0.1 m rail elements, 10,452 active dofs. For the mass-scaling
# study (1.2 cm elements at the seats, ~21,700 dofs) see scenarios/tangent_track_fine.yaml.
track:
  source: generated            # generated | matrix_market (then track.dir: folder, relative to this file)
  length_m: 72.0               # rails 0 .. n·spacing, n = round(length/spacing) = 120 sleepers
  sleeper_spacing_m: 0.6       # docs/PHYSICS.md 2
  rail_centre_y_m: 0.75        # rail centre lines at ±0.75 m: gauge 1.435 m + 60E1 head (72 mm) ≈ 1.50 m
  rail:                        # 60E1, EN 13674-1; steel
    mass_per_m_kg: 60.21
    area_m2: 76.70e-4
    I_vertical_m4: 3038.3e-8   # bending in the vertical plane
    I_lateral_m4: 512.3e-8     # bending in the horizontal plane
    J_torsion_m4: 2.2e-6       # Saint-Venant torsion constant: thin-walled estimate (choose)
    E_Pa: 210.0e9
    G_Pa: 81.0e9
    density_kg_m3: 7850        # rotary inertia of torsion ρ·(Iy + Iz)
  mesh:                        # Euler–Bernoulli rail elements (fe_track/beam_element.hpp)
    element_length_m: 0.1      # at most this long away from the seats (6 per 0.6 m span)
    refined_halfwidth_m: 0.0   # > 0: finer elements within ± this of every rail seat
    refined_element_length_m: 0.0125  # element length in the refined zones (paper: ~1 cm)
  rail_pad:                    # rail seat node -> sleeper node
    k_z_N_per_m: 120.0e6       # docs/PHYSICS.md 2 (literature 60–1000 MN/m)
    c_z_Ns_per_m: 25.0e3       # docs/PHYSICS.md 2
    k_y_N_per_m: 50.0e6        # docs/PHYSICS.md 2 (choose)
    c_y_Ns_per_m: 25.0e3       # choose: as c_z
    k_x_N_per_m: 20.0e6        # longitudinal fastening restraint, to ground (choose)
    c_x_Ns_per_m: 10.0e3       # choose
    k_roll_Nm_per_rad: 2.25e5  # k_z·b²/12 over the 0.150 m rail foot
    c_roll_Nms_per_rad: 46.875 # c_z·b²/12
  sleeper:                     # concrete monoblock, beam along y with nodes at ends, seats, centre
    length_m: 2.6              # docs/PHYSICS.md 2
    mass_kg: 280               # docs/PHYSICS.md 2: 250–300 kg (choose)
    EI_vertical_Nm2: 4.5e6     # docs/PHYSICS.md 2: 4–5 MN·m² (choose)
    EA_N: 1.9e9                # concrete E ≈ 38 GPa × A ≈ 0.05 m² (choose)
    elements_per_segment: 1    # elements between end, seat, centre, seat, end nodes
  ballast:                     # to ground (or to the subgrade layer), spread over the sleeper's nodes
    k_z_N_per_m: 100.0e6       # per rail seat; docs/PHYSICS.md 2: 40–140 MN/m (choose)
    c_z_Ns_per_m: 50.0e3       # per rail seat; docs/PHYSICS.md 2: 30–60 kNs/m (choose)
    k_y_N_per_m: 40.0e6        # lateral, per sleeper (choose)
    c_y_Ns_per_m: 40.0e3       # lateral, per sleeper (choose)
  subgrade:                    # optional massless layer: sleeper -ballast-> ballast node -subgrade-> ground
    enabled: false             # true: the ballast node dofs (uz) are massless unless ballast_mass_kg > 0
    k_z_N_per_m: 200.0e6       # per rail seat, in series with the ballast (choose)
    c_z_Ns_per_m: 60.0e3       # per rail seat (choose)
    ballast_mass_kg: 0         # per sleeper; 0 = massless (condensed by the explicit solver)
  end_damping:                 # non-reflecting ends: rail dashpots to ground (uy, uz), quadratic ramp
    length_m: 6.0              # damped length at each end (10 spans)
    c_max_Ns_per_m2: 5.0e5     # per metre of rail at the very end (tests/fe_track/test_end_damping.cpp)
  rayleigh:                    # C += α·M + β·K
    alpha_per_s: 0
    beta_s: 0
  sleeper_overrides: []        # e.g. [{index: 60, length_m: 3.2, mass_kg: 360}] (S&C bearers)
  voided_sleepers: []          # e.g. [{index: 60, gap_m: 0.003}] (docs/PHYSICS.md 1.3; paper: 4 × 3 mm)

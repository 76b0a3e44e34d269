# Design search on the DOE-Sandia 17-m rotor (vawt-optimize): the lightest thin-walled
# 6063-T6 blade whose first 4 tracked modes stay 5 % clear of every harmonic 1P..6P over the
# 48-52 rpm operating band, keep a first frequency up to a 70 rpm overspeed, and carry the
# root centrifugal stress with a safety factor of 2 on yield. Four variables: chord, thickness
# ratio (NACA 00tt), skin and spar wall thicknesses. The mesh is coarse (64 elements) for
# the search; the first four frequencies of the best design agree with 368 elements to 1e-5.
#   Run:    vawt-optimize configs/optimize-17m.yaml --out out/optimize-17m --plot
#   Verify: vawt-optimize configs/optimize-17m.yaml --out out/optimize-17m --verify
#   Then:   vawt-modal out/optimize-17m/best.yaml --out out/best-modal --plot
#   Expect: 426 evaluations (DIRECT-L + COBYLA, converged), best blade 355.08 kg (both walls at
#           their 3 mm bound), min margin 5.000 %
name: optimize-17m
rotor:
  blades: 2
  rotor_speed_rpm: 50
geometry:
  type: sandia
  equator_radius_m: 8.365
  arc_radius_m: 5.64
  straight_length_m: 6.21
section:
  type: naca_shell
  chord_m: 0.61
  thickness_ratio: 0.15
  wall_thickness_m: 0.005
  spar:
    end_x_over_c: 0.3
    wall_thickness_m: 0.005
  material: aluminium-6063-t6
structure:
  mesh_elements: 64
modal:
  modes: 8
  rpm_min: 0
  rpm_max: 80
  rpm_step: 1
aero:
  airfoil: ../../shared/data/airfoils/cactus/NACA_0015.dat
  elements: 23
wind:
  wind_speed_mps: 9.0
transient:
  revs: 6
  steps_per_rev: 20
optimize:
  objective: mass
  variables:
    section.chord_m: [0.40, 0.90]
    section.thickness_ratio: [0.12, 0.21]
    section.wall_thickness_m: [0.003, 0.008]
    section.spar.wall_thickness_m: [0.003, 0.015]
  constraints:
    modes: 4
    harmonics: 6
    margin_percent: 5
    band_rpm: [48, 52]
    band_step_rpm: 1
    overspeed_rpm: 70
    safety_factor: 2
  search:
    global: direct-l
    local: cobyla
    max_evals: 500
    seed: 1
  verify:
    wind_speeds_mps: [9, 13]

# Design search on the DOE-Sandia 17-m rotor over a tapered blade (vawt-optimize, issue 12
# item 2): the blade of configs/optimize-17m.yaml (6063-T6 NACA 0018 shell with a spar, 64
# elements) described by 4 section stations along the span (s/l = 0, 1/3, 2/3, 1; the
# constants vary linearly between them), and 12 variables: the chord, the skin wall and the
# spar wall at each station (section.stations[i].<key>). Minimum blade mass, the first 4
# tracked modes 5 % clear of 1P..6P over 48-52 rpm, a first frequency up to a 70 rpm overspeed
# and the root centrifugal stress with a safety factor of 2 on yield. The budget here (60
# evaluations, multistart + SLSQP with exact eigenvalue derivatives) is the smoke test's; the
# benchmark gives more and compares with DIRECT-L + COBYLA (scripts/bench-optimize-12,
# BENCHMARKS.md "12-variable search").
#   Run:    vawt-optimize configs/optimize-17m-stations.yaml --out out/optimize-17m-stations --plot
#   More:   vawt-optimize configs/optimize-17m-stations.yaml --out DIR --max-evals 400
#   Then:   vawt-modal out/optimize-17m-stations/best.yaml --out out/best-modal --plot
#   Expect: 60 evaluations, best blade 270.85 kg, min margin 5.000 % (225.37 kg with 200)
name: optimize-17m-stations
rotor:
  blades: 2
  rotor_speed_rpm: 50
geometry:
  type: sandia
  equator_radius_m: 8.365
  arc_radius_m: 5.64
  straight_length_m: 6.21
section:
  stations:
    - s_over_length: 0.0
      type: naca_shell
      chord_m: 0.61
      thickness_ratio: 0.18
      wall_thickness_m: 0.005
      spar:
        end_x_over_c: 0.3
        wall_thickness_m: 0.005
      material: aluminium-6063-t6
    - s_over_length: 0.3333333333333333
      type: naca_shell
      chord_m: 0.61
      thickness_ratio: 0.18
      wall_thickness_m: 0.005
      spar:
        end_x_over_c: 0.3
        wall_thickness_m: 0.005
      material: aluminium-6063-t6
    - s_over_length: 0.6666666666666666
      type: naca_shell
      chord_m: 0.61
      thickness_ratio: 0.18
      wall_thickness_m: 0.005
      spar:
        end_x_over_c: 0.3
        wall_thickness_m: 0.005
      material: aluminium-6063-t6
    - s_over_length: 1.0
      type: naca_shell
      chord_m: 0.61
      thickness_ratio: 0.18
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
  airfoil: ../../shared/data/airfoils/cactus/NACA_0018.dat
  elements: 23
wind:
  wind_speed_mps: 9.0
transient:
  revs: 6
  steps_per_rev: 20
optimize:
  objective: mass
  variables:
    section.stations[0].chord_m: [0.35, 0.90]
    section.stations[0].wall_thickness_m: [0.002, 0.008]
    section.stations[0].spar.wall_thickness_m: [0.002, 0.015]
    section.stations[1].chord_m: [0.35, 0.90]
    section.stations[1].wall_thickness_m: [0.002, 0.008]
    section.stations[1].spar.wall_thickness_m: [0.002, 0.015]
    section.stations[2].chord_m: [0.35, 0.90]
    section.stations[2].wall_thickness_m: [0.002, 0.008]
    section.stations[2].spar.wall_thickness_m: [0.002, 0.015]
    section.stations[3].chord_m: [0.35, 0.90]
    section.stations[3].wall_thickness_m: [0.002, 0.008]
    section.stations[3].spar.wall_thickness_m: [0.002, 0.015]
  constraints:
    modes: 4
    harmonics: 6
    margin_percent: 5
    band_rpm: [48, 52]
    band_step_rpm: 1
    overspeed_rpm: 70
    safety_factor: 2
  search:
    global: multistart
    local: slsqp
    max_evals: 60
    seed: 1
  verify:
    wind_speeds_mps: [9, 13]

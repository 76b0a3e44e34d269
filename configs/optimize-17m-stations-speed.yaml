# Design search on the DOE-Sandia 17-m rotor over a tapered blade and its rotor speed
# (vawt-optimize, issue 12 item 2): configs/optimize-17m-stations.yaml's blade (6063-T6 NACA 0018
# shell with a spar, 64 elements, 4 section stations at s/l = 0, 1/3, 2/3, 1) and its 12
# variables (chord, skin wall, spar wall at each station), plus the rotor speed
# (rotor.rotor_speed_rpm, 40-60 rpm): 13 variables. The operating band follows the speed,
# rotor speed -+ 4 % (48-52 rpm at the config's 50 rpm), and the first 4 tracked modes stay 5 %
# clear of 1P..6P over it; the overspeed (70 rpm, the first frequency up to it) and the root
# centrifugal stress there (safety factor 2 on yield) stay fixed speeds. Minimum blade mass
# (no reward for the speed itself). The budget here (60 evaluations, multistart + SLSQP with
# exact derivatives, the rotor speed's included) is the smoke test's; the benchmark gives more
# (scripts/bench-optimize-12 --config configs/optimize-17m-stations-speed.yaml, BENCHMARKS.md
# "12-variable search").
#   Run:    vawt-optimize configs/optimize-17m-stations-speed.yaml --out out/optimize-17m-speed --plot
#   Then:   vawt-modal out/optimize-17m-speed/best.yaml --out out/best-modal --plot
#   Expect: 60 evaluations, best blade 245.78 kg at 40 rpm (the speed's lower bound: mass is
#           the only objective), min margin 5.000 %
name: optimize-17m-stations-speed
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
    rotor.rotor_speed_rpm: [40, 60]
  constraints:
    modes: 4
    harmonics: 6
    margin_percent: 5
    band_percent: 4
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

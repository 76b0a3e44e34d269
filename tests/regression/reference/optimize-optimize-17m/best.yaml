# Best design of vawt-optimize on <root>/configs/optimize-17m.yaml
#   vawt-modal best.yaml --out DIR --plot; vawt-transient best.yaml --out DIR
name: optimize-17m-best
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
  chord_m: 0.48333333333333339
  thickness_ratio: 0.16589999999999999
  wall_thickness_m: 0.0038333333333333336
  spar:
    end_x_over_c: 0.3
    wall_thickness_m: 0.0090000000000000011
  material: aluminium-6063-t6
structure:
  mesh_elements: 64
modal:
  modes: 8
  rpm_min: 48
  rpm_max: 70
  rpm_step: 1
aero:
  airfoil: <data>/airfoils/cactus/NACA_0015.dat
  elements: 23
wind:
  wind_speed_mps: 9.0
transient:
  revs: 6
  steps_per_rev: 20

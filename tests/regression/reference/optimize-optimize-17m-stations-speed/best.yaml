# Best design of vawt-optimize on <root>/configs/optimize-17m-stations-speed.yaml
#   vawt-modal best.yaml --out DIR --plot; vawt-transient best.yaml --out DIR
name: optimize-17m-stations-speed-best
rotor:
  blades: 2
  rotor_speed_rpm: 40.000000000000036
geometry:
  type: sandia
  equator_radius_m: 8.365
  arc_radius_m: 5.64
  straight_length_m: 6.21
section:
  stations:
    - s_over_length: 0.0
      type: naca_shell
      chord_m: 0.66086425021079309
      thickness_ratio: 0.18
      wall_thickness_m: 0.002
      spar:
        end_x_over_c: 0.3
        wall_thickness_m: 0.002
      material: aluminium-6063-t6
    - s_over_length: 0.3333333333333333
      type: naca_shell
      chord_m: 0.63244586415323556
      thickness_ratio: 0.18
      wall_thickness_m: 0.002
      spar:
        end_x_over_c: 0.3
        wall_thickness_m: 0.002
      material: aluminium-6063-t6
    - s_over_length: 0.6666666666666666
      type: naca_shell
      chord_m: 0.47160987302975699
      thickness_ratio: 0.18
      wall_thickness_m: 0.002
      spar:
        end_x_over_c: 0.3
        wall_thickness_m: 0.002
      material: aluminium-6063-t6
    - s_over_length: 1.0
      type: naca_shell
      chord_m: 0.34999999999999998
      thickness_ratio: 0.18
      wall_thickness_m: 0.002
      spar:
        end_x_over_c: 0.3
        wall_thickness_m: 0.0020000000000000451
      material: aluminium-6063-t6
structure:
  mesh_elements: 64
modal:
  modes: 8
  rpm_min: 38.400000000000034
  rpm_max: 70.400000000000063
  rpm_step: 0.80000000000000071
aero:
  airfoil: <data>/airfoils/cactus/NACA_0018.dat
  elements: 23
wind:
  wind_speed_mps: 9.0
transient:
  revs: 6
  steps_per_rev: 20

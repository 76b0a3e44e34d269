# Best design of vawt-optimize on <root>/configs/optimize-17m-stations-speed.yaml
#   vawt-modal best.yaml --out DIR --plot; vawt-transient best.yaml --out DIR
name: optimize-17m-stations-speed-best
rotor:
  blades: 2
  rotor_speed_rpm: 40
geometry:
  type: sandia
  equator_radius_m: 8.365
  arc_radius_m: 5.64
  straight_length_m: 6.21
section:
  stations:
    - s_over_length: 0.0
      type: naca_shell
      chord_m: 0.6608642468718553
      thickness_ratio: 0.18
      wall_thickness_m: 0.0020000000000000035
      spar:
        end_x_over_c: 0.3
        wall_thickness_m: 0.0020000000000000031
      material: aluminium-6063-t6
    - s_over_length: 0.3333333333333333
      type: naca_shell
      chord_m: 0.63244587443191747
      thickness_ratio: 0.18
      wall_thickness_m: 0.002
      spar:
        end_x_over_c: 0.3
        wall_thickness_m: 0.0020000000000000052
      material: aluminium-6063-t6
    - s_over_length: 0.6666666666666666
      type: naca_shell
      chord_m: 0.47160986297362095
      thickness_ratio: 0.18
      wall_thickness_m: 0.0020000000000000039
      spar:
        end_x_over_c: 0.3
        wall_thickness_m: 0.0020000000000000104
      material: aluminium-6063-t6
    - s_over_length: 1.0
      type: naca_shell
      chord_m: 0.35000000000000053
      thickness_ratio: 0.18
      wall_thickness_m: 0.002
      spar:
        end_x_over_c: 0.3
        wall_thickness_m: 0.002
      material: aluminium-6063-t6
structure:
  mesh_elements: 64
modal:
  modes: 8
  rpm_min: 38.399999999999999
  rpm_max: 70.400000000000034
  rpm_step: 0.80000000000000071
aero:
  airfoil: <data>/airfoils/cactus/NACA_0018.dat
  elements: 23
wind:
  wind_speed_mps: 9.0
transient:
  revs: 6
  steps_per_rev: 20

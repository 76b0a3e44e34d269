# ILLUSTRATIVE, not a measured machine: a three-bladed straight-bladed (H) rotor, R = 3 m,
# H = 12 m, chord 0.25 m (C/R = 0.083), NACA 0015, at 90 rpm, held by two struts per blade on a
# 0.3 m column, to show the blade-attachment and loss keys (README "Flow curvature, mount point
# and pitch along the span", "Parasitic losses"). The strut section (chord 0.25 m, CD 0.02: a
# streamlined section at zero lift, roughness included), the joints' drag areas and the column
# are plausible round numbers, not data. Aerodynamics only (no section).
#   Run:    vawt-transient configs/h-rotor-struts-illustrative.yaml --rigid --out out/h-rotor
#           (add --tsr-sweep 2:6:1 for the power curve with its loss columns)
#   Expect: summary.json gives cp (the wake model's, gross) and cp_struts, cp_joints, cp_column
#           (0: its drag absorbs no shaft power; `shadow: powles` would put its wake's deficit
#           into cp) and cp_net = cp - the losses; the struts cost
#           about 0.01 in CP at TSR 4 and, growing as TSR^3, several times that at TSR 6.
name: h-rotor-struts-illustrative
rotor:
  blades: 3
  rotor_speed_rpm: 90
geometry:
  type: straight
  radius_m: 3.0
  height_m: 12.0
aero:
  airfoil: ../../shared/data/airfoils/cactus/NACA_0015.dat
  chord_m: 0.25
  elements: 12
  flow_curvature: migliore      # virtual camber and incidence of the circular path
  mount_x_over_c: 0.3           # blades held 30 % of the chord behind the leading edge
  losses:
    struts:                     # one per blade each, from the column to the blade
      - {z_m: 3.0, r_inner_m: 0.15, r_outer_m: 3.0, chord_m: 0.25, cd: 0.02}
      - {z_m: 9.0, r_inner_m: 0.15, r_outer_m: 3.0, chord_m: 0.25, cd: 0.02}
    joints:                     # blade-strut clamps, one per blade each
      - {z_m: 3.0, r_m: 3.0, drag_area_m2: 0.005}
      - {z_m: 9.0, r_m: 3.0, drag_area_m2: 0.005}
    column: {diameter_m: 0.3, z_bottom_m: 0.0, z_top_m: 12.0, cd: auto}
wind:
  tsr: 4.0
transient:
  revs: 4
  steps_per_rev: 40
  stations_s_over_length: [0.5]

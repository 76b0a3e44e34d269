# A straight vertical blade (H-rotor blade without struts, clamped at both ends), 12 m long at a
# 3 m radius, 3 blades, section given directly. The centrifugal load is purely transverse here,
# so the linear static solution carries no tension: nothing stiffens the blade, and the
# centrifugal softening lowers the flatwise (radial) frequencies with speed.
#   Run:    vawt-modal configs/straight-blade.yaml --out out/straight-blade --plot
#   Expect: at rest the bending frequencies of a clamped-clamped beam,
#           (4.730^2 / L^2) sqrt(EI / m): 3.19 Hz flatwise, 6.38 Hz edgewise; with speed the
#           flatwise ones fall (softening) and the Coriolis coupling pushes the edgewise ones up
#           (2.85 Hz and 6.67 Hz at 60 rpm).
name: straight-blade
rotor:
  blades: 3
  rotor_speed_rpm: 60
geometry:
  type: straight
  radius_m: 3.0
  height_m: 12.0
section:
  type: direct
  chord_m: 0.5
  EA_n: 3.0e8
  EI_flatwise_nm2: 2.0e5
  EI_edgewise_nm2: 8.0e5
  GJ_nm2: 1.5e5
  GA_n: 5.0e7
  mass_per_length_kg_m: 12.0
  mass_offset_xalpha: 0.0
  neutral_offset_xn: 0.0
  radius_of_gyration_m: 0.12
  lambda: 0.97
  ea_ac_distance_m: 0.02
  youngs_modulus_pa: 70.0e9
structure:
  mesh_elements: 120
modal:
  modes: 8
  rpm_min: 0
  rpm_max: 90
  rpm_step: 2

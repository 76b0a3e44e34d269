# A 5-m-radius exact troposkien rotor (Blackwell & Reis shape, H/D = 1), 3 blades, with a
# thin-walled NACA 0018 blade having a thicker leading-edge spar skin and one internal web.
#   Run:    vawt-modal configs/troposkien-5m.yaml --out out/troposkien-5m --plot
#   Expect: the pre-tension from the closed form tau0 = sigmaA Omega^2 h^2/theta_t^2 (...)
#           ("tension": "closed_form" in summary.json); the lowest mode is the antisymmetric
#           flatwise one; a smooth spanwise component in it, with no straight segments to
#           interrupt it.
name: troposkien-5m
rotor:
  blades: 3
  rotor_speed_rpm: 90
geometry:
  type: troposkien
  equator_radius_m: 5.0
  half_height_m: 5.0
section:
  type: naca_shell
  chord_m: 0.35
  thickness_ratio: 0.18
  wall_thickness_m: 0.003
  spar:
    end_x_over_c: 0.3
    wall_thickness_m: 0.006
  webs:
    - x_over_c: 0.3
      thickness_m: 0.004
  material: aluminium-6061-t6
structure:
  mesh_elements: 200
modal:
  modes: 8
  rpm_min: 0
  rpm_max: 150
  rpm_step: 2

# Four cruciform tail planes; dihedral: 0 starboard, 180 port, -90 upper, 90 lower.
planes:
  - name: upper_rudder
    position_m: {value: [-0.85, 0.0, -0.15], source: assumption, note: "centre of pressure"}
    dihedral_deg: {value: -90, source: assumption}
    area_m2: {value: 0.012, source: assumption, note: "0.10 m chord, 0.12 m span"}
    lift_slope_per_rad: {value: 2.5, source: empirical, note: "Whicker-Fehlner, hull reflection"}
    aspect_ratio: {value: 2.0, source: assumption, note: "effective, with the hull"}
    cd0: {value: 0.012, source: assumption}
    stall_deg: {value: 18, source: assumption}
    max_deflection_deg: {value: 25, source: assumption}
    max_rate_degps: {value: 20, source: assumption}
    natural_frequency_radps: {value: 12, source: assumption}
    damping_ratio: {value: 0.8, source: assumption}
  - name: lower_rudder
    position_m: {value: [-0.85, 0.0, 0.15], source: assumption, note: "centre of pressure"}
    dihedral_deg: {value: 90, source: assumption}
    area_m2: {value: 0.012, source: assumption, note: "0.10 m chord, 0.12 m span"}
    lift_slope_per_rad: {value: 2.5, source: empirical, note: "Whicker-Fehlner, hull reflection"}
    aspect_ratio: {value: 2.0, source: assumption, note: "effective, with the hull"}
    cd0: {value: 0.012, source: assumption}
    stall_deg: {value: 18, source: assumption}
    max_deflection_deg: {value: 25, source: assumption}
    max_rate_degps: {value: 20, source: assumption}
    natural_frequency_radps: {value: 12, source: assumption}
    damping_ratio: {value: 0.8, source: assumption}
  - name: starboard_sternplane
    position_m: {value: [-0.85, 0.15, 0.0], source: assumption, note: "centre of pressure"}
    dihedral_deg: {value: 0, source: assumption}
    area_m2: {value: 0.012, source: assumption, note: "0.10 m chord, 0.12 m span"}
    lift_slope_per_rad: {value: 2.5, source: empirical, note: "Whicker-Fehlner, hull reflection"}
    aspect_ratio: {value: 2.0, source: assumption, note: "effective, with the hull"}
    cd0: {value: 0.012, source: assumption}
    stall_deg: {value: 18, source: assumption}
    max_deflection_deg: {value: 25, source: assumption}
    max_rate_degps: {value: 20, source: assumption}
    natural_frequency_radps: {value: 12, source: assumption}
    damping_ratio: {value: 0.8, source: assumption}
  - name: port_sternplane
    position_m: {value: [-0.85, -0.15, 0.0], source: assumption, note: "centre of pressure"}
    dihedral_deg: {value: 180, source: assumption}
    area_m2: {value: 0.012, source: assumption, note: "0.10 m chord, 0.12 m span"}
    lift_slope_per_rad: {value: 2.5, source: empirical, note: "Whicker-Fehlner, hull reflection"}
    aspect_ratio: {value: 2.0, source: assumption, note: "effective, with the hull"}
    cd0: {value: 0.012, source: assumption}
    stall_deg: {value: 18, source: assumption}
    max_deflection_deg: {value: 25, source: assumption}
    max_rate_degps: {value: 20, source: assumption}
    natural_frequency_radps: {value: 12, source: assumption}
    damping_ratio: {value: 0.8, source: assumption}
modes:
  - name: normal
    note: "rudders for yaw, sternplanes for pitch, all four for roll"
    mixing:           # [rudder, sternplane, bowplane, roll]
      upper_rudder:         [1, 0, 0, 0.5]
      lower_rudder:         [-1, 0, 0, 0.5]
      starboard_sternplane: [0, 1, 0, 0.5]
      port_sternplane:      [0, -1, 0, 0.5]
  - name: no_roll
    note: "as normal, without roll control"
    mixing:
      upper_rudder:         [1, 0, 0, 0]
      lower_rudder:         [-1, 0, 0, 0]
      starboard_sternplane: [0, 1, 0, 0]
      port_sternplane:      [0, -1, 0, 0]
  - name: stern_depth
    note: "no bow planes: the bowplane command is added to the sternplanes"
    mixing:
      upper_rudder:         [1, 0, 0, 0]
      lower_rudder:         [-1, 0, 0, 0]
      starboard_sternplane: [0, 1, 0.5, 0]
      port_sternplane:      [0, -1, -0.5, 0]

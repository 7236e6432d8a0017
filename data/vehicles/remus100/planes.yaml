# REMUS 100 fins (Prestero 2001): four cruciform fins at x = -0.638 m, the rudders at
# dihedral 270 (upper) / 90 (lower), the stern planes at 0 (starboard) / 180 (port).
# Normal n = [0, -sin G, cos G]: upper rudder +y, lower -y, starboard stern plane +z,
# port -z.  A positive rudder command (+Y at the tail, SNAME delta_r) deflects the upper
# rudder +1 and the lower -1; a positive sternplane command (-Z at the tail, delta_s) the
# starboard plane -1 and the port +1, so each pair turns together as on the vehicle's
# linked shafts.  No bow planes and no roll command: those columns are zero.
# Each fin's lift slope is chosen so that the pairs reproduce Prestero's Y_uudr = 9.64,
# Z_uuds = -9.64, M_uuds = N_uudr = -6.15 (see the lift_slope note).
# Check (per-plane model, u = 1 m/s, rho = 1030), wrench per rad of each unit virtual command [X Y Z K M N] in N, N m:
#   standard rudder: [0, 9.64, 0, 0, 0, -6.15]
#   standard sternplane: [0, 0, -9.64, 0, -6.15, 0]
#   standard bowplane: none
#   standard roll: none
#   standard_2 rudder: [0, 9.64, 0, 0, 0, -6.15]
#   standard_2 sternplane: [0, 0, -9.64, 0, -6.15, 0]
#   standard_2 bowplane: none
#   standard_2 roll: none
#   standard_3 rudder: [0, 9.64, 0, 0, 0, -6.15]
#   standard_3 sternplane: [0, 0, -9.64, 0, -6.15, 0]
#   standard_3 bowplane: none
#   standard_3 roll: none
planes:
  - name: upper_rudder
    position_m: {value: [-0.6380, 0.0000, -0.0849], source: derived, note: "x_fin = -0.638 m (Prestero 2001: the ratio M_uuds / Z_uuds; the DSTO file's -0.6827 not used), 0.45 span out from the 0.0463 m Myring radius there; upper rudder, span up (270 = -90)"}
    dihedral_deg: {value: 270, source: assumption, note: "upper rudder, span up (270 = -90)"}
    area_m2: {value: 0.00665, source: public, note: "Prestero (2001) S_fin, one fin's planform (span 0.0857 m x chord 0.0776 m)"}
    lift_slope_per_rad: {value: 1.407, source: derived, note: "chosen so each fin pair reproduces Prestero's tabulated Y_uudr = -Z_uuds = rho S C_La = 9.64 kg/m (M_uuds = N_uudr = -0.638 x 9.64 = -6.15): 9.64 / (1030 x 0.00665) = 1.407/rad.  The DATCOM slope for AR_e 2.21 is 3.12 (Prestero: 3.12); Prestero's 1/2 rho c_La S_fin counts one fin per pair and gives 10.7, not 9.64 (hydrodynamics.md s3; PythonVehicleSimulator issue 7 doubles the area)"}
    aspect_ratio: {value: 1.105, source: public, note: "Prestero (2001): his effective AR 2.21 (hull as reflection plane) halved, the geometric span^2 / area of one fin"}
    cd0: {value: 0.015, source: assumption, note: "assumption: thin section at chord Re ~ 1e5"}
    stall_deg: {value: 20, source: assumption, note: "tanh saturation scale; Prestero's model is linear (his fins stop at about 13.6 deg)"}
    max_deflection_deg: {value: 13.6, source: assumption, note: "assumption: about Prestero's fin stop of 13.6 deg (not re-checked against the thesis); rate, wn, zeta assumed"}
    max_rate_degps: {value: 30, source: assumption}
    natural_frequency_radps: {value: 15, source: assumption}
    damping_ratio: {value: 0.8, source: assumption}
  - name: lower_rudder
    position_m: {value: [-0.6380, 0.0000, 0.0849], source: derived, note: "x_fin = -0.638 m (Prestero 2001: the ratio M_uuds / Z_uuds; the DSTO file's -0.6827 not used), 0.45 span out from the 0.0463 m Myring radius there; lower rudder, span down"}
    dihedral_deg: {value: 90, source: assumption, note: "lower rudder, span down"}
    area_m2: {value: 0.00665, source: public, note: "Prestero (2001) S_fin, one fin's planform (span 0.0857 m x chord 0.0776 m)"}
    lift_slope_per_rad: {value: 1.407, source: derived, note: "chosen so each fin pair reproduces Prestero's tabulated Y_uudr = -Z_uuds = rho S C_La = 9.64 kg/m (M_uuds = N_uudr = -0.638 x 9.64 = -6.15): 9.64 / (1030 x 0.00665) = 1.407/rad.  The DATCOM slope for AR_e 2.21 is 3.12 (Prestero: 3.12); Prestero's 1/2 rho c_La S_fin counts one fin per pair and gives 10.7, not 9.64 (hydrodynamics.md s3; PythonVehicleSimulator issue 7 doubles the area)"}
    aspect_ratio: {value: 1.105, source: public, note: "Prestero (2001): his effective AR 2.21 (hull as reflection plane) halved, the geometric span^2 / area of one fin"}
    cd0: {value: 0.015, source: assumption, note: "assumption: thin section at chord Re ~ 1e5"}
    stall_deg: {value: 20, source: assumption, note: "tanh saturation scale; Prestero's model is linear (his fins stop at about 13.6 deg)"}
    max_deflection_deg: {value: 13.6, source: assumption, note: "assumption: about Prestero's fin stop of 13.6 deg (not re-checked against the thesis); rate, wn, zeta assumed"}
    max_rate_degps: {value: 30, source: assumption}
    natural_frequency_radps: {value: 15, source: assumption}
    damping_ratio: {value: 0.8, source: assumption}
  - name: starboard_sternplane
    position_m: {value: [-0.6380, 0.0849, 0.0000], source: derived, note: "x_fin = -0.638 m (Prestero 2001: the ratio M_uuds / Z_uuds; the DSTO file's -0.6827 not used), 0.45 span out from the 0.0463 m Myring radius there; starboard stern plane"}
    dihedral_deg: {value: 0, source: assumption, note: "starboard stern plane"}
    area_m2: {value: 0.00665, source: public, note: "Prestero (2001) S_fin, one fin's planform (span 0.0857 m x chord 0.0776 m)"}
    lift_slope_per_rad: {value: 1.407, source: derived, note: "chosen so each fin pair reproduces Prestero's tabulated Y_uudr = -Z_uuds = rho S C_La = 9.64 kg/m (M_uuds = N_uudr = -0.638 x 9.64 = -6.15): 9.64 / (1030 x 0.00665) = 1.407/rad.  The DATCOM slope for AR_e 2.21 is 3.12 (Prestero: 3.12); Prestero's 1/2 rho c_La S_fin counts one fin per pair and gives 10.7, not 9.64 (hydrodynamics.md s3; PythonVehicleSimulator issue 7 doubles the area)"}
    aspect_ratio: {value: 1.105, source: public, note: "Prestero (2001): his effective AR 2.21 (hull as reflection plane) halved, the geometric span^2 / area of one fin"}
    cd0: {value: 0.015, source: assumption, note: "assumption: thin section at chord Re ~ 1e5"}
    stall_deg: {value: 20, source: assumption, note: "tanh saturation scale; Prestero's model is linear (his fins stop at about 13.6 deg)"}
    max_deflection_deg: {value: 13.6, source: assumption, note: "assumption: about Prestero's fin stop of 13.6 deg (not re-checked against the thesis); rate, wn, zeta assumed"}
    max_rate_degps: {value: 30, source: assumption}
    natural_frequency_radps: {value: 15, source: assumption}
    damping_ratio: {value: 0.8, source: assumption}
  - name: port_sternplane
    position_m: {value: [-0.6380, -0.0849, 0.0000], source: derived, note: "x_fin = -0.638 m (Prestero 2001: the ratio M_uuds / Z_uuds; the DSTO file's -0.6827 not used), 0.45 span out from the 0.0463 m Myring radius there; port stern plane"}
    dihedral_deg: {value: 180, source: assumption, note: "port stern plane"}
    area_m2: {value: 0.00665, source: public, note: "Prestero (2001) S_fin, one fin's planform (span 0.0857 m x chord 0.0776 m)"}
    lift_slope_per_rad: {value: 1.407, source: derived, note: "chosen so each fin pair reproduces Prestero's tabulated Y_uudr = -Z_uuds = rho S C_La = 9.64 kg/m (M_uuds = N_uudr = -0.638 x 9.64 = -6.15): 9.64 / (1030 x 0.00665) = 1.407/rad.  The DATCOM slope for AR_e 2.21 is 3.12 (Prestero: 3.12); Prestero's 1/2 rho c_La S_fin counts one fin per pair and gives 10.7, not 9.64 (hydrodynamics.md s3; PythonVehicleSimulator issue 7 doubles the area)"}
    aspect_ratio: {value: 1.105, source: public, note: "Prestero (2001): his effective AR 2.21 (hull as reflection plane) halved, the geometric span^2 / area of one fin"}
    cd0: {value: 0.015, source: assumption, note: "assumption: thin section at chord Re ~ 1e5"}
    stall_deg: {value: 20, source: assumption, note: "tanh saturation scale; Prestero's model is linear (his fins stop at about 13.6 deg)"}
    max_deflection_deg: {value: 13.6, source: assumption, note: "assumption: about Prestero's fin stop of 13.6 deg (not re-checked against the thesis); rate, wn, zeta assumed"}
    max_rate_degps: {value: 30, source: assumption}
    natural_frequency_radps: {value: 15, source: assumption}
    damping_ratio: {value: 0.8, source: assumption}
modes:
  - name: standard
    note: "REMUS 100 has one mode: rudder pair for yaw, stern-plane pair for pitch, no bow planes, no roll control"
    mixing:   # [rudder, sternplane, bowplane, roll]
      upper_rudder: [1, 0, 0, 0]
      lower_rudder: [-1, 0, 0, 0]
      starboard_sternplane: [0, -1, 0, 0]
      port_sternplane: [0, 1, 0, 0]
  - name: standard_2
    note: "same as mode 1: REMUS has one mode in reality; simauv needs three"
    mixing:   # [rudder, sternplane, bowplane, roll]
      upper_rudder: [1, 0, 0, 0]
      lower_rudder: [-1, 0, 0, 0]
      starboard_sternplane: [0, -1, 0, 0]
      port_sternplane: [0, 1, 0, 0]
  - name: standard_3
    note: "same as mode 1: REMUS has one mode in reality; simauv needs three"
    mixing:   # [rudder, sternplane, bowplane, roll]
      upper_rudder: [1, 0, 0, 0]
      lower_rudder: [-1, 0, 0, 0]
      starboard_sternplane: [0, -1, 0, 0]
      port_sternplane: [0, 1, 0, 0]

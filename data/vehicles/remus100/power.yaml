# REMUS 100 battery and loads.  Hydroid's brochure gives about 1 kWh of Li-ion and an
# endurance of about 22 h at 3 kn (1.5 m/s) (figures as commonly quoted; shared/reference
# does not carry them); Prestero gives neither.  The hotel load is the
# remainder of that endurance once the propulsion chain of propulsion.yaml is paid for.
battery_capacity_kWh: {value: 1.0, source: public, note: "Hydroid/Kongsberg REMUS 100 brochure figure of about 1 kWh lithium-ion (quoted to one figure; not in shared/reference, not re-checked against a brochure copy)"}
initial_soc: {value: 1.0, source: assumption, note: "full charge at launch"}
hotel_W: {value: 30, source: derived, note: "brochure endurance 22 h at 1.5 m/s on 1 kWh: 1000 Wh / 22 h = 45.5 W at the battery; the propulsion chain of propulsion.yaml draws about 15 W there (trim at 1.5 m/s), leaving about 30 W for computer, navigation, sonar and CTD (a 10-40 W range is typical of a 100 m class AUV)"}
drive_efficiency: {value: 0.95, source: assumption, note: "small brushless motor controller, propulsion.md s3 table (0.95-0.98), low end for a 20 W drive"}
distribution_efficiency: {value: 0.98, source: assumption, note: "bus distribution and cabling losses"}

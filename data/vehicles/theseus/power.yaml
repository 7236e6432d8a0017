# Theseus battery and loads.  Neither the battery energy nor the hotel load is published;
# the values follow from the design statement (450 km at 2 m/s, paper s1.0) as explained.
battery_capacity_kWh: {value: 250, source: assumption, note: "sized for the 450 km design range at the 2 m/s design speed with this hotel load, plus about 10 % reserve; the sometimes-quoted 360 kWh Ag-Zn figure is unconfirmed (propulsion.md s4)"}
initial_soc: {value: 1.0, source: assumption, note: "a full charge at launch"}
hotel_W: {value: 2000, source: assumption, note: "navigation (INS + Doppler), computers, telemetry, cable-lay equipment and Arctic heating; chosen so that 2 m/s is near the energy-optimal cruise speed, as a designer would choose the design speed (optimisation.md s1)"}
drive_efficiency: {value: 0.96, source: assumption, note: "motor controller / inverter, propulsion.md s3 table (0.95-0.98)"}
distribution_efficiency: {value: 0.98, source: assumption, note: "bus distribution and cabling losses"}

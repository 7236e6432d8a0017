# Lithium-ion pack and electrical loads.
battery_capacity_kWh: {value: 1.0, source: assumption}
initial_soc: {value: 0.95, source: assumption}
hotel_W: {value: 30, source: assumption, note: "sensors, computer, navigation"}
drive_efficiency: {value: 0.95, source: assumption}
distribution_efficiency: {value: 0.98, source: assumption}

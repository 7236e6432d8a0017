# Hull profile for `simauv derive`; the same stations as hydrodynamics.yaml crossflow.
reference_length_m: {value: 2.0, source: assumption, note: "overall length"}
profile:
  source: assumption
  note: "ogive nose, parallel mid-body, conical tail"
  x_m:        [1.0, 0.9, 0.7, 0.0, -0.5, -0.8, -1.0]
  diameter_m: [0.0, 0.14, 0.2, 0.2, 0.2, 0.12, 0.02]
crossflow_cd: {value: 1.1, source: public, note: "Hoerner 1965, circular cylinder"}
roughness_allowance: {value: 0.0004, source: assumption, note: "ITTC-57 allowance"}

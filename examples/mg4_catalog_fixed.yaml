# examples/mg4_catalog_fixed.yaml — the MG-4 catalog loop written as a vendor would give it:
# Q(s) = num/den in descending powers of s (here K (T1 s + 1)/(T1 s (T2 s + 1)^2) expanded,
# K = 0.312 N·m/rad, T1 = 0.015 s, T2 = 0.001 s). `dtg-synth verify` gives the same figures
# as examples/mg4_catalog.yaml.
name: mg4-catalog-fixed
gyro: MG-4
controller:
  structure: fixed
  num: [0.00468, 0.312]             # N·m/rad: K T1, K
  den: [1.5e-8, 3.0e-5, 0.015, 0]   # T1 T2², 2 T1 T2, T1, 0
requirements:
  bandwidth_hz: 50
  gain_margin_db: 10
  phase_margin_deg: 45
  cross_error_pct: 10
  cross_error_at_hz: 20
  disk_margin_deg: 40
  sensitivity_peak_db: 6

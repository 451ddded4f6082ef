# GVK-6: the catalog loop's bandwidth (53.0 Hz) with 10 dB / 45 deg margins.
name: gvk6
gyro: GVK-6
requirements:
  bandwidth_hz: 52
  gain_margin_db: 10
  phase_margin_deg: 45
  cross_error_pct: 6
  cross_error_at_hz: 20
  peak_db: 3
  # Robustness of the coupled two-axis loop (docs/specs-and-requirements.md, "Metric definitions"); the catalog
  # loop has 27.7° and 6.7 dB.
  disk_margin_deg: 30         # min, balanced disk margin of the 2×2 loop
  sensitivity_peak_db: 6      # max, peak of sigma_max of S = (I + L)^-1
  min_decay_rate_per_s: 10    # min, slowest closed-loop mode: bounds T1 by what it costs
objective: min_cross_error

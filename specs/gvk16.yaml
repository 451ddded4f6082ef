# GVK-16: the catalog loop's bandwidth (93.0 Hz). Its catalog loop has 7.2 dB / 38 deg;
# 8 dB / 40 deg are asked (10 dB is not reachable at this bandwidth in the default bounds).
name: gvk16
gyro: GVK-16
requirements:
  bandwidth_hz: 93
  gain_margin_db: 8
  phase_margin_deg: 40
  cross_error_pct: 11
  cross_error_at_hz: 20
  peak_db: 3.5
  # Robustness of the coupled two-axis loop (docs/specs-and-requirements.md, "Metric definitions"); the catalog
  # loop has 20.1° and 10.0 dB; with 30° and 6 dB the synthesis reports the spec
  # infeasible (29.3°, 7.3 dB reached, bandwidth 88 Hz).
  disk_margin_deg: 25         # min, balanced disk margin of the 2×2 loop
  sensitivity_peak_db: 8      # max, peak of sigma_max of S = (I + L)^-1
  min_decay_rate_per_s: 10    # min, slowest closed-loop mode: bounds T1 by what it costs
objective: min_cross_error

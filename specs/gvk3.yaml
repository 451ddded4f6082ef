# GVK-3: the catalog loop's bandwidth (97.5 Hz). The catalog loop has a 9.8 dB gain margin;
# 10 dB is not reachable at this bandwidth within the default bounds (see
# specs/gvk3_10db.yaml), so 8 dB is asked.
name: gvk3
gyro: GVK-3
requirements:
  bandwidth_hz: 97
  gain_margin_db: 8
  phase_margin_deg: 45
  cross_error_pct: 9
  cross_error_at_hz: 20
  peak_db: 3
  # Robustness of the coupled two-axis loop (docs/specs-and-requirements.md, "Metric definitions"); the catalog
  # loop has 26.0° and 7.3 dB; with 30° and 6 dB the synthesis reports the spec
  # infeasible (29.95°, 6.7 dB reached within the cross error asked).
  disk_margin_deg: 28         # min, balanced disk margin of the 2×2 loop
  sensitivity_peak_db: 7      # max, peak of sigma_max of S = (I + L)^-1
  min_decay_rate_per_s: 10    # min, slowest closed-loop mode: bounds T1 by what it costs
objective: min_cross_error

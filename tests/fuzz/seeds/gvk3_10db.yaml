# GVK-3 with a 10 dB gain margin at the catalog bandwidth: infeasible within the default
# search bounds. Kept to show what an infeasible result reports.
name: gvk3_10db
gyro: GVK-3
requirements:
  bandwidth_hz: 97
  gain_margin_db: 10
  phase_margin_deg: 45
  cross_error_pct: 9
  cross_error_at_hz: 20
  peak_db: 3
objective: min_cross_error

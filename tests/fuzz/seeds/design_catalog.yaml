name: mg4-catalog
gyro: MG-4
loop: {K: 0.312, T1: 0.015, T2: 0.001}
requirements:
  bandwidth_hz: 20
  gain_margin_db: 6
  phase_margin_deg: 30
  cross_error_pct: 10
  cross_error_at_hz: 12.5
  peak_db: 6
  overshoot_pct: 50

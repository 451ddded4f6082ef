# As specs/mg4_comp.yaml, designed over the parameter spread A ±5 %, H ±2 % (nominal and
# corners) and verified on a 9×9 sample of the box. A fixed compensator cannot follow a
# ±7 % spread of A/H: the worst case over the box cannot reach 0.2 % (the report says by
# how much), so the band requirement is set at 0.35 %.
name: mg4_robust
gyro: MG-4
requirements:
  bandwidth_hz: 60
  gain_margin_db: 10
  phase_margin_deg: 45
  cross_error_pct: 0.35
  cross_error_band_hz: [0.1, 20]
  peak_db: 3
  # Robustness of the coupled two-axis loop (docs/specs-and-requirements.md, "Metric definitions"): limits the
  # catalog loop meets (47.0°, 3.6 dB, 2.5 dB; the simultaneous phase margin, 48.2° there,
  # follows the disk margin closely for this loop). No decay-rate limit: T1 then ends on
  # its search bound, and the report says what raising it would be worth.
  disk_margin_deg: 40         # min, balanced disk margin of the 2×2 loop
  sensitivity_peak_db: 4.5    # max, peak of sigma_max of S = (I + L)^-1
  complementary_peak_db: 4.5  # max, peak of sigma_max of T = L (I + L)^-1
  settling_time_s: 0.2        # max, s, settled for good within ...
  settling_band_pct: 0.1      # ... ± this % of the final value (as specs/mg4.yaml)
search:
  K: [0.03, 6.0]
  T1: [5.0e-4, 0.3]
  T2: [3.0e-5, 5.0e-3]
objective: min_cross_error
compensator: {order: 2, band_hz: [0.1, 20], max_gain_db: 20, main_tolerance_pct: 1, sample_rate_hz: 10000}
tolerances: {A_pct: 5, H_pct: 2}

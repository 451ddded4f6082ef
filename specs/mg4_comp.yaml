# MG-4 with the requirements of specs/mg4.yaml and an order-2 decoupling compensator:
# the worst compensated cross-channel error over 0.1-20 Hz must stay below 0.2 %.
name: mg4_comp
gyro: MG-4
requirements:
  bandwidth_hz: 60
  gain_margin_db: 10
  phase_margin_deg: 45
  cross_error_pct: 0.2
  cross_error_band_hz: [0.1, 20]   # worst over the band, compensated outputs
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
compensator:
  order: 2
  band_hz: [0.1, 20]
  max_gain_db: 20            # bound on |C(jw)| above the band (noise)
  main_tolerance_pct: 1      # |main_c - main| <= 1 % of |main| in the band
  sample_rate_hz: 10000      # Tustin form for firmware

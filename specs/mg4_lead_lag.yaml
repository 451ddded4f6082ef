# specs/mg4.yaml searched in the lead-lag structure K (T1 s+1)(T3 s+1)/(T1 s (T4 s+1)(T2 s+1)):
# a lead (T3 > T4) or a second lag (T3 < T4) in place of one of the paper's two lags. Its
# search box holds the paper's loop (T3 = 0, T4 = T2), so its optimum is never worse than
# results/mg4's (docs/controllers.md).
name: mg4_lead_lag
gyro: MG-4
controller: {structure: pi_lead_lag}
requirements:
  bandwidth_hz: 60            # minimum -3 dB bandwidth of the main channel
  gain_margin_db: 10          # minimum, loop-at-a-time
  phase_margin_deg: 45        # minimum, loop-at-a-time
  cross_error_pct: 5          # maximum cross-channel error ...
  cross_error_at_hz: 20       # ... at this frequency
  peak_db: 3                  # maximum main-channel peak
  disk_margin_deg: 40         # min, balanced disk margin of the 2×2 loop
  sensitivity_peak_db: 4.5    # max, peak of sigma_max of S = (I + L)^-1
  complementary_peak_db: 4.5  # max, peak of sigma_max of T = L (I + L)^-1
  settling_time_s: 0.2        # max, s, settled for good within ...
  settling_band_pct: 0.1      # ... ± this % of the final value (as specs/mg4.yaml)
search:
  K: [0.03, 6.0]
  T1: [5.0e-4, 0.3]
  T2: [3.0e-5, 5.0e-3]
  T3: [0, 5.0e-3]
  T4: [3.0e-5, 5.0e-3]
objective: min_cross_error

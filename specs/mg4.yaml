# MG-4 rebalance loop: the catalog loop's bandwidth (60.3 Hz) with classical margins, a
# cross-channel error at 20 Hz below the catalog loop's 7.4 %, and robustness limits of the
# coupled loop that the catalog loop meets (specs/mg4_classic.yaml: the same without them).
name: mg4
gyro: MG-4
requirements:
  bandwidth_hz: 60            # minimum -3 dB bandwidth of the main channel
  gain_margin_db: 10          # minimum, loop-at-a-time
  phase_margin_deg: 45        # minimum, loop-at-a-time
  cross_error_pct: 5          # maximum cross-channel error ...
  cross_error_at_hz: 20       # ... at this frequency
  peak_db: 3                  # maximum main-channel peak
  # Robustness of the coupled two-axis loop (docs/specs-and-requirements.md, "Metric definitions"): limits the
  # catalog loop meets (47.0°, 3.6 dB, 2.5 dB; the simultaneous phase margin, 48.2° there,
  # follows the disk margin closely for this loop).
  disk_margin_deg: 40         # min, balanced disk margin of the 2×2 loop
  sensitivity_peak_db: 4.5    # max, peak of sigma_max of S = (I + L)^-1
  complementary_peak_db: 4.5  # max, peak of sigma_max of T = L (I + L)^-1
  # The step settled for good to 0.1 % (the catalog loop: 0.063 s). Without it the least
  # cross error puts T1 on its search bound and the step creeps to 0.1 % for 0.8 s.
  settling_time_s: 0.2        # max, s, to settle within ...
  settling_band_pct: 0.1      # ... ± this % of the final value
search:
  K: [0.03, 6.0]
  T1: [5.0e-4, 0.3]
  T2: [3.0e-5, 5.0e-3]
objective: min_cross_error

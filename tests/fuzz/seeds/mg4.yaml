# MG-4 rebalance loop: the catalog loop's bandwidth (60.3 Hz) with classical margins,
# and a cross-channel error at 20 Hz below the catalog loop's 7.4 %.
name: mg4
gyro: MG-4
requirements:
  bandwidth_hz: 60            # minimum -3 dB bandwidth of the main channel
  gain_margin_db: 10          # minimum, loop-at-a-time
  phase_margin_deg: 45        # minimum, loop-at-a-time
  cross_error_pct: 5          # maximum cross-channel error ...
  cross_error_at_hz: 20       # ... at this frequency
  peak_db: 3                  # maximum main-channel peak
search:
  K: [0.03, 6.0]
  T1: [5.0e-4, 0.3]
  T2: [3.0e-5, 5.0e-3]
objective: min_cross_error

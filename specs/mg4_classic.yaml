# specs/mg4.yaml without its robustness limits: the catalog loop's bandwidth (60.3 Hz)
# with classical (loop-at-a-time) margins only, and a cross-channel error at 20 Hz below the
# catalog loop's 7.4 %. Kept to show what robustness costs: the optimizer then drives the
# loop to a fragile corner (simultaneous phase margin ~22°, |S| peak ~8.4 dB) and T1 to its
# upper search bound (results/README.md compares the two designs with the catalog loop).
name: mg4_classic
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

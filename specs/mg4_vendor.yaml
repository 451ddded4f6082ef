# A vendor's MG-4 loop given as a transfer function (here the catalog loop
# K (T1 s + 1)/(T1 s (T2 s + 1)^2), K = 0.312 N·m/rad, T1 = 0.015 s, T2 = 0.001 s, expanded),
# with only its gain searched: Q(s) = K·num(s)/den(s), K a factor in [0.1, 10]. What the
# vendor's shape can reach on specs/mg4_classic.yaml's bandwidth and margins, against the
# catalog loop (K = 1) and the synthesized loops.
name: mg4_vendor
gyro: MG-4
controller:
  structure: fixed
  num: [0.00468, 0.312]             # N·m/rad: K T1, K
  den: [1.5e-8, 3.0e-5, 0.015, 0]   # T1 T2², 2 T1 T2, T1, 0
requirements:
  bandwidth_hz: 60            # minimum -3 dB bandwidth of the main channel
  gain_margin_db: 10          # minimum, loop-at-a-time
  phase_margin_deg: 45        # minimum, loop-at-a-time
  peak_db: 3                  # maximum main-channel peak
search:
  K: [0.1, 10]
objective: min_cross_error

# examples/mg4_catalog.yaml — the MG-4 catalog loop (paper, Table 1) as a design file,
# with requirements to check it against (`dtg-synth verify examples/mg4_catalog.yaml`).
name: mg4-catalog
gyro: MG-4
loop:                         # W(s) = K (T1 s + 1)/(T1 s (T2 s + 1)^2), SI units
  K: 0.312                    # N·m/rad (K_as·K_amp·K_tq of Table 1)
  T1: 0.015                   # s
  T2: 0.001                   # s
requirements:
  bandwidth_hz: 50            # min, -3 dB of the main channel
  gain_margin_db: 10          # min, loop-at-a-time
  phase_margin_deg: 45        # min, loop-at-a-time
  cross_error_pct: 10         # max cross-channel error ...
  cross_error_at_hz: 20       # ... at 20 Hz (the paper's Fig. 4 frequency)
  disk_margin_deg: 40         # min, balanced disk margin of the coupled 2×2 loop
  sensitivity_peak_db: 6      # max, peak of sigma_max of S = (I + L)^-1

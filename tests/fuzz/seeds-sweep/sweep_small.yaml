# examples/sweep_small.yaml — a small design-space sweep (8 specs, well under a second): MG-4 and
# GVK-16 × two bandwidths × two cross-error limits, loop only. `dtg-synth sweep examples/sweep_small.yaml --out /tmp/small`
# The nightly one is specs/sweeps/nightly.yaml (1400 specs).
name: small
gyros: [MG-4, GVK-16]
requirements:
  bandwidth_hz: [40, 80]                  # min -3 dB bandwidth, Hz
  cross_error_pct: [4, 8]                 # max at 20 Hz, %
  cross_error_at_hz: 20
  gain_margin_db: 8                       # min, loop-at-a-time
  phase_margin_deg: 40                    # min, loop-at-a-time
  peak_db: 3.5                            # max main-channel peak
map: [bandwidth_hz, cross_error_pct]      # axes of the feasibility maps

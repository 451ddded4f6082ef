# Nightly design-space sweep: every catalog gyro × a grid of requirement levels ×
# compensator off/on. 5 × 7 × 5 × 2 × 2 × 2 = 1400 specs, about a minute or two on 2 cores.
#
#   dtg-synth sweep specs/sweeps/nightly.yaml                  # -> results/sweeps/nightly/
#   dtg-synth sweep specs/sweeps/nightly.yaml --shard 2/4      # one quarter of the specs
#   dtg-synth sweep merge results/sweeps/nightly/shard-*-of-4 --out results/sweeps/nightly
#
# Format (README.md, "Sweeps"): the keys of a spec file, with `gyros` (a list) instead of
# `gyro`, and where any requirement, search, objective, compensator or tolerances key may
# give a list of values. The specs are the product of all the lists.
#   - a single value:          peak_db: 3.5
#   - a list:                  gain_margin_db: [6, 10]        (`none`: no requirement)
#   - a linear range:          bandwidth_hz: {from: 20, to: 100, steps: 5}
#   - a geometric range:       cross_error_pct: {from: 1, to: 16, steps: 5, log: true}
#   - pairs ([min, max]):      search: {T2: [[3.0e-5, 5.0e-3], [1.0e-4, 2.0e-3]]}
#   - objective, compensator and tolerances: one value or a list of values, each as in a
#     spec file (`none` for no compensator / no tolerances)
# Spec ids are `<index>-<hash>`: index in the product order (gyro, then requirements,
# search, objective, compensator, tolerances; the last varies fastest), hash of the
# spec's content. They are the same on every run: resuming and sharding rely on them.
name: nightly
gyros: all                       # every catalog gyro (or a list: [MG-4, GVK-16, {name: x, A: ...}])
requirements:
  bandwidth_hz: [25, 35, 50, 70, 100, 140, 200]               # min -3 dB bandwidth, Hz
  cross_error_pct: {from: 1, to: 16, steps: 5, log: true}     # max at 20 Hz: 1, 2, 4, 8, 16 %
  cross_error_at_hz: 20
  gain_margin_db: [6, 10]        # min, loop-at-a-time
  phase_margin_deg: [35, 45]     # min, loop-at-a-time
  peak_db: 3.5                   # max main-channel peak
  # Robustness of the coupled 2×2 loop (docs/specs-and-requirements.md, "Metric definitions"): without these the
  # optimizer drives every design to a fragile corner (disk margin ~20°, |S| peaks ~9 dB).
  disk_margin_deg: 30            # min, balanced disk margin (both channels at once)
  sensitivity_peak_db: 6         # max, peak of sigma_max of (I + L)^-1
  min_decay_rate_per_s: 5        # min, slowest closed-loop mode (prices a slow integrator)
objective: min_cross_error
compensator: [none, {order: 2, band_hz: [0.1, 20]}]
# Axes of the feasibility maps in summary.md and <gyro>-feasibility.svg (x, then y).
# Default: the first two swept requirements. Each cell sums over the other axes.
map: [bandwidth_hz, cross_error_pct]

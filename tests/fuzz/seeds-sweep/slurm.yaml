# Sweep of tests/slurm/run.sh (a one-node Slurm cluster): 2 gyros x 5 bandwidths x 5 cross
# errors x compensator off/on = 100 specs, in 4 shards of 25. The tolerance box makes each
# spec slow enough (its 81 plants verified) that task 1 is still running when the test
# cancels it after its first results: without it the shard's 25 specs took 0.1 s, and the
# cancellation came after 17-22 of them.
name: slurm-ci
gyros: [MG-4, GVK-16]
requirements:
  bandwidth_hz: [30, 45, 60, 80, 100]
  cross_error_pct: [2, 4, 8, 16, 32]
  gain_margin_db: 8
  phase_margin_deg: 40
  peak_db: 3.5
compensator: [none, {order: 2, band_hz: [0.1, 20]}]
tolerances: {A_pct: 5, H_pct: 2}

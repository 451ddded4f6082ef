# The 10^5-spec sweep of tests/slurm/run.sh (part 5): MG-4 with a decoupling compensator
# × 10 bandwidths × 10 phase margins × 1000 cross-error limits = 100 000 specs. Every spec
# runs, through a Slurm job array and its streaming merge, in about a minute of CPU: the
# specs of one bandwidth and phase margin differ only in the cross-error limit, which the
# compensated loop search does not read, so the sweep is 100 loop searches (about 85 ms
# each) and 100 000 checks against a limit (well under a millisecond each). This is what
# "a size that fits CI" means here: the full count of specs, results, merge and summaries
# at the scale of a cluster sweep, with the synthesis work of 100 specs; a sweep of 10^5
# distinct searches is 15-140 CPU-hours (docs/sweeps.md, "Scale").
# run.sh also runs a 2x10^4-spec version of it (steps: 200) in 2 shards, so that both
# sweeps have 10^4 specs per task: the peak memory of a task must not grow with the sweep.
name: slurm-1e5
gyros: [MG-4]
requirements:
  bandwidth_hz: {from: 20, to: 110, steps: 10}
  phase_margin_deg: {from: 30, to: 48, steps: 10}
  cross_error_pct: {from: 0.5, to: 16, steps: 1000, log: true}
  cross_error_at_hz: 20
  gain_margin_db: 6
  peak_db: 3.5
objective: min_cross_error
compensator: {order: 2, band_hz: [0.1, 20]}
map: [bandwidth_hz, phase_margin_deg]

# examples/mg4_lead_lag.yaml — the MG-4 catalog loop in the lead-lag structure, its second lag
# made faster (T3 = 0, T4 = 0.8 ms in place of T2 = 1 ms): it meets the same requirements
# with a cross error of 7.15 % at 20 Hz (the catalog loop's: 7.41 %). A lead (T3 > T4) or a
# zero (T3 > 0) here costs disk margin or stability near the nutation frequency: try it.
# `dtg-synth verify examples/mg4_lead_lag.yaml`; `dtg-synth compare examples/mg4_catalog.yaml
# examples/mg4_lead_lag.yaml` sets it beside the catalog loop.
name: mg4-lead-lag
gyro: MG-4
controller:
  structure: pi_lead_lag            # K (T1 s + 1)(T3 s + 1)/(T1 s (T4 s + 1)(T2 s + 1))
  params: {K: 0.312, T1: 0.015, T2: 0.001, T3: 0, T4: 0.0008}
requirements:
  bandwidth_hz: 50
  gain_margin_db: 10
  phase_margin_deg: 45
  cross_error_pct: 10
  cross_error_at_hz: 20
  disk_margin_deg: 40
  sensitivity_peak_db: 6

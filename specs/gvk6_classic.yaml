# specs/gvk6.yaml without its robustness limits (classical requirements only), kept to show
# what the robustness costs in cross error (results/README.md).
# GVK-6: the catalog loop's bandwidth (53.0 Hz) with 10 dB / 45 deg margins.
name: gvk6_classic
gyro: GVK-6
requirements:
  bandwidth_hz: 52
  gain_margin_db: 10
  phase_margin_deg: 45
  cross_error_pct: 6
  cross_error_at_hz: 20
  peak_db: 3
objective: min_cross_error

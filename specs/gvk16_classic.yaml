# specs/gvk16.yaml without its robustness limits (classical requirements only), kept to show
# what the robustness costs in cross error (results/README.md).
# GVK-16: the catalog loop's bandwidth (93.0 Hz). Its catalog loop has 7.2 dB / 38 deg;
# 8 dB / 40 deg are asked (10 dB is not reachable at this bandwidth in the default bounds).
name: gvk16_classic
gyro: GVK-16
requirements:
  bandwidth_hz: 93
  gain_margin_db: 8
  phase_margin_deg: 40
  cross_error_pct: 11
  cross_error_at_hz: 20
  peak_db: 3.5
objective: min_cross_error

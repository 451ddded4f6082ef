# specs/gvk3.yaml without its robustness limits (classical requirements only), kept to show
# what the robustness costs in cross error (results/README.md).
# GVK-3: the catalog loop's bandwidth (97.5 Hz). The catalog loop has a 9.8 dB gain margin;
# 10 dB is not reachable at this bandwidth within the default bounds (see
# specs/gvk3_10db.yaml), so 8 dB is asked.
name: gvk3_classic
gyro: GVK-3
requirements:
  bandwidth_hz: 97
  gain_margin_db: 8
  phase_margin_deg: 45
  cross_error_pct: 9
  cross_error_at_hz: 20
  peak_db: 3
objective: min_cross_error

# specs/kind0591.yaml without its robustness limits (classical requirements only), kept to show
# what the robustness costs in cross error (results/README.md).
# KIND 05-91: the catalog loop's bandwidth (198.8 Hz) with 10 dB / 45 deg margins; the
# least aggressive loop (lowest K: noise, torquer current) that meets them.
name: kind0591_classic
gyro: KIND 05-91
requirements:
  bandwidth_hz: 198
  gain_margin_db: 10
  phase_margin_deg: 45
  cross_error_pct: 3
  cross_error_at_hz: 20
  peak_db: 3
objective: min_gain

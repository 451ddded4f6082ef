generated_by: dtg-synth 0.1.0 from specs/gvk3_10db.yaml; regenerate with `dtg-synth specs/gvk3_10db.yaml`
name: gvk3_10db
gyro: GVK-3
loop:
  K: 10.132373688694784
  T1: 0.2999999999999999
  T2: 0.0010816986955165936
requirements:
  bandwidth_hz: 97.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 9.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
status: infeasible
objective:
  name: min_cross_error
  value: 8.253544675078626
  unit: '%'
implied_amplifier_gain_a_per_v: 4.712731948230132
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.3643854708262877
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.04941211714441
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 9.882042978667434
  unit: dB
  met: false
  note: loop-at-a-time, minimum over phase crossovers, at 146.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 52.791172593776096
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 52.19 Hz
- requirement: cross_error_pct
  kind: max
  limit: 9.0
  value: 8.253544675078626
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.9371999001753061
  unit: dB
  met: true
  note: max |main| (loop outputs), at 45.32 Hz
infeasibility:
  binding:
  - requirement: bandwidth_hz
    limit: 97.0
    achieved: 97.04941211714441
    shortfall: 0.0
    unit: Hz
    met: true
  - requirement: gain_margin_db
    limit: 10.0
    achieved: 9.882042978667434
    shortfall: 0.11795702133256647
    unit: dB
    met: false
  search_bounds_hit:
  - search.T1 max 0.3000
metrics:
  stable: true
  bandwidth_hz: 97.04941211714441
  bandwidth_above_range: false
  peak_db: 0.9371999001753061
  peak_hz: 45.321332865975215
  gain_margin_db: 9.882042978667434
  gain_margin_hz: 146.60278915932886
  phase_margin_deg: 52.791172593776096
  phase_margin_hz: 52.191756033820226
  simultaneous_gain_margin_db: 7.052807613982692
  simultaneous_phase_margin_deg: 28.701421924147326
  disk_margin_db: 4.5323686330999315
  disk_margin_deg: 28.626272361409416
  sensitivity_peak_db: 6.5812435732419985
  complementary_peak_db: 6.255141764848043
  min_damping: 0.03621183191971936
  min_decay_rate_per_s: 3.3643854708262877
  simultaneous_gain_margin_hz: 146.60278915932886
  simultaneous_phase_margin_hz: 247.69748567808264
  disk_margin_alpha: 0.5102819676487784
  disk_margin_hz: 246.93509771915063
  sensitivity_peak_hz: 102.00242772793383
  complementary_peak_hz: 249.52429930714118
  cross_error_pct:
    '20': 8.253544675078626
  overshoot_pct: 14.745978605185407
  settling_time_s: 0.013673787430412233
  peak_time_s: 0.008294115317247157
  poles:
  - re: -3.3643854708262877
    im: -0.00006423740847869625
    freq_hz: 0.5354585782461597
    damping: 0.9999999998177219
  - re: -3.3643854708262877
    im: 0.00006423740847869625
    freq_hz: 0.5354585782461597
    damping: 0.9999999998177219
  - re: -213.4367415988188
    im: -345.04805781487886
    freq_hz: 64.57326270298095
    damping: 0.5260615778256379
  - re: -213.4367415988188
    im: 345.04805781487886
    freq_hz: 64.57326270298095
    damping: 0.5260615778256379
  - re: -249.89216134889116
    im: -542.5732867544001
    freq_hz: 95.071850200034
    damping: 0.41833174209729723
  - re: -249.89216134889116
    im: 542.5732867544001
    freq_hz: 95.071850200034
    damping: 0.41833174209729723
  - re: -1325.2251316770396
    im: -114.45728655981569
    freq_hz: 211.70132938327043
    damping: 0.9962910059679402
  - re: -1325.2251316770396
    im: 114.45728655981569
    freq_hz: 211.70132938327043
    damping: 0.9962910059679402
  - re: -57.02529065268196
    im: -1573.736727110722
    freq_hz: 250.63235985263915
    damping: 0.03621183191971936
  - re: -57.02529065268196
    im: 1573.736727110722
    freq_hz: 250.63235985263915
    damping: 0.03621183191971936
  loop_at_a_time:
    gain_margin_db: 9.882042978667434
    gain_margin_hz: 146.60278915932886
    phase_margin_deg: 52.791172593776096
    phase_margin_hz: 52.191756033820226
    gain_crossings:
    - freq_hz: 52.191756033820226
      phase_margin_deg: 52.791172593776096
    - freq_hz: 250.1881054955465
      phase_margin_deg: -58.40477067372677
    - freq_hz: 263.33143289018415
      phase_margin_deg: -176.71997037125868
    phase_crossings:
    - freq_hz: 146.60278915932886
      gain_margin_db: 9.882042978667434
  simultaneous:
    gain_margin_db: 7.052807613982692
    gain_margin_hz: 146.60278915932886
    phase_margin_deg: 28.701421924147326
    phase_margin_hz: 247.69748567808264
    gain_crossings:
    - freq_hz: -44.994262183460684
      phase_margin_deg: -55.3167764058623
    - freq_hz: 63.954172821138485
      phase_margin_deg: 42.53889349333633
    - freq_hz: 247.69748567808264
      phase_margin_deg: -28.701421924147326
    - freq_hz: 275.87919721864773
      phase_margin_deg: 146.0343716184336
    phase_crossings:
    - freq_hz: -146.60278915932886
      gain_margin_db: 17.944566960416036
    - freq_hz: 146.60278915932886
      gain_margin_db: 7.052807613982692
  freq_range_hz:
  - 0.0005305164769729847
  - 263688.6631108325
catalog_metrics:
  loop:
    K: 9.674999999999999
    T1: 0.02
    T2: 0.001
  met: false
  metrics:
    stable: true
    bandwidth_hz: 97.54377197484452
    bandwidth_above_range: false
    peak_db: 1.935127726986547
    peak_hz: 39.11891858607363
    gain_margin_db: 9.81482797336151
    gain_margin_hz: 150.9876363134611
    phase_margin_deg: 48.06155708352367
    phase_margin_hz: 51.38162086628496
    simultaneous_gain_margin_db: 6.952319544434865
    simultaneous_phase_margin_deg: 26.11993645728421
    disk_margin_db: 4.090515627090946
    disk_margin_deg: 26.037346312969447
    sensitivity_peak_db: 7.311468578170014
    complementary_peak_db: 7.010565319484127
    min_damping: 0.03695943152032052
    min_decay_rate_per_s: 57.82759064123289
    simultaneous_gain_margin_hz: 150.9876363134611
    simultaneous_phase_margin_hz: 246.34467938853368
    disk_margin_alpha: 0.46242299194074576
    disk_margin_hz: 245.5143664388447
    sensitivity_peak_hz: 242.879971109259
    complementary_peak_hz: 247.88775139372888
    cross_error_pct:
      '20': 10.613040407427174
    overshoot_pct: 25.58104809547972
    settling_time_s: 0.039465020569158696
    peak_time_s: 0.008611682871393817
    poles:
    - re: -58.879127924260835
      im: -0.44035864302349936
      freq_hz: 9.371166335210699
      damping: 0.9999720332437645
    - re: -58.879127924260835
      im: 0.44035864302349936
      freq_hz: 9.371166335210699
      damping: 0.9999720332437645
    - re: -210.664877990255
      im: -310.08422211832294
      freq_hz: 59.66334727177165
      damping: 0.5619590284681075
    - re: -210.664877990255
      im: 310.08422211832294
      freq_hz: 59.66334727177165
      damping: 0.5619590284681075
    - re: -273.37060470915424
      im: -523.0288956655016
      freq_hz: 93.92713574241587
      damping: 0.4632131352839164
    - re: -273.37060470915424
      im: 523.0288956655016
      freq_hz: 93.92713574241587
      damping: 0.4632131352839164
    - re: -1399.2577987350976
      im: -120.1346751055008
      freq_hz: 223.51807284379072
      damping: 0.9963346251835838
    - re: -1399.2577987350976
      im: 120.1346751055008
      freq_hz: 223.51807284379072
      damping: 0.9963346251835838
    - re: -57.82759064123289
      im: -1563.5543766431094
      freq_hz: 249.01754488801254
      damping: 0.03695943152032052
    - re: -57.82759064123289
      im: 1563.5543766431094
      freq_hz: 249.01754488801254
      damping: 0.03695943152032052
    loop_at_a_time:
      gain_margin_db: 9.81482797336151
      gain_margin_hz: 150.9876363134611
      phase_margin_deg: 48.06155708352367
      phase_margin_hz: 51.38162086628496
      gain_crossings:
      - freq_hz: 51.38162086628496
        phase_margin_deg: 48.06155708352367
      - freq_hz: 248.6377667611409
        phase_margin_deg: -53.17181710698242
      - freq_hz: 263.27590866289034
        phase_margin_deg: -176.69109662651584
      phase_crossings:
      - freq_hz: 150.9876363134611
        gain_margin_db: 9.81482797336151
    simultaneous:
      gain_margin_db: 6.952319544434865
      gain_margin_hz: 150.9876363134611
      phase_margin_deg: 26.11993645728421
      phase_margin_hz: 246.34467938853368
      gain_crossings:
      - freq_hz: -44.37388402117472
        phase_margin_deg: -48.675057667342685
      - freq_hz: 62.96443831389139
        phase_margin_deg: 39.627664654065825
      - freq_hz: 246.34467938853368
        phase_margin_deg: -26.11993645728421
      - freq_hz: 276.72006610437296
        phase_margin_deg: 148.16330985542848
      phase_crossings:
      - freq_hz: -150.98763631346108
        gain_margin_db: 18.267946372325817
      - freq_hz: 150.9876363134611
        gain_margin_db: 6.952319544434865
    freq_range_hz:
    - 0.007957747154594767
    - 263688.6631108325
search_record:
  convex_solves: 75
  clarabel_iterations: 0
  outer_iterations: 11
  evaluations: 585
  grid_refinements: 0
  grid_points: 385

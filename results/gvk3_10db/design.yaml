generated_by: dtg-synth 0.1.0 from specs/gvk3_10db.yaml; regenerate with `dtg-synth specs/gvk3_10db.yaml`
name: gvk3_10db
gyro: GVK-3
loop:
  K: 10.132373688471937
  T1: 0.29999999996873117
  T2: 0.0010816986953029045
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
  value: 8.253544674769321
  unit: '%'
implied_amplifier_gain_a_per_v: 4.712731948126482
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.364385471180969
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.04941211709634
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 9.88204297872224
  unit: dB
  met: false
  note: loop-at-a-time, minimum over phase crossovers, at 146.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 52.79117259992165
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 52.19 Hz
- requirement: cross_error_pct
  kind: max
  limit: 9.0
  value: 8.253544674769321
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.9371998993736629
  unit: dB
  met: true
  note: max |main| (loop outputs), at 45.32 Hz
infeasibility:
  binding:
  - requirement: bandwidth_hz
    limit: 97.0
    achieved: 97.04941211709634
    shortfall: 0.0
    unit: Hz
    met: true
  - requirement: gain_margin_db
    limit: 10.0
    achieved: 9.88204297872224
    shortfall: 0.11795702127776053
    unit: dB
    met: false
  search_bounds_hit:
  - search.T1 max 0.3000
metrics:
  stable: true
  bandwidth_hz: 97.04941211709634
  bandwidth_above_range: false
  peak_db: 0.9371998993736629
  peak_hz: 45.32133249005205
  gain_margin_db: 9.88204297872224
  gain_margin_hz: 146.60278918833987
  phase_margin_deg: 52.79117259992165
  phase_margin_hz: 52.191756034798686
  simultaneous_gain_margin_db: 7.052807613743356
  simultaneous_gain_margin_hz: 146.60278918833984
  simultaneous_phase_margin_deg: 28.701421913178592
  simultaneous_phase_margin_hz: 247.69748567294155
  cross_error_pct:
    '20': 8.253544674769321
  overshoot_pct: 14.745978597648381
  settling_time_s: 0.013673787430831174
  peak_time_s: 0.008294115273299648
  poles:
  - re: -3.364385471180969
    im: -0.00006423739007108473
    freq_hz: 0.5354585783026089
    damping: 0.999999999817722
  - re: -3.364385471180969
    im: 0.00006423739007108473
    freq_hz: 0.5354585783026089
    damping: 0.999999999817722
  - re: -213.43674165304412
    im: -345.048057816691
    freq_hz: 64.57326270776628
    damping: 0.5260615779203034
  - re: -213.43674165304412
    im: 345.048057816691
    freq_hz: 64.57326270776628
    damping: 0.5260615779203034
  - re: -249.8921614471691
    im: -542.5732868174101
    freq_hz: 95.07185021568601
    damping: 0.4183317421929479
  - re: -249.8921614471691
    im: 542.5732868174101
    freq_hz: 95.07185021568601
    damping: 0.4183317421929479
  - re: -1325.2251318860476
    im: -114.45728658180798
    freq_hz: 211.7013294167129
    damping: 0.9962910059676862
  - re: -1325.2251318860476
    im: 114.45728658180798
    freq_hz: 211.7013294167129
    damping: 0.9962910059676862
  - re: -57.025290656073146
    im: -1573.736727071522
    freq_hz: 250.63235984642392
    damping: 0.036211831922770804
  - re: -57.025290656073146
    im: 1573.736727071522
    freq_hz: 250.63235984642392
    damping: 0.036211831922770804
  loop_at_a_time:
    gain_margin_db: 9.88204297872224
    gain_margin_hz: 146.60278918833987
    phase_margin_deg: 52.79117259992165
    phase_margin_hz: 52.191756034798686
    gain_crossings:
    - freq_hz: 52.191756034798686
      phase_margin_deg: 52.79117259992165
    - freq_hz: 250.1881054895683
      phase_margin_deg: -58.4047706515812
    - freq_hz: 263.3314328899832
      phase_margin_deg: -176.71997037117322
    phase_crossings:
    - freq_hz: 146.60278918833987
      gain_margin_db: 9.88204297872224
  simultaneous:
    gain_margin_db: 7.052807613743356
    gain_margin_hz: 146.60278918833984
    phase_margin_deg: 28.701421913178592
    phase_margin_hz: 247.69748567294155
    gain_crossings:
    - freq_hz: -44.99426218386416
      phase_margin_deg: -55.31677641184126
    - freq_hz: 63.95417282375378
      phase_margin_deg: 42.538893499869175
    - freq_hz: 247.69748567294155
      phase_margin_deg: -28.701421913178592
    - freq_hz: 275.87919722177605
      phase_margin_deg: 146.03437162728346
    phase_crossings:
    - freq_hz: -146.60278918833984
      gain_margin_db: 17.94456696294301
    - freq_hz: 146.60278918833984
      gain_margin_db: 7.052807613743356
  freq_range_hz:
  - 0.0005305164770282799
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
    simultaneous_gain_margin_hz: 150.9876363134611
    simultaneous_phase_margin_deg: 26.11993645728421
    simultaneous_phase_margin_hz: 246.34467938853368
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
  convex_solves: 104
  clarabel_iterations: 859
  outer_iterations: 17
  evaluations: 948
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/gvk3_classic.yaml; regenerate with `dtg-synth specs/gvk3_classic.yaml`
name: gvk3_classic
gyro: GVK-3
loop:
  K: 10.122984839364998
  T1: 0.29999999971102664
  T2: 0.0009660775441921617
requirements:
  bandwidth_hz: 97.0
  gain_margin_db: 8.0
  phase_margin_deg: 45.0
  cross_error_pct: 9.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
status: met
objective:
  name: min_cross_error
  value: 8.08437088848095
  unit: '%'
implied_amplifier_gain_a_per_v: 4.7083650415651155
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.364439544494115
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.04948191812448
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 9.57822763759268
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 164.2 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.090760405883145
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 246.2 Hz
- requirement: cross_error_pct
  kind: max
  limit: 9.0
  value: 8.08437088848095
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.5601598915305308
  unit: dB
  met: true
  note: max |main| (loop outputs), at 41.40 Hz
active_constraints:
- constraint: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.090760405883145
  unit: deg
  sensitivity: 0.01096180353858744
  sensitivity_unit: '% per deg'
  relaxed_limit: 40.5
  objective_change: -0.04932811592364348
- constraint: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.04948191812448
  unit: Hz
  sensitivity: 0.00602456728696392
  sensitivity_unit: '% per Hz'
  relaxed_limit: 87.3
  objective_change: -0.058438302683550034
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.29999999971102664
  unit: s
  sensitivity: -0.15042643350195695
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.014337170424394845
metrics:
  stable: true
  bandwidth_hz: 97.04948191812448
  bandwidth_above_range: false
  peak_db: 0.5601598915305308
  peak_hz: 41.40347484817054
  gain_margin_db: 9.57822763759268
  gain_margin_hz: 164.212071896489
  phase_margin_deg: 45.090760405883145
  phase_margin_hz: 246.19265699841523
  simultaneous_gain_margin_db: 6.633815249607395
  simultaneous_phase_margin_deg: 22.13013543327395
  disk_margin_db: 3.4249476129328302
  disk_margin_deg: 22.02872052195996
  sensitivity_peak_db: 8.68056668044288
  complementary_peak_db: 8.367303001301412
  min_damping: 0.03712017414533823
  min_decay_rate_per_s: 3.364439544494115
  simultaneous_gain_margin_hz: 164.21207189648902
  simultaneous_phase_margin_hz: 244.2683976994278
  disk_margin_alpha: 0.38928085105187044
  disk_margin_hz: 243.306262156022
  sensitivity_peak_hz: 241.20704568389533
  complementary_peak_hz: 245.28759315276903
  cross_error_pct:
    '20': 8.08437088848095
  overshoot_pct: 10.893151731971074
  settling_time_s: 0.013828928015193356
  peak_time_s: 0.008227536340722144
  poles:
  - re: -3.364439544494115
    im: -0.00006435284840612344
    freq_hz: 0.5354671843380351
    damping: 0.9999999998170721
  - re: -3.364439544494115
    im: 0.00006435284840612344
    freq_hz: 0.5354671843380351
    damping: 0.9999999998170721
  - re: -245.0499114214762
    im: -347.16633688894905
    freq_hz: 67.63128671519812
    damping: 0.5766695652441985
  - re: -245.0499114214762
    im: 347.16633688894905
    freq_hz: 67.63128671519812
    damping: 0.5766695652441985
  - re: -311.63923880669745
    im: -584.8675612091223
    freq_hz: 105.47411691898836
    damping: 0.4702473627304889
  - re: -311.63923880669745
    im: 584.8675612091223
    freq_hz: 105.47411691898836
    damping: 0.4702473627304889
  - re: -1452.7008467256983
    im: -128.1183955762248
    freq_hz: 232.10193882713506
    damping: 0.9961335168439642
  - re: -1452.7008467256983
    im: 128.1183955762248
    freq_hz: 232.10193882713506
    damping: 0.9961335168439642
  - re: -57.47275387940929
    im: -1547.2218406310415
    freq_hz: 246.4178329874736
    damping: 0.03712017414533823
  - re: -57.47275387940929
    im: 1547.2218406310415
    freq_hz: 246.4178329874736
    damping: 0.03712017414533823
  loop_at_a_time:
    gain_margin_db: 9.57822763759268
    gain_margin_hz: 164.212071896489
    phase_margin_deg: 45.090760405883145
    phase_margin_hz: 246.19265699841523
    gain_crossings:
    - freq_hz: 53.20263162992685
      phase_margin_deg: 55.988624103587824
    - freq_hz: 246.19265699841523
      phase_margin_deg: -45.090760405883145
    - freq_hz: 263.1887648399121
      phase_margin_deg: -176.72509940033444
    phase_crossings:
    - freq_hz: 164.212071896489
      gain_margin_db: 9.57822763759268
  simultaneous:
    gain_margin_db: 6.633815249607395
    gain_margin_hz: 164.21207189648902
    phase_margin_deg: 22.13013543327395
    phase_margin_hz: 244.2683976994278
    gain_crossings:
    - freq_hz: -45.57577109644297
      phase_margin_deg: -58.405203295506396
    - freq_hz: 66.14616263148669
      phase_margin_deg: 45.78855572019532
    - freq_hz: 244.2683976994278
      phase_margin_deg: -22.13013543327395
    - freq_hz: 277.8879529607699
      phase_margin_deg: 151.21303993900318
    phase_crossings:
    - freq_hz: -164.21207189648902
      gain_margin_db: 19.306258003279748
    - freq_hz: 164.21207189648902
      gain_margin_db: 6.633815249607395
  freq_range_hz:
  - 0.0005305164774840015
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
  convex_solves: 52
  clarabel_iterations: 422
  outer_iterations: 12
  evaluations: 535
  grid_refinements: 0
  grid_points: 385

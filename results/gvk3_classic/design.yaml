generated_by: dtg-synth 0.1.0 from specs/gvk3_classic.yaml; regenerate with `dtg-synth specs/gvk3_classic.yaml`
name: gvk3_classic
gyro: GVK-3
controller:
  structure: pi_double_lag
  params:
    K: 10.122984838555254
    T1: 0.3
    T2: 0.0009660775441921617
  num:
  - 3.036895451566576
  - 10.122984838555254
  den:
  - 2.7999174641770746e-7
  - 0.000579646526515297
  - 0.3
  - 0.0
  implied_amplifier_gain_a_per_v: 4.7083650411884905
loop:
  K: 10.122984838555254
  T1: 0.3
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
  value: 8.08437088828753
  unit: '%'
implied_amplifier_gain_a_per_v: 4.7083650411884905
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.3644395412255474
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.04948190907913
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 9.578227638435447
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 164.2 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.090760406380184
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 246.2 Hz
- requirement: cross_error_pct
  kind: max
  limit: 9.0
  value: 8.08437088828753
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.5601598912536503
  unit: dB
  met: true
  note: max |main| (loop outputs), at 41.40 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.04948190907913
  unit: Hz
  sensitivity: 0.006024567291710548
  sensitivity_unit: '% per Hz'
  relaxed_limit: 87.3
  objective_change: -0.05843830272959232
- constraint: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.090760406380184
  unit: deg
  sensitivity: 0.010961803537318158
  sensitivity_unit: '% per deg'
  relaxed_limit: 40.5
  objective_change: -0.04932811591793171
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.3
  unit: s
  sensitivity: -0.1504264333794967
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.014337170412723138
metrics:
  stable: true
  bandwidth_hz: 97.04948190907913
  bandwidth_above_range: false
  peak_db: 0.5601598912536503
  peak_hz: 41.40347483342003
  gain_margin_db: 9.578227638435447
  gain_margin_hz: 164.2120718970017
  phase_margin_deg: 45.090760406380184
  phase_margin_hz: 246.1926570001273
  simultaneous_gain_margin_db: 6.633815250311654
  simultaneous_phase_margin_deg: 22.130135433569535
  disk_margin_db: 3.4249476129854495
  disk_margin_deg: 22.02872052228172
  sensitivity_peak_db: 8.680566680301617
  complementary_peak_db: 8.367303001200225
  min_damping: 0.03712017414092864
  min_decay_rate_per_s: 3.3644395412255474
  simultaneous_gain_margin_hz: 164.21207189700172
  simultaneous_phase_margin_hz: 244.2683977013429
  disk_margin_alpha: 0.389280851057699
  disk_margin_hz: 243.30626204053388
  sensitivity_peak_hz: 241.20704597596108
  complementary_peak_hz: 245.2875928951617
  cross_error_pct:
    '20': 8.08437088828753
  overshoot_pct: 10.893151729523431
  settling_time_s: 0.013828928014942843
  settling_time_0p1_pct_s: 0.6666027429919639
  peak_time_s: 0.008227536332473709
  poles:
  - re: -3.3644395412255474
    im: -0.00006435282429578184
    freq_hz: 0.5354671838178263
    damping: 0.9999999998170722
  - re: -3.3644395412255474
    im: 0.00006435282429578184
    freq_hz: 0.5354671838178263
    damping: 0.9999999998170722
  - re: -245.0499114278335
    im: -347.16633686755733
    freq_hz: 67.6312867130001
    damping: 0.5766695652779008
  - re: -245.0499114278335
    im: 347.16633686755733
    freq_hz: 67.6312867130001
    damping: 0.5766695652779008
  - re: -311.6392388232236
    im: -584.8675611727793
    freq_hz: 105.4741169151205
    damping: 0.4702473627726705
  - re: -311.6392388232236
    im: 584.8675611727793
    freq_hz: 105.4741169151205
    damping: 0.4702473627726705
  - re: -1452.7008467125256
    im: -128.11839557189663
    freq_hz: 232.10193882498615
    damping: 0.9961335168441542
  - re: -1452.7008467125256
    im: 128.11839557189663
    freq_hz: 232.10193882498615
    damping: 0.9961335168441542
  - re: -57.47275387296696
    im: -1547.2218406416596
    freq_hz: 246.4178329891243
    damping: 0.03712017414092864
  - re: -57.47275387296696
    im: 1547.2218406416596
    freq_hz: 246.4178329891243
    damping: 0.03712017414092864
  loop_at_a_time:
    gain_margin_db: 9.578227638435447
    gain_margin_hz: 164.2120718970017
    phase_margin_deg: 45.090760406380184
    phase_margin_hz: 246.1926570001273
    gain_crossings:
    - freq_hz: 53.20263162621064
      phase_margin_deg: 55.9886241059577
    - freq_hz: 246.1926570001273
      phase_margin_deg: -45.090760406380184
    - freq_hz: 263.1887648399928
      phase_margin_deg: -176.72509940062494
    phase_crossings:
    - freq_hz: 164.2120718970017
      gain_margin_db: 9.578227638435447
  simultaneous:
    gain_margin_db: 6.633815250311654
    gain_margin_hz: 164.21207189700172
    phase_margin_deg: 22.130135433569535
    phase_margin_hz: 244.2683977013429
    gain_crossings:
    - freq_hz: -45.57577109361161
      phase_margin_deg: -58.40520329793674
    - freq_hz: 66.14616262587076
      phase_margin_deg: 45.78855572396293
    - freq_hz: 244.2683977013429
      phase_margin_deg: -22.130135433569535
    - freq_hz: 277.8879529597618
      phase_margin_deg: 151.21303993929052
    phase_crossings:
    - freq_hz: -164.2120718970017
      gain_margin_db: 19.30625800403918
    - freq_hz: 164.21207189700172
      gain_margin_db: 6.633815250311654
  freq_range_hz:
  - 0.0005305164769729845
  - 263688.6631108325
catalog_metrics:
  loop:
    K: 9.674999999999999
    T1: 0.02
    T2: 0.001
  met: false
  metrics:
    stable: true
    bandwidth_hz: 97.5437719748445
    bandwidth_above_range: false
    peak_db: 1.935127726986547
    peak_hz: 39.11891841227549
    gain_margin_db: 9.81482797336151
    gain_margin_hz: 150.9876363134611
    phase_margin_deg: 48.06155708352367
    phase_margin_hz: 51.38162086628496
    simultaneous_gain_margin_db: 6.952319544434865
    simultaneous_phase_margin_deg: 26.11993645728421
    disk_margin_db: 4.090515627090947
    disk_margin_deg: 26.037346312969454
    sensitivity_peak_db: 7.311468578170014
    complementary_peak_db: 7.010565319484127
    min_damping: 0.03695943152032056
    min_decay_rate_per_s: 57.82759064123296
    simultaneous_gain_margin_hz: 150.98763631346114
    simultaneous_phase_margin_hz: 246.3446793885337
    disk_margin_alpha: 0.4624229919407459
    disk_margin_hz: 245.51436670453614
    sensitivity_peak_hz: 242.8799708805363
    complementary_peak_hz: 247.88775138140107
    cross_error_pct:
      '20': 10.613040407427174
    overshoot_pct: 25.581048095479808
    settling_time_s: 0.03946502056915846
    settling_time_0p1_pct_s: 0.09054883801827487
    peak_time_s: 0.00861168282440921
    poles:
    - re: -58.879127924260864
      im: -0.4403586430220463
      freq_hz: 9.3711663352107
      damping: 0.9999720332437647
    - re: -58.879127924260864
      im: 0.4403586430220463
      freq_hz: 9.3711663352107
      damping: 0.9999720332437647
    - re: -210.6648779902549
      im: -310.08422211832317
      freq_hz: 59.66334727177166
      damping: 0.5619590284681071
    - re: -210.6648779902549
      im: 310.08422211832317
      freq_hz: 59.66334727177166
      damping: 0.5619590284681071
    - re: -273.370604709154
      im: -523.0288956655007
      freq_hz: 93.92713574241573
      damping: 0.4632131352839167
    - re: -273.370604709154
      im: 523.0288956655007
      freq_hz: 93.92713574241573
      damping: 0.4632131352839167
    - re: -1399.2577987350974
      im: -120.13467510550002
      freq_hz: 223.5180728437907
      damping: 0.9963346251835838
    - re: -1399.2577987350974
      im: 120.13467510550002
      freq_hz: 223.5180728437907
      damping: 0.9963346251835838
    - re: -57.82759064123296
      im: -1563.5543766431097
      freq_hz: 249.0175448880126
      damping: 0.03695943152032056
    - re: -57.82759064123296
      im: 1563.5543766431097
      freq_hz: 249.0175448880126
      damping: 0.03695943152032056
    loop_at_a_time:
      gain_margin_db: 9.81482797336151
      gain_margin_hz: 150.9876363134611
      phase_margin_deg: 48.06155708352367
      phase_margin_hz: 51.38162086628496
      gain_crossings:
      - freq_hz: 51.38162086628496
        phase_margin_deg: 48.06155708352367
      - freq_hz: 248.63776676114094
        phase_margin_deg: -53.17181710698253
      - freq_hz: 263.27590866289034
        phase_margin_deg: -176.69109662651584
      phase_crossings:
      - freq_hz: 150.9876363134611
        gain_margin_db: 9.81482797336151
    simultaneous:
      gain_margin_db: 6.952319544434865
      gain_margin_hz: 150.98763631346114
      phase_margin_deg: 26.11993645728421
      phase_margin_hz: 246.3446793885337
      gain_crossings:
      - freq_hz: -44.37388402117472
        phase_margin_deg: -48.675057667342685
      - freq_hz: 62.96443831389139
        phase_margin_deg: 39.627664654065825
      - freq_hz: 246.3446793885337
        phase_margin_deg: -26.11993645728421
      - freq_hz: 276.72006610437285
        phase_margin_deg: 148.16330985542848
      phase_crossings:
      - freq_hz: -150.9876363134611
        gain_margin_db: 18.26794637232582
      - freq_hz: 150.98763631346114
        gain_margin_db: 6.952319544434865
    freq_range_hz:
    - 0.007957747154594767
    - 263688.6631108325
search_record:
  convex_solves: 60
  clarabel_iterations: 0
  outer_iterations: 12
  evaluations: 545
  grid_refinements: 0
  grid_points: 385

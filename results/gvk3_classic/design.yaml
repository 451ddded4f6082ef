generated_by: dtg-synth 0.1.0 from specs/gvk3_classic.yaml; regenerate with `dtg-synth specs/gvk3_classic.yaml`
name: gvk3_classic
gyro: GVK-3
controller:
  structure: pi_double_lag
  params:
    K: 10.118353560861603
    T1: 0.3
    T2: 0.0009660775441921617
  num:
  - 3.035506068258481
  - 10.118353560861603
  den:
  - 2.7999174641770746e-7
  - 0.000579646526515297
  - 0.3
  - 0.0
  implied_amplifier_gain_a_per_v: 4.7062109585402805
loop:
  K: 10.118353560861603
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
  value: 8.084121730622464
  unit: '%'
implied_amplifier_gain_a_per_v: 4.7062109585402805
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.364454046329541
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.00000045556486
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 9.582955295094441
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 164.2 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.09501263060588
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 246.2 Hz
- requirement: cross_error_pct
  kind: max
  limit: 9.0
  value: 8.084121730622464
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.559048477720252
  unit: dB
  met: true
  note: max |main| (loop outputs), at 41.37 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.00000045556486
  unit: Hz
  sensitivity: 0.005995580670175747
  sensitivity_unit: '% per Hz'
  relaxed_limit: 87.3
  objective_change: -0.05815713250070475
- constraint: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.09501263060588
  unit: deg
  sensitivity: 0.01085932170113586
  sensitivity_unit: '% per deg'
  relaxed_limit: 40.5
  objective_change: -0.04886694765511137
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.3
  unit: s
  sensitivity: -0.1504799830045604
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.014342274237116412
metrics:
  stable: true
  bandwidth_hz: 97.00000045556486
  bandwidth_above_range: false
  peak_db: 0.559048477720252
  peak_hz: 41.37137429793488
  gain_margin_db: 9.582955295094441
  gain_margin_hz: 164.2120718970017
  phase_margin_deg: 45.09501263060588
  phase_margin_hz: 246.20256313445725
  simultaneous_gain_margin_db: 6.637789964516663
  simultaneous_phase_margin_deg: 22.13251138277883
  disk_margin_db: 3.425360416165666
  disk_margin_deg: 22.031244731394896
  sensitivity_peak_db: 8.679506127952244
  complementary_peak_db: 8.366465894967007
  min_damping: 0.037095944958289176
  min_decay_rate_per_s: 3.364454046329541
  simultaneous_gain_margin_hz: 164.21207189700172
  simultaneous_phase_margin_hz: 244.27934899170737
  disk_margin_alpha: 0.38932657606164084
  disk_margin_hz: 243.3185883149642
  sensitivity_peak_hz: 241.22057298157733
  complementary_peak_hz: 245.29873970766326
  cross_error_pct:
    '20': 8.084121730622464
  overshoot_pct: 10.884878992937486
  settling_time_s: 0.013831475834444332
  settling_time_0p1_pct_s: 0.6667397323645938
  peak_time_s: 0.008229968116121117
  poles:
  - re: -3.364454046329541
    im: -0.00006438367793165833
    freq_hz: 0.5354694923769205
    damping: 0.9999999998168982
  - re: -3.364454046329541
    im: 0.00006438367793165833
    freq_hz: 0.5354694923769205
    damping: 0.9999999998168982
  - re: -245.07751913110775
    im: -347.034669190013
    freq_hz: 67.61670213738117
    damping: 0.5768589324448979
  - re: -245.07751913110775
    im: 347.034669190013
    freq_hz: 67.61670213738117
    damping: 0.5768589324448979
  - re: -311.7244348756284
    im: -584.6489013957433
    freq_hz: 105.44978408219417
    damping: 0.47048445973405495
  - re: -311.7244348756284
    im: 584.6489013957433
    freq_hz: 105.44978408219417
    damping: 0.47048445973405495
  - re: -1452.6233037865484
    im: -128.0930968963736
    freq_hz: 232.08929149196499
    damping: 0.9961346245744952
  - re: -1452.6233037865484
    im: 128.0930968963736
    freq_hz: 232.08929149196499
    damping: 0.9961346245744952
  - re: -57.43747853816126
    im: -1547.2835340347813
    freq_hz: 246.42743670128115
    damping: 0.037095944958289176
  - re: -57.43747853816126
    im: 1547.2835340347813
    freq_hz: 246.42743670128115
    damping: 0.037095944958289176
  loop_at_a_time:
    gain_margin_db: 9.582955295094441
    gain_margin_hz: 164.2120718970017
    phase_margin_deg: 45.09501263060588
    phase_margin_hz: 246.20256313445725
    gain_crossings:
    - freq_hz: 53.181400894789306
      phase_margin_deg: 55.999181442788526
    - freq_hz: 246.20256313445725
      phase_margin_deg: -45.09501263060588
    - freq_hz: 263.189226854613
      phase_margin_deg: -176.72668888631335
    phase_crossings:
    - freq_hz: 164.2120718970017
      gain_margin_db: 9.582955295094441
  simultaneous:
    gain_margin_db: 6.637789964516663
    gain_margin_hz: 164.21207189700172
    phase_margin_deg: 22.13251138277883
    phase_margin_hz: 244.27934899170737
    gain_crossings:
    - freq_hz: -45.55960195510982
      phase_margin_deg: -58.415414189240835
    - freq_hz: 66.11406752836903
      phase_margin_deg: 45.80755921493477
    - freq_hz: 244.27934899170737
      phase_margin_deg: -22.13251138277883
    - freq_hz: 277.88218708107064
      phase_margin_deg: 151.21408068347415
    phase_crossings:
    - freq_hz: -164.2120718970017
      gain_margin_db: 19.310232718244183
    - freq_hz: 164.21207189700172
      gain_margin_db: 6.637789964516663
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
    min_damping: 0.03695943152032055
    min_decay_rate_per_s: 57.82759064123295
    simultaneous_gain_margin_hz: 150.98763631346114
    simultaneous_phase_margin_hz: 246.34467938853365
    disk_margin_alpha: 0.4624229919407459
    disk_margin_hz: 245.51436670453614
    sensitivity_peak_hz: 242.8799708805363
    complementary_peak_hz: 247.88775138140107
    cross_error_pct:
      '20': 10.613040407427174
    overshoot_pct: 25.58104809547974
    settling_time_s: 0.039465020569158515
    settling_time_0p1_pct_s: 0.0905488380182749
    peak_time_s: 0.008611682867309591
    poles:
    - re: -58.87912792426086
      im: -0.44035864302217004
      freq_hz: 9.3711663352107
      damping: 0.9999720332437647
    - re: -58.87912792426086
      im: 0.44035864302217004
      freq_hz: 9.3711663352107
      damping: 0.9999720332437647
    - re: -210.66487799025492
      im: -310.08422211832305
      freq_hz: 59.663347271771656
      damping: 0.5619590284681073
    - re: -210.66487799025492
      im: 310.08422211832305
      freq_hz: 59.663347271771656
      damping: 0.5619590284681073
    - re: -273.37060470915407
      im: -523.0288956655011
      freq_hz: 93.92713574241579
      damping: 0.46321313528391656
    - re: -273.37060470915407
      im: 523.0288956655011
      freq_hz: 93.92713574241579
      damping: 0.46321313528391656
    - re: -1399.2577987350974
      im: -120.13467510550412
      freq_hz: 223.51807284379075
      damping: 0.9963346251835835
    - re: -1399.2577987350974
      im: 120.13467510550412
      freq_hz: 223.51807284379075
      damping: 0.9963346251835835
    - re: -57.82759064123295
      im: -1563.5543766431097
      freq_hz: 249.0175448880126
      damping: 0.03695943152032055
    - re: -57.82759064123295
      im: 1563.5543766431097
      freq_hz: 249.0175448880126
      damping: 0.03695943152032055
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
      - freq_hz: 263.2759086628904
        phase_margin_deg: -176.69109662651593
      phase_crossings:
      - freq_hz: 150.9876363134611
        gain_margin_db: 9.81482797336151
    simultaneous:
      gain_margin_db: 6.952319544434865
      gain_margin_hz: 150.98763631346114
      phase_margin_deg: 26.11993645728421
      phase_margin_hz: 246.34467938853365
      gain_crossings:
      - freq_hz: -44.37388402117472
        phase_margin_deg: -48.675057667342685
      - freq_hz: 62.96443831389139
        phase_margin_deg: 39.627664654065825
      - freq_hz: 246.34467938853365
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
  convex_solves: 141
  clarabel_iterations: 102
  outer_iterations: 29
  evaluations: 2077
  grid_refinements: 0
  grid_points: 385

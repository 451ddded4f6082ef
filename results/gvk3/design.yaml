generated_by: dtg-synth 0.1.0 from specs/gvk3.yaml; regenerate with `dtg-synth specs/gvk3.yaml`
name: gvk3
gyro: GVK-3
controller:
  structure: pi_double_lag
  params:
    K: 10.056442025225238
    T1: 0.10143168304587073
    T2: 0.001064827731281913
  num:
  - 1.0200418400718207
  - 10.056442025225238
  den:
  - 1.1500913514503625e-7
  - 0.00021601453787568122
  - 0.10143168304587073
  - 0.0
  implied_amplifier_gain_a_per_v: 4.677414895453599
loop:
  K: 10.056442025225238
  T1: 0.10143168304587073
  T2: 0.001064827731281913
requirements:
  bandwidth_hz: 97.0
  gain_margin_db: 8.0
  phase_margin_deg: 45.0
  cross_error_pct: 9.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
  disk_margin_deg: 28.0
  sensitivity_peak_db: 7.0
  min_decay_rate_per_s: 10.0
status: met
objective:
  name: min_cross_error
  value: 8.550217045076213
  unit: '%'
implied_amplifier_gain_a_per_v: 4.677414895453599
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.138923032484922
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.04936752020734
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 9.87880795211054
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 147.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 52.33158444921962
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 52.03 Hz
- requirement: cross_error_pct
  kind: max
  limit: 9.0
  value: 8.550217045076213
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 1.0347264299440142
  unit: dB
  met: true
  note: max |main| (loop outputs), at 44.17 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 28.0
  value: 28.009440554576994
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.4988, at 246.6 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 7.0
  value: 6.725550348767553
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 243.7 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.138923032484922
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.04936752020734
  unit: Hz
  sensitivity: 0.002803691446699082
  sensitivity_unit: '% per Hz'
  relaxed_limit: 87.3
  objective_change: -0.027195807032981096
- constraint: disk_margin_deg
  kind: min
  limit: 28.0
  value: 28.009440554576994
  unit: deg
  sensitivity: 0.029938825529749535
  sensitivity_unit: '% per deg'
  relaxed_limit: 25.2
  objective_change: -0.0838287114832987
metrics:
  stable: true
  bandwidth_hz: 97.04936752020734
  bandwidth_above_range: false
  peak_db: 1.0347264299440142
  peak_hz: 44.174931001697644
  gain_margin_db: 9.87880795211054
  gain_margin_hz: 147.88802901974407
  phase_margin_deg: 52.33158444921962
  phase_margin_hz: 52.02984883491314
  simultaneous_gain_margin_db: 7.037365666334404
  simultaneous_phase_margin_deg: 28.086594712706187
  disk_margin_db: 4.42614614616194
  disk_margin_deg: 28.009440554576994
  sensitivity_peak_db: 6.725550348767553
  complementary_peak_db: 6.427245145679732
  min_damping: 0.03639203490069578
  min_decay_rate_per_s: 10.138923032484922
  simultaneous_gain_margin_hz: 147.888029019744
  simultaneous_phase_margin_hz: 247.3966914385649
  disk_margin_alpha: 0.49883102080215225
  disk_margin_hz: 246.61735430442334
  sensitivity_peak_hz: 243.72714417346282
  complementary_peak_hz: 249.15652151606952
  cross_error_pct:
    '20': 8.550217045076213
  overshoot_pct: 16.14668274607558
  settling_time_s: 0.03747237563878216
  settling_time_0p1_pct_s: 0.33285736773819213
  peak_time_s: 0.008350409224652326
  poles:
  - re: -10.138923032484922
    im: -0.0018129835585567588
    freq_hz: 1.6136597440462448
    damping: 0.9999999840127386
  - re: -10.138923032484922
    im: 0.0018129835585567588
    freq_hz: 1.6136597440462448
    damping: 0.9999999840127386
  - re: -215.06573787538605
    im: -340.56650243800925
    freq_hz: 64.10582790693715
    damping: 0.5339417084241339
  - re: -215.06573787538605
    im: 340.56650243800925
    freq_hz: 64.10582790693715
    damping: 0.5339417084241339
  - re: -255.5868577562144
    im: -541.6563003619153
    freq_hz: 95.32254313626368
    damping: 0.4267396825856559
  - re: -255.5868577562144
    im: 541.6563003619153
    freq_hz: 95.32254313626368
    damping: 0.4267396825856559
  - re: -1340.2200629380725
    im: -115.74605077578364
    freq_hz: 214.0966447864312
    damping: 0.9962914087715017
  - re: -1340.2200629380725
    im: 115.74605077578364
    freq_hz: 214.0966447864312
    damping: 0.9962914087715017
  - re: -57.22650447047102
    im: -1571.4591735961135
    freq_hz: 250.2712774154813
    damping: 0.03639203490069578
  - re: -57.22650447047102
    im: 1571.4591735961135
    freq_hz: 250.2712774154813
    damping: 0.03639203490069578
  loop_at_a_time:
    gain_margin_db: 9.87880795211054
    gain_margin_hz: 147.88802901974407
    phase_margin_deg: 52.33158444921962
    phase_margin_hz: 52.02984883491314
    gain_crossings:
    - freq_hz: 52.02984883491314
      phase_margin_deg: 52.33158444921962
    - freq_hz: 249.84087081577405
      phase_margin_deg: -57.161029182899995
    - freq_hz: 263.3194561615596
      phase_margin_deg: -176.71363279855717
    phase_crossings:
    - freq_hz: 147.88802901974407
      gain_margin_db: 9.87880795211054
  simultaneous:
    gain_margin_db: 7.037365666334404
    gain_margin_hz: 147.888029019744
    phase_margin_deg: 28.086594712706187
    phase_margin_hz: 247.3966914385649
    gain_crossings:
    - freq_hz: -44.84593839466121
      phase_margin_deg: -54.59320839444217
    - freq_hz: 63.80410556076473
      phase_margin_deg: 42.35772547484095
    - freq_hz: 247.3966914385649
      phase_margin_deg: -28.086594712706187
    - freq_hz: 276.06547181837675
      phase_margin_deg: 146.53773062478888
    phase_crossings:
    - freq_hz: -147.88802901974404
      gain_margin_db: 18.052162364800807
    - freq_hz: 147.888029019744
      gain_margin_db: 7.037365666334404
  freq_range_hz:
  - 0.001569085105488393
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
  convex_solves: 73
  clarabel_iterations: 0
  outer_iterations: 12
  evaluations: 599
  grid_refinements: 0
  grid_points: 385

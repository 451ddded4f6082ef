generated_by: dtg-synth 0.1.0 from specs/gvk3.yaml; regenerate with `dtg-synth specs/gvk3.yaml`
name: gvk3
gyro: GVK-3
controller:
  structure: pi_double_lag
  params:
    K: 10.056442025225229
    T1: 0.1014316830458711
    T2: 0.001064827731281913
  num:
  - 1.0200418400718234
  - 10.056442025225229
  den:
  - 1.1500913514503667e-7
  - 0.000216014537875682
  - 0.1014316830458711
  - 0.0
  implied_amplifier_gain_a_per_v: 4.677414895453595
loop:
  K: 10.056442025225229
  T1: 0.1014316830458711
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
  value: 8.550217045076211
  unit: '%'
implied_amplifier_gain_a_per_v: 4.677414895453595
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.13892303248488
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.0493675202073
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 9.878807952110542
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 147.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 52.33158444921965
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 52.03 Hz
- requirement: cross_error_pct
  kind: max
  limit: 9.0
  value: 8.550217045076211
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 1.0347264299440109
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
  value: 6.725550348767552
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 243.7 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.13892303248488
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.0493675202073
  unit: Hz
  sensitivity: 0.00280369144681017
  sensitivity_unit: '% per Hz'
  relaxed_limit: 87.3
  objective_change: -0.027195807034058654
- constraint: disk_margin_deg
  kind: min
  limit: 28.0
  value: 28.009440554576994
  unit: deg
  sensitivity: 0.029938825529751675
  sensitivity_unit: '% per deg'
  relaxed_limit: 25.2
  objective_change: -0.0838287114833047
metrics:
  stable: true
  bandwidth_hz: 97.0493675202073
  bandwidth_above_range: false
  peak_db: 1.0347264299440109
  peak_hz: 44.17493049413138
  gain_margin_db: 9.878807952110542
  gain_margin_hz: 147.888029019744
  phase_margin_deg: 52.33158444921965
  phase_margin_hz: 52.02984883491311
  simultaneous_gain_margin_db: 7.037365666334412
  simultaneous_phase_margin_deg: 28.086594712706187
  disk_margin_db: 4.42614614616194
  disk_margin_deg: 28.009440554576994
  sensitivity_peak_db: 6.725550348767552
  complementary_peak_db: 6.427245145679727
  min_damping: 0.036392034900695876
  min_decay_rate_per_s: 10.13892303248488
  simultaneous_gain_margin_hz: 147.88802901974407
  simultaneous_phase_margin_hz: 247.39669143856486
  disk_margin_alpha: 0.49883102080215225
  disk_margin_hz: 246.61735433529805
  sensitivity_peak_hz: 243.72714363164104
  complementary_peak_hz: 249.1565212994259
  cross_error_pct:
    '20': 8.550217045076211
  overshoot_pct: 16.146682746075527
  settling_time_s: 0.03747237563878246
  settling_time_0p1_pct_s: 0.332857367738212
  peak_time_s: 0.008350409178520979
  poles:
  - re: -10.13892303248488
    im: -0.0018129835791502588
    freq_hz: 1.6136597440462388
    damping: 0.9999999840127383
  - re: -10.13892303248488
    im: 0.0018129835791502588
    freq_hz: 1.6136597440462388
    damping: 0.9999999840127383
  - re: -215.06573787538602
    im: -340.56650243800857
    freq_hz: 64.10582790693707
    damping: 0.5339417084241347
  - re: -215.06573787538602
    im: 340.56650243800857
    freq_hz: 64.10582790693707
    damping: 0.5339417084241347
  - re: -255.5868577562144
    im: -541.6563003619157
    freq_hz: 95.32254313626372
    damping: 0.4267396825856557
  - re: -255.5868577562144
    im: 541.6563003619157
    freq_hz: 95.32254313626372
    damping: 0.4267396825856557
  - re: -1340.2200629380723
    im: -115.74605077578434
    freq_hz: 214.09664478643117
    damping: 0.9962914087715017
  - re: -1340.2200629380723
    im: 115.74605077578434
    freq_hz: 214.09664478643117
    damping: 0.9962914087715017
  - re: -57.22650447047117
    im: -1571.4591735961133
    freq_hz: 250.27127741548125
    damping: 0.036392034900695876
  - re: -57.22650447047117
    im: 1571.4591735961133
    freq_hz: 250.27127741548125
    damping: 0.036392034900695876
  loop_at_a_time:
    gain_margin_db: 9.878807952110542
    gain_margin_hz: 147.888029019744
    phase_margin_deg: 52.33158444921965
    phase_margin_hz: 52.02984883491311
    gain_crossings:
    - freq_hz: 52.02984883491311
      phase_margin_deg: 52.33158444921965
    - freq_hz: 249.84087081577408
      phase_margin_deg: -57.16102918290011
    - freq_hz: 263.3194561615595
      phase_margin_deg: -176.71363279855694
    phase_crossings:
    - freq_hz: 147.888029019744
      gain_margin_db: 9.878807952110542
  simultaneous:
    gain_margin_db: 7.037365666334412
    gain_margin_hz: 147.88802901974407
    phase_margin_deg: 28.086594712706187
    phase_margin_hz: 247.39669143856486
    gain_crossings:
    - freq_hz: -44.84593839466116
      phase_margin_deg: -54.59320839444223
    - freq_hz: 63.80410556076466
      phase_margin_deg: 42.357725474841004
    - freq_hz: 247.39669143856486
      phase_margin_deg: -28.086594712706187
    - freq_hz: 276.06547181837675
      phase_margin_deg: 146.5377306247889
    phase_crossings:
    - freq_hz: -147.88802901974404
      gain_margin_db: 18.05216236480081
    - freq_hz: 147.88802901974407
      gain_margin_db: 7.037365666334412
  freq_range_hz:
  - 0.0015690851054883876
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

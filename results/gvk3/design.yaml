generated_by: dtg-synth 0.1.0 from specs/gvk3.yaml; regenerate with `dtg-synth specs/gvk3.yaml`
name: gvk3
gyro: GVK-3
controller:
  structure: pi_double_lag
  params:
    K: 10.056442025225234
    T1: 0.10143168304587095
    T2: 0.001064827731281913
  num:
  - 1.0200418400718225
  - 10.056442025225234
  den:
  - 1.150091351450365e-7
  - 0.0002160145378756817
  - 0.10143168304587095
  - 0.0
  implied_amplifier_gain_a_per_v: 4.677414895453597
loop:
  K: 10.056442025225234
  T1: 0.10143168304587095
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
implied_amplifier_gain_a_per_v: 4.677414895453597
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.138923032484893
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
  value: 52.33158444921965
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
  value: 1.0347264299440126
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
  value: 10.138923032484893
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.04936752020734
  unit: Hz
  sensitivity: 0.0028036914468261144
  sensitivity_unit: '% per Hz'
  relaxed_limit: 87.3
  objective_change: -0.02719580703421331
- constraint: disk_margin_deg
  kind: min
  limit: 28.0
  value: 28.009440554576994
  unit: deg
  sensitivity: 0.029938825529752976
  sensitivity_unit: '% per deg'
  relaxed_limit: 25.2
  objective_change: -0.08382871148330834
metrics:
  stable: true
  bandwidth_hz: 97.04936752020734
  bandwidth_above_range: false
  peak_db: 1.0347264299440126
  peak_hz: 44.17493217237591
  gain_margin_db: 9.87880795211054
  gain_margin_hz: 147.88802901974407
  phase_margin_deg: 52.33158444921965
  phase_margin_hz: 52.02984883491312
  simultaneous_gain_margin_db: 7.0373656663344075
  simultaneous_phase_margin_deg: 28.086594712706187
  disk_margin_db: 4.42614614616194
  disk_margin_deg: 28.009440554576994
  sensitivity_peak_db: 6.725550348767553
  complementary_peak_db: 6.427245145679731
  min_damping: 0.0363920349006956
  min_decay_rate_per_s: 10.138923032484893
  simultaneous_gain_margin_hz: 147.88802901974404
  simultaneous_phase_margin_hz: 247.39669143856486
  disk_margin_alpha: 0.49883102080215225
  disk_margin_hz: 246.61735429716285
  sensitivity_peak_hz: 243.72714393609883
  complementary_peak_hz: 249.15652161270162
  cross_error_pct:
    '20': 8.550217045076213
  overshoot_pct: 16.146682746075527
  settling_time_s: 0.03747237563878247
  peak_time_s: 0.00835040924548179
  poles:
  - re: -10.138923032484893
    im: -0.0018129835820050971
    freq_hz: 1.6136597440462408
    damping: 0.9999999840127383
  - re: -10.138923032484893
    im: 0.0018129835820050971
    freq_hz: 1.6136597440462408
    damping: 0.9999999840127383
  - re: -215.06573787538593
    im: -340.5665024380093
    freq_hz: 64.10582790693715
    damping: 0.5339417084241337
  - re: -215.06573787538593
    im: 340.5665024380093
    freq_hz: 64.10582790693715
    damping: 0.5339417084241337
  - re: -255.58685775621564
    im: -541.6563003619152
    freq_hz: 95.32254313626375
    damping: 0.42673968258565764
  - re: -255.58685775621564
    im: 541.6563003619152
    freq_hz: 95.32254313626375
    damping: 0.42673968258565764
  - re: -1340.2200629380723
    im: -115.74605077577829
    freq_hz: 214.09664478643109
    damping: 0.996291408771502
  - re: -1340.2200629380723
    im: 115.74605077577829
    freq_hz: 214.09664478643109
    damping: 0.996291408771502
  - re: -57.22650447047073
    im: -1571.4591735961133
    freq_hz: 250.27127741548125
    damping: 0.0363920349006956
  - re: -57.22650447047073
    im: 1571.4591735961133
    freq_hz: 250.27127741548125
    damping: 0.0363920349006956
  loop_at_a_time:
    gain_margin_db: 9.87880795211054
    gain_margin_hz: 147.88802901974407
    phase_margin_deg: 52.33158444921965
    phase_margin_hz: 52.02984883491312
    gain_crossings:
    - freq_hz: 52.02984883491312
      phase_margin_deg: 52.33158444921965
    - freq_hz: 249.84087081577405
      phase_margin_deg: -57.161029182899995
    - freq_hz: 263.3194561615595
      phase_margin_deg: -176.71363279855692
    phase_crossings:
    - freq_hz: 147.88802901974407
      gain_margin_db: 9.87880795211054
  simultaneous:
    gain_margin_db: 7.0373656663344075
    gain_margin_hz: 147.88802901974404
    phase_margin_deg: 28.086594712706187
    phase_margin_hz: 247.39669143856486
    gain_crossings:
    - freq_hz: -44.8459383946612
      phase_margin_deg: -54.59320839444217
    - freq_hz: 63.80410556076472
      phase_margin_deg: 42.357725474840976
    - freq_hz: 247.39669143856486
      phase_margin_deg: -28.086594712706187
    - freq_hz: 276.06547181837675
      phase_margin_deg: 146.5377306247889
    phase_crossings:
    - freq_hz: -147.88802901974404
      gain_margin_db: 18.05216236480081
    - freq_hz: 147.88802901974404
      gain_margin_db: 7.0373656663344075
  freq_range_hz:
  - 0.0015690851054883897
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
    peak_hz: 39.118918790804116
    gain_margin_db: 9.81482797336151
    gain_margin_hz: 150.9876363134611
    phase_margin_deg: 48.06155708352367
    phase_margin_hz: 51.38162086628496
    simultaneous_gain_margin_db: 6.952319544434865
    simultaneous_phase_margin_deg: 26.11993645728421
    disk_margin_db: 4.090515627090947
    disk_margin_deg: 26.037346312969454
    sensitivity_peak_db: 7.311468578170015
    complementary_peak_db: 7.010565319484127
    min_damping: 0.036959431520320635
    min_decay_rate_per_s: 57.82759064123309
    simultaneous_gain_margin_hz: 150.98763631346114
    simultaneous_phase_margin_hz: 246.3446793885337
    disk_margin_alpha: 0.4624229919407459
    disk_margin_hz: 245.51436670453614
    sensitivity_peak_hz: 242.87997094672633
    complementary_peak_hz: 247.88775138140107
    cross_error_pct:
      '20': 10.613040407427174
    overshoot_pct: 25.58104809547974
    settling_time_s: 0.03946502056915859
    peak_time_s: 0.008611682944273393
    poles:
    - re: -58.87912792426084
      im: -0.440358643022192
      freq_hz: 9.371166335210697
      damping: 0.9999720332437647
    - re: -58.87912792426084
      im: 0.440358643022192
      freq_hz: 9.371166335210697
      damping: 0.9999720332437647
    - re: -210.664877990255
      im: -310.0842221183231
      freq_hz: 59.66334727177166
      damping: 0.5619590284681074
    - re: -210.664877990255
      im: 310.0842221183231
      freq_hz: 59.66334727177166
      damping: 0.5619590284681074
    - re: -273.37060470915407
      im: -523.0288956655011
      freq_hz: 93.92713574241579
      damping: 0.46321313528391656
    - re: -273.37060470915407
      im: 523.0288956655011
      freq_hz: 93.92713574241579
      damping: 0.46321313528391656
    - re: -1399.2577987350974
      im: -120.1346751055042
      freq_hz: 223.51807284379075
      damping: 0.9963346251835835
    - re: -1399.2577987350974
      im: 120.1346751055042
      freq_hz: 223.51807284379075
      damping: 0.9963346251835835
    - re: -57.82759064123309
      im: -1563.5543766431097
      freq_hz: 249.0175448880126
      damping: 0.036959431520320635
    - re: -57.82759064123309
      im: 1563.5543766431097
      freq_hz: 249.0175448880126
      damping: 0.036959431520320635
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
      phase_margin_hz: 246.3446793885337
      gain_crossings:
      - freq_hz: -44.37388402117473
        phase_margin_deg: -48.675057667342685
      - freq_hz: 62.96443831389139
        phase_margin_deg: 39.627664654065825
      - freq_hz: 246.3446793885337
        phase_margin_deg: -26.11993645728421
      - freq_hz: 276.72006610437296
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

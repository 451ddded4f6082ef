generated_by: dtg-synth 0.1.0 from specs/gvk3.yaml; regenerate with `dtg-synth specs/gvk3.yaml`
name: gvk3
gyro: GVK-3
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
  value: 97.04936752020731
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
  value: 1.0347264299440142
  unit: dB
  met: true
  note: max |main| (loop outputs), at 44.17 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 28.0
  value: 28.009440554577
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
  value: 10.138923032484893
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.04936752020731
  unit: Hz
  sensitivity: 0.0028036914468261144
  sensitivity_unit: '% per Hz'
  relaxed_limit: 87.3
  objective_change: -0.02719580703421331
- constraint: disk_margin_deg
  kind: min
  limit: 28.0
  value: 28.009440554577
  unit: deg
  sensitivity: 0.029938825529752976
  sensitivity_unit: '% per deg'
  relaxed_limit: 25.2
  objective_change: -0.08382871148330834
metrics:
  stable: true
  bandwidth_hz: 97.04936752020731
  bandwidth_above_range: false
  peak_db: 1.0347264299440142
  peak_hz: 44.17493149546868
  gain_margin_db: 9.87880795211054
  gain_margin_hz: 147.88802901974407
  phase_margin_deg: 52.33158444921965
  phase_margin_hz: 52.02984883491312
  simultaneous_gain_margin_db: 7.0373656663344075
  simultaneous_phase_margin_deg: 28.08659471270613
  disk_margin_db: 4.426146146161943
  disk_margin_deg: 28.009440554577
  sensitivity_peak_db: 6.725550348767552
  complementary_peak_db: 6.427245145679731
  min_damping: 0.03639203490069557
  min_decay_rate_per_s: 10.138923032484893
  simultaneous_gain_margin_hz: 147.88802901974404
  simultaneous_phase_margin_hz: 247.39669143856483
  disk_margin_alpha: 0.49883102080215236
  disk_margin_hz: 246.61735428102315
  sensitivity_peak_hz: 243.72714406260386
  complementary_peak_hz: 249.1565214394206
  cross_error_pct:
    '20': 8.550217045076213
  overshoot_pct: 16.146682746075548
  settling_time_s: 0.03747237563878245
  peak_time_s: 0.008350409178512205
  poles:
  - re: -10.138923032484893
    im: -0.0018129835839063788
    freq_hz: 1.6136597440462408
    damping: 0.9999999840127383
  - re: -10.138923032484893
    im: 0.0018129835839063788
    freq_hz: 1.6136597440462408
    damping: 0.9999999840127383
  - re: -215.06573787538574
    im: -340.5665024380093
    freq_hz: 64.10582790693714
    damping: 0.5339417084241334
  - re: -215.06573787538574
    im: 340.5665024380093
    freq_hz: 64.10582790693714
    damping: 0.5339417084241334
  - re: -255.58685775621544
    im: -541.6563003619153
    freq_hz: 95.32254313626375
    damping: 0.4267396825856573
  - re: -255.58685775621544
    im: 541.6563003619153
    freq_hz: 95.32254313626375
    damping: 0.4267396825856573
  - re: -1340.2200629380727
    im: -115.74605077578232
    freq_hz: 214.0966447864312
    damping: 0.9962914087715018
  - re: -1340.2200629380727
    im: 115.74605077578232
    freq_hz: 214.0966447864312
    damping: 0.9962914087715018
  - re: -57.2265044704707
    im: -1571.4591735961135
    freq_hz: 250.2712774154813
    damping: 0.03639203490069557
  - re: -57.2265044704707
    im: 1571.4591735961135
    freq_hz: 250.2712774154813
    damping: 0.03639203490069557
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
    phase_margin_deg: 28.08659471270613
    phase_margin_hz: 247.39669143856483
    gain_crossings:
    - freq_hz: -44.8459383946612
      phase_margin_deg: -54.59320839444217
    - freq_hz: 63.80410556076472
      phase_margin_deg: 42.357725474840976
    - freq_hz: 247.39669143856483
      phase_margin_deg: -28.08659471270613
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
  convex_solves: 73
  clarabel_iterations: 0
  outer_iterations: 12
  evaluations: 599
  grid_refinements: 0
  grid_points: 385

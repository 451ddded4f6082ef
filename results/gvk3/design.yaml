generated_by: dtg-synth 0.1.0 from specs/gvk3.yaml; regenerate with `dtg-synth specs/gvk3.yaml`
name: gvk3
gyro: GVK-3
controller:
  structure: pi_double_lag
  params:
    K: 10.052595396975486
    T1: 0.10280275170697614
    T2: 0.001064827731281913
  num:
  - 1.033434468605962
  - 10.052595396975486
  den:
  - 1.1656373244839447e-7
  - 0.00021893444173935443
  - 0.10280275170697614
  - 0.0
  implied_amplifier_gain_a_per_v: 4.67562576603511
loop:
  K: 10.052595396975486
  T1: 0.10280275170697614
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
  value: 8.543455838505674
  unit: '%'
implied_amplifier_gain_a_per_v: 4.67562576603511
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.000000000009743
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.00000000024018
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 9.883925017517456
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 147.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 52.36238083258766
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 52.01 Hz
- requirement: cross_error_pct
  kind: max
  limit: 9.0
  value: 8.543455838505674
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 1.029965033700622
  unit: dB
  met: true
  note: max |main| (loop outputs), at 44.16 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 28.0
  value: 28.00620192456858
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.4988, at 246.6 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 7.0
  value: 6.726362573172744
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 243.7 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.000000000009743
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.00000000024018
  unit: Hz
  sensitivity: 0.002989758659380428
  sensitivity_unit: '% per Hz'
  relaxed_limit: 87.3
  objective_change: -0.029000658995990157
- constraint: disk_margin_deg
  kind: min
  limit: 28.0
  value: 28.00620192456858
  unit: deg
  sensitivity: 0.029918930634035622
  sensitivity_unit: '% per deg'
  relaxed_limit: 25.2
  objective_change: -0.08377300577529975
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.000000000009743
  unit: 1/s
  sensitivity: 0.04695916228531572
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.04695916228531572
metrics:
  stable: true
  bandwidth_hz: 97.00000000024018
  bandwidth_above_range: false
  peak_db: 1.029965033700622
  peak_hz: 44.15734403413768
  gain_margin_db: 9.883925017517456
  gain_margin_hz: 147.90917742727896
  phase_margin_deg: 52.36238083258766
  phase_margin_hz: 52.01239999500183
  simultaneous_gain_margin_db: 7.041586295404142
  simultaneous_phase_margin_deg: 28.083264721879402
  disk_margin_db: 4.425590050367823
  disk_margin_deg: 28.00620192456858
  sensitivity_peak_db: 6.726362573172744
  complementary_peak_db: 6.428253432691431
  min_damping: 0.03636819086239932
  min_decay_rate_per_s: 10.000000000009743
  simultaneous_gain_margin_hz: 147.909177427279
  simultaneous_phase_margin_hz: 247.40414068753225
  disk_margin_alpha: 0.49877098017091603
  disk_margin_hz: 246.62578645829421
  sensitivity_peak_hz: 243.73826313908654
  complementary_peak_hz: 249.1627703010076
  cross_error_pct:
    '20': 8.543455838505674
  overshoot_pct: 16.094803479303987
  settling_time_s: 0.037283539574296656
  settling_time_0p1_pct_s: 0.3360957190467283
  peak_time_s: 0.00835178341090547
  poles:
  - re: -10.000000000009743
    im: -0.0017393671098468071
    freq_hz: 1.5915494549958558
    damping: 0.9999999848730106
  - re: -10.000000000009743
    im: 0.0017393671098468071
    freq_hz: 1.5915494549958558
    damping: 0.9999999848730106
  - re: -215.153347987919
    im: -340.5285056590517
    freq_hz: 64.10816154189837
    damping: 0.5341397730251306
  - re: -215.153347987919
    im: 340.5285056590517
    freq_hz: 64.10816154189837
    damping: 0.5341397730251306
  - re: -255.7203643909047
    im: -541.5714912017463
    freq_hz: 95.31940681256539
    damping: 0.42697663994178414
  - re: -255.7203643909047
    im: 541.5714912017463
    freq_hz: 95.31940681256539
    damping: 0.42697663994178414
  - re: -1340.1742825543802
    im: -115.73024590996336
    freq_hz: 214.08916920680701
    damping: 0.9962921639773559
  - re: -1340.1742825543802
    im: 115.73024590996336
    freq_hz: 214.08916920680701
    damping: 0.9962921639773559
  - re: -57.19009113941614
    im: -1571.490254727985
    freq_hz: 250.2760100207413
    damping: 0.03636819086239932
  - re: -57.19009113941614
    im: 1571.490254727985
    freq_hz: 250.2760100207413
    damping: 0.03636819086239932
  loop_at_a_time:
    gain_margin_db: 9.883925017517456
    gain_margin_hz: 147.90917742727896
    phase_margin_deg: 52.36238083258766
    phase_margin_hz: 52.01239999500183
    gain_crossings:
    - freq_hz: 52.01239999500183
      phase_margin_deg: 52.36238083258766
    - freq_hz: 249.8463547888789
      phase_margin_deg: -57.153632014747416
    - freq_hz: 263.31974110650884
      phase_margin_deg: -176.71537841517863
    phase_crossings:
    - freq_hz: 147.90917742727896
      gain_margin_db: 9.883925017517456
  simultaneous:
    gain_margin_db: 7.041586295404142
    gain_margin_hz: 147.909177427279
    phase_margin_deg: 28.083264721879402
    phase_margin_hz: 247.40414068753225
    gain_crossings:
    - freq_hz: -44.832306221778744
      phase_margin_deg: -54.62890018070641
    - freq_hz: 63.77892884582587
      phase_margin_deg: 42.3922859920942
    - freq_hz: 247.40414068753225
      phase_margin_deg: -28.083264721879402
    - freq_hz: 276.06121786520845
      phase_margin_deg: 146.54280806032205
    phase_crossings:
    - freq_hz: -147.909177427279
      gain_margin_db: 18.05841572633871
    - freq_hz: 147.909177427279
      gain_margin_db: 7.041586295404142
  freq_range_hz:
  - 0.0015481583950743138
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
  convex_solves: 120
  clarabel_iterations: 0
  outer_iterations: 21
  evaluations: 1269
  grid_refinements: 0
  grid_points: 385

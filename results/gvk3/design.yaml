generated_by: dtg-synth 0.1.0 from specs/gvk3.yaml; regenerate with `dtg-synth specs/gvk3.yaml`
name: gvk3
gyro: GVK-3
loop:
  K: 10.056442035143617
  T1: 0.10143168073755325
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
  value: 8.550217056658141
  unit: '%'
implied_amplifier_gain_a_per_v: 4.677414900066799
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.138923269522712
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.0493676370842
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 9.878807940030367
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 147.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 52.33158438903813
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 52.03 Hz
- requirement: cross_error_pct
  kind: max
  limit: 9.0
  value: 8.550217056658141
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 1.0347264390355744
  unit: dB
  met: true
  note: max |main| (loop outputs), at 44.17 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 28.0
  value: 28.009440558704142
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.4988, at 246.6 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 7.0
  value: 6.725550347862498
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 243.7 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.138923269522712
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.0493676370842
  unit: Hz
  sensitivity: 0.002803691268805403
  sensitivity_unit: '% per Hz'
  relaxed_limit: 87.3
  objective_change: -0.02719580530741241
- constraint: disk_margin_deg
  kind: min
  limit: 28.0
  value: 28.009440558704142
  unit: deg
  sensitivity: 0.029938825624602226
  sensitivity_unit: '% per deg'
  relaxed_limit: 25.2
  objective_change: -0.08382871174888624
metrics:
  stable: true
  bandwidth_hz: 97.0493676370842
  bandwidth_above_range: false
  peak_db: 1.0347264390355744
  peak_hz: 44.17493063082092
  gain_margin_db: 9.878807940030367
  gain_margin_hz: 147.88802898365495
  phase_margin_deg: 52.33158438903813
  phase_margin_hz: 52.02984887944248
  simultaneous_gain_margin_db: 7.0373656562354725
  simultaneous_phase_margin_deg: 28.08659471706767
  disk_margin_db: 4.426146146870612
  disk_margin_deg: 28.009440558704142
  sensitivity_peak_db: 6.725550347862498
  complementary_peak_db: 6.42724514428783
  min_damping: 0.03639203495788042
  min_decay_rate_per_s: 10.138923269522712
  simultaneous_gain_margin_hz: 147.8880289836549
  simultaneous_phase_margin_hz: 247.39669141936454
  disk_margin_alpha: 0.4988310208786656
  disk_margin_hz: 246.61735417471843
  sensitivity_peak_hz: 243.72714393464952
  complementary_peak_hz: 249.1565215054671
  cross_error_pct:
    '20': 8.550217056658141
  overshoot_pct: 16.146682842302535
  settling_time_s: 0.03747237592973628
  peak_time_s: 0.008350409193790964
  poles:
  - re: -10.138923269522712
    im: -0.0018129837045222491
    freq_hz: 1.6136597817719842
    damping: 0.9999999840127369
  - re: -10.138923269522712
    im: 0.0018129837045222491
    freq_hz: 1.6136597817719842
    damping: 0.9999999840127369
  - re: -215.06573770504576
    im: -340.5665025904844
    freq_hz: 64.10582791298013
    damping: 0.5339417079508993
  - re: -215.06573770504576
    im: 340.5665025904844
    freq_hz: 64.10582791298013
    damping: 0.5339417079508993
  - re: -255.58685747030722
    im: -541.6563006439011
    freq_hz: 95.32254315743332
    damping: 0.4267396820135198
  - re: -255.58685747030722
    im: 541.6563006439011
    freq_hz: 95.32254315743332
    damping: 0.4267396820135198
  - re: -1340.2200630703644
    im: -115.74605081965267
    freq_hz: 214.09664480800876
    damping: 0.9962914087694342
  - re: -1340.2200630703644
    im: 115.74605081965267
    freq_hz: 214.09664480800876
    damping: 0.9962914087694342
  - re: -57.22650455738992
    im: -1571.459173510348
    freq_hz: 250.27127740234377
    damping: 0.03639203495788042
  - re: -57.22650455738992
    im: 1571.459173510348
    freq_hz: 250.27127740234377
    damping: 0.03639203495788042
  loop_at_a_time:
    gain_margin_db: 9.878807940030367
    gain_margin_hz: 147.88802898365495
    phase_margin_deg: 52.33158438903813
    phase_margin_hz: 52.02984887944248
    gain_crossings:
    - freq_hz: 52.02984887944248
      phase_margin_deg: 52.33158438903813
    - freq_hz: 249.84087080093977
      phase_margin_deg: -57.16102919332491
    - freq_hz: 263.31945616082504
      phase_margin_deg: -176.71363279442673
    phase_crossings:
    - freq_hz: 147.88802898365495
      gain_margin_db: 9.878807940030367
  simultaneous:
    gain_margin_db: 7.0373656562354725
    gain_margin_hz: 147.8880289836549
    phase_margin_deg: 28.08659471706767
    phase_margin_hz: 247.39669141936454
    gain_crossings:
    - freq_hz: -44.84593842933089
      phase_margin_deg: -54.59320832603942
    - freq_hz: 63.80410562523593
      phase_margin_deg: 42.357725402407794
    - freq_hz: 247.39669141936454
      phase_margin_deg: -28.08659471706767
    - freq_hz: 276.06547182934094
      phase_margin_deg: 146.53773061548557
    phase_crossings:
    - freq_hz: -147.88802898365495
      gain_margin_db: 18.052162351233306
    - freq_hz: 147.8880289836549
      gain_margin_db: 7.0373656562354725
  freq_range_hz:
  - 0.001569085141196631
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
  convex_solves: 70
  clarabel_iterations: 586
  outer_iterations: 12
  evaluations: 590
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/gvk3_10db.yaml; regenerate with `dtg-synth specs/gvk3_10db.yaml`
name: gvk3_10db
gyro: GVK-3
loop:
  K: 10.132373688521884
  T1: 0.29999999996873133
  T2: 0.0010816986953526336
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
  value: 8.253544674845138
  unit: '%'
implied_amplifier_gain_a_per_v: 4.712731948149714
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.3643854711808006
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.04941211709624
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 9.882042978710569
  unit: dB
  met: false
  note: loop-at-a-time, minimum over phase crossovers, at 146.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 52.79117259848262
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 52.19 Hz
- requirement: cross_error_pct
  kind: max
  limit: 9.0
  value: 8.253544674845138
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.9371998995618093
  unit: dB
  met: true
  note: max |main| (loop outputs), at 45.32 Hz
infeasibility:
  binding:
  - requirement: bandwidth_hz
    limit: 97.0
    achieved: 97.04941211709624
    shortfall: 0.0
    unit: Hz
    met: true
  - requirement: gain_margin_db
    limit: 10.0
    achieved: 9.882042978710569
    shortfall: 0.1179570212894312
    unit: dB
    met: false
  search_bounds_hit:
  - search.T1 max 0.3000
metrics:
  stable: true
  bandwidth_hz: 97.04941211709624
  bandwidth_above_range: false
  peak_db: 0.9371998995618093
  peak_hz: 45.321332778101976
  gain_margin_db: 9.882042978710569
  gain_margin_hz: 146.60278918157562
  phase_margin_deg: 52.79117259848262
  phase_margin_hz: 52.191756034562765
  simultaneous_gain_margin_db: 7.052807613800123
  simultaneous_phase_margin_deg: 28.701421915734954
  disk_margin_db: 4.532368631641574
  disk_margin_deg: 28.626272352965394
  sensitivity_peak_db: 6.581243572672037
  complementary_peak_db: 6.255141767169058
  min_damping: 0.036211831922054336
  min_decay_rate_per_s: 3.3643854711808006
  simultaneous_gain_margin_hz: 146.60278918157556
  simultaneous_phase_margin_hz: 247.69748567414152
  disk_margin_alpha: 0.5102819674918087
  disk_margin_hz: 246.9350976265998
  sensitivity_peak_hz: 102.00242814421708
  complementary_peak_hz: 249.5242994865462
  cross_error_pct:
    '20': 8.253544674845138
  overshoot_pct: 14.745978599424504
  settling_time_s: 0.013673787430750222
  peak_time_s: 0.00829411528463392
  poles:
  - re: -3.3643854711808006
    im: -0.00006423740298424232
    freq_hz: 0.5354585783025821
    damping: 0.9999999998177219
  - re: -3.3643854711808006
    im: 0.00006423740298424232
    freq_hz: 0.5354585783025821
    damping: 0.9999999998177219
  - re: -213.43674164040033
    im: -345.04805781618336
    freq_hz: 64.57326270663894
    damping: 0.526061577898324
  - re: -213.43674164040033
    im: 345.04805781618336
    freq_hz: 64.57326270663894
    damping: 0.526061577898324
  - re: -249.89216142429055
    im: -542.5732868026267
    freq_hz: 95.07185021202568
    damping: 0.41833174217075414
  - re: -249.89216142429055
    im: 542.5732868026267
    freq_hz: 95.07185021202568
    damping: 0.41833174217075414
  - re: -1325.2251318373671
    im: -114.45728657668123
    freq_hz: 211.7013294089237
    damping: 0.9962910059677456
  - re: -1325.2251318373671
    im: 114.45728657668123
    freq_hz: 211.7013294089237
    damping: 0.9962910059677456
  - re: -57.02529065527476
    im: -1573.7367270806667
    freq_hz: 250.63235984787377
    damping: 0.036211831922054336
  - re: -57.02529065527476
    im: 1573.7367270806667
    freq_hz: 250.63235984787377
    damping: 0.036211831922054336
  loop_at_a_time:
    gain_margin_db: 9.882042978710569
    gain_margin_hz: 146.60278918157562
    phase_margin_deg: 52.79117259848262
    phase_margin_hz: 52.191756034562765
    gain_crossings:
    - freq_hz: 52.191756034562765
      phase_margin_deg: 52.79117259848262
    - freq_hz: 250.18810549096307
      phase_margin_deg: -58.40477065674247
    - freq_hz: 263.3314328900301
      phase_margin_deg: -176.71997037119345
    phase_crossings:
    - freq_hz: 146.60278918157562
      gain_margin_db: 9.882042978710569
  simultaneous:
    gain_margin_db: 7.052807613800123
    gain_margin_hz: 146.60278918157556
    phase_margin_deg: 28.701421915734954
    phase_margin_hz: 247.69748567414152
    gain_crossings:
    - freq_hz: -44.99426218376394
      phase_margin_deg: -55.31677641043785
    - freq_hz: 63.954172823133156
      phase_margin_deg: 42.538893498345146
    - freq_hz: 247.69748567414152
      phase_margin_deg: -28.701421915734954
    - freq_hz: 275.87919722104596
      phase_margin_deg: 146.03437162522164
    phase_crossings:
    - freq_hz: -146.60278918157556
      gain_margin_db: 17.944566962354777
    - freq_hz: 146.60278918157556
      gain_margin_db: 7.052807613800123
  freq_range_hz:
  - 0.0005305164770282796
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
  clarabel_iterations: 582
  outer_iterations: 11
  evaluations: 599
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/gvk16.yaml; regenerate with `dtg-synth specs/gvk16.yaml`
name: gvk16
gyro: GVK-16
controller:
  structure: pi_double_lag
  params:
    K: 0.5116913214952884
    T1: 0.10294572896648942
    T2: 0.0012012112825849528
  num:
  - 0.05267643609715876
  - 0.5116913214952884
  den:
  - 1.485412720391463e-7
  - 0.0002473191422569594
  - 0.10294572896648942
  - 0.0
  implied_amplifier_gain_a_per_v: 4.57684545165732
loop:
  K: 0.5116913214952884
  T1: 0.10294572896648942
  T2: 0.0012012112825849528
requirements:
  bandwidth_hz: 93.0
  gain_margin_db: 8.0
  phase_margin_deg: 40.0
  cross_error_pct: 11.0
  cross_error_at_hz: 20.0
  peak_db: 3.5
  disk_margin_deg: 25.0
  sensitivity_peak_db: 8.0
  min_decay_rate_per_s: 10.0
status: met
objective:
  name: min_cross_error
  value: 10.304942761787492
  unit: '%'
implied_amplifier_gain_a_per_v: 4.57684545165732
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.000000000689722
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 93.0
  value: 93.00000011763144
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 8.654928717586383
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 130.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 40.0
  value: 50.79518359833946
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 48.97 Hz
- requirement: cross_error_pct
  kind: max
  limit: 11.0
  value: 10.304942761787492
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.5
  value: 1.2442607427493426
  unit: dB
  met: true
  note: max |main| (loop outputs), at 42.07 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.081998820841598
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.4449, at 206.1 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 8.0
  value: 7.649355412732765
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 203.5 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.000000000689722
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 93.0
  value: 93.00000011763144
  unit: Hz
  sensitivity: 0.0032829676848336103
  sensitivity_unit: '% per Hz'
  relaxed_limit: 83.7
  objective_change: -0.030531599468952578
- constraint: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.081998820841598
  unit: deg
  sensitivity: 0.04262904398804174
  sensitivity_unit: '% per deg'
  relaxed_limit: 22.5
  objective_change: -0.10657260997010434
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.000000000689722
  unit: 1/s
  sensitivity: 0.06005672088967074
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.06005672088967074
metrics:
  stable: true
  bandwidth_hz: 93.00000011763144
  bandwidth_above_range: false
  peak_db: 1.2442607427493426
  peak_hz: 42.06924557761902
  gain_margin_db: 8.654928717586383
  gain_margin_hz: 130.9402433818024
  phase_margin_deg: 50.79518359833946
  phase_margin_hz: 48.973132999894
  simultaneous_gain_margin_db: 5.943872506144419
  simultaneous_phase_margin_deg: 25.206578745026604
  disk_margin_db: 3.9299738165303126
  disk_margin_deg: 25.081998820841598
  sensitivity_peak_db: 7.649355412732765
  complementary_peak_db: 7.281602547999377
  min_damping: 0.04342026226700294
  min_decay_rate_per_s: 10.000000000689722
  simultaneous_gain_margin_hz: 130.9402433818024
  simultaneous_phase_margin_hz: 207.09305659015368
  disk_margin_alpha: 0.4448910520613644
  disk_margin_hz: 206.05589858047554
  sensitivity_peak_hz: 203.48498001397078
  complementary_peak_hz: 208.38644903986875
  cross_error_pct:
    '20': 10.304942761787492
  overshoot_pct: 17.37271348059261
  settling_time_s: 0.04405605509496989
  settling_time_0p1_pct_s: 0.34120526116952044
  peak_time_s: 0.00898903734284652
  poles:
  - re: -10.000000000689722
    im: -0.002153367405655005
    freq_hz: 1.591549467928729
    damping: 0.9999999768150449
  - re: -10.000000000689722
    im: 0.002153367405655005
    freq_hz: 1.591549467928729
    damping: 0.9999999768150449
  - re: -185.87988660035134
    im: -315.43102710548845
    freq_hz: 58.270722968828665
    damping: 0.5076941089203987
  - re: -185.87988660035134
    im: 315.43102710548845
    freq_hz: 58.270722968828665
    damping: 0.5076941089203987
  - re: -217.34068650724666
    im: -514.9334767254119
    freq_hz: 88.95515032168353
    damping: 0.3888571315716445
  - re: -217.34068650724666
    im: 514.9334767254119
    freq_hz: 88.95515032168353
    damping: 0.3888571315716445
  - re: -1194.5434144663152
    im: -107.6758921489784
    freq_hz: 190.88829615143078
    damping: 0.9959619996784164
  - re: -1194.5434144663152
    im: 107.6758921489784
    freq_hz: 190.88829615143078
    damping: 0.9959619996784164
  - re: -57.222038610639636
    im: -1316.6219933870098
    freq_hz: 209.74470957075604
    damping: 0.04342026226700294
  - re: -57.222038610639636
    im: 1316.6219933870098
    freq_hz: 209.74470957075604
    damping: 0.04342026226700294
  loop_at_a_time:
    gain_margin_db: 8.654928717586383
    gain_margin_hz: 130.9402433818024
    phase_margin_deg: 50.79518359833946
    phase_margin_hz: 48.973132999894
    gain_crossings:
    - freq_hz: 48.973132999894
      phase_margin_deg: 50.79518359833946
    - freq_hz: 209.3038697746974
      phase_margin_deg: -51.506452684383476
    - freq_hz: 223.7163166644458
      phase_margin_deg: -176.2818050707433
    phase_crossings:
    - freq_hz: 130.9402433818024
      gain_margin_db: 8.654928717586383
  simultaneous:
    gain_margin_db: 5.943872506144419
    gain_margin_hz: 130.9402433818024
    phase_margin_deg: 25.206578745026604
    phase_margin_hz: 207.09305659015368
    gain_crossings:
    - freq_hz: -41.684644569403815
      phase_margin_deg: -52.94756759310735
    - freq_hz: 61.57794048881276
      phase_margin_deg: 38.70799832618735
    - freq_hz: 207.09305659015368
      phase_margin_deg: -25.206578745026604
    - freq_hz: 236.4603284689839
      phase_margin_deg: 148.15167276634452
    phase_crossings:
    - freq_hz: -130.9402433818024
      gain_margin_db: 17.56060262377096
    - freq_hz: 130.9402433818024
      gain_margin_db: 5.943872506144419
  freq_range_hz:
  - 0.0015460082189879191
  - 224161.89167872586
catalog_metrics:
  loop:
    K: 0.5589999999999999
    T1: 0.03
    T2: 0.0015
  met: false
  metrics:
    stable: true
    bandwidth_hz: 93.0486470446698
    bandwidth_above_range: false
    peak_db: 3.518992635849023
    peak_hz: 46.40597580301355
    gain_margin_db: 7.152143474519873
    gain_margin_hz: 100.65842420897407
    phase_margin_deg: 38.31474549719471
    phase_margin_hz: 50.05127027550573
    simultaneous_gain_margin_db: 4.979561305299506
    simultaneous_phase_margin_deg: 24.933105627148507
    disk_margin_db: 3.1127040688088043
    disk_margin_deg: 20.106825855806626
    sensitivity_peak_db: 10.036878973298247
    complementary_peak_db: 8.233213445458606
    min_damping: 0.040829391212320224
    min_decay_rate_per_s: 36.53213898490879
    simultaneous_gain_margin_hz: 100.65842420897408
    simultaneous_phase_margin_hz: 61.41958729613032
    disk_margin_alpha: 0.3545767093375377
    disk_margin_hz: 74.14890461952548
    sensitivity_peak_hz: 76.2953475157469
    complementary_peak_hz: 70.8922980057694
    cross_error_pct:
      '20': 12.462215638852452
    overshoot_pct: 39.443755208682
    settling_time_s: 0.03991670846510675
    settling_time_0p1_pct_s: 0.12737925376290654
    peak_time_s: 0.009307932525496863
    poles:
    - re: -36.53213898490879
      im: -0.0993847113537607
      freq_hz: 5.814292016764951
      damping: 0.9999962995328547
    - re: -36.53213898490879
      im: 0.0993847113537607
      freq_hz: 5.814292016764951
      damping: 0.9999962995328547
    - re: -120.7056510260931
      im: -309.9601852866922
      freq_hz: 52.940295746315094
      damping: 0.3628786116342238
    - re: -120.7056510260931
      im: 309.9601852866922
      freq_hz: 52.940295746315094
      damping: 0.3628786116342238
    - re: -113.68211604331763
      im: -453.2516664732686
      freq_hz: 74.37164151653597
      damping: 0.24327916313932108
    - re: -113.68211604331763
      im: 453.2516664732686
      freq_hz: 74.37164151653597
      damping: 0.24327916313932108
    - re: -1007.1089313280523
      im: -88.33725385711453
      freq_hz: 160.90178031479766
      damping: 0.9961752091198872
    - re: -1007.1089313280523
      im: 88.33725385711453
      freq_hz: 160.90178031479766
      damping: 0.9961752091198872
    - re: -55.30449595096151
      im: -1353.397092184538
      freq_hz: 215.5796019595131
      damping: 0.040829391212320224
    - re: -55.30449595096151
      im: 1353.397092184538
      freq_hz: 215.5796019595131
      damping: 0.040829391212320224
    loop_at_a_time:
      gain_margin_db: 7.152143474519873
      gain_margin_hz: 100.65842420897407
      phase_margin_deg: 38.31474549719471
      phase_margin_hz: 50.05127027550573
      gain_crossings:
      - freq_hz: 50.05127027550573
        phase_margin_deg: 38.31474549719471
      - freq_hz: 214.84386286167745
        phase_margin_deg: -77.69691990182656
      - freq_hz: 223.89706115074608
        phase_margin_deg: -176.23527020999396
      phase_crossings:
      - freq_hz: 100.65842420897407
        gain_margin_db: 7.152143474519873
    simultaneous:
      gain_margin_db: 4.979561305299506
      gain_margin_hz: 100.65842420897408
      phase_margin_deg: 24.933105627148507
      phase_margin_hz: 61.41958729613032
      gain_crossings:
      - freq_hz: -43.047370888893134
        phase_margin_deg: -38.808324109260866
      - freq_hz: 61.41958729613032
        phase_margin_deg: 24.933105627148507
      - freq_hz: 211.52151823591464
        phase_margin_deg: -38.158271390133564
      - freq_hz: 233.8685439136605
        phase_margin_deg: 137.50693124607005
      phase_crossings:
      - freq_hz: -100.65842420897408
        gain_margin_db: 13.37884197324929
      - freq_hz: 100.65842420897408
        gain_margin_db: 4.979561305299506
    freq_range_hz:
    - 0.005305164769729846
    - 224161.89167872586
search_record:
  convex_solves: 303
  clarabel_iterations: 408
  outer_iterations: 38
  evaluations: 2435
  grid_refinements: 0
  grid_points: 385

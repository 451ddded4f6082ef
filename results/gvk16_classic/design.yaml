generated_by: dtg-synth 0.1.0 from specs/gvk16_classic.yaml; regenerate with `dtg-synth specs/gvk16_classic.yaml`
name: gvk16_classic
gyro: GVK-16
controller:
  structure: pi_double_lag
  params:
    K: 0.5128405037033498
    T1: 0.3
    T2: 0.0011016662601493468
  num:
  - 0.15385215111100492
  - 0.5128405037033498
  den:
  - 3.6410056462543443e-7
  - 0.000660999756089608
  - 0.3
  - 0.0
  implied_amplifier_gain_a_per_v: 4.587124362283987
loop:
  K: 0.5128405037033498
  T1: 0.3
  T2: 0.0011016662601493468
requirements:
  bandwidth_hz: 93.0
  gain_margin_db: 8.0
  phase_margin_deg: 40.0
  cross_error_pct: 11.0
  cross_error_at_hz: 20.0
  peak_db: 3.5
status: met
objective:
  name: min_cross_error
  value: 9.710397111563983
  unit: '%'
implied_amplifier_gain_a_per_v: 4.587124362283987
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.36623134637292
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 93.0
  value: 93.00000104179763
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 8.262236521278124
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 143.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 40.0
  value: 40.08268648840357
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 205.9 Hz
- requirement: cross_error_pct
  kind: max
  limit: 11.0
  value: 9.710397111563983
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.5
  value: 0.7516458783165623
  unit: dB
  met: true
  note: max |main| (loop outputs), at 40.28 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 93.0
  value: 93.00000104179763
  unit: Hz
  sensitivity: 0.007481753293064618
  sensitivity_unit: '% per Hz'
  relaxed_limit: 83.7
  objective_change: -0.06958030562550095
- constraint: phase_margin_deg
  kind: min
  limit: 40.0
  value: 40.08268648840357
  unit: deg
  sensitivity: 0.015366368397888958
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.06146547359155583
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.3
  unit: s
  sensitivity: -0.19261002904220623
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.018357696500128924
metrics:
  stable: true
  bandwidth_hz: 93.00000104179763
  bandwidth_above_range: false
  peak_db: 0.7516458783165623
  peak_hz: 40.27922464635774
  gain_margin_db: 8.262236521278124
  gain_margin_hz: 143.93598102001323
  phase_margin_deg: 40.08268648840357
  phase_margin_hz: 205.91422831424137
  simultaneous_gain_margin_db: 5.512806782835089
  simultaneous_phase_margin_deg: 19.604070911168947
  disk_margin_db: 3.0068302676854635
  disk_margin_deg: 19.449640630936155
  sensitivity_peak_db: 9.741754404096843
  complementary_peak_db: 9.371671989971679
  min_damping: 0.0430465731780932
  min_decay_rate_per_s: 3.36623134637292
  simultaneous_gain_margin_hz: 143.93598102001323
  simultaneous_phase_margin_hz: 204.2474714399641
  disk_margin_alpha: 0.342758033607193
  disk_margin_hz: 203.03303033250717
  sensitivity_peak_hz: 201.2466882746418
  complementary_peak_hz: 204.76363033708975
  cross_error_pct:
    '20': 9.710397111563983
  overshoot_pct: 11.642043421020507
  settling_time_s: 0.01589528682160343
  settling_time_0p1_pct_s: 0.6830421308634462
  peak_time_s: 0.008923725080261779
  poles:
  - re: -3.36623134637292
    im: -0.00008018857467340199
    freq_hz: 0.535752358518146
    damping: 0.9999999997162687
  - re: -3.36623134637292
    im: 0.00008018857467340199
    freq_hz: 0.535752358518146
    damping: 0.9999999997162687
  - re: -210.1314455731482
    im: -321.49959151707105
    freq_hz: 61.128181928584965
    damping: 0.5471037614219173
  - re: -210.1314455731482
    im: 321.49959151707105
    freq_hz: 61.128181928584965
    damping: 0.5471037614219173
  - re: -263.82036830706016
    im: -553.9082183955868
    freq_hz: 97.64587051792428
    damping: 0.4300060563921695
  - re: -263.82036830706016
    im: 553.9082183955868
    freq_hz: 97.64587051792428
    damping: 0.4300060563921695
  - re: -1282.37994551821
    im: -117.49145710291822
    freq_hz: 204.95193274382854
    damping: 0.9958291415882453
  - re: -1282.37994551821
    im: 117.49145710291822
    freq_hz: 204.95193274382854
    damping: 0.9958291415882453
  - re: -55.733844055045104
    im: -1293.5334542611577
    freq_hz: 206.0632501958939
    damping: 0.0430465731780932
  - re: -55.733844055045104
    im: 1293.5334542611577
    freq_hz: 206.0632501958939
    damping: 0.0430465731780932
  loop_at_a_time:
    gain_margin_db: 8.262236521278124
    gain_margin_hz: 143.93598102001323
    phase_margin_deg: 40.08268648840357
    phase_margin_hz: 205.91422831424137
    gain_crossings:
    - freq_hz: 49.87257085586885
      phase_margin_deg: 54.32734415106387
    - freq_hz: 205.91422831424137
      phase_margin_deg: -40.08268648840357
    - freq_hz: 223.58526833710243
      phase_margin_deg: -176.37105530962282
    phase_crossings:
    - freq_hz: 143.93598102001323
      gain_margin_db: 8.262236521278124
  simultaneous:
    gain_margin_db: 5.512806782835089
    gain_margin_hz: 143.93598102001323
    phase_margin_deg: 19.604070911168947
    phase_margin_hz: 204.2474714399641
    gain_crossings:
    - freq_hz: -42.197214379277106
      phase_margin_deg: -56.71479835928801
    - freq_hz: 63.640007740466594
      phase_margin_deg: 41.97401376684408
    - freq_hz: 204.2474714399641
      phase_margin_deg: -19.604070911168947
    - freq_hz: 237.96590843998325
      phase_margin_deg: 152.39556835577088
    phase_crossings:
    - freq_hz: -143.93598102001323
      gain_margin_db: 18.745779823652377
    - freq_hz: 143.93598102001323
      gain_margin_db: 5.512806782835089
  freq_range_hz:
  - 0.0005305164769729845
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
  convex_solves: 229
  clarabel_iterations: 155
  outer_iterations: 36
  evaluations: 2179
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/gvk16.yaml; regenerate with `dtg-synth specs/gvk16.yaml`
name: gvk16
gyro: GVK-16
controller:
  structure: pi_double_lag
  params:
    K: 0.5117147246142456
    T1: 0.10294556942586672
    T2: 0.001201550272165792
  num:
  - 0.05267876370901409
  - 0.5117147246142456
  den:
  - 1.4862489214893693e-7
  - 0.0002473885539238252
  - 0.10294556942586672
  - 0.0
  implied_amplifier_gain_a_per_v: 4.577054781880551
loop:
  K: 0.5117147246142456
  T1: 0.10294556942586672
  T2: 0.001201550272165792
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
  value: 10.305639509240871
  unit: '%'
implied_amplifier_gain_a_per_v: 4.577054781880551
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.000000004930579
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 93.0
  value: 93.00000119774306
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 8.655203449732715
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 130.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 40.0
  value: 50.78594165680494
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 48.97 Hz
- requirement: cross_error_pct
  kind: max
  limit: 11.0
  value: 10.305639509240871
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.5
  value: 1.2455268039937502
  unit: dB
  met: true
  note: max |main| (loop outputs), at 42.08 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.0986434549945
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.4452, at 206.1 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 8.0
  value: 7.643968889342477
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 203.5 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.000000004930579
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 93.0
  value: 93.00000119774306
  unit: Hz
  sensitivity: 0.003292927806902539
  sensitivity_unit: '% per Hz'
  relaxed_limit: 83.7
  objective_change: -0.030624228604193615
- constraint: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.0986434549945
  unit: deg
  sensitivity: 0.0426152523776758
  sensitivity_unit: '% per deg'
  relaxed_limit: 22.5
  objective_change: -0.1065381309441895
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.000000004930579
  unit: 1/s
  sensitivity: 0.060061088884311026
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.060061088884311026
metrics:
  stable: true
  bandwidth_hz: 93.00000119774306
  bandwidth_above_range: false
  peak_db: 1.2455268039937502
  peak_hz: 42.07720354954668
  gain_margin_db: 8.655203449732715
  gain_margin_hz: 130.9028578489558
  phase_margin_deg: 50.78594165680494
  phase_margin_hz: 48.97222409042929
  simultaneous_gain_margin_db: 5.944448173643425
  simultaneous_phase_margin_deg: 25.223140367249698
  disk_margin_db: 3.9327600026290805
  disk_margin_deg: 25.0986434549945
  sensitivity_peak_db: 7.643968889342477
  complementary_peak_db: 7.276249042955688
  min_damping: 0.043418703492089324
  min_decay_rate_per_s: 10.000000004930579
  simultaneous_gain_margin_hz: 130.90285784895576
  simultaneous_phase_margin_hz: 207.10061731509225
  disk_margin_alpha: 0.44519594028943293
  disk_margin_hz: 206.0639758248014
  sensitivity_peak_hz: 203.49065050875743
  complementary_peak_hz: 208.39619510051085
  cross_error_pct:
    '20': 10.305639509240871
  overshoot_pct: 17.38570605284262
  settling_time_s: 0.04404891873781799
  settling_time_0p1_pct_s: 0.34119966503432475
  peak_time_s: 0.008989155731087823
  poles:
  - re: -10.000000004930579
    im: -0.0021532468999677493
    freq_hz: 1.5915494685995524
    damping: 0.9999999768176399
  - re: -10.000000004930579
    im: 0.0021532468999677493
    freq_hz: 1.5915494685995524
    damping: 0.9999999768176399
  - re: -185.80990532222128
    im: -315.4303742380475
    freq_hz: 58.264979601362164
    damping: 0.507552995123287
  - re: -185.80990532222128
    im: 315.4303742380475
    freq_hz: 58.264979601362164
    damping: 0.507552995123287
  - re: -217.20636241455264
    im: -514.8434227608825
    freq_hz: 88.93363378621181
    damping: 0.3887108260119844
  - re: -217.20636241455264
    im: 514.8434227608825
    freq_hz: 88.93363378621181
    damping: 0.3887108260119844
  - re: -1194.2773774774805
    im: -107.64777173799867
    freq_hz: 190.84572423229102
    damping: 0.9959623083670102
  - re: -1194.2773774774805
    im: 107.64777173799867
    freq_hz: 190.84572423229102
    damping: 0.9959623083670102
  - re: -57.22264372060633
    im: -1316.6832741936203
    freq_hz: 209.75445769771088
    damping: 0.043418703492089324
  - re: -57.22264372060633
    im: 1316.6832741936203
    freq_hz: 209.75445769771088
    damping: 0.043418703492089324
  loop_at_a_time:
    gain_margin_db: 8.655203449732715
    gain_margin_hz: 130.9028578489558
    phase_margin_deg: 50.78594165680494
    phase_margin_hz: 48.97222409042929
    gain_crossings:
    - freq_hz: 48.97222409042929
      phase_margin_deg: 50.78594165680494
    - freq_hz: 209.31295417850407
      phase_margin_deg: -51.54013554067802
    - freq_hz: 223.71665176715368
      phase_margin_deg: -176.28165439511207
    phase_crossings:
    - freq_hz: 130.9028578489558
      gain_margin_db: 8.655203449732715
  simultaneous:
    gain_margin_db: 5.944448173643425
    gain_margin_hz: 130.90285784895576
    phase_margin_deg: 25.223140367249698
    phase_margin_hz: 207.10061731509225
    gain_crossings:
    - freq_hz: -41.68448565455815
      phase_margin_deg: -52.93842380337776
    - freq_hz: 61.57450483369161
      phase_margin_deg: 38.698000770028216
    - freq_hz: 207.10061731509225
      phase_margin_deg: -25.223140367249698
    - freq_hz: 236.4561565791192
      phase_margin_deg: 148.13874016136478
    phase_crossings:
    - freq_hz: -130.9028578489558
      gain_margin_db: 17.55678109966365
    - freq_hz: 130.90285784895576
      gain_margin_db: 5.944448173643425
  freq_range_hz:
  - 0.0015460106149250666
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
  convex_solves: 252
  clarabel_iterations: 408
  outer_iterations: 28
  evaluations: 1833
  grid_refinements: 0
  grid_points: 385

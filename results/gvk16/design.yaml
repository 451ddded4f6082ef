generated_by: dtg-synth 0.1.0 from specs/gvk16.yaml; regenerate with `dtg-synth specs/gvk16.yaml`
name: gvk16
gyro: GVK-16
controller:
  structure: pi_double_lag
  params:
    K: 0.5117147246142604
    T1: 0.1029455694258675
    T2: 0.0012015502721658775
  num:
  - 0.05267876370901601
  - 0.5117147246142604
  den:
  - 1.486248921489592e-7
  - 0.00024738855392384464
  - 0.1029455694258675
  - 0.0
  implied_amplifier_gain_a_per_v: 4.577054781880683
loop:
  K: 0.5117147246142604
  T1: 0.1029455694258675
  T2: 0.0012015502721658775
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
  value: 10.305639509241042
  unit: '%'
implied_amplifier_gain_a_per_v: 4.577054781880683
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.00000000493049
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 93.0
  value: 93.00000119774467
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 8.655203449732605
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 130.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 40.0
  value: 50.78594165680224
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 48.97 Hz
- requirement: cross_error_pct
  kind: max
  limit: 11.0
  value: 10.305639509241042
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.5
  value: 1.2455268039941212
  unit: dB
  met: true
  note: max |main| (loop outputs), at 42.08 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.09864345499859
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.4452, at 206.1 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 8.0
  value: 7.64396888934116
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 203.5 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.00000000493049
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 93.0
  value: 93.00000119774467
  unit: Hz
  sensitivity: 0.003292927806928845
  sensitivity_unit: '% per Hz'
  relaxed_limit: 83.7
  objective_change: -0.030624228604438263
- constraint: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.09864345499859
  unit: deg
  sensitivity: 0.042615252377669624
  sensitivity_unit: '% per deg'
  relaxed_limit: 22.5
  objective_change: -0.10653813094417405
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.00000000493049
  unit: 1/s
  sensitivity: 0.0600610888821466
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.0600610888821466
metrics:
  stable: true
  bandwidth_hz: 93.00000119774467
  bandwidth_above_range: false
  peak_db: 1.2455268039941212
  peak_hz: 42.077203840248664
  gain_margin_db: 8.655203449732605
  gain_margin_hz: 130.90285784894635
  phase_margin_deg: 50.78594165680224
  phase_margin_hz: 48.972224090429805
  simultaneous_gain_margin_db: 5.9444481736434165
  simultaneous_phase_margin_deg: 25.22314036725379
  disk_margin_db: 3.9327600026297644
  disk_margin_deg: 25.09864345499859
  sensitivity_peak_db: 7.64396888934116
  complementary_peak_db: 7.276249042954365
  min_damping: 0.043418703492090226
  min_decay_rate_per_s: 10.00000000493049
  simultaneous_gain_margin_hz: 130.90285784894635
  simultaneous_phase_margin_hz: 207.10061731509376
  disk_margin_alpha: 0.4451959402895079
  disk_margin_hz: 206.06397585700225
  sensitivity_peak_hz: 203.49065037927872
  complementary_peak_hz: 208.39619510669326
  cross_error_pct:
    '20': 10.305639509241042
  overshoot_pct: 17.385706052846103
  settling_time_s: 0.04404891873781346
  settling_time_0p1_pct_s: 0.34119966503431964
  peak_time_s: 0.008989155706491935
  poles:
  - re: -10.00000000493049
    im: -0.002153246901593007
    freq_hz: 1.5915494685995384
    damping: 0.9999999768176399
  - re: -10.00000000493049
    im: 0.002153246901593007
    freq_hz: 1.5915494685995384
    damping: 0.9999999768176399
  - re: -185.80990532220224
    im: -315.43037423805094
    freq_hz: 58.264979601361105
    damping: 0.5075529951232443
  - re: -185.80990532220224
    im: 315.43037423805094
    freq_hz: 58.264979601361105
    damping: 0.5075529951232443
  - re: -217.20636241451604
    im: -514.8434227608678
    freq_hz: 88.9336337862074
    damping: 0.38871082601193824
  - re: -217.20636241451604
    im: 514.8434227608678
    freq_hz: 88.9336337862074
    damping: 0.38871082601193824
  - re: -1194.2773774774157
    im: -107.64777173799355
    freq_hz: 190.84572423228067
    damping: 0.9959623083670102
  - re: -1194.2773774774157
    im: 107.64777173799355
    freq_hz: 190.84572423228067
    damping: 0.9959623083670102
  - re: -57.222643720608104
    im: -1316.6832741936337
    freq_hz: 209.75445769771306
    damping: 0.043418703492090226
  - re: -57.222643720608104
    im: 1316.6832741936337
    freq_hz: 209.75445769771306
    damping: 0.043418703492090226
  loop_at_a_time:
    gain_margin_db: 8.655203449732605
    gain_margin_hz: 130.90285784894635
    phase_margin_deg: 50.78594165680224
    phase_margin_hz: 48.972224090429805
    gain_crossings:
    - freq_hz: 48.972224090429805
      phase_margin_deg: 50.78594165680224
    - freq_hz: 209.312954178506
      phase_margin_deg: -51.54013554068638
    - freq_hz: 223.71665176715373
      phase_margin_deg: -176.2816543951122
    phase_crossings:
    - freq_hz: 130.90285784894635
      gain_margin_db: 8.655203449732605
  simultaneous:
    gain_margin_db: 5.9444481736434165
    gain_margin_hz: 130.90285784894635
    phase_margin_deg: 25.22314036725379
    phase_margin_hz: 207.10061731509376
    gain_crossings:
    - freq_hz: -41.684485654558664
      phase_margin_deg: -52.93842380337503
    - freq_hz: 61.57450483369183
      phase_margin_deg: 38.69800077002495
    - freq_hz: 207.10061731509376
      phase_margin_deg: -25.22314036725379
    - freq_hz: 236.45615657911833
      phase_margin_deg: 148.13874016136148
    phase_crossings:
    - freq_hz: -130.90285784894638
      gain_margin_db: 17.55678109966254
    - freq_hz: 130.90285784894635
      gain_margin_db: 5.9444481736434165
  freq_range_hz:
  - 0.0015460106149250547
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
    peak_db: 3.518992635849024
    peak_hz: 46.40597639106346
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
    min_damping: 0.04082939121232032
    min_decay_rate_per_s: 36.532138984908784
    simultaneous_gain_margin_hz: 100.65842420897408
    simultaneous_phase_margin_hz: 61.41958729613032
    disk_margin_alpha: 0.3545767093375377
    disk_margin_hz: 74.14890461952548
    sensitivity_peak_hz: 76.2953475157469
    complementary_peak_hz: 70.8922980057694
    cross_error_pct:
      '20': 12.462215638852452
    overshoot_pct: 39.44375520868195
    settling_time_s: 0.03991670846510677
    settling_time_0p1_pct_s: 0.1273792537629069
    peak_time_s: 0.009307932533696368
    poles:
    - re: -36.532138984908784
      im: -0.099384711354569
      freq_hz: 5.81429201676495
      damping: 0.9999962995328547
    - re: -36.532138984908784
      im: 0.099384711354569
      freq_hz: 5.81429201676495
      damping: 0.9999962995328547
    - re: -120.70565102609316
      im: -309.9601852866923
      freq_hz: 52.94029574631511
      damping: 0.3628786116342239
    - re: -120.70565102609316
      im: 309.9601852866923
      freq_hz: 52.94029574631511
      damping: 0.3628786116342239
    - re: -113.68211604331775
      im: -453.2516664732686
      freq_hz: 74.37164151653599
      damping: 0.2432791631393213
    - re: -113.68211604331775
      im: 453.2516664732686
      freq_hz: 74.37164151653599
      damping: 0.2432791631393213
    - re: -1007.1089313280521
      im: -88.33725385711325
      freq_hz: 160.9017803147976
      damping: 0.9961752091198873
    - re: -1007.1089313280521
      im: 88.33725385711325
      freq_hz: 160.9017803147976
      damping: 0.9961752091198873
    - re: -55.30449595096164
      im: -1353.3970921845378
      freq_hz: 215.57960195951307
      damping: 0.04082939121232032
    - re: -55.30449595096164
      im: 1353.3970921845378
      freq_hz: 215.57960195951307
      damping: 0.04082939121232032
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
      - freq_hz: 223.89706115074617
        phase_margin_deg: -176.23527020999478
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
      - freq_hz: 211.5215182359146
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

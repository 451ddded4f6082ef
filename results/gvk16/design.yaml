generated_by: dtg-synth 0.1.0 from specs/gvk16.yaml; regenerate with `dtg-synth specs/gvk16.yaml`
name: gvk16
gyro: GVK-16
controller:
  structure: pi_double_lag
  params:
    K: 0.5323696241934999
    T1: 0.10277791370749244
    T2: 0.0012044545438432462
  num:
  - 0.05471583929584971
  - 0.5323696241934999
  den:
  - 1.4910102409145297e-7
  - 0.00024758265034343664
  - 0.10277791370749244
  - 0.0
  implied_amplifier_gain_a_per_v: 4.761803436435598
loop:
  K: 0.5323696241934999
  T1: 0.10277791370749244
  T2: 0.0012044545438432462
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
  value: 10.313490394887207
  unit: '%'
implied_amplifier_gain_a_per_v: 4.761803436435598
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.00500005595985
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 93.0
  value: 96.8140618846434
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 8.246205024120698
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 130.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 40.0
  value: 49.84340319993234
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 50.59 Hz
- requirement: cross_error_pct
  kind: max
  limit: 11.0
  value: 10.313490394887207
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.5
  value: 1.3776591564030363
  unit: dB
  met: true
  note: max |main| (loop outputs), at 44.00 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.00997883974216
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.4436, at 205.1 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 8.0
  value: 7.802615332671804
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 96.56 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.00500005595985
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.00997883974216
  unit: deg
  sensitivity: 0.039104173047040246
  sensitivity_unit: '% per deg'
  relaxed_limit: 22.5
  objective_change: -0.09776043261760062
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.00500005595985
  unit: 1/s
  sensitivity: 0.058214086207833506
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.058214086207833506
metrics:
  stable: true
  bandwidth_hz: 96.8140618846434
  bandwidth_above_range: false
  peak_db: 1.3776591564030363
  peak_hz: 44.00194122132322
  gain_margin_db: 8.246205024120698
  gain_margin_hz: 130.58089082385456
  phase_margin_deg: 49.84340319993234
  phase_margin_hz: 50.59278978013438
  simultaneous_gain_margin_db: 5.60886589970671
  simultaneous_phase_margin_deg: 25.15152393261252
  disk_margin_db: 3.917922576754267
  disk_margin_deg: 25.00997883974216
  sensitivity_peak_db: 7.802615332671804
  complementary_peak_db: 7.293286743485282
  min_damping: 0.04600324354648174
  min_decay_rate_per_s: 10.00500005595985
  simultaneous_gain_margin_hz: 130.58089082385456
  simultaneous_phase_margin_hz: 206.30776215875647
  disk_margin_alpha: 0.44357205230724234
  disk_margin_hz: 205.13002618822827
  sensitivity_peak_hz: 96.56385284124205
  complementary_peak_hz: 207.61813330537325
  cross_error_pct:
    '20': 10.313490394887207
  overshoot_pct: 18.327585461022935
  settling_time_s: 0.03580910535648505
  settling_time_0p1_pct_s: 0.3368871020365193
  peak_time_s: 0.008662731375738255
  poles:
  - re: -10.00500005595985
    im: -0.0020679037309930975
    freq_hz: 1.5923452485528171
    damping: 0.9999999786402369
  - re: -10.00500005595985
    im: 0.0020679037309930975
    freq_hz: 1.5923452485528171
    damping: 0.9999999786402369
  - re: -182.92377081319185
    im: -324.41987233600963
    freq_hz: 59.275198199388115
    damping: 0.4911535215116157
  - re: -182.92377081319185
    im: 324.41987233600963
    freq_hz: 59.275198199388115
    damping: 0.4911535215116157
  - re: -209.3691580795632
    im: -529.3437476903065
    freq_hz: 90.59820835967167
    damping: 0.36780127380734967
  - re: -209.3691580795632
    im: 529.3437476903065
    freq_hz: 90.59820835967167
    damping: 0.36780127380734967
  - re: -1197.7490613947507
    im: -109.2454188381744
    freq_hz: 191.41896397666457
    damping: 0.9958662388742818
  - re: -1197.7490613947507
    im: 109.2454188381744
    freq_hz: 191.41896397666457
    damping: 0.9958662388742818
  - re: -60.45569132543789
    im: -1312.7701798055004
    freq_hz: 209.15529799022445
    damping: 0.04600324354648174
  - re: -60.45569132543789
    im: 1312.7701798055004
    freq_hz: 209.15529799022445
    damping: 0.04600324354648174
  loop_at_a_time:
    gain_margin_db: 8.246205024120698
    gain_margin_hz: 130.58089082385456
    phase_margin_deg: 49.84340319993234
    phase_margin_hz: 50.59278978013438
    gain_crossings:
    - freq_hz: 50.59278978013438
      phase_margin_deg: 49.84340319993234
    - freq_hz: 208.6483830525727
      phase_margin_deg: -51.464889044843346
    - freq_hz: 223.68302524571646
      phase_margin_deg: -176.12215892650198
    phase_crossings:
    - freq_hz: 130.58089082385456
      gain_margin_db: 8.246205024120698
  simultaneous:
    gain_margin_db: 5.60886589970671
    gain_margin_hz: 130.58089082385456
    phase_margin_deg: 25.15152393261252
    phase_margin_hz: 206.30776215875647
    gain_crossings:
    - freq_hz: -42.914359609161444
      phase_margin_deg: -51.94916938512364
    - freq_hz: 64.05572367554743
      phase_margin_deg: 36.890503742741316
    - freq_hz: 206.30776215875647
      phase_margin_deg: -25.15152393261252
    - freq_hz: 236.85178377245222
      phase_margin_deg: 147.93933140829142
    phase_crossings:
    - freq_hz: -130.58089082385456
      gain_margin_db: 17.183383549641018
    - freq_hz: 130.58089082385456
      gain_margin_db: 5.60886589970671
  freq_range_hz:
  - 0.001548532533408421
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
  convex_solves: 91
  clarabel_iterations: 0
  outer_iterations: 12
  evaluations: 656
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/gvk16.yaml; regenerate with `dtg-synth specs/gvk16.yaml`
name: gvk16
gyro: GVK-16
controller:
  structure: pi_double_lag
  params:
    K: 0.5323696241934815
    T1: 0.10277791370749186
    T2: 0.0012044545438432462
  num:
  - 0.054715839295847515
  - 0.5323696241934815
  den:
  - 1.491010240914521e-7
  - 0.00024758265034343523
  - 0.10277791370749186
  - 0.0
  implied_amplifier_gain_a_per_v: 4.761803436435434
loop:
  K: 0.5323696241934815
  T1: 0.10277791370749186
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
  value: 10.31349039488721
  unit: '%'
implied_amplifier_gain_a_per_v: 4.761803436435434
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.005000055959917
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 93.0
  value: 96.81406188464003
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 8.246205024121059
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 130.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 40.0
  value: 49.84340319993308
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 50.59 Hz
- requirement: cross_error_pct
  kind: max
  limit: 11.0
  value: 10.31349039488721
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.5
  value: 1.3776591564029308
  unit: dB
  met: true
  note: max |main| (loop outputs), at 44.00 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.009978839742377
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.4436, at 205.1 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 8.0
  value: 7.802615332671455
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 96.56 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.005000055959917
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.009978839742377
  unit: deg
  sensitivity: 0.03910417304729036
  sensitivity_unit: '% per deg'
  relaxed_limit: 22.5
  objective_change: -0.0977604326182259
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.005000055959917
  unit: 1/s
  sensitivity: 0.05821408620784035
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.05821408620784035
metrics:
  stable: true
  bandwidth_hz: 96.81406188464003
  bandwidth_above_range: false
  peak_db: 1.3776591564029308
  peak_hz: 44.0019413193116
  gain_margin_db: 8.246205024121059
  gain_margin_hz: 130.58089082385456
  phase_margin_deg: 49.84340319993308
  phase_margin_hz: 50.59278978013293
  simultaneous_gain_margin_db: 5.608865899707007
  simultaneous_phase_margin_deg: 25.15152393261269
  disk_margin_db: 3.917922576754303
  disk_margin_deg: 25.009978839742377
  sensitivity_peak_db: 7.802615332671455
  complementary_peak_db: 7.2932867434852255
  min_damping: 0.046003243546479826
  min_decay_rate_per_s: 10.005000055959917
  simultaneous_gain_margin_hz: 130.58089082385453
  simultaneous_phase_margin_hz: 206.30776215875727
  disk_margin_alpha: 0.4435720523072463
  disk_margin_hz: 205.1300260249977
  sensitivity_peak_hz: 96.56385241721647
  complementary_peak_hz: 207.6181331228757
  cross_error_pct:
    '20': 10.31349039488721
  overshoot_pct: 18.327585461022146
  settling_time_s: 0.03580910535648574
  peak_time_s: 0.00866273133736459
  poles:
  - re: -10.005000055959917
    im: -0.0020679037273911714
    freq_hz: 1.5923452485528276
    damping: 0.9999999786402369
  - re: -10.005000055959917
    im: 0.0020679037273911714
    freq_hz: 1.5923452485528276
    damping: 0.9999999786402369
  - re: -182.92377081319393
    im: -324.4198723360016
    freq_hz: 59.27519819938716
    damping: 0.49115352151162917
  - re: -182.92377081319393
    im: 324.4198723360016
    freq_hz: 59.27519819938716
    damping: 0.49115352151162917
  - re: -209.3691580795692
    im: -529.3437476902933
    freq_hz: 90.59820835967008
    damping: 0.36780127380736666
  - re: -209.3691580795692
    im: 529.3437476902933
    freq_hz: 90.59820835967008
    damping: 0.36780127380736666
  - re: -1197.7490613947402
    im: -109.2454188381754
    freq_hz: 191.41896397666295
    damping: 0.9958662388742816
  - re: -1197.7490613947402
    im: 109.2454188381754
    freq_hz: 191.41896397666295
    damping: 0.9958662388742816
  - re: -60.455691325435524
    im: -1312.770179805504
    freq_hz: 209.155297990225
    damping: 0.046003243546479826
  - re: -60.455691325435524
    im: 1312.770179805504
    freq_hz: 209.155297990225
    damping: 0.046003243546479826
  loop_at_a_time:
    gain_margin_db: 8.246205024121059
    gain_margin_hz: 130.58089082385456
    phase_margin_deg: 49.84340319993308
    phase_margin_hz: 50.59278978013293
    gain_crossings:
    - freq_hz: 50.59278978013293
      phase_margin_deg: 49.84340319993308
    - freq_hz: 208.6483830525734
      phase_margin_deg: -51.46488904484386
    - freq_hz: 223.68302524571652
      phase_margin_deg: -176.12215892650215
    phase_crossings:
    - freq_hz: 130.58089082385456
      gain_margin_db: 8.246205024121059
  simultaneous:
    gain_margin_db: 5.608865899707007
    gain_margin_hz: 130.58089082385453
    phase_margin_deg: 25.15152393261269
    phase_margin_hz: 206.30776215875727
    gain_crossings:
    - freq_hz: -42.914359609160364
      phase_margin_deg: -51.949169385124435
    - freq_hz: 64.05572367554517
      phase_margin_deg: 36.89050374274285
    - freq_hz: 206.30776215875727
      phase_margin_deg: -25.15152393261269
    - freq_hz: 236.85178377245185
      phase_margin_deg: 147.93933140829148
    phase_crossings:
    - freq_hz: -130.58089082385456
      gain_margin_db: 17.183383549641317
    - freq_hz: 130.58089082385453
      gain_margin_db: 5.608865899707007
  freq_range_hz:
  - 0.0015485325334084299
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
    peak_hz: 46.40597573253007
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

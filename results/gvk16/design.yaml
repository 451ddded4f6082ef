generated_by: dtg-synth 0.1.0 from specs/gvk16.yaml; regenerate with `dtg-synth specs/gvk16.yaml`
name: gvk16
gyro: GVK-16
controller:
  structure: pi_double_lag
  params:
    K: 0.5323696241934255
    T1: 0.10277791370749076
    T2: 0.0012044545438432462
  num:
  - 0.054715839295841166
  - 0.5323696241934255
  den:
  - 1.4910102409145053e-7
  - 0.00024758265034343263
  - 0.10277791370749076
  - 0.0
  implied_amplifier_gain_a_per_v: 4.761803436434933
loop:
  K: 0.5323696241934255
  T1: 0.10277791370749076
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
  value: 10.31349039488722
  unit: '%'
implied_amplifier_gain_a_per_v: 4.761803436434933
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.005000055960057
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 93.0
  value: 96.81406188462961
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 8.246205024122172
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 130.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 40.0
  value: 49.84340319993535
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 50.59 Hz
- requirement: cross_error_pct
  kind: max
  limit: 11.0
  value: 10.31349039488722
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.5
  value: 1.3776591564026066
  unit: dB
  met: true
  note: max |main| (loop outputs), at 44.00 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.00997883974302
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.4436, at 205.1 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 8.0
  value: 7.802615332670396
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 96.56 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.005000055960057
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.00997883974302
  unit: deg
  sensitivity: 0.03910417304729877
  sensitivity_unit: '% per deg'
  relaxed_limit: 22.5
  objective_change: -0.09776043261824692
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.005000055960057
  unit: 1/s
  sensitivity: 0.058214086206858896
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.058214086206858896
metrics:
  stable: true
  bandwidth_hz: 96.81406188462961
  bandwidth_above_range: false
  peak_db: 1.3776591564026066
  peak_hz: 44.0019412254551
  gain_margin_db: 8.246205024122172
  gain_margin_hz: 130.58089082385453
  phase_margin_deg: 49.84340319993535
  phase_margin_hz: 50.59278978012853
  simultaneous_gain_margin_db: 5.608865899707924
  simultaneous_phase_margin_deg: 25.151523932613316
  disk_margin_db: 3.917922576754412
  disk_margin_deg: 25.00997883974302
  sensitivity_peak_db: 7.802615332670396
  complementary_peak_db: 7.293286743485048
  min_damping: 0.04600324354647246
  min_decay_rate_per_s: 10.005000055960057
  simultaneous_gain_margin_hz: 130.58089082385453
  simultaneous_phase_margin_hz: 206.30776215875966
  disk_margin_alpha: 0.44357205230725805
  disk_margin_hz: 205.13002627188132
  sensitivity_peak_hz: 96.56385327084767
  complementary_peak_hz: 207.61813295561112
  cross_error_pct:
    '20': 10.31349039488722
  overshoot_pct: 18.32758546101987
  settling_time_s: 0.03580910535648741
  settling_time_0p1_pct_s: 0.3368871020365268
  peak_time_s: 0.008662731327915934
  poles:
  - re: -10.005000055960057
    im: -0.00206790372654256
    freq_hz: 1.5923452485528498
    damping: 0.9999999786402369
  - re: -10.005000055960057
    im: 0.00206790372654256
    freq_hz: 1.5923452485528498
    damping: 0.9999999786402369
  - re: -182.92377081320012
    im: -324.4198723359774
    freq_hz: 59.2751981993843
    damping: 0.4911535215116695
  - re: -182.92377081320012
    im: 324.4198723359774
    freq_hz: 59.2751981993843
    damping: 0.4911535215116695
  - re: -209.36915807958712
    im: -529.3437476902517
    freq_hz: 90.59820835966498
    damping: 0.3678012738074189
  - re: -209.36915807958712
    im: 529.3437476902517
    freq_hz: 90.59820835966498
    damping: 0.3678012738074189
  - re: -1197.7490613947245
    im: -109.24541883816995
    freq_hz: 191.4189639766604
    damping: 0.9958662388742819
  - re: -1197.7490613947245
    im: 109.24541883816995
    freq_hz: 191.4189639766604
    damping: 0.9958662388742819
  - re: -60.4556913254264
    im: -1312.7701798055166
    freq_hz: 209.1552979902269
    damping: 0.04600324354647246
  - re: -60.4556913254264
    im: 1312.7701798055166
    freq_hz: 209.1552979902269
    damping: 0.04600324354647246
  loop_at_a_time:
    gain_margin_db: 8.246205024122172
    gain_margin_hz: 130.58089082385453
    phase_margin_deg: 49.84340319993535
    phase_margin_hz: 50.59278978012853
    gain_crossings:
    - freq_hz: 50.59278978012853
      phase_margin_deg: 49.84340319993535
    - freq_hz: 208.64838305257547
      phase_margin_deg: -51.46488904484477
    - freq_hz: 223.68302524571658
      phase_margin_deg: -176.12215892650235
    phase_crossings:
    - freq_hz: 130.58089082385453
      gain_margin_db: 8.246205024122172
  simultaneous:
    gain_margin_db: 5.608865899707924
    gain_margin_hz: 130.58089082385453
    phase_margin_deg: 25.151523932613316
    phase_margin_hz: 206.30776215875966
    gain_crossings:
    - freq_hz: -42.91435960915701
      phase_margin_deg: -51.94916938512688
    - freq_hz: 64.05572367553829
      phase_margin_deg: 36.89050374274754
    - freq_hz: 206.30776215875966
      phase_margin_deg: -25.151523932613316
    - freq_hz: 236.85178377245066
      phase_margin_deg: 147.9393314082917
    phase_crossings:
    - freq_hz: -130.58089082385456
      gain_margin_db: 17.18338354964223
    - freq_hz: 130.58089082385453
      gain_margin_db: 5.608865899707924
  freq_range_hz:
  - 0.0015485325334084461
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

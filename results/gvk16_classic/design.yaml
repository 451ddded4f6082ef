generated_by: dtg-synth 0.1.0 from specs/gvk16_classic.yaml; regenerate with `dtg-synth specs/gvk16_classic.yaml`
name: gvk16_classic
gyro: GVK-16
controller:
  structure: pi_double_lag
  params:
    K: 0.5130618778297394
    T1: 0.2999999999999999
    T2: 0.0011016662601493468
  num:
  - 0.15391856334892176
  - 0.5130618778297394
  den:
  - 3.641005646254343e-7
  - 0.0006609997560896078
  - 0.2999999999999999
  - 0.0
  implied_amplifier_gain_a_per_v: 4.589104452859924
loop:
  K: 0.5130618778297394
  T1: 0.2999999999999999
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
  value: 9.710670474262399
  unit: '%'
implied_amplifier_gain_a_per_v: 4.589104452859924
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.3662168698763355
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 93.0
  value: 93.04723008835752
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 8.257578339043864
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 143.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 40.0
  value: 40.077317293053284
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 205.9 Hz
- requirement: cross_error_pct
  kind: max
  limit: 11.0
  value: 9.710670474262399
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.5
  value: 0.7527955594008645
  unit: dB
  met: true
  note: max |main| (loop outputs), at 40.30 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 93.0
  value: 93.04723008835752
  unit: Hz
  sensitivity: 0.007560711733030992
  sensitivity_unit: '% per Hz'
  relaxed_limit: 83.7
  objective_change: -0.07031461911718823
- constraint: phase_margin_deg
  kind: min
  limit: 40.0
  value: 40.077317293053284
  unit: deg
  sensitivity: 0.015504216054708087
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.062016864218832346
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.2999999999999999
  unit: s
  sensitivity: -0.1925450616567812
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.018351504446942647
metrics:
  stable: true
  bandwidth_hz: 93.04723008835752
  bandwidth_above_range: false
  peak_db: 0.7527955594008645
  peak_hz: 40.30324386047856
  gain_margin_db: 8.257578339043864
  gain_margin_hz: 143.93598102001323
  phase_margin_deg: 40.077317293053284
  phase_margin_hz: 205.90394005738952
  simultaneous_gain_margin_db: 5.50905821709433
  simultaneous_phase_margin_deg: 19.60113517330501
  disk_margin_db: 3.0063204443644675
  disk_margin_deg: 19.44646950271216
  sensitivity_peak_db: 9.743252547026158
  complementary_peak_db: 9.372899491535849
  min_damping: 0.04307518149649592
  min_decay_rate_per_s: 3.3662168698763355
  simultaneous_gain_margin_hz: 143.9359810200132
  simultaneous_phase_margin_hz: 204.23634216026093
  disk_margin_alpha: 0.3427010616759109
  disk_margin_hz: 203.02008993628806
  sensitivity_peak_hz: 201.23276453113195
  complementary_peak_hz: 204.75169326077625
  cross_error_pct:
    '20': 9.710670474262399
  overshoot_pct: 11.64777208896707
  settling_time_s: 0.01589320294038944
  settling_time_0p1_pct_s: 0.6829130235169895
  peak_time_s: 0.008918998903401318
  poles:
  - re: -3.3662168698763355
    im: -0.00008015226798093254
    freq_hz: 0.535750054512019
    damping: 0.9999999997165232
  - re: -3.3662168698763355
    im: 0.00008015226798093254
    freq_hz: 0.535750054512019
    damping: 0.9999999997165232
  - re: -210.10716407312194
    im: -321.6071394600582
    freq_hz: 61.14039679258797
    damping: 0.5469312516027228
  - re: -210.10716407312194
    im: 321.6071394600582
    freq_hz: 61.14039679258797
    damping: 0.5469312516027228
  - re: -263.74508041378806
    im: -554.1024597845986
    freq_hz: 97.66863136609095
    damping: 0.4297831624842174
  - re: -263.74508041378806
    im: 554.1024597845986
    freq_hz: 97.66863136609095
    damping: 0.4297831624842174
  - re: -1282.4452229285819
    im: -117.51314969928553
    freq_hz: 204.96259364626073
    damping: 0.9958280330211617
  - re: -1282.4452229285819
    im: 117.51314969928553
    freq_hz: 204.96259364626073
    damping: 0.9958280330211617
  - re: -55.768150514466484
    im: -1293.468453447841
    freq_hz: 206.0531497050615
    damping: 0.04307518149649592
  - re: -55.768150514466484
    im: 1293.468453447841
    freq_hz: 206.0531497050615
    damping: 0.04307518149649592
  loop_at_a_time:
    gain_margin_db: 8.257578339043864
    gain_margin_hz: 143.93598102001323
    phase_margin_deg: 40.077317293053284
    phase_margin_hz: 205.90394005738952
    gain_crossings:
    - freq_hz: 49.89111217187466
      phase_margin_deg: 54.317613791156674
    - freq_hz: 205.90394005738952
      phase_margin_deg: -40.077317293053284
    - freq_hz: 223.5847634816921
      phase_margin_deg: -176.3693755559477
    phase_crossings:
    - freq_hz: 143.93598102001323
      gain_margin_db: 8.257578339043864
  simultaneous:
    gain_margin_db: 5.50905821709433
    gain_margin_hz: 143.9359810200132
    phase_margin_deg: 19.60113517330501
    phase_margin_hz: 204.23634216026093
    gain_crossings:
    - freq_hz: -42.21105621594482
      phase_margin_deg: -56.70491852917132
    - freq_hz: 63.66959013033283
      phase_margin_deg: 41.95458581218935
    - freq_hz: 204.23634216026093
      phase_margin_deg: -19.60113517330501
    - freq_hz: 237.97112237123116
      phase_margin_deg: 152.39445740608411
    phase_crossings:
    - freq_hz: -143.93598102001323
      gain_margin_db: 18.742031257911616
    - freq_hz: 143.9359810200132
      gain_margin_db: 5.50905821709433
  freq_range_hz:
  - 0.0005305164769729847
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
  convex_solves: 93
  clarabel_iterations: 0
  outer_iterations: 12
  evaluations: 644
  grid_refinements: 0
  grid_points: 385

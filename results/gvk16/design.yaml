generated_by: dtg-synth 0.1.0 from specs/gvk16.yaml; regenerate with `dtg-synth specs/gvk16.yaml`
name: gvk16
gyro: GVK-16
controller:
  structure: pi_double_lag
  params:
    K: 0.5332168496932198
    T1: 0.10282302069090202
    T2: 0.0012044545438432452
  num:
  - 0.05482696716874353
  - 0.5332168496932198
  den:
  - 1.4916646127710318e-7
  - 0.0002476913089656899
  - 0.10282302069090202
  - 0.0
  implied_amplifier_gain_a_per_v: 4.7693814820502665
loop:
  K: 0.5332168496932198
  T1: 0.10282302069090202
  T2: 0.0012044545438432452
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
  value: 10.313151171634981
  unit: '%'
implied_amplifier_gain_a_per_v: 4.7693814820502665
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.000024405111212
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 93.0
  value: 96.97095861432348
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 8.22945720423492
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 130.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 40.0
  value: 49.809416553466605
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 50.66 Hz
- requirement: cross_error_pct
  kind: max
  limit: 11.0
  value: 10.313151171634981
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.5
  value: 1.3825178203397481
  unit: dB
  met: true
  note: max |main| (loop outputs), at 44.08 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.000008962684284
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.4434, at 205.1 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 8.0
  value: 7.81860880393144
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 96.63 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.000024405111212
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.000008962684284
  unit: deg
  sensitivity: 0.03920426500791568
  sensitivity_unit: '% per deg'
  relaxed_limit: 22.5
  objective_change: -0.0980106625197892
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.000024405111212
  unit: 1/s
  sensitivity: 0.05811580722808154
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.05811580722808154
metrics:
  stable: true
  bandwidth_hz: 96.97095861432348
  bandwidth_above_range: false
  peak_db: 1.3825178203397481
  peak_hz: 44.07600618919967
  gain_margin_db: 8.22945720423492
  gain_margin_hz: 130.5815782447148
  phase_margin_deg: 49.809416553466605
  phase_margin_hz: 50.65968137304743
  simultaneous_gain_margin_db: 5.595081604822578
  simultaneous_phase_margin_deg: 25.1423398670467
  disk_margin_db: 3.9162548556677845
  disk_margin_deg: 25.000008962684284
  sensitivity_peak_db: 7.81860880393144
  complementary_peak_db: 7.296012708259067
  min_damping: 0.046112947883841
  min_decay_rate_per_s: 10.000024405111212
  simultaneous_gain_margin_hz: 130.58157824471482
  simultaneous_phase_margin_hz: 206.27181135905192
  disk_margin_alpha: 0.44338948940245565
  disk_margin_hz: 205.0876416547366
  sensitivity_peak_hz: 96.63005263758808
  complementary_peak_hz: 207.5817543411802
  cross_error_pct:
    '20': 10.313151171634981
  overshoot_pct: 18.36105663267047
  settling_time_s: 0.03578084089310553
  settling_time_0p1_pct_s: 0.3368353034266849
  peak_time_s: 0.00864886918406814
  poles:
  - re: -10.000024405111212
    im: -0.0020613193512764244
    freq_hz: 1.5915533489257225
    damping: 0.9999999787549171
  - re: -10.000024405111212
    im: 0.0020613193512764244
    freq_hz: 1.5915533489257225
    damping: 0.9999999787549171
  - re: -182.8318065257641
    im: -324.78658219807636
    freq_hz: 59.31886288724675
    damping: 0.49054523884429435
  - re: -182.8318065257641
    im: 324.78658219807636
    freq_hz: 59.31886288724675
    damping: 0.49054523884429435
  - re: -209.09477363839915
    im: -529.9715539691341
    freq_hz: 90.67509423830437
    damping: 0.3670077994269583
  - re: -209.09477363839915
    im: 529.9715539691341
    freq_hz: 90.67509423830437
    damping: 0.3670077994269583
  - re: -1197.9844845802843
    im: -109.32075282801999
    freq_hz: 191.4573670979934
    damping: 0.9958621877985024
  - re: -1197.9844845802843
    im: 109.32075282801999
    freq_hz: 191.4573670979934
    damping: 0.9958621877985024
  - re: -60.591592519340715
    im: -1312.5844239629607
    freq_hz: 209.12676161053375
    damping: 0.046112947883841
  - re: -60.591592519340715
    im: 1312.5844239629607
    freq_hz: 209.12676161053375
    damping: 0.046112947883841
  loop_at_a_time:
    gain_margin_db: 8.22945720423492
    gain_margin_hz: 130.5815782447148
    phase_margin_deg: 49.809416553466605
    phase_margin_hz: 50.65968137304743
    gain_crossings:
    - freq_hz: 50.65968137304743
      phase_margin_deg: 49.809416553466605
    - freq_hz: 208.61723661195072
      phase_margin_deg: -51.44917701314603
    - freq_hz: 223.68148177946136
      phase_margin_deg: -176.11560998028557
    phase_crossings:
    - freq_hz: 130.5815782447148
      gain_margin_db: 8.22945720423492
  simultaneous:
    gain_margin_db: 5.595081604822578
    gain_margin_hz: 130.58157824471482
    phase_margin_deg: 25.1423398670467
    phase_margin_hz: 206.27181135905192
    gain_crossings:
    - freq_hz: -42.96480457235872
      phase_margin_deg: -51.91293044784118
    - freq_hz: 64.1596116579828
      phase_margin_deg: 36.8204243445696
    - freq_hz: 206.27181135905192
      phase_margin_deg: -25.1423398670467
    - freq_hz: 236.8695687011719
      phase_margin_deg: 147.9358630823945
    phase_crossings:
    - freq_hz: -130.5815782447148
      gain_margin_db: 17.169679890708007
    - freq_hz: 130.58157824471482
      gain_margin_db: 5.595081604822578
  freq_range_hz:
  - 0.00154785321441133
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
  convex_solves: 161
  clarabel_iterations: 0
  outer_iterations: 21
  evaluations: 1349
  grid_refinements: 0
  grid_points: 385

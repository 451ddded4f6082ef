generated_by: dtg-synth 0.1.0 from specs/gvk6.yaml; regenerate with `dtg-synth specs/gvk6.yaml`
name: gvk6
gyro: GVK-6
controller:
  structure: pi_double_lag
  params:
    K: 4.260653905173479
    T1: 0.10478806239654115
    T2: 0.0008492722371028033
  num:
  - 0.4464656672653852
  - 4.260653905173479
  den:
  - 7.557978711272995e-8
  - 0.00017798718434635727
  - 0.10478806239654115
  - 0.0
  implied_amplifier_gain_a_per_v: 29.878358381300693
loop:
  K: 4.260653905173479
  T1: 0.10478806239654115
  T2: 0.0008492722371028033
requirements:
  bandwidth_hz: 52.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 6.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
  disk_margin_deg: 30.0
  sensitivity_peak_db: 6.0
  min_decay_rate_per_s: 10.0
status: met
objective:
  name: min_cross_error
  value: 5.872274249229101
  unit: '%'
implied_amplifier_gain_a_per_v: 29.878358381300693
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.004999999999992
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.02622950053898
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 17.133973104645833
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 185.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 61.49117494259531
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 327.8 Hz
- requirement: cross_error_pct
  kind: max
  limit: 6.0
  value: 5.872274249229101
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.34548418756722427
  unit: dB
  met: true
  note: max |main| (loop outputs), at 5.174 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 30.0
  value: 30.537644567750423
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.5460, at 326.3 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 6.0
  value: 5.93983979708465
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 324.8 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.004999999999992
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.02622950053898
  unit: Hz
  sensitivity: 0.03348505356396255
  sensitivity_unit: '% per Hz'
  relaxed_limit: 46.8
  objective_change: -0.17412227853260528
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.004999999999992
  unit: 1/s
  sensitivity: 0.043639057047377326
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.043639057047377326
metrics:
  stable: true
  bandwidth_hz: 52.02622950053898
  bandwidth_above_range: false
  peak_db: 0.34548418756722427
  peak_hz: 5.17409824355828
  gain_margin_db: 17.133973104645833
  gain_margin_hz: 185.87652893965728
  phase_margin_deg: 61.49117494259531
  phase_margin_hz: 327.75244476701016
  simultaneous_gain_margin_db: 13.70085070194584
  simultaneous_phase_margin_deg: 30.54780211812431
  disk_margin_db: 4.865584251778964
  disk_margin_deg: 30.537644567750423
  sensitivity_peak_db: 5.93983979708465
  complementary_peak_db: 5.830763050441763
  min_damping: 0.014282042613728441
  min_decay_rate_per_s: 10.004999999999992
  simultaneous_gain_margin_hz: 185.87652893965728
  simultaneous_phase_margin_hz: 326.4365040279569
  disk_margin_alpha: 0.5459685035941425
  disk_margin_hz: 326.300627934306
  sensitivity_peak_hz: 324.7645122900828
  complementary_peak_hz: 327.62456972346
  cross_error_pct:
    '20': 5.872274249229101
  overshoot_pct: 4.635681492588417
  settling_time_s: 0.09309770497148907
  peak_time_s: 0.016206376615427356
  poles:
  - re: -10.004999999999992
    im: -0.002416489327436944
    freq_hz: 1.5923452520798216
    damping: 0.9999999708320731
  - re: -10.004999999999992
    im: 0.002416489327436944
    freq_hz: 1.5923452520798216
    damping: 0.9999999708320731
  - re: -291.1119804132833
    im: -153.04725632222045
    freq_hz: 52.34471499127579
    damping: 0.8851306322666408
  - re: -291.1119804132833
    im: 153.04725632222045
    freq_hz: 52.34471499127579
    damping: 0.8851306322666408
  - re: -476.7630579959262
    im: -302.09761225968
    freq_hz: 89.82967527925337
    damping: 0.8447007865471415
  - re: -476.7630579959262
    im: 302.09761225968
    freq_hz: 89.82967527925337
    damping: 0.8447007865471415
  - re: -1547.658627055661
    im: -103.42535296276016
    freq_hz: 246.8669159940892
    damping: 0.9977745285262212
  - re: -1547.658627055661
    im: 103.42535296276016
    freq_hz: 246.8669159940892
    damping: 0.9977745285262212
  - re: -29.41880591412312
    im: -2059.6357384307
    freq_hz: 327.834645766504
    damping: 0.014282042613728441
  - re: -29.41880591412312
    im: 2059.6357384307
    freq_hz: 327.834645766504
    damping: 0.014282042613728441
  loop_at_a_time:
    gain_margin_db: 17.133973104645833
    gain_margin_hz: 185.87652893965728
    phase_margin_deg: 61.49117494259531
    phase_margin_hz: 327.75244476701016
    gain_crossings:
    - freq_hz: 33.07706640934697
      phase_margin_deg: 67.77237071056818
    - freq_hz: 327.75244476701016
      phase_margin_deg: -61.49117494259531
    - freq_hz: 334.9654799319502
      phase_margin_deg: -178.51214734684208
    phase_crossings:
    - freq_hz: 185.87652893965728
      gain_margin_db: 17.133973104645833
  simultaneous:
    gain_margin_db: 13.70085070194584
    gain_margin_hz: 185.87652893965728
    phase_margin_deg: 30.54780211812431
    phase_margin_hz: 326.4365040279569
    gain_crossings:
    - freq_hz: -30.334590758820188
      phase_margin_deg: -68.74427237399465
    - freq_hz: 36.700789947386816
      phase_margin_deg: 65.4690469343641
    - freq_hz: 326.4365040279569
      phase_margin_deg: -30.54780211812431
    - freq_hz: 342.6943547139355
      phase_margin_deg: 147.08993557036598
    phase_crossings:
    - freq_hz: -185.87652893965722
      gain_margin_db: 24.562006558611333
    - freq_hz: 185.87652893965728
      gain_margin_db: 13.70085070194584
  freq_range_hz:
  - 0.0015188270443403937
  - 335063.0380882007
catalog_metrics:
  loop:
    K: 4.278
    T1: 0.05
    T2: 0.0008
  met: false
  metrics:
    stable: true
    bandwidth_hz: 52.977582905050525
    bandwidth_above_range: false
    peak_db: 0.686685549577011
    peak_hz: 8.488951180615892
    gain_margin_db: 16.998781199711182
    gain_margin_hz: 195.7346994397237
    phase_margin_deg: 55.773945173184075
    phase_margin_hz: 326.7475282154163
    simultaneous_gain_margin_db: 13.45035036010038
    simultaneous_phase_margin_deg: 27.69957674635623
    disk_margin_db: 4.370997351900079
    disk_margin_deg: 27.687788322059276
    sensitivity_peak_db: 6.718037600938651
    complementary_peak_db: 6.6041030699909244
    min_damping: 0.014607049452167993
    min_decay_rate_per_s: 22.22845749655119
    simultaneous_gain_margin_hz: 195.7346994397237
    simultaneous_phase_margin_hz: 325.53452105750637
    disk_margin_alpha: 0.49287205704895987
    disk_margin_hz: 325.38102433716483
    sensitivity_peak_hz: 324.0114990000877
    complementary_peak_hz: 326.5991274597268
    cross_error_pct:
      '20': 6.393657152969541
    overshoot_pct: 8.489683019777326
    settling_time_s: 0.08236780470006902
    peak_time_s: 0.016214929332957508
    poles:
    - re: -22.22845749655119
      im: -0.02929847751384883
      freq_hz: 3.5377719609420035
      damping: 0.9999991313578664
    - re: -22.22845749655119
      im: 0.02929847751384883
      freq_hz: 3.5377719609420035
      damping: 0.9999991313578664
    - re: -285.5157453069328
      im: -124.71090314270668
      freq_hz: 49.5869312997674
      damping: 0.9163955301339272
    - re: -285.5157453069328
      im: 124.71090314270668
      freq_hz: 49.5869312997674
      damping: 0.9163955301339272
    - re: -534.348475862747
      im: -286.8298167328665
      freq_hz: 96.52188172508761
      damping: 0.8810872700285549
    - re: -534.348475862747
      im: 286.8298167328665
      freq_hz: 96.52188172508761
      damping: 0.8810872700285549
    - re: -1627.9125877775575
      im: -110.10829800093025
      freq_hz: 259.6823101686102
      damping: 0.9977203880314044
    - re: -1627.9125877775575
      im: 110.10829800093025
      freq_hz: 259.6823101686102
      damping: 0.9977203880314044
    - re: -29.994733556209226
      im: -2053.2232438280075
      freq_hz: 326.81549602657844
      damping: 0.014607049452167993
    - re: -29.994733556209226
      im: 2053.2232438280075
      freq_hz: 326.81549602657844
      damping: 0.014607049452167993
    loop_at_a_time:
      gain_margin_db: 16.998781199711182
      gain_margin_hz: 195.7346994397237
      phase_margin_deg: 55.773945173184075
      phase_margin_hz: 326.7475282154163
      gain_crossings:
      - freq_hz: 33.425160799240466
        phase_margin_deg: 65.93092046037911
      - freq_hz: 326.7475282154163
        phase_margin_deg: -55.773945173184075
      - freq_hz: 334.94530669545225
        phase_margin_deg: -178.4865445718238
      phase_crossings:
      - freq_hz: 195.7346994397237
        gain_margin_db: 16.998781199711182
    simultaneous:
      gain_margin_db: 13.45035036010038
      gain_margin_hz: 195.7346994397237
      phase_margin_deg: 27.69957674635623
      phase_margin_hz: 325.53452105750637
      gain_crossings:
      - freq_hz: -30.63318989529064
        phase_margin_deg: -66.56045934314761
      - freq_hz: 37.13302914707973
        phase_margin_deg: 63.955189497591576
      - freq_hz: 325.53452105750637
        phase_margin_deg: -27.69957674635623
      - freq_hz: 343.4098115032247
        phase_margin_deg: 149.6379533714257
      phase_crossings:
      - freq_hz: -195.7346994397237
        gain_margin_db: 25.068142449031853
      - freq_hz: 195.7346994397237
        gain_margin_db: 13.45035036010038
    freq_range_hz:
    - 0.003183098861837907
    - 335063.0380882007
search_record:
  convex_solves: 57
  clarabel_iterations: 0
  outer_iterations: 14
  evaluations: 550
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/gvk6.yaml; regenerate with `dtg-synth specs/gvk6.yaml`
name: gvk6
gyro: GVK-6
controller:
  structure: pi_double_lag
  params:
    K: 4.260653905173481
    T1: 0.10478806239654105
    T2: 0.0008492722371028018
  num:
  - 0.446465667265385
  - 4.260653905173481
  den:
  - 7.557978711272962e-8
  - 0.0001779871843463568
  - 0.10478806239654105
  - 0.0
  implied_amplifier_gain_a_per_v: 29.878358381300703
loop:
  K: 4.260653905173481
  T1: 0.10478806239654105
  T2: 0.0008492722371028018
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
implied_amplifier_gain_a_per_v: 29.878358381300703
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.005000000000003
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.02622950053896
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 17.133973104645825
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 185.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 61.491174942595194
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
  value: 0.3454841875672261
  unit: dB
  met: true
  note: max |main| (loop outputs), at 5.174 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 30.0
  value: 30.537644567750327
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.5460, at 326.3 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 6.0
  value: 5.939839797084673
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 324.8 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.005000000000003
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.02622950053896
  unit: Hz
  sensitivity: 0.033485053563694585
  sensitivity_unit: '% per Hz'
  relaxed_limit: 46.8
  objective_change: -0.17412227853121184
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.005000000000003
  unit: 1/s
  sensitivity: 0.0436390570490333
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.0436390570490333
metrics:
  stable: true
  bandwidth_hz: 52.02622950053896
  bandwidth_above_range: false
  peak_db: 0.3454841875672261
  peak_hz: 5.174097346208966
  gain_margin_db: 17.133973104645825
  gain_margin_hz: 185.8765289396576
  phase_margin_deg: 61.491174942595194
  phase_margin_hz: 327.75244476701016
  simultaneous_gain_margin_db: 13.700850701945832
  simultaneous_phase_margin_deg: 30.54780211812431
  disk_margin_db: 4.865584251778948
  disk_margin_deg: 30.537644567750327
  sensitivity_peak_db: 5.939839797084673
  complementary_peak_db: 5.830763050441786
  min_damping: 0.0142820426137284
  min_decay_rate_per_s: 10.005000000000003
  simultaneous_gain_margin_hz: 185.8765289396576
  simultaneous_phase_margin_hz: 326.43650402795697
  disk_margin_alpha: 0.5459685035941407
  disk_margin_hz: 326.3006278685263
  sensitivity_peak_hz: 324.7645122333104
  complementary_peak_hz: 327.6245698306497
  cross_error_pct:
    '20': 5.872274249229101
  overshoot_pct: 4.635681492588484
  settling_time_s: 0.09309770497148986
  settling_time_0p1_pct_s: 0.3926345857531589
  peak_time_s: 0.016206376671525517
  poles:
  - re: -10.005000000000003
    im: -0.002416489331981856
    freq_hz: 1.5923452520798231
    damping: 0.9999999708320731
  - re: -10.005000000000003
    im: 0.002416489331981856
    freq_hz: 1.5923452520798231
    damping: 0.9999999708320731
  - re: -291.11198041328356
    im: -153.0472563222204
    freq_hz: 52.34471499127583
    damping: 0.885130632266641
  - re: -291.11198041328356
    im: 153.0472563222204
    freq_hz: 52.34471499127583
    damping: 0.885130632266641
  - re: -476.76305799592814
    im: -302.097612259679
    freq_hz: 89.82967527925354
    damping: 0.8447007865471433
  - re: -476.76305799592814
    im: 302.097612259679
    freq_hz: 89.82967527925354
    damping: 0.8447007865471433
  - re: -1547.6586270556647
    im: -103.42535296275642
    freq_hz: 246.86691599408977
    damping: 0.9977745285262214
  - re: -1547.6586270556647
    im: 103.42535296275642
    freq_hz: 246.86691599408977
    damping: 0.9977745285262214
  - re: -29.418805914123027
    im: -2059.6357384306993
    freq_hz: 327.83464576650397
    damping: 0.0142820426137284
  - re: -29.418805914123027
    im: 2059.6357384306993
    freq_hz: 327.83464576650397
    damping: 0.0142820426137284
  loop_at_a_time:
    gain_margin_db: 17.133973104645825
    gain_margin_hz: 185.8765289396576
    phase_margin_deg: 61.491174942595194
    phase_margin_hz: 327.75244476701016
    gain_crossings:
    - freq_hz: 33.07706640934698
      phase_margin_deg: 67.77237071056821
    - freq_hz: 327.75244476701016
      phase_margin_deg: -61.491174942595194
    - freq_hz: 334.9654799319502
      phase_margin_deg: -178.51214734684197
    phase_crossings:
    - freq_hz: 185.8765289396576
      gain_margin_db: 17.133973104645825
  simultaneous:
    gain_margin_db: 13.700850701945832
    gain_margin_hz: 185.8765289396576
    phase_margin_deg: 30.54780211812431
    phase_margin_hz: 326.43650402795697
    gain_crossings:
    - freq_hz: -30.334590758820198
      phase_margin_deg: -68.7442723739947
    - freq_hz: 36.70078994738684
      phase_margin_deg: 65.46904693436413
    - freq_hz: 326.43650402795697
      phase_margin_deg: -30.54780211812431
    - freq_hz: 342.6943547139355
      phase_margin_deg: 147.0899355703661
    phase_crossings:
    - freq_hz: -185.87652893965756
      gain_margin_db: 24.562006558611348
    - freq_hz: 185.8765289396576
      gain_margin_db: 13.700850701945832
  freq_range_hz:
  - 0.001518827044340395
  - 335063.0380882007
catalog_metrics:
  loop:
    K: 4.278
    T1: 0.05
    T2: 0.0008
  met: false
  metrics:
    stable: true
    bandwidth_hz: 52.97758290505053
    bandwidth_above_range: false
    peak_db: 0.6866855495770129
    peak_hz: 8.48895170102076
    gain_margin_db: 16.998781199711182
    gain_margin_hz: 195.7346994397237
    phase_margin_deg: 55.773945173184075
    phase_margin_hz: 326.7475282154163
    simultaneous_gain_margin_db: 13.45035036010038
    simultaneous_phase_margin_deg: 27.69957674635623
    disk_margin_db: 4.370997351900075
    disk_margin_deg: 27.687788322059266
    sensitivity_peak_db: 6.71803760093865
    complementary_peak_db: 6.6041030699909244
    min_damping: 0.014607049452167998
    min_decay_rate_per_s: 22.228457496551194
    simultaneous_gain_margin_hz: 195.7346994397237
    simultaneous_phase_margin_hz: 325.53452105750637
    disk_margin_alpha: 0.49287205704895964
    disk_margin_hz: 325.3810244394576
    sensitivity_peak_hz: 324.01149893126683
    complementary_peak_hz: 326.5991274597268
    cross_error_pct:
      '20': 6.393657152969541
    overshoot_pct: 8.48968301977737
    settling_time_s: 0.08236780470006935
    settling_time_0p1_pct_s: 0.21716363454270954
    peak_time_s: 0.01621492947122943
    poles:
    - re: -22.228457496551194
      im: -0.029298477514763503
      freq_hz: 3.5377719609420044
      damping: 0.9999991313578662
    - re: -22.228457496551194
      im: 0.029298477514763503
      freq_hz: 3.5377719609420044
      damping: 0.9999991313578662
    - re: -285.515745306932
      im: -124.71090314270677
      freq_hz: 49.58693129976729
      damping: 0.9163955301339266
    - re: -285.515745306932
      im: 124.71090314270677
      freq_hz: 49.58693129976729
      damping: 0.9163955301339266
    - re: -534.3484758627476
      im: -286.82981673286565
      freq_hz: 96.52188172508764
      damping: 0.8810872700285557
    - re: -534.3484758627476
      im: 286.82981673286565
      freq_hz: 96.52188172508764
      damping: 0.8810872700285557
    - re: -1627.91258777756
      im: -110.10829800094426
      freq_hz: 259.6823101686107
      damping: 0.9977203880314038
    - re: -1627.91258777756
      im: 110.10829800094426
      freq_hz: 259.6823101686107
      damping: 0.9977203880314038
    - re: -29.994733556209237
      im: -2053.2232438280075
      freq_hz: 326.81549602657844
      damping: 0.014607049452167998
    - re: -29.994733556209237
      im: 2053.2232438280075
      freq_hz: 326.81549602657844
      damping: 0.014607049452167998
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

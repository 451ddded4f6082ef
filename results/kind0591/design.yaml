generated_by: dtg-synth 0.1.0 from specs/kind0591.yaml; regenerate with `dtg-synth specs/kind0591.yaml`
name: kind0591
gyro: KIND 05-91
controller:
  structure: pi_double_lag
  params:
    K: 2.909367929336713
    T1: 0.004156884980713562
    T2: 0.00034608082975208894
  num:
  - 0.012093907848829497
  - 2.909367929336713
  den:
  - 4.978781814977577e-10
  - 2.8772364066186914e-6
  - 0.004156884980713562
  - 0.0
  implied_amplifier_gain_a_per_v: 29.210521378882657
loop:
  K: 2.909367929336713
  T1: 0.004156884980713562
  T2: 0.00034608082975208894
requirements:
  bandwidth_hz: 198.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 3.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
  disk_margin_deg: 30.0
  sensitivity_peak_db: 6.0
  min_decay_rate_per_s: 10.0
status: met
objective:
  name: min_gain
  value: 2.909367929336713
  unit: N·m/rad
implied_amplifier_gain_a_per_v: 29.210521378882657
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -103.73743213704998
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.01020849182422
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 13.750386574083482
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 419.8 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.38076988883279
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 107.8 Hz
- requirement: cross_error_pct
  kind: max
  limit: 3.0
  value: 2.9798347042908766
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 2.999996669490954
  unit: dB
  met: true
  note: max |main| (loop outputs), at 74.19 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 30.0
  value: 30.735118192142135
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.5497, at 762.9 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 6.0
  value: 5.918078718811928
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 757.3 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 103.73743213704998
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.01020849182422
  unit: Hz
  sensitivity: 0.015090714653643467
  sensitivity_unit: N·m/rad per Hz
  relaxed_limit: 178.2
  objective_change: -0.29879615014214067
- constraint: peak_db
  kind: max
  limit: 3.0
  value: 2.999996669490954
  unit: dB
  sensitivity: -0.12415071317887051
  sensitivity_unit: N·m/rad per dB
  relaxed_limit: 3.3
  objective_change: -0.037245213953661156
metrics:
  stable: true
  bandwidth_hz: 198.01020849182422
  bandwidth_above_range: false
  peak_db: 2.999996669490954
  peak_hz: 74.19450409419206
  gain_margin_db: 13.750386574083482
  gain_margin_hz: 419.84874950139596
  phase_margin_deg: 45.38076988883279
  phase_margin_hz: 107.82680095417923
  simultaneous_gain_margin_db: 10.621622297138696
  simultaneous_phase_margin_deg: 30.757133757877114
  disk_margin_db: 4.9003772083321
  disk_margin_deg: 30.735118192142135
  sensitivity_peak_db: 5.918078718811928
  complementary_peak_db: 5.756391869273393
  min_damping: 0.021473559770657978
  min_decay_rate_per_s: 103.73743213704998
  simultaneous_gain_margin_hz: 419.84874950139607
  simultaneous_phase_margin_hz: 763.6576186109883
  disk_margin_alpha: 0.5496736546070287
  disk_margin_hz: 762.9445535217335
  sensitivity_peak_hz: 757.3496360344461
  complementary_peak_hz: 767.7422907361059
  cross_error_pct:
    '20': 2.9798347042908766
  overshoot_pct: 32.21564143056702
  settling_time_s: 0.010080950672232162
  settling_time_0p1_pct_s: 0.01743590239649656
  peak_time_s: 0.004199779153502363
  poles:
  - re: -434.9074638086985
    im: -75.65584203505112
    freq_hz: 70.25718410360051
    damping: 0.9852041970632681
  - re: -434.9074638086985
    im: 75.65584203505112
    freq_hz: 70.25718410360051
    damping: 0.9852041970632681
  - re: -449.13765382205276
    im: -469.39687260689624
    freq_hz: 103.39659304012324
    damping: 0.6913426799927276
  - re: -449.13765382205276
    im: 469.39687260689624
    freq_hz: 103.39659304012324
    damping: 0.6913426799927276
  - re: -927.3957345671762
    im: -829.4955439013036
    freq_hz: 198.02646852340024
    damping: 0.7453529644763824
  - re: -927.3957345671762
    im: 829.4955439013036
    freq_hz: 198.02646852340024
    damping: 0.7453529644763824
  - re: -3863.818493477528
    im: -282.72126123690674
    freq_hz: 616.5898442401638
    damping: 0.9973336703341896
  - re: -3863.818493477528
    im: 282.72126123690674
    freq_hz: 616.5898442401638
    damping: 0.9973336703341896
  - re: -103.73743213704998
    im: -4829.823890764564
    freq_hz: 768.8676346448935
    damping: 0.021473559770657978
  - re: -103.73743213704998
    im: 4829.823890764564
    freq_hz: 768.8676346448935
    damping: 0.021473559770657978
  loop_at_a_time:
    gain_margin_db: 13.750386574083482
    gain_margin_hz: 419.84874950139596
    phase_margin_deg: 45.38076988883279
    phase_margin_hz: 107.82680095417923
    gain_crossings:
    - freq_hz: 107.82680095417923
      phase_margin_deg: 45.38076988883279
    - freq_hz: 768.396336930735
      phase_margin_deg: -62.10457297703272
    - freq_hz: 792.5935534134967
      phase_margin_deg: -177.85782993243967
    phase_crossings:
    - freq_hz: 419.84874950139596
      gain_margin_db: 13.750386574083482
  simultaneous:
    gain_margin_db: 10.621622297138696
    gain_margin_hz: 419.84874950139607
    phase_margin_deg: 30.757133757877114
    phase_margin_hz: 763.6576186109883
    gain_crossings:
    - freq_hz: -97.30015857650274
      phase_margin_deg: -44.62792402483399
    - freq_hz: 122.86269371525461
      phase_margin_deg: 42.77566578262184
    - freq_hz: 763.6576186109883
      phase_margin_deg: -30.757133757877114
    - freq_hz: 817.814934284138
      phase_margin_deg: 146.01987111492105
    phase_crossings:
    - freq_hz: -419.84874950139607
      gain_margin_db: 20.85931034975784
    - freq_hz: 419.84874950139607
      gain_margin_db: 10.621622297138696
  freq_range_hz:
  - 0.03828706924303091
  - 793046.3450064728
catalog_metrics:
  loop:
    K: 3.486
    T1: 0.1
    T2: 0.0006
  met: false
  metrics:
    stable: true
    bandwidth_hz: 198.75342443098165
    bandwidth_above_range: false
    peak_db: 2.140271488859329
    peak_hz: 113.10966111570055
    gain_margin_db: 10.925326268445318
    gain_margin_hz: 263.66188554271037
    phase_margin_deg: 45.58650419317743
    phase_margin_hz: 109.72518013194377
    simultaneous_gain_margin_db: 8.785348330774706
    simultaneous_phase_margin_deg: 39.2162467404481
    disk_margin_db: 5.131443971107598
    disk_margin_deg: 32.036261373302764
    sensitivity_peak_db: 6.523304328748183
    complementary_peak_db: 3.847690863860888
    min_damping: 0.01383149181241669
    min_decay_rate_per_s: 10.126707374599524
    simultaneous_gain_margin_hz: 263.66188554271037
    simultaneous_phase_margin_hz: 123.82544561963297
    disk_margin_alpha: 0.5741757513179037
    disk_margin_hz: 164.1070212862261
    sensitivity_peak_hz: 174.22593203114127
    complementary_peak_hz: 144.48138967561562
    cross_error_pct:
      '20': 2.6462306331988135
    overshoot_pct: 24.08272034575493
    settling_time_s: 0.008741915365885403
    settling_time_0p1_pct_s: 0.251995605789973
    peak_time_s: 0.004089369320175657
    poles:
    - re: -10.126707374599524
      im: -0.0002640766247874646
      freq_hz: 1.611715536460666
      damping: 0.9999999996599886
    - re: -10.126707374599524
      im: 0.0002640766247874646
      freq_hz: 1.611715536460666
      damping: 0.9999999996599886
    - re: -361.3090048857773
      im: -758.2355759591504
      freq_hz: 133.67739888808543
      damping: 0.43017080366238725
    - re: -361.3090048857773
      im: 758.2355759591504
      freq_hz: 133.67739888808543
      damping: 0.43017080366238725
    - re: -371.4535446734075
      im: -974.479274233566
      freq_hz: 165.9786598571983
      damping: 0.3561823418422731
    - re: -371.4535446734075
      im: 974.479274233566
      freq_hz: 165.9786598571983
      damping: 0.3561823418422731
    - re: -2522.1779604768058
      im: -168.47166320870363
      freq_hz: 402.31159836629547
      damping: 0.9977765776512306
    - re: -2522.1779604768058
      im: 168.47166320870363
      freq_hz: 402.31159836629547
      damping: 0.9977765776512306
    - re: -68.26611592274375
      im: -4935.084843714846
      freq_hz: 785.5182898662799
      damping: 0.01383149181241669
    - re: -68.26611592274375
      im: 4935.084843714846
      freq_hz: 785.5182898662799
      damping: 0.01383149181241669
    loop_at_a_time:
      gain_margin_db: 10.925326268445318
      gain_margin_hz: 263.66188554271037
      phase_margin_deg: 45.58650419317743
      phase_margin_hz: 109.72518013194377
      gain_crossings:
      - freq_hz: 109.72518013194377
        phase_margin_deg: 45.58650419317743
      - freq_hz: 785.1520687082162
        phase_margin_deg: -105.5635362033664
      - freq_hz: 792.9429002520737
        phase_margin_deg: -178.50510820534532
      phase_crossings:
      - freq_hz: 263.66188554271037
        gain_margin_db: 10.925326268445318
    simultaneous:
      gain_margin_db: 8.785348330774706
      gain_margin_hz: 263.66188554271037
      phase_margin_deg: 39.2162467404481
      phase_margin_hz: 123.82544561963297
      gain_crossings:
      - freq_hz: -99.2283672802538
        phase_margin_deg: -48.06124692779758
      - freq_hz: 123.82544561963297
        phase_margin_deg: 39.2162467404481
      - freq_hz: 779.6161224618653
        phase_margin_deg: -52.536032409819256
      - freq_hz: 805.3114918334543
        phase_margin_deg: 126.34907247414102
      phase_crossings:
      - freq_hz: -263.66188554271037
        gain_margin_db: 14.789026371370984
      - freq_hz: 263.66188554271037
        gain_margin_db: 8.785348330774706
    freq_range_hz:
    - 0.0015915494309189536
    - 793046.3450064728
search_record:
  convex_solves: 407
  clarabel_iterations: 164
  outer_iterations: 53
  evaluations: 2474
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/kind0591_classic.yaml; regenerate with `dtg-synth specs/kind0591_classic.yaml`
name: kind0591_classic
gyro: KIND 05-91
controller:
  structure: pi_double_lag
  params:
    K: 2.906092069969085
    T1: 0.003944557170818152
    T2: 0.0003235435503701267
  num:
  - 0.01146324631365432
  - 2.906092069969085
  den:
  - 4.129179368014676e-10
  - 2.5524720633688944e-6
  - 0.003944557170818152
  - 0.0
  implied_amplifier_gain_a_per_v: 29.177631224589202
loop:
  K: 2.906092069969085
  T1: 0.003944557170818152
  T2: 0.0003235435503701267
requirements:
  bandwidth_hz: 198.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 3.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
status: met
objective:
  name: min_gain
  value: 2.906092069969085
  unit: N·m/rad
implied_amplifier_gain_a_per_v: 29.177631224589202
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -104.89178759242846
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.00653114872992
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 13.78611296263066
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 449.8 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 46.03103857624561
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 108.9 Hz
- requirement: cross_error_pct
  kind: max
  limit: 3.0
  value: 2.9628155965043153
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 2.9999959883275293
  unit: dB
  met: true
  note: max |main| (loop outputs), at 73.47 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.00653114872992
  unit: Hz
  sensitivity: 0.01482093431175819
  sensitivity_unit: N·m/rad per Hz
  relaxed_limit: 178.2
  objective_change: -0.29345449937281215
- constraint: peak_db
  kind: max
  limit: 3.0
  value: 2.9999959883275293
  unit: dB
  sensitivity: -0.13616528771892106
  sensitivity_unit: N·m/rad per dB
  relaxed_limit: 3.3
  objective_change: -0.040849586315676326
metrics:
  stable: true
  bandwidth_hz: 198.00653114872992
  bandwidth_above_range: false
  peak_db: 2.9999959883275293
  peak_hz: 73.46524577159596
  gain_margin_db: 13.78611296263066
  gain_margin_hz: 449.75778400441664
  phase_margin_deg: 46.03103857624561
  phase_margin_hz: 108.87942142231184
  simultaneous_gain_margin_db: 10.516354807320049
  simultaneous_phase_margin_deg: 27.235795618723103
  disk_margin_db: 4.289386971954511
  disk_margin_deg: 27.210058853022776
  sensitivity_peak_db: 6.886284009207774
  complementary_peak_db: 6.718126495736408
  min_damping: 0.02182354718676462
  min_decay_rate_per_s: 104.89178759242846
  simultaneous_gain_margin_hz: 449.75778400441664
  simultaneous_phase_margin_hz: 760.3548420604466
  disk_margin_alpha: 0.484036761145587
  disk_margin_hz: 759.5491585407262
  sensitivity_peak_hz: 754.7761455441757
  complementary_peak_hz: 763.8148056057224
  cross_error_pct:
    '20': 2.9628155965043153
  overshoot_pct: 31.610999446414034
  settling_time_s: 0.009908227815986744
  settling_time_0p1_pct_s: 0.015448474765846668
  peak_time_s: 0.004193505188543301
  poles:
  - re: -472.6447525664197
    im: -126.23001416336409
    freq_hz: 77.86029617501778
    damping: 0.9661374589212999
  - re: -472.6447525664197
    im: 126.23001416336409
    freq_hz: 77.86029617501778
    damping: 0.9661374589212999
  - re: -431.60496485175565
    im: -444.63710897673576
    freq_hz: 98.62278532754998
    damping: 0.6965131170349509
  - re: -431.60496485175565
    im: 444.63710897673576
    freq_hz: 98.62278532754998
    damping: 0.6965131170349509
  - re: -1084.0742920851142
    im: -798.8000887118471
    freq_hz: 214.31610168564512
    damping: 0.8050528210767167
  - re: -1084.0742920851142
    im: 798.8000887118471
    freq_hz: 214.31610168564512
    damping: 0.8050528210767167
  - re: -4088.3322440012053
    im: -302.7494792652864
    freq_hz: 652.4599118646416
    damping: 0.9972693705812862
  - re: -4088.3322440012053
    im: 302.7494792652864
    freq_hz: 652.4599118646416
    damping: 0.9972693705812862
  - re: -104.89178759242846
    im: -4805.21362822392
    freq_hz: 764.955684894553
    damping: 0.02182354718676462
  - re: -104.89178759242846
    im: 4805.21362822392
    freq_hz: 764.955684894553
    damping: 0.02182354718676462
  loop_at_a_time:
    gain_margin_db: 13.78611296263066
    gain_margin_hz: 449.75778400441664
    phase_margin_deg: 46.03103857624561
    phase_margin_hz: 108.87942142231184
    gain_crossings:
    - freq_hz: 108.87942142231184
      phase_margin_deg: 46.03103857624561
    - freq_hz: 764.5816125517106
      phase_margin_deg: -55.01683591241925
    - freq_hz: 792.4951290363887
      phase_margin_deg: -177.8423121822237
    phase_crossings:
    - freq_hz: 449.75778400441664
      gain_margin_db: 13.78611296263066
  simultaneous:
    gain_margin_db: 10.516354807320049
    gain_margin_hz: 449.75778400441664
    phase_margin_deg: 27.235795618723103
    phase_margin_hz: 760.3548420604466
    gain_crossings:
    - freq_hz: -98.15490944767255
      phase_margin_deg: -45.08527580246823
    - freq_hz: 124.32261460230868
      phase_margin_deg: 43.65244049399121
    - freq_hz: 760.3548420604466
      phase_margin_deg: -27.235795618723103
    - freq_hz: 820.2122476659355
      phase_margin_deg: 149.08915321669284
    phase_crossings:
    - freq_hz: -449.7577840044167
      gain_margin_db: 21.691221912727666
    - freq_hz: 449.75778400441664
      gain_margin_db: 10.516354807320049
  freq_range_hz:
  - 0.040347987416515144
  - 793046.3450064728
catalog_metrics:
  loop:
    K: 3.486
    T1: 0.1
    T2: 0.0006
  met: true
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
  convex_solves: 264
  clarabel_iterations: 153
  outer_iterations: 41
  evaluations: 2277
  grid_refinements: 1
  grid_points: 385

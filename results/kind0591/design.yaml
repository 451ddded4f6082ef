generated_by: dtg-synth 0.1.0 from specs/kind0591.yaml; regenerate with `dtg-synth specs/kind0591.yaml`
name: kind0591
gyro: KIND 05-91
controller:
  structure: pi_double_lag
  params:
    K: 2.9090572790205944
    T1: 0.00414690995841729
    T2: 0.0003448403488419463
  num:
  - 0.012063598599976808
  - 2.9090572790205944
  den:
  - 4.931292428048284e-10
  - 2.8600437533535185e-6
  - 0.00414690995841729
  - 0.0
  implied_amplifier_gain_a_per_v: 29.20740239980516
loop:
  K: 2.9090572790205944
  T1: 0.00414690995841729
  T2: 0.0003448403488419463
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
  value: 2.9090572790205944
  unit: N·m/rad
implied_amplifier_gain_a_per_v: 29.20740239980516
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -103.84691349072841
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.00000000001992
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 13.755988900973893
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 421.4 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.425078746132925
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 107.9 Hz
- requirement: cross_error_pct
  kind: max
  limit: 3.0
  value: 2.9790715291718306
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 2.99846328781906
  unit: dB
  met: true
  note: max |main| (loop outputs), at 74.13 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 30.0
  value: 30.549269651638053
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.5462, at 762.8 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 6.0
  value: 5.96578025296864
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 757.2 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 103.84691349072841
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.00000000001992
  unit: Hz
  sensitivity: 0.015115790787465033
  sensitivity_unit: N·m/rad per Hz
  relaxed_limit: 178.2
  objective_change: -0.2992926575918077
- constraint: peak_db
  kind: max
  limit: 3.0
  value: 2.99846328781906
  unit: dB
  sensitivity: -0.12446673343214605
  sensitivity_unit: N·m/rad per dB
  relaxed_limit: 3.3
  objective_change: -0.037340020029643824
metrics:
  stable: true
  bandwidth_hz: 198.00000000001992
  bandwidth_above_range: false
  peak_db: 2.99846328781906
  peak_hz: 74.1270977922504
  gain_margin_db: 13.755988900973893
  gain_margin_hz: 421.4090354354196
  phase_margin_deg: 45.425078746132925
  phase_margin_hz: 107.87506871126543
  simultaneous_gain_margin_db: 10.619409010584839
  simultaneous_phase_margin_deg: 30.571483333971003
  disk_margin_db: 4.867630515393878
  disk_margin_deg: 30.549269651638053
  sensitivity_peak_db: 5.96578025296864
  complementary_peak_db: 5.803658326729582
  min_damping: 0.021501730723306106
  min_decay_rate_per_s: 103.84691349072841
  simultaneous_gain_margin_hz: 421.4090354354195
  simultaneous_phase_margin_hz: 763.4893831797926
  disk_margin_alpha: 0.5461865255130436
  disk_margin_hz: 762.77128671414
  sensitivity_peak_hz: 757.2191092152647
  complementary_peak_hz: 767.5434061395283
  cross_error_pct:
    '20': 2.9790715291718306
  overshoot_pct: 32.16858256910431
  settling_time_s: 0.010074931808829188
  settling_time_0p1_pct_s: 0.017409929250198346
  peak_time_s: 0.004199626490714503
  poles:
  - re: -436.9678470627768
    im: -77.69617385790626
    freq_hz: 70.63639829443261
    damping: 0.9845574592064907
  - re: -436.9678470627768
    im: 77.69617385790626
    freq_hz: 70.63639829443261
    damping: 0.9845574592064907
  - re: -448.6199240410043
    im: -467.73714330791313
    freq_hz: 103.1488418652839
    damping: 0.6922043639994284
  - re: -448.6199240410043
    im: 467.73714330791313
    freq_hz: 103.1488418652839
    damping: 0.6922043639994284
  - re: -934.8964891773801
    im: -828.0789180030604
    freq_hz: 198.76828537142768
    damping: 0.7485771548202289
  - re: -934.8964891773801
    im: 828.0789180030604
    freq_hz: 198.76828537142768
    damping: 0.7485771548202289
  - re: -3875.454166651475
    im: -283.76444713901157
    freq_hz: 618.4488983164531
    damping: 0.9973300769517355
  - re: -3875.454166651475
    im: 283.76444713901157
    freq_hz: 618.4488983164531
    damping: 0.9973300769517355
  - re: -103.84691349072841
    im: -4828.583641443069
    freq_hz: 768.6706628211625
    damping: 0.021501730723306106
  - re: -103.84691349072841
    im: 4828.583641443069
    freq_hz: 768.6706628211625
    damping: 0.021501730723306106
  loop_at_a_time:
    gain_margin_db: 13.755988900973893
    gain_margin_hz: 421.4090354354196
    phase_margin_deg: 45.425078746132925
    phase_margin_hz: 107.87506871126543
    gain_crossings:
    - freq_hz: 107.87506871126543
      phase_margin_deg: 45.425078746132925
    - freq_hz: 768.2034153196117
      phase_margin_deg: -61.73136035473965
    - freq_hz: 792.5887434398581
      phase_margin_deg: -177.85620613415705
    phase_crossings:
    - freq_hz: 421.4090354354196
      gain_margin_db: 13.755988900973893
  simultaneous:
    gain_margin_db: 10.619409010584839
    gain_margin_hz: 421.4090354354195
    phase_margin_deg: 30.571483333971003
    phase_margin_hz: 763.4893831797926
    gain_crossings:
    - freq_hz: -97.33843150445348
      phase_margin_deg: -44.662763547979466
    - freq_hz: 122.93174959801351
      phase_margin_deg: 42.832125913420555
    - freq_hz: 763.4893831797926
      phase_margin_deg: -30.571483333971003
    - freq_hz: 817.9383394963442
      phase_margin_deg: 146.18239653266158
    phase_crossings:
    - freq_hz: -421.40903543541947
      gain_margin_db: 20.904654128603998
    - freq_hz: 421.4090354354195
      gain_margin_db: 10.619409010584839
  freq_range_hz:
  - 0.038379165375618245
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
  convex_solves: 430
  clarabel_iterations: 164
  outer_iterations: 60
  evaluations: 2851
  grid_refinements: 1
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/kind0591.yaml; regenerate with `dtg-synth specs/kind0591.yaml`
name: kind0591
gyro: KIND 05-91
controller:
  structure: pi_double_lag
  params:
    K: 3.0981789961815296
    T1: 0.0049392543983504565
    T2: 0.00038729833462074144
  num:
  - 0.015302694233766623
  - 3.0981789961815296
  den:
  - 7.408881597525675e-10
  - 3.825930005498608e-6
  - 0.0049392543983504565
  - 0.0
  implied_amplifier_gain_a_per_v: 31.10621482109969
loop:
  K: 3.0981789961815296
  T1: 0.0049392543983504565
  T2: 0.00038729833462074144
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
  value: 3.0981789961815296
  unit: N·m/rad
implied_amplifier_gain_a_per_v: 31.10621482109969
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -104.08385156070057
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 198.0
  value: 206.82914355128952
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 13.005555183130708
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 377.3 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.010454343674155
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 110.9 Hz
- requirement: cross_error_pct
  kind: max
  limit: 3.0
  value: 2.998499999999992
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 2.778947759118809
  unit: dB
  met: true
  note: max |main| (loop outputs), at 79.70 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 30.0
  value: 36.0211519829506
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.6502, at 766.3 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 6.0
  value: 5.241144078460759
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 205.6 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 104.08385156070057
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.010454343674155
  unit: deg
  sensitivity: 2.0428777590952188e-10
  sensitivity_unit: N·m/rad per deg
  relaxed_limit: 40.5
  objective_change: -9.192949915928485e-10
- constraint: cross_error_pct
  kind: max
  limit: 3.0
  value: 2.998499999999992
  unit: '%'
  sensitivity: -5.78563757539307
  sensitivity_unit: N·m/rad per %
  relaxed_limit: 3.3
  objective_change: -1.7356912726179214
metrics:
  stable: true
  bandwidth_hz: 206.82914355128952
  bandwidth_above_range: false
  peak_db: 2.778947759118809
  peak_hz: 79.70260073911754
  gain_margin_db: 13.005555183130708
  gain_margin_hz: 377.3405359214833
  phase_margin_deg: 45.010454343674155
  phase_margin_hz: 110.87112583115383
  simultaneous_gain_margin_db: 10.13539590343198
  simultaneous_phase_margin_deg: 36.039758196417324
  disk_margin_db: 5.860646473142941
  disk_margin_deg: 36.0211519829506
  sensitivity_peak_db: 5.241144078460759
  complementary_peak_db: 4.543181864910553
  min_damping: 0.02142543670030527
  min_decay_rate_per_s: 104.08385156070057
  simultaneous_gain_margin_hz: 377.34053592148337
  simultaneous_phase_margin_hz: 766.9380435538183
  disk_margin_alpha: 0.6502475631947495
  disk_margin_hz: 766.299690463753
  sensitivity_peak_hz: 205.5841393611929
  complementary_peak_hz: 772.0163496777669
  cross_error_pct:
    '20': 2.998499999999992
  overshoot_pct: 32.05964235751328
  settling_time_s: 0.011209845642600604
  settling_time_0p1_pct_s: 0.022335136704949177
  peak_time_s: 0.004051115031265083
  poles:
  - re: -301.2103110504109
    im: -14.078722809045283
    freq_hz: 47.99144703312975
    damping: 0.9989094490280033
  - re: -301.2103110504109
    im: 14.078722809045283
    freq_hz: 47.99144703312975
    damping: 0.9989094490280033
  - re: -490.221034132741
    im: -586.7258009539361
    freq_hz: 121.68473502079843
    damping: 0.6411741027049208
  - re: -490.221034132741
    im: 586.7258009539361
    freq_hz: 121.68473502079843
    damping: 0.6411741027049208
  - re: -725.4101644290932
    im: -957.3718262794863
    freq_hz: 191.17024502283516
    damping: 0.6039256445175557
  - re: -725.4101644290932
    im: 957.3718262794863
    freq_hz: 191.17024502283516
    damping: 0.6039256445175557
  - re: -3543.05243377028
    im: -258.70951998022014
    freq_hz: 565.3955813630238
    damping: 0.9973447388975089
  - re: -3543.05243377028
    im: 258.70951998022014
    freq_hz: 565.3955813630238
    damping: 0.9973447388975089
  - re: -104.08385156070057
    im: -4856.841914702755
    freq_hz: 773.1678800130387
    damping: 0.02142543670030527
  - re: -104.08385156070057
    im: 4856.841914702755
    freq_hz: 773.1678800130387
    damping: 0.02142543670030527
  loop_at_a_time:
    gain_margin_db: 13.005555183130708
    gain_margin_hz: 377.3405359214833
    phase_margin_deg: 45.010454343674155
    phase_margin_hz: 110.87112583115383
    gain_crossings:
    - freq_hz: 110.87112583115383
      phase_margin_deg: 45.010454343674155
    - freq_hz: 772.5626312889102
      phase_margin_deg: -72.74026633623077
    - freq_hz: 792.6835077649573
      phase_margin_deg: -177.83735380318112
    phase_crossings:
    - freq_hz: 377.3405359214833
      gain_margin_db: 13.005555183130708
  simultaneous:
    gain_margin_db: 10.13539590343198
    gain_margin_hz: 377.34053592148337
    phase_margin_deg: 36.039758196417324
    phase_margin_hz: 766.9380435538183
    gain_crossings:
    - freq_hz: -99.70865693414764
      phase_margin_deg: -44.813826901973755
    - freq_hz: 126.82102591448216
      phase_margin_deg: 41.44204646378236
    - freq_hz: 766.9380435538183
      phase_margin_deg: -36.039758196417324
    - freq_hz: 815.3459389734602
      phase_margin_deg: 141.23327516997168
    phase_crossings:
    - freq_hz: -377.3405359214833
      gain_margin_db: 19.126262936815543
    - freq_hz: 377.34053592148337
      gain_margin_db: 10.13539590343198
  freq_range_hz:
  - 0.03222246320113572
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
    min_damping: 0.013831491812416703
    min_decay_rate_per_s: 10.126707374599524
    simultaneous_gain_margin_hz: 263.66188554271037
    simultaneous_phase_margin_hz: 123.82544561963297
    disk_margin_alpha: 0.5741757513179037
    disk_margin_hz: 164.1070212862261
    sensitivity_peak_hz: 174.22593203114127
    complementary_peak_hz: 144.48138967561562
    cross_error_pct:
      '20': 2.6462306331988135
    overshoot_pct: 24.082720345755018
    settling_time_s: 0.008741915365885396
    settling_time_0p1_pct_s: 0.2519956057899745
    peak_time_s: 0.004089369333838601
    poles:
    - re: -10.126707374599524
      im: -0.00026407662234759563
      freq_hz: 1.611715536460666
      damping: 0.9999999996599886
    - re: -10.126707374599524
      im: 0.00026407662234759563
      freq_hz: 1.611715536460666
      damping: 0.9999999996599886
    - re: -361.30900488577737
      im: -758.2355759591512
      freq_hz: 133.67739888808555
      damping: 0.43017080366238697
    - re: -361.30900488577737
      im: 758.2355759591512
      freq_hz: 133.67739888808555
      damping: 0.43017080366238697
    - re: -371.45354467340763
      im: -974.4792742335659
      freq_hz: 165.9786598571983
      damping: 0.3561823418422732
    - re: -371.45354467340763
      im: 974.4792742335659
      freq_hz: 165.9786598571983
      damping: 0.3561823418422732
    - re: -2522.177960476816
      im: -168.4716632086798
      freq_hz: 402.31159836629683
      damping: 0.9977765776512313
    - re: -2522.177960476816
      im: 168.4716632086798
      freq_hz: 402.31159836629683
      damping: 0.9977765776512313
    - re: -68.26611592274381
      im: -4935.084843714846
      freq_hz: 785.5182898662799
      damping: 0.013831491812416703
    - re: -68.26611592274381
      im: 4935.084843714846
      freq_hz: 785.5182898662799
      damping: 0.013831491812416703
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
      - freq_hz: 779.6161224618651
        phase_margin_deg: -52.536032409819256
      - freq_hz: 805.3114918334543
        phase_margin_deg: 126.34907247414102
      phase_crossings:
      - freq_hz: -263.6618855427104
        gain_margin_db: 14.789026371370987
      - freq_hz: 263.66188554271037
        gain_margin_db: 8.785348330774706
    freq_range_hz:
    - 0.0015915494309189536
    - 793046.3450064728
search_record:
  convex_solves: 99
  clarabel_iterations: 0
  outer_iterations: 13
  evaluations: 676
  grid_refinements: 0
  grid_points: 385

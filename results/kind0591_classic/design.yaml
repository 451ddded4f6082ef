generated_by: dtg-synth 0.1.0 from specs/kind0591_classic.yaml; regenerate with `dtg-synth specs/kind0591_classic.yaml`
name: kind0591_classic
gyro: KIND 05-91
controller:
  structure: pi_double_lag
  params:
    K: 2.9083992807404444
    T1: 0.003948547797648966
    T2: 0.0003230954808342688
  num:
  - 0.011483953574651519
  - 2.9083992807404444
  den:
  - 4.121916280502731e-10
  - 2.5515158985569715e-6
  - 0.003948547797648966
  - 0.0
  implied_amplifier_gain_a_per_v: 29.200795991369922
loop:
  K: 2.9083992807404444
  T1: 0.003948547797648966
  T2: 0.0003230954808342688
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
  value: 2.9083992807404444
  unit: N·m/rad
implied_amplifier_gain_a_per_v: 29.200795991369922
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -104.96768287276146
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.098771979018
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 13.779614803543348
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 450.5 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 46.079898506411325
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 109.0 Hz
- requirement: cross_error_pct
  kind: max
  limit: 3.0
  value: 2.9627109082680074
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 2.993160104502635
  unit: dB
  met: true
  note: max |main| (loop outputs), at 73.43 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.098771979018
  unit: Hz
  sensitivity: 0.014767964020746415
  sensitivity_unit: N·m/rad per Hz
  relaxed_limit: 178.2
  objective_change: -0.292405687610779
- constraint: peak_db
  kind: max
  limit: 3.0
  value: 2.993160104502635
  unit: dB
  sensitivity: -0.13595643568188764
  sensitivity_unit: N·m/rad per dB
  relaxed_limit: 3.3
  objective_change: -0.0407869307045663
metrics:
  stable: true
  bandwidth_hz: 198.098771979018
  bandwidth_above_range: false
  peak_db: 2.993160104502635
  peak_hz: 73.42922704281467
  gain_margin_db: 13.779614803543348
  gain_margin_hz: 450.48729573388664
  phase_margin_deg: 46.079898506411325
  phase_margin_hz: 108.95245108112545
  simultaneous_gain_margin_db: 10.50710098232691
  simultaneous_phase_margin_deg: 27.153789385648565
  disk_margin_db: 4.275391505317028
  disk_margin_deg: 27.127925134763355
  sensitivity_peak_db: 6.910635597519438
  complementary_peak_db: 6.742234145912532
  min_damping: 0.021842544612584027
  min_decay_rate_per_s: 104.96768287276146
  simultaneous_gain_margin_hz: 450.48729573388647
  simultaneous_phase_margin_hz: 760.2545929324322
  disk_margin_alpha: 0.48251955579013167
  disk_margin_hz: 759.4455899709376
  sensitivity_peak_hz: 754.6883538022004
  complementary_peak_hz: 763.7009569009107
  cross_error_pct:
    '20': 2.9627109082680074
  overshoot_pct: 31.549737295251745
  settling_time_s: 0.009915833288737751
  settling_time_0p1_pct_s: 0.015435316531636913
  peak_time_s: 0.0041919773542344226
  poles:
  - re: -471.8477087146899
    im: -125.30644169508606
    freq_hz: 77.6998873226407
    damping: 0.9664994096670388
  - re: -471.8477087146899
    im: 125.30644169508606
    freq_hz: 77.6998873226407
    damping: 0.9664994096670388
  - re: -432.7385545232428
    im: -444.3092454146082
    freq_hz: 98.71114471890697
    damping: 0.6977173673240165
  - re: -432.7385545232428
    im: 444.3092454146082
    freq_hz: 98.71114471890697
    damping: 0.6977173673240165
  - re: -1087.0713785620865
    im: -800.6486008481157
    freq_hz: 214.87463800565672
    damping: 0.8051801040722284
  - re: -1087.0713785620865
    im: 800.6486008481157
    freq_hz: 214.87463800565672
    damping: 0.8051801040722284
  - re: -4093.495301080867
    im: -303.29480849171335
    freq_hz: 653.2858041690159
    damping: 0.9972664453028777
  - re: -4093.495301080867
    im: 303.29480849171335
    freq_hz: 653.2858041690159
    damping: 0.9972664453028777
  - re: -104.96768287276146
    im: -4804.506154220295
    freq_hz: 764.8433774734128
    damping: 0.021842544612584027
  - re: -104.96768287276146
    im: 4804.506154220295
    freq_hz: 764.8433774734128
    damping: 0.021842544612584027
  loop_at_a_time:
    gain_margin_db: 13.779614803543348
    gain_margin_hz: 450.48729573388664
    phase_margin_deg: 46.079898506411325
    phase_margin_hz: 108.95245108112545
    gain_crossings:
    - freq_hz: 108.95245108112545
      phase_margin_deg: 46.079898506411325
    - freq_hz: 764.4714840353023
      phase_margin_deg: -54.852015391306054
    - freq_hz: 792.4920318370032
      phase_margin_deg: -177.84101599022188
    phase_crossings:
    - freq_hz: 450.48729573388664
      gain_margin_db: 13.779614803543348
  simultaneous:
    gain_margin_db: 10.50710098232691
    gain_margin_hz: 450.48729573388647
    phase_margin_deg: 27.153789385648565
    phase_margin_hz: 760.2545929324322
    gain_crossings:
    - freq_hz: -98.21050431830902
      phase_margin_deg: -45.13505533274815
    - freq_hz: 124.42699938224791
      phase_margin_deg: 43.6984223923109
    - freq_hz: 760.2545929324322
      phase_margin_deg: -27.153789385648565
    - freq_hz: 820.2833668420664
      phase_margin_deg: 149.15792296033476
    phase_crossings:
    - freq_hz: -450.4872957338865
      gain_margin_db: 21.705542860478126
    - freq_hz: 450.48729573388647
      gain_margin_db: 10.50710098232691
  freq_range_hz:
  - 0.04030720944714382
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
  convex_solves: 72
  clarabel_iterations: 0
  outer_iterations: 11
  evaluations: 565
  grid_refinements: 0
  grid_points: 385

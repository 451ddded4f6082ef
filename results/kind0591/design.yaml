generated_by: dtg-synth 0.1.0 from specs/kind0591.yaml; regenerate with `dtg-synth specs/kind0591.yaml`
name: kind0591
gyro: KIND 05-91
loop:
  K: 3.0981789966810496
  T1: 0.004939254398828695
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
  value: 3.0981789966810496
  unit: N·m/rad
implied_amplifier_gain_a_per_v: 31.106214826114954
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -104.08385157929939
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 198.0
  value: 206.829143580276
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 13.0055551817387
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 377.3 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.01045434380379
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 110.9 Hz
- requirement: cross_error_pct
  kind: max
  limit: 3.0
  value: 2.998499999938289
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 2.778947758853367
  unit: dB
  met: true
  note: max |main| (loop outputs), at 79.70 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 30.0
  value: 36.02115198243837
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.6502, at 766.3 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 6.0
  value: 5.241144079122597
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 205.6 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 104.08385157929939
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.01045434380379
  unit: deg
  sensitivity: 2.0428769629682403e-10
  sensitivity_unit: N·m/rad per deg
  relaxed_limit: 40.5
  objective_change: -9.192946333357082e-10
- constraint: cross_error_pct
  kind: max
  limit: 3.0
  value: 2.998499999938289
  unit: '%'
  sensitivity: -5.785637577141706
  sensitivity_unit: N·m/rad per %
  relaxed_limit: 3.3
  objective_change: -1.7356912731425123
metrics:
  stable: true
  bandwidth_hz: 206.829143580276
  bandwidth_above_range: false
  peak_db: 2.778947758853367
  peak_hz: 79.70259841886762
  gain_margin_db: 13.0055551817387
  gain_margin_hz: 377.340535924881
  phase_margin_deg: 45.01045434380379
  phase_margin_hz: 110.871125845429
  simultaneous_gain_margin_db: 10.135395902116981
  simultaneous_phase_margin_deg: 36.039758195912555
  disk_margin_db: 5.8606464730469305
  disk_margin_deg: 36.02115198243837
  sensitivity_peak_db: 5.241144079122597
  complementary_peak_db: 4.543181865003567
  min_damping: 0.021425436704228484
  min_decay_rate_per_s: 104.08385157929939
  simultaneous_gain_margin_hz: 377.340535924881
  simultaneous_phase_margin_hz: 766.9380435492127
  disk_margin_alpha: 0.6502475631848644
  disk_margin_hz: 766.2996903564534
  sensitivity_peak_hz: 205.58413658209216
  complementary_peak_hz: 772.0163495069547
  cross_error_pct:
    '20': 2.998499999938289
  overshoot_pct: 32.05964235650367
  settling_time_s: 0.011209845643687369
  peak_time_s: 0.004051115035330818
  poles:
  - re: -301.2103109706672
    im: -14.078722790799873
    freq_hz: 47.99144702031641
    damping: 0.9989094490302487
  - re: -301.2103109706672
    im: 14.078722790799873
    freq_hz: 47.99144702031641
    damping: 0.9989094490302487
  - re: -490.221034178022
    im: -586.7258011127883
    freq_hz: 121.68473504482056
    damping: 0.641174102637569
  - re: -490.221034178022
    im: 586.7258011127883
    freq_hz: 121.68473504482056
    damping: 0.641174102637569
  - re: -725.4101643777957
    im: -957.3718264979194
    freq_hz: 191.17024504561346
    damping: 0.6039256444028902
  - re: -725.4101643777957
    im: 957.3718264979194
    freq_hz: 191.17024504561346
    damping: 0.6039256444028902
  - re: -3543.0524338374403
    im: -258.7095199996451
    freq_hz: 565.3955813739095
    damping: 0.997344738897212
  - re: -3543.0524338374403
    im: 258.7095199996451
    freq_hz: 565.3955813739095
    damping: 0.997344738897212
  - re: -104.08385157929939
    im: -4856.841914680883
    freq_hz: 773.1678800096219
    damping: 0.021425436704228484
  - re: -104.08385157929939
    im: 4856.841914680883
    freq_hz: 773.1678800096219
    damping: 0.021425436704228484
  loop_at_a_time:
    gain_margin_db: 13.0055551817387
    gain_margin_hz: 377.340535924881
    phase_margin_deg: 45.01045434380379
    phase_margin_hz: 110.871125845429
    gain_crossings:
    - freq_hz: 110.871125845429
      phase_margin_deg: 45.01045434380379
    - freq_hz: 772.5626312852697
      phase_margin_deg: -72.74026633534322
    - freq_hz: 792.6835077648401
      phase_margin_deg: -177.83735380283449
    phase_crossings:
    - freq_hz: 377.340535924881
      gain_margin_db: 13.0055551817387
  simultaneous:
    gain_margin_db: 10.135395902116981
    gain_margin_hz: 377.340535924881
    phase_margin_deg: 36.039758195912555
    phase_margin_hz: 766.9380435492127
    gain_crossings:
    - freq_hz: -99.70865694565714
      phase_margin_deg: -44.813826902501205
    - freq_hz: 126.82102593335081
      phase_margin_deg: 41.44204646233692
    - freq_hz: 766.9380435492127
      phase_margin_deg: -36.039758195912555
    - freq_hz: 815.3459389768141
      phase_margin_deg: 141.23327517001044
    phase_crossings:
    - freq_hz: -377.34053592488095
      gain_margin_db: 19.12626293559675
    - freq_hz: 377.340535924881
      gain_margin_db: 10.135395902116981
  freq_range_hz:
  - 0.03222246319801581
  - 793046.3450064728
catalog_metrics:
  loop:
    K: 3.486
    T1: 0.1
    T2: 0.0006
  met: false
  metrics:
    stable: true
    bandwidth_hz: 198.75342443098157
    bandwidth_above_range: false
    peak_db: 2.140271488859329
    peak_hz: 113.10965948414177
    gain_margin_db: 10.925326268445318
    gain_margin_hz: 263.66188554271037
    phase_margin_deg: 45.58650419317743
    phase_margin_hz: 109.72518013194377
    simultaneous_gain_margin_db: 8.785348330774703
    simultaneous_phase_margin_deg: 39.2162467404481
    disk_margin_db: 5.131443971107595
    disk_margin_deg: 32.036261373302764
    sensitivity_peak_db: 6.523304328748183
    complementary_peak_db: 3.847690863860892
    min_damping: 0.013831491812416667
    min_decay_rate_per_s: 10.126707374599526
    simultaneous_gain_margin_hz: 263.66188554271037
    simultaneous_phase_margin_hz: 123.82544561963297
    disk_margin_alpha: 0.5741757513179035
    disk_margin_hz: 164.10702057997548
    sensitivity_peak_hz: 174.22593184788553
    complementary_peak_hz: 144.4813886805599
    cross_error_pct:
      '20': 2.6462306331988135
    overshoot_pct: 24.082720345755064
    settling_time_s: 0.008741915365885379
    peak_time_s: 0.004089369320169153
    poles:
    - re: -10.126707374599526
      im: -0.00026407660759869333
      freq_hz: 1.611715536460666
      damping: 0.9999999996599888
    - re: -10.126707374599526
      im: 0.00026407660759869333
      freq_hz: 1.611715536460666
      damping: 0.9999999996599888
    - re: -361.3090048857772
      im: -758.235575959151
      freq_hz: 133.6773988880855
      damping: 0.4301708036623869
    - re: -361.3090048857772
      im: 758.235575959151
      freq_hz: 133.6773988880855
      damping: 0.4301708036623869
    - re: -371.4535446734073
      im: -974.479274233566
      freq_hz: 165.9786598571983
      damping: 0.3561823418422729
    - re: -371.4535446734073
      im: 974.479274233566
      freq_hz: 165.9786598571983
      damping: 0.3561823418422729
    - re: -2522.1779604768058
      im: -168.47166320870406
      freq_hz: 402.31159836629547
      damping: 0.9977765776512306
    - re: -2522.1779604768058
      im: 168.47166320870406
      freq_hz: 402.31159836629547
      damping: 0.9977765776512306
    - re: -68.26611592274362
      im: -4935.084843714846
      freq_hz: 785.5182898662799
      damping: 0.013831491812416667
    - re: -68.26611592274362
      im: 4935.084843714846
      freq_hz: 785.5182898662799
      damping: 0.013831491812416667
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
      - freq_hz: 792.942900252074
        phase_margin_deg: -178.50510820534566
      phase_crossings:
      - freq_hz: 263.66188554271037
        gain_margin_db: 10.925326268445318
    simultaneous:
      gain_margin_db: 8.785348330774703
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
      - freq_hz: 805.3114918334544
        phase_margin_deg: 126.34907247414102
      phase_crossings:
      - freq_hz: -263.6618855427104
        gain_margin_db: 14.789026371370987
      - freq_hz: 263.66188554271037
        gain_margin_db: 8.785348330774703
    freq_range_hz:
    - 0.0015915494309189536
    - 793046.3450064728
search_record:
  convex_solves: 95
  clarabel_iterations: 849
  outer_iterations: 13
  evaluations: 664
  grid_refinements: 0
  grid_points: 385

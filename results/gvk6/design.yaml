generated_by: dtg-synth 0.1.0 from specs/gvk6.yaml; regenerate with `dtg-synth specs/gvk6.yaml`
name: gvk6
gyro: GVK-6
controller:
  structure: pi_double_lag
  params:
    K: 4.258988200662864
    T1: 0.10483994756509737
    T2: 0.0008492722371028018
  num:
  - 0.44651209963786304
  - 4.258988200662864
  den:
  - 7.561720998232096e-8
  - 0.00017807531361270138
  - 0.10483994756509737
  - 0.0
  implied_amplifier_gain_a_per_v: 29.86667742400325
loop:
  K: 4.258988200662864
  T1: 0.10483994756509737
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
  value: 5.871184734486323
  unit: '%'
implied_amplifier_gain_a_per_v: 29.86667742400325
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.000000000000831
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.0000000000156
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 17.13758399065754
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 185.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 61.49182353407741
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 327.8 Hz
- requirement: cross_error_pct
  kind: max
  limit: 6.0
  value: 5.871184734486323
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.3454216208806352
  unit: dB
  met: true
  note: max |main| (loop outputs), at 5.170 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 30.0
  value: 30.538066414080074
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.5460, at 326.3 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 6.0
  value: 5.939704336135407
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 324.8 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.000000000000831
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.0000000000156
  unit: Hz
  sensitivity: 0.03283455500367083
  sensitivity_unit: '% per Hz'
  relaxed_limit: 46.8
  objective_change: -0.17073968601908832
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.000000000000831
  unit: 1/s
  sensitivity: 0.04368520164658155
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.04368520164658155
metrics:
  stable: true
  bandwidth_hz: 52.0000000000156
  bandwidth_above_range: false
  peak_db: 0.3454216208806352
  peak_hz: 5.1703262176550435
  gain_margin_db: 17.13758399065754
  gain_margin_hz: 185.8772867709318
  phase_margin_deg: 61.49182353407741
  phase_margin_hz: 327.7554858721027
  simultaneous_gain_margin_db: 13.704273821722396
  simultaneous_phase_margin_deg: 30.54821464419416
  disk_margin_db: 4.8656585014799285
  disk_margin_deg: 30.538066414080074
  sensitivity_peak_db: 5.939704336135407
  complementary_peak_db: 5.830677660923022
  min_damping: 0.014275696749877335
  min_decay_rate_per_s: 10.000000000000831
  simultaneous_gain_margin_hz: 185.8772867709318
  simultaneous_phase_margin_hz: 326.44011557750025
  disk_margin_alpha: 0.5459764148739433
  disk_margin_hz: 326.304362918806
  sensitivity_peak_hz: 324.7689152310712
  complementary_peak_hz: 327.6277240982108
  cross_error_pct:
    '20': 5.871184734486323
  overshoot_pct: 4.6325629445773
  settling_time_s: 0.09312255285071629
  settling_time_0p1_pct_s: 0.3928199946144526
  peak_time_s: 0.01621109928857863
  poles:
  - re: -10.000000000000831
    im: -0.0024138092367298183
    freq_hz: 1.5915494772847
    damping: 0.9999999708676262
  - re: -10.000000000000831
    im: 0.0024138092367298183
    freq_hz: 1.5915494772847
    damping: 0.9999999708676262
  - re: -291.07591838063416
    im: -152.8801404767042
    freq_hz: 52.3272621264253
    damping: 0.8853161687184137
  - re: -291.07591838063416
    im: 152.8801404767042
    freq_hz: 52.3272621264253
    damping: 0.8853161687184137
  - re: -476.87768622843737
    im: -301.8935488461613
    freq_hz: 89.82771008085412
    damping: 0.8449223624332205
  - re: -476.87768622843737
    im: 301.8935488461613
    freq_hz: 89.82771008085412
    damping: 0.8449223624332205
  - re: -1547.5978663305473
    im: -103.40722239952096
    freq_hz: 246.857074750884
    damping: 0.9977751320011332
  - re: -1547.5978663305473
    im: 103.40722239952096
    freq_hz: 246.857074750884
    damping: 0.9977751320011332
  - re: -29.40600043938061
    im: -2059.654558115544
    freq_hz: 327.8376116058983
    damping: 0.014275696749877335
  - re: -29.40600043938061
    im: 2059.654558115544
    freq_hz: 327.8376116058983
    damping: 0.014275696749877335
  loop_at_a_time:
    gain_margin_db: 17.13758399065754
    gain_margin_hz: 185.8772867709318
    phase_margin_deg: 61.49182353407741
    phase_margin_hz: 327.7554858721027
    gain_crossings:
    - freq_hz: 33.06474909558674
      phase_margin_deg: 67.77962101271662
    - freq_hz: 327.7554858721027
      phase_margin_deg: -61.49182353407741
    - freq_hz: 334.965556323135
      phase_margin_deg: -178.51274689549075
    phase_crossings:
    - freq_hz: 185.8772867709318
      gain_margin_db: 17.13758399065754
  simultaneous:
    gain_margin_db: 13.704273821722396
    gain_margin_hz: 185.8772867709318
    phase_margin_deg: 30.54821464419416
    phase_margin_hz: 326.44011557750025
    gain_crossings:
    - freq_hz: -30.32412303109329
      phase_margin_deg: -68.75093864322992
    - freq_hz: 36.685694968957165
      phase_margin_deg: 65.47813432194009
    - freq_hz: 326.44011557750025
      phase_margin_deg: -30.54821464419416
    - freq_hz: 342.69153081468204
      phase_margin_deg: 147.09045665219912
    phase_crossings:
    - freq_hz: -185.8772867709318
      gain_margin_db: 24.565486436408207
    - freq_hz: 185.8772867709318
      gain_margin_db: 13.704273821722396
  freq_range_hz:
  - 0.001518075378596242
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
  convex_solves: 96
  clarabel_iterations: 0
  outer_iterations: 23
  evaluations: 1284
  grid_refinements: 0
  grid_points: 385

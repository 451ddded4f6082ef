generated_by: dtg-synth 0.1.0 from specs/gvk6.yaml; regenerate with `dtg-synth specs/gvk6.yaml`
name: gvk6
gyro: GVK-6
controller:
  structure: pi_double_lag
  params:
    K: 4.263566042352901
    T1: 0.10483486114371121
    T2: 0.0008457362258604842
  num:
  - 0.4469703540271087
  - 4.263566042352901
  den:
  - 7.49852063612165e-8
  - 0.0001773252796045805
  - 0.10483486114371121
  - 0.0
  implied_amplifier_gain_a_per_v: 29.898780100651475
loop:
  K: 4.263566042352901
  T1: 0.10483486114371121
  T2: 0.0008457362258604842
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
  value: 5.867930884565459
  unit: '%'
implied_amplifier_gain_a_per_v: 29.898780100651475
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
  value: 52.00000000001564
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 17.128826604729007
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 186.7 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 61.056866589165
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 327.7 Hz
- requirement: cross_error_pct
  kind: max
  limit: 6.0
  value: 5.867930884565459
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.3448608373920735
  unit: dB
  met: true
  note: max |main| (loop outputs), at 5.161 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 30.0
  value: 30.321006081258787
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.5419, at 326.2 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 6.0
  value: 5.9959122881592535
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 324.7 Hz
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
  value: 52.00000000001564
  unit: Hz
  sensitivity: 0.033939210527574565
  sensitivity_unit: '% per Hz'
  relaxed_limit: 46.8
  objective_change: -0.17648389474338774
- constraint: sensitivity_peak_db
  kind: max
  limit: 6.0
  value: 5.9959122881592535
  unit: dB
  sensitivity: -0.05468096564291593
  sensitivity_unit: '% per dB'
  relaxed_limit: 6.6
  objective_change: -0.03280857938574956
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.000000000000831
  unit: 1/s
  sensitivity: 0.04307058072807933
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.04307058072807933
metrics:
  stable: true
  bandwidth_hz: 52.00000000001564
  bandwidth_above_range: false
  peak_db: 0.3448608373920735
  peak_hz: 5.1613306246440915
  gain_margin_db: 17.128826604729007
  gain_margin_hz: 186.660761822138
  phase_margin_deg: 61.056866589165
  phase_margin_hz: 327.68053314568067
  simultaneous_gain_margin_db: 13.686035504178108
  simultaneous_phase_margin_deg: 30.331286223345728
  disk_margin_db: 4.827495895863544
  disk_margin_deg: 30.321006081258787
  sensitivity_peak_db: 5.9959122881592535
  complementary_peak_db: 5.886410789349532
  min_damping: 0.014309567446423178
  min_decay_rate_per_s: 10.000000000000831
  simultaneous_gain_margin_hz: 186.660761822138
  simultaneous_phase_margin_hz: 326.3720228266313
  disk_margin_alpha: 0.5419077738307542
  disk_margin_hz: 326.23483482975587
  sensitivity_peak_hz: 324.7114008120031
  complementary_peak_hz: 327.55115229721684
  cross_error_pct:
    '20': 5.867930884565459
  overshoot_pct: 4.6127655709659034
  settling_time_s: 0.09305037263316714
  settling_time_0p1_pct_s: 0.3927098818200563
  peak_time_s: 0.016218223115336893
  poles:
  - re: -10.000000000000831
    im: -0.00241115474275141
    freq_hz: 1.5915494771827785
    damping: 0.9999999709316654
  - re: -10.000000000000831
    im: 0.00241115474275141
    freq_hz: 1.5915494771827785
    damping: 0.9999999709316654
  - re: -291.74807182477326
    im: -152.09170046437265
    freq_hz: 52.36386838818195
    damping: 0.886740212243783
  - re: -291.74807182477326
    im: 152.09170046437265
    freq_hz: 52.36386838818195
    damping: 0.886740212243783
  - re: -480.3253583992821
    im: -302.09351502764514
    freq_hz: 90.30874758048375
    damping: 0.8464977881960178
  - re: -480.3253583992821
    im: 302.09351502764514
    freq_hz: 90.30874758048375
    damping: 0.8464977881960178
  - re: -1553.2611297459662
    im: -103.91848743726604
    freq_hz: 247.76183156027557
    damping: 0.9977694512297436
  - re: -1553.2611297459662
    im: 103.91848743726604
    freq_hz: 247.76183156027557
    damping: 0.9977694512297436
  - re: -29.46895541105622
    im: -2059.1774196140072
    freq_hz: 327.76182361798783
    damping: 0.014309567446423178
  - re: -29.46895541105622
    im: 2059.1774196140072
    freq_hz: 327.76182361798783
    damping: 0.014309567446423178
  loop_at_a_time:
    gain_margin_db: 17.128826604729007
    gain_margin_hz: 186.660761822138
    phase_margin_deg: 61.056866589165
    phase_margin_hz: 327.68053314568067
    gain_crossings:
    - freq_hz: 33.106421210417224
      phase_margin_deg: 67.84041918753395
    - freq_hz: 327.68053314568067
      phase_margin_deg: -61.056866589165
    - freq_hz: 334.9640958680177
      phase_margin_deg: -178.50996423093363
    phase_crossings:
    - freq_hz: 186.660761822138
      gain_margin_db: 17.128826604729007
  simultaneous:
    gain_margin_db: 13.686035504178108
    gain_margin_hz: 186.660761822138
    phase_margin_deg: 30.331286223345728
    phase_margin_hz: 326.3720228266313
    gain_crossings:
    - freq_hz: -30.358476780825512
      phase_margin_deg: -68.80888980868394
    - freq_hz: 36.738956318865284
      phase_margin_deg: 65.5401734391584
    - freq_hz: 326.3720228266313
      phase_margin_deg: -30.331286223345728
    - freq_hz: 342.74580861410715
      phase_margin_deg: 147.28431997696813
    phase_crossings:
    - freq_hz: -186.660761822138
      gain_margin_db: 24.60603723087745
    - freq_hz: 186.660761822138
      gain_margin_db: 13.686035504178108
  freq_range_hz:
  - 0.0015181490332087176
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
    complementary_peak_db: 6.604103069990925
    min_damping: 0.014607049452167974
    min_decay_rate_per_s: 22.228457496551194
    simultaneous_gain_margin_hz: 195.7346994397237
    simultaneous_phase_margin_hz: 325.53452105750637
    disk_margin_alpha: 0.49287205704895964
    disk_margin_hz: 325.3810244394576
    sensitivity_peak_hz: 324.01149893126683
    complementary_peak_hz: 326.59912758062853
    cross_error_pct:
      '20': 6.393657152969541
    overshoot_pct: 8.48968301977737
    settling_time_s: 0.08236780470006952
    settling_time_0p1_pct_s: 0.21716363454270954
    peak_time_s: 0.016214929472345627
    poles:
    - re: -22.228457496551194
      im: -0.029298477516598313
      freq_hz: 3.5377719609420044
      damping: 0.9999991313578662
    - re: -22.228457496551194
      im: 0.029298477516598313
      freq_hz: 3.5377719609420044
      damping: 0.9999991313578662
    - re: -285.515745306933
      im: -124.71090314270663
      freq_hz: 49.586931299767436
      damping: 0.9163955301339272
    - re: -285.515745306933
      im: 124.71090314270663
      freq_hz: 49.586931299767436
      damping: 0.9163955301339272
    - re: -534.3484758627474
      im: -286.829816732866
      freq_hz: 96.52188172508761
      damping: 0.8810872700285555
    - re: -534.3484758627474
      im: 286.829816732866
      freq_hz: 96.52188172508761
      damping: 0.8810872700285555
    - re: -1627.9125877775598
      im: -110.10829800093994
      freq_hz: 259.6823101686106
      damping: 0.997720388031404
    - re: -1627.9125877775598
      im: 110.10829800093994
      freq_hz: 259.6823101686106
      damping: 0.997720388031404
    - re: -29.994733556209187
      im: -2053.2232438280075
      freq_hz: 326.81549602657844
      damping: 0.014607049452167974
    - re: -29.994733556209187
      im: 2053.2232438280075
      freq_hz: 326.81549602657844
      damping: 0.014607049452167974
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
  convex_solves: 82
  clarabel_iterations: 134
  outer_iterations: 16
  evaluations: 1898
  grid_refinements: 0
  grid_points: 385

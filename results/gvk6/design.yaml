generated_by: dtg-synth 0.1.0 from specs/gvk6.yaml; regenerate with `dtg-synth specs/gvk6.yaml`
name: gvk6
gyro: GVK-6
loop:
  K: 4.48419230877456
  T1: 0.2999999999634817
  T2: 0.0007429094185875874
requirements:
  bandwidth_hz: 52.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 6.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
status: met
objective:
  name: min_cross_error
  value: 5.518306828804617
  unit: '%'
implied_amplifier_gain_a_per_v: 31.445948869386815
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.3841563052149106
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.0262414968566
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 16.448162624311532
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 213.7 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 46.569556815104306
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 324.8 Hz
- requirement: cross_error_pct
  kind: max
  limit: 6.0
  value: 5.518306828804617
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.11848091638016198
  unit: dB
  met: true
  note: max |main| (loop outputs), at 2.316 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.0262414968566
  unit: Hz
  sensitivity: 0.030830981254273828
  sensitivity_unit: '% per Hz'
  relaxed_limit: 46.8
  objective_change: -0.16032110252222392
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.2999999999634817
  unit: s
  sensitivity: -0.13310941538158383
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.01268668231366733
metrics:
  stable: true
  bandwidth_hz: 52.0262414968566
  bandwidth_above_range: false
  peak_db: 0.11848091638016198
  peak_hz: 2.3163993859589675
  gain_margin_db: 16.448162624311532
  gain_margin_hz: 213.70078803756158
  phase_margin_deg: 46.569556815104306
  phase_margin_hz: 324.84558272115726
  simultaneous_gain_margin_db: 12.724814158257116
  simultaneous_gain_margin_hz: 213.70078803756164
  simultaneous_phase_margin_deg: 23.118839306810514
  simultaneous_phase_margin_hz: 323.82249207277914
  cross_error_pct:
    '20': 5.518306828804617
  overshoot_pct: 1.6944781709886225
  settling_time_s: 0.01062641243098084
  peak_time_s: 0.018873423943615915
  poles:
  - re: -3.3841563052149106
    im: -0.00008421987541542806
    freq_hz: 0.5386052043373475
    damping: 0.9999999996903306
  - re: -3.3841563052149106
    im: 0.00008421987541542806
    freq_hz: 0.5386052043373475
    damping: 0.9999999996903306
  - re: -317.6324074044495
    im: -139.8642812724014
    freq_hz: 55.23670888357799
    damping: 0.9152023852678585
  - re: -317.6324074044495
    im: 139.8642812724014
    freq_hz: 55.23670888357799
    damping: 0.9152023852678585
  - re: -597.2993513983668
    im: -325.81923508958187
    freq_hz: 108.2867460038933
    damping: 0.8778834694803296
  - re: -597.2993513983668
    im: 325.81923508958187
    freq_hz: 108.2867460038933
    damping: 0.8778834694803296
  - re: -1743.3991661615826
    im: -121.73947165245491
    freq_hz: 278.1462542557165
    damping: 0.9975708492619468
  - re: -1743.3991661615826
    im: 121.73947165245491
    freq_hz: 278.1462542557165
    damping: 0.9975708492619468
  - re: -30.403163512342076
    im: -2041.0475915101447
    freq_hz: 324.8788504270136
    damping: 0.014894209802393605
  - re: -30.403163512342076
    im: 2041.0475915101447
    freq_hz: 324.8788504270136
    damping: 0.014894209802393605
  loop_at_a_time:
    gain_margin_db: 16.448162624311532
    gain_margin_hz: 213.70078803756158
    phase_margin_deg: 46.569556815104306
    phase_margin_hz: 324.84558272115726
    gain_crossings:
    - freq_hz: 34.95349415738438
      phase_margin_deg: 71.04005044394192
    - freq_hz: 324.84558272115726
      phase_margin_deg: -46.569556815104306
    - freq_hz: 334.902627426991
      phase_margin_deg: -178.465502751905
    phase_crossings:
    - freq_hz: 213.70078803756158
      gain_margin_db: 16.448162624311532
  simultaneous:
    gain_margin_db: 12.724814158257116
    gain_margin_hz: 213.70078803756164
    phase_margin_deg: 23.118839306810514
    phase_margin_hz: 323.82249207277914
    gain_crossings:
    - freq_hz: -31.88205866573446
      phase_margin_deg: -72.11739185351786
    - freq_hz: 39.09958096855844
      phase_margin_deg: 68.53616116641928
    - freq_hz: 323.82249207277914
      phase_margin_deg: -23.118839306810514
    - freq_hz: 344.726195193271
      phase_margin_deg: 153.63004211948777
    phase_crossings:
    - freq_hz: -213.70078803756158
      gain_margin_db: 25.83085127427376
    - freq_hz: 213.70078803756164
      gain_margin_db: 12.724814158257116
  freq_range_hz:
  - 0.000530516477037563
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
    simultaneous_gain_margin_hz: 195.7346994397237
    simultaneous_phase_margin_deg: 27.69957674635623
    simultaneous_phase_margin_hz: 325.53452105750637
    cross_error_pct:
      '20': 6.393657152969541
    overshoot_pct: 8.48968301977737
    settling_time_s: 0.08236780470006923
    peak_time_s: 0.016214929449513055
    poles:
    - re: -22.228457496551194
      im: -0.02929847751570083
      freq_hz: 3.5377719609420044
      damping: 0.9999991313578662
    - re: -22.228457496551194
      im: 0.02929847751570083
      freq_hz: 3.5377719609420044
      damping: 0.9999991313578662
    - re: -285.51574530693296
      im: -124.71090314270671
      freq_hz: 49.58693129976743
      damping: 0.9163955301339272
    - re: -285.51574530693296
      im: 124.71090314270671
      freq_hz: 49.58693129976743
      damping: 0.9163955301339272
    - re: -534.3484758627468
      im: -286.8298167328665
      freq_hz: 96.52188172508758
      damping: 0.8810872700285549
    - re: -534.3484758627468
      im: 286.8298167328665
      freq_hz: 96.52188172508758
      damping: 0.8810872700285549
    - re: -1627.9125877775607
      im: -110.10829800094538
      freq_hz: 259.6823101686108
      damping: 0.9977203880314038
    - re: -1627.9125877775607
      im: 110.10829800094538
      freq_hz: 259.6823101686108
      damping: 0.9977203880314038
    - re: -29.994733556209418
      im: -2053.2232438280075
      freq_hz: 326.81549602657844
      damping: 0.014607049452168086
    - re: -29.994733556209418
      im: 2053.2232438280075
      freq_hz: 326.81549602657844
      damping: 0.014607049452168086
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
      - freq_hz: 334.9453066954522
        phase_margin_deg: -178.48654457182334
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
  convex_solves: 90
  clarabel_iterations: 743
  outer_iterations: 17
  evaluations: 906
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/gvk6_classic.yaml; regenerate with `dtg-synth specs/gvk6_classic.yaml`
name: gvk6_classic
gyro: GVK-6
controller:
  structure: pi_double_lag
  params:
    K: 4.48419230821549
    T1: 0.3
    T2: 0.0007429094185875874
  num:
  - 1.3452576924646469
  - 4.48419230821549
  den:
  - 1.6557432126784412e-7
  - 0.0004457456511525524
  - 0.3
  - 0.0
  implied_amplifier_gain_a_per_v: 31.445948865466267
loop:
  K: 4.48419230821549
  T1: 0.3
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
  value: 5.518306828531084
  unit: '%'
implied_amplifier_gain_a_per_v: 31.445948865466267
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.384156304803151
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.02624148843408
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 16.448162625474872
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 213.7 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 46.569556815531996
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 324.8 Hz
- requirement: cross_error_pct
  kind: max
  limit: 6.0
  value: 5.518306828531084
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.11848091637902047
  unit: dB
  met: true
  note: max |main| (loop outputs), at 2.316 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.02624148843408
  unit: Hz
  sensitivity: 0.03083098126986302
  sensitivity_unit: '% per Hz'
  relaxed_limit: 46.8
  objective_change: -0.16032110260328772
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.3
  unit: s
  sensitivity: -0.1331094153626593
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.01268668231186363
metrics:
  stable: true
  bandwidth_hz: 52.02624148843408
  bandwidth_above_range: false
  peak_db: 0.11848091637902047
  peak_hz: 2.3163999310048453
  gain_margin_db: 16.448162625474872
  gain_margin_hz: 213.70078803762632
  phase_margin_deg: 46.569556815531996
  phase_margin_hz: 324.84558272254867
  simultaneous_gain_margin_db: 12.724814159340667
  simultaneous_phase_margin_deg: 23.118839307047494
  disk_margin_db: 3.6014405015130464
  disk_margin_deg: 23.10378363307126
  sensitivity_peak_db: 8.188305468978953
  complementary_peak_db: 8.067693031079989
  min_damping: 0.014894209800247945
  min_decay_rate_per_s: 3.384156304803151
  simultaneous_gain_margin_hz: 213.70078803762627
  simultaneous_phase_margin_hz: 323.82249207430743
  disk_margin_alpha: 0.4087912907021725
  disk_margin_hz: 323.6356196045486
  sensitivity_peak_hz: 322.53464914194586
  complementary_peak_hz: 324.6586893133993
  cross_error_pct:
    '20': 5.518306828531084
  overshoot_pct: 1.6944781707654677
  settling_time_s: 0.0106264124331614
  settling_time_0p1_pct_s: 0.8095545895990028
  peak_time_s: 0.01887342407688481
  poles:
  - re: -3.384156304803151
    im: -0.00008421989002901266
    freq_hz: 0.538605204271814
    damping: 0.9999999996903305
  - re: -3.384156304803151
    im: 0.00008421989002901266
    freq_hz: 0.538605204271814
    damping: 0.9999999996903305
  - re: -317.632407380668
    im: -139.86428121509
    freq_hz: 55.23670887643813
    damping: 0.9152023853176345
  - re: -317.632407380668
    im: 139.86428121509
    freq_hz: 55.23670887643813
    damping: 0.9152023853176345
  - re: -597.2993514477488
    im: -325.8192350168059
    freq_hz: 108.2867460052463
    damping: 0.8778834695419402
  - re: -597.2993514477488
    im: 325.8192350168059
    freq_hz: 108.2867460052463
    damping: 0.8778834695419402
  - re: -1743.399166140645
    im: -121.73947164573556
    freq_hz: 278.14625425231776
    damping: 0.9975708492621559
  - re: -1743.399166140645
    im: 121.73947164573556
    freq_hz: 278.14625425231776
    damping: 0.9975708492621559
  - re: -30.403163508091517
    im: -2041.0475915188917
    freq_hz: 324.8788504283955
    damping: 0.014894209800247945
  - re: -30.403163508091517
    im: 2041.0475915188917
    freq_hz: 324.8788504283955
    damping: 0.014894209800247945
  loop_at_a_time:
    gain_margin_db: 16.448162625474872
    gain_margin_hz: 213.70078803762632
    phase_margin_deg: 46.569556815531996
    phase_margin_hz: 324.84558272254867
    gain_crossings:
    - freq_hz: 34.95349415319757
      phase_margin_deg: 71.04005044600054
    - freq_hz: 324.84558272254867
      phase_margin_deg: -46.569556815531996
    - freq_hz: 334.9026274270311
      phase_margin_deg: -178.46550275210302
    phase_crossings:
    - freq_hz: 213.70078803762632
      gain_margin_db: 16.448162625474872
  simultaneous:
    gain_margin_db: 12.724814159340667
    gain_margin_hz: 213.70078803762627
    phase_margin_deg: 23.118839307047494
    phase_margin_hz: 323.82249207430743
    gain_crossings:
    - freq_hz: -31.88205866221743
      phase_margin_deg: -72.11739185536919
    - freq_hz: 39.09958096333014
      phase_margin_deg: 68.5361611691164
    - freq_hz: 323.82249207430743
      phase_margin_deg: -23.118839307047494
    - freq_hz: 344.72619519214345
      phase_margin_deg: 153.63004211966626
    phase_crossings:
    - freq_hz: -213.70078803762632
      gain_margin_db: 25.830851275362967
    - freq_hz: 213.70078803762627
      gain_margin_db: 12.724814159340667
  freq_range_hz:
  - 0.0005305164769729845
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
  convex_solves: 61
  clarabel_iterations: 0
  outer_iterations: 11
  evaluations: 546
  grid_refinements: 0
  grid_points: 385

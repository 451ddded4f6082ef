generated_by: dtg-synth 0.1.0 from specs/gvk6_classic.yaml; regenerate with `dtg-synth specs/gvk6_classic.yaml`
name: gvk6_classic
gyro: GVK-6
controller:
  structure: pi_double_lag
  params:
    K: 4.487886963993407
    T1: 0.3
    T2: 0.0007395754674583007
  num:
  - 1.3463660891980223
  - 4.487886963993407
  den:
  - 1.6409156161984922e-7
  - 0.00044374528047498043
  - 0.3
  - 0.0
  implied_amplifier_gain_a_per_v: 31.47185809252039
loop:
  K: 4.487886963993407
  T1: 0.3
  T2: 0.0007395754674583007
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
  value: 5.515476793879393
  unit: '%'
implied_amplifier_gain_a_per_v: 31.47185809252039
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.384114357809729
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.00000009652452
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 16.41959952698428
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 214.7 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 46.06289556545079
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 324.7 Hz
- requirement: cross_error_pct
  kind: max
  limit: 6.0
  value: 5.515476793879393
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.11834359035621597
  unit: dB
  met: true
  note: max |main| (loop outputs), at 2.313 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.00000009652452
  unit: Hz
  sensitivity: 0.030151214364185684
  sensitivity_unit: '% per Hz'
  relaxed_limit: 46.8
  objective_change: -0.15678631469376555
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.3
  unit: s
  sensitivity: -0.1330211814116897
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.01267827271813187
metrics:
  stable: true
  bandwidth_hz: 52.00000009652452
  bandwidth_above_range: false
  peak_db: 0.11834359035621597
  peak_hz: 2.31250924040281
  gain_margin_db: 16.41959952698428
  gain_margin_hz: 214.6665327350421
  phase_margin_deg: 46.06289556545079
  phase_margin_hz: 324.7454321173306
  simultaneous_gain_margin_db: 12.68752714887489
  simultaneous_phase_margin_deg: 22.86728046439407
  disk_margin_db: 3.5599967786159707
  disk_margin_deg: 22.85209498027705
  sensitivity_peak_db: 8.278226889468177
  complementary_peak_db: 8.15761062042215
  min_damping: 0.014872038527395054
  min_decay_rate_per_s: 3.384114357809729
  simultaneous_gain_margin_hz: 214.66653273504213
  simultaneous_phase_margin_hz: 323.7354494607527
  disk_margin_alpha: 0.4042170208390146
  disk_margin_hz: 323.5473684237906
  sensitivity_peak_hz: 322.4631812039309
  complementary_peak_hz: 324.55700197817396
  cross_error_pct:
    '20': 5.515476793879393
  overshoot_pct: 1.688578791373363
  settling_time_s: 0.010641347913357028
  settling_time_0p1_pct_s: 0.8093169797067123
  peak_time_s: 0.018880228542523417
  poles:
  - re: -3.384114357809729
    im: -0.00008414723032767114
    freq_hz: 0.5385985282001774
    damping: 0.999999999690857
  - re: -3.384114357809729
    im: 0.00008414723032767114
    freq_hz: 0.5385985282001774
    damping: 0.999999999690857
  - re: -318.01318353107587
    im: -138.75301042034025
    freq_hz: 55.22121124588311
    damping: 0.9165566814895645
  - re: -318.01318353107587
    im: 138.75301042034025
    freq_hz: 55.22121124588311
    damping: 0.9165566814895645
  - re: -602.2957459689367
    im: -325.9497109962173
    freq_hz: 108.99538701770201
    damping: 0.8794715794587559
  - re: -602.2957459689367
    im: 325.9497109962173
    freq_hz: 108.99538701770201
    damping: 0.8794715794587559
  - re: -1750.2127567508894
    im: -122.33691842092809
    freq_hz: 279.23466098945045
    damping: 0.997566028201352
  - re: -1750.2127567508894
    im: 122.33691842092809
    freq_hz: 279.23466098945045
    damping: 0.997566028201352
  - re: -30.34831273201162
    im: -2040.4032915925977
    freq_hz: 324.7761883417052
    damping: 0.014872038527395054
  - re: -30.34831273201162
    im: 2040.4032915925977
    freq_hz: 324.7761883417052
    damping: 0.014872038527395054
  loop_at_a_time:
    gain_margin_db: 16.41959952698428
    gain_margin_hz: 214.6665327350421
    phase_margin_deg: 46.06289556545079
    phase_margin_hz: 324.7454321173306
    gain_crossings:
    - freq_hz: 34.988974541594665
      phase_margin_deg: 71.10464038790418
    - freq_hz: 324.7454321173306
      phase_margin_deg: -46.06289556545079
    - freq_hz: 334.9002951726308
      phase_margin_deg: -178.4676426940477
    phase_crossings:
    - freq_hz: 214.6665327350421
      gain_margin_db: 16.41959952698428
  simultaneous:
    gain_margin_db: 12.68752714887489
    gain_margin_hz: 214.66653273504213
    phase_margin_deg: 22.86728046439407
    phase_margin_hz: 323.7354494607527
    gain_crossings:
    - freq_hz: -31.910778859979203
      phase_margin_deg: -72.1781652538242
    - freq_hz: 39.14627442778895
      phase_margin_deg: 68.60386370382626
    - freq_hz: 323.7354494607527
      phase_margin_deg: -22.86728046439407
    - freq_hz: 344.79247731555796
      phase_margin_deg: 153.8514577702719
    phase_crossings:
    - freq_hz: -214.66653273504213
      gain_margin_db: 25.878231504327736
    - freq_hz: 214.66653273504213
      gain_margin_db: 12.68752714887489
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
  convex_solves: 189
  clarabel_iterations: 0
  outer_iterations: 33
  evaluations: 1507
  grid_refinements: 0
  grid_points: 385

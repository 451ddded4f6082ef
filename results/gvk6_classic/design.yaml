generated_by: dtg-synth 0.1.0 from specs/gvk6_classic.yaml; regenerate with `dtg-synth specs/gvk6_classic.yaml`
name: gvk6_classic
gyro: GVK-6
loop:
  K: 4.484192308778731
  T1: 0.29999999996348164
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
  value: 5.51830682880652
  unit: '%'
implied_amplifier_gain_a_per_v: 31.445948869416064
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.3841563052148635
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.026241496918935
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 16.448162624302864
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 213.7 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 46.569556815100896
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 324.8 Hz
- requirement: cross_error_pct
  kind: max
  limit: 6.0
  value: 5.51830682880652
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.11848091638006875
  unit: dB
  met: true
  note: max |main| (loop outputs), at 2.316 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.026241496918935
  unit: Hz
  sensitivity: 0.030830981254224326
  sensitivity_unit: '% per Hz'
  relaxed_limit: 46.8
  objective_change: -0.1603211025219665
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.29999999996348164
  unit: s
  sensitivity: -0.1331094153827074
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.012686682313774417
metrics:
  stable: true
  bandwidth_hz: 52.026241496918935
  bandwidth_above_range: false
  peak_db: 0.11848091638006875
  peak_hz: 2.3163999475572337
  gain_margin_db: 16.448162624302864
  gain_margin_hz: 213.7007880375616
  phase_margin_deg: 46.569556815100896
  phase_margin_hz: 324.8455827211468
  simultaneous_gain_margin_db: 12.724814158249039
  simultaneous_phase_margin_deg: 23.11883930680858
  disk_margin_db: 3.601440501472928
  disk_margin_deg: 23.103783632827845
  sensitivity_peak_db: 8.188305469074768
  complementary_peak_db: 8.067693031157816
  min_damping: 0.014894209802409259
  min_decay_rate_per_s: 3.3841563052148635
  simultaneous_gain_margin_hz: 213.70078803756158
  simultaneous_phase_margin_hz: 323.8224920727677
  disk_margin_alpha: 0.40879129069774667
  disk_margin_hz: 323.6356197626654
  sensitivity_peak_hz: 322.53464922318716
  complementary_peak_hz: 324.6586892839391
  cross_error_pct:
    '20': 5.51830682880652
  overshoot_pct: 1.6944781709890222
  settling_time_s: 0.010626412430965274
  peak_time_s: 0.018873424083256797
  poles:
  - re: -3.3841563052148635
    im: -0.00008421985900475553
    freq_hz: 0.5386052043373399
    damping: 0.9999999996903307
  - re: -3.3841563052148635
    im: 0.00008421985900475553
    freq_hz: 0.5386052043373399
    damping: 0.9999999996903307
  - re: -317.6324074046315
    im: -139.8642812728314
    freq_hz: 55.236708883632076
    damping: 0.9152023852674867
  - re: -317.6324074046315
    im: 139.8642812728314
    freq_hz: 55.236708883632076
    damping: 0.9152023852674867
  - re: -597.299351397996
    im: -325.81923509012853
    freq_hz: 108.28674600388317
    damping: 0.8778834694798668
  - re: -597.299351397996
    im: 325.81923509012853
    freq_hz: 108.28674600388317
    damping: 0.8778834694798668
  - re: -1743.3991661617415
    im: -121.73947165251943
    freq_hz: 278.1462542557424
    damping: 0.9975708492619447
  - re: -1743.3991661617415
    im: 121.73947165251943
    freq_hz: 278.1462542557424
    damping: 0.9975708492619447
  - re: -30.403163512373062
    im: -2041.0475915100792
    freq_hz: 324.8788504270033
    damping: 0.014894209802409259
  - re: -30.403163512373062
    im: 2041.0475915100792
    freq_hz: 324.8788504270033
    damping: 0.014894209802409259
  loop_at_a_time:
    gain_margin_db: 16.448162624302864
    gain_margin_hz: 213.7007880375616
    phase_margin_deg: 46.569556815100896
    phase_margin_hz: 324.8455827211468
    gain_crossings:
    - freq_hz: 34.95349415741561
      phase_margin_deg: 71.04005044392736
    - freq_hz: 324.8455827211468
      phase_margin_deg: -46.569556815100896
    - freq_hz: 334.90262742699065
      phase_margin_deg: -178.46550275190367
    phase_crossings:
    - freq_hz: 213.7007880375616
      gain_margin_db: 16.448162624302864
  simultaneous:
    gain_margin_db: 12.724814158249039
    gain_margin_hz: 213.70078803756158
    phase_margin_deg: 23.11883930680858
    phase_margin_hz: 323.8224920727677
    gain_crossings:
    - freq_hz: -31.88205866576069
      phase_margin_deg: -72.1173918535049
    - freq_hz: 39.099580968597444
      phase_margin_deg: 68.53616116639986
    - freq_hz: 323.8224920727677
      phase_margin_deg: -23.11883930680858
    - freq_hz: 344.72619519327947
      phase_margin_deg: 153.63004211948652
    phase_crossings:
    - freq_hz: -213.70078803756158
      gain_margin_db: 25.830851274265683
    - freq_hz: 213.70078803756158
      gain_margin_db: 12.724814158249039
  freq_range_hz:
  - 0.0005305164770375632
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
    simultaneous_phase_margin_deg: 27.69957674635623
    disk_margin_db: 4.370997351900077
    disk_margin_deg: 27.687788322059273
    sensitivity_peak_db: 6.718037600938651
    complementary_peak_db: 6.6041030699909244
    min_damping: 0.014607049452168086
    min_decay_rate_per_s: 22.228457496551194
    simultaneous_gain_margin_hz: 195.7346994397237
    simultaneous_phase_margin_hz: 325.53452105750637
    disk_margin_alpha: 0.49287205704895976
    disk_margin_hz: 325.38102437122666
    sensitivity_peak_hz: 324.01149897562703
    complementary_peak_hz: 326.5991274597268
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
  convex_solves: 61
  clarabel_iterations: 478
  outer_iterations: 11
  evaluations: 562
  grid_refinements: 0
  grid_points: 385

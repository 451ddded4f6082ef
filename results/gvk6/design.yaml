generated_by: dtg-synth 0.1.0 from specs/gvk6.yaml; regenerate with `dtg-synth specs/gvk6.yaml`
name: gvk6
gyro: GVK-6
loop:
  K: 4.260653905173479
  T1: 0.10478806239654115
  T2: 0.0008492722371028033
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
  value: 5.872274249229101
  unit: '%'
implied_amplifier_gain_a_per_v: 29.878358381300693
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.004999999999994
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.02622950053893
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 17.133973104645833
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 185.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 61.49117494259531
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 327.8 Hz
- requirement: cross_error_pct
  kind: max
  limit: 6.0
  value: 5.872274249229101
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.34548418756722427
  unit: dB
  met: true
  note: max |main| (loop outputs), at 5.174 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 30.0
  value: 30.537644567750423
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.5460, at 326.3 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 6.0
  value: 5.93983979708465
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 324.8 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.004999999999994
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.02622950053893
  unit: Hz
  sensitivity: 0.03348505356396255
  sensitivity_unit: '% per Hz'
  relaxed_limit: 46.8
  objective_change: -0.17412227853260528
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.004999999999994
  unit: 1/s
  sensitivity: 0.043639057047377326
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.043639057047377326
metrics:
  stable: true
  bandwidth_hz: 52.02622950053893
  bandwidth_above_range: false
  peak_db: 0.34548418756722427
  peak_hz: 5.174098243673988
  gain_margin_db: 17.133973104645833
  gain_margin_hz: 185.87652893965728
  phase_margin_deg: 61.49117494259531
  phase_margin_hz: 327.75244476701016
  simultaneous_gain_margin_db: 13.70085070194584
  simultaneous_phase_margin_deg: 30.54780211812431
  disk_margin_db: 4.865584251778964
  disk_margin_deg: 30.537644567750423
  sensitivity_peak_db: 5.93983979708465
  complementary_peak_db: 5.830763050441763
  min_damping: 0.014282042613728504
  min_decay_rate_per_s: 10.004999999999994
  simultaneous_gain_margin_hz: 185.87652893965728
  simultaneous_phase_margin_hz: 326.4365040279569
  disk_margin_alpha: 0.5459685035941425
  disk_margin_hz: 326.3006278652718
  sensitivity_peak_hz: 324.764512381766
  complementary_peak_hz: 327.62456972346
  cross_error_pct:
    '20': 5.872274249229101
  overshoot_pct: 4.635681492588417
  settling_time_s: 0.09309770497148874
  peak_time_s: 0.016206376652710394
  poles:
  - re: -10.004999999999994
    im: -0.00241648932832446
    freq_hz: 1.5923452520798218
    damping: 0.9999999708320731
  - re: -10.004999999999994
    im: 0.00241648932832446
    freq_hz: 1.5923452520798218
    damping: 0.9999999708320731
  - re: -291.11198041328277
    im: -153.04725632222068
    freq_hz: 52.34471499127572
    damping: 0.8851306322666403
  - re: -291.11198041328277
    im: 153.04725632222068
    freq_hz: 52.34471499127572
    damping: 0.8851306322666403
  - re: -476.76305799592706
    im: -302.09761225968043
    freq_hz: 89.82967527925351
    damping: 0.8447007865471418
  - re: -476.76305799592706
    im: 302.09761225968043
    freq_hz: 89.82967527925351
    damping: 0.8447007865471418
  - re: -1547.6586270556616
    im: -103.42535296276527
    freq_hz: 246.86691599408937
    damping: 0.997774528526221
  - re: -1547.6586270556616
    im: 103.42535296276527
    freq_hz: 246.86691599408937
    damping: 0.997774528526221
  - re: -29.418805914123247
    im: -2059.6357384307
    freq_hz: 327.834645766504
    damping: 0.014282042613728504
  - re: -29.418805914123247
    im: 2059.6357384307
    freq_hz: 327.834645766504
    damping: 0.014282042613728504
  loop_at_a_time:
    gain_margin_db: 17.133973104645833
    gain_margin_hz: 185.87652893965728
    phase_margin_deg: 61.49117494259531
    phase_margin_hz: 327.75244476701016
    gain_crossings:
    - freq_hz: 33.07706640934697
      phase_margin_deg: 67.77237071056818
    - freq_hz: 327.75244476701016
      phase_margin_deg: -61.49117494259531
    - freq_hz: 334.9654799319502
      phase_margin_deg: -178.51214734684208
    phase_crossings:
    - freq_hz: 185.87652893965728
      gain_margin_db: 17.133973104645833
  simultaneous:
    gain_margin_db: 13.70085070194584
    gain_margin_hz: 185.87652893965728
    phase_margin_deg: 30.54780211812431
    phase_margin_hz: 326.4365040279569
    gain_crossings:
    - freq_hz: -30.334590758820188
      phase_margin_deg: -68.74427237399465
    - freq_hz: 36.70078994738682
      phase_margin_deg: 65.4690469343641
    - freq_hz: 326.4365040279569
      phase_margin_deg: -30.54780211812431
    - freq_hz: 342.6943547139354
      phase_margin_deg: 147.089935570366
    phase_crossings:
    - freq_hz: -185.87652893965722
      gain_margin_db: 24.562006558611333
    - freq_hz: 185.87652893965728
      gain_margin_db: 13.70085070194584
  freq_range_hz:
  - 0.0015188270443403937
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
  convex_solves: 57
  clarabel_iterations: 0
  outer_iterations: 14
  evaluations: 550
  grid_refinements: 0
  grid_points: 385

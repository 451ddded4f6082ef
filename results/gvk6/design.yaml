generated_by: dtg-synth 0.1.0 from specs/gvk6.yaml; regenerate with `dtg-synth specs/gvk6.yaml`
name: gvk6
gyro: GVK-6
loop:
  K: 4.260653910262113
  T1: 0.10478806227283603
  T2: 0.0008492722360059175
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
  value: 5.872274250655161
  unit: '%'
implied_amplifier_gain_a_per_v: 29.878358416985364
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.005000011805105
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.026229558493
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 17.133973094040392
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 185.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 61.49117480673601
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 327.8 Hz
- requirement: cross_error_pct
  kind: max
  limit: 6.0
  value: 5.872274250655161
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.3454841875556921
  unit: dB
  met: true
  note: max |main| (loop outputs), at 5.174 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 30.0
  value: 30.537644499730487
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.5460, at 326.3 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 6.0
  value: 5.9398398146824825
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 324.8 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.005000011805105
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.026229558493
  unit: Hz
  sensitivity: 0.033485053419629915
  sensitivity_unit: '% per Hz'
  relaxed_limit: 46.8
  objective_change: -0.17412227778207556
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.005000011805105
  unit: 1/s
  sensitivity: 0.04363905702938995
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.04363905702938995
metrics:
  stable: true
  bandwidth_hz: 52.026229558493
  bandwidth_above_range: false
  peak_db: 0.3454841875556921
  peak_hz: 5.1740971390391515
  gain_margin_db: 17.133973094040392
  gain_margin_hz: 185.87652917989791
  phase_margin_deg: 61.49117480673601
  phase_margin_hz: 327.75244473718794
  simultaneous_gain_margin_db: 13.700850688819024
  simultaneous_phase_margin_deg: 30.54780205016573
  disk_margin_db: 4.865584239806715
  disk_margin_deg: 30.537644499730487
  sensitivity_peak_db: 5.9398398146824825
  complementary_peak_db: 5.830763067780874
  min_damping: 0.014282042638374667
  min_decay_rate_per_s: 10.005000011805105
  simultaneous_gain_margin_hz: 185.87652917989791
  simultaneous_phase_margin_hz: 326.43650399897604
  disk_margin_alpha: 0.5459685023185022
  disk_margin_hz: 326.30062785963406
  sensitivity_peak_hz: 324.76451227332086
  complementary_peak_hz: 327.6245697466361
  cross_error_pct:
    '20': 5.872274250655161
  overshoot_pct: 4.635681493585564
  settling_time_s: 0.09309770489523732
  peak_time_s: 0.016206376583672005
  poles:
  - re: -10.005000011805105
    im: -0.00241648933637529
    freq_hz: 1.592345253958664
    damping: 0.9999999708320729
  - re: -10.005000011805105
    im: 0.00241648933637529
    freq_hz: 1.592345253958664
    damping: 0.9999999708320729
  - re: -291.11198070194325
    im: -153.04725644682802
    freq_hz: 52.34471504116879
    damping: 0.885130632300643
  - re: -291.11198070194325
    im: 153.04725644682802
    freq_hz: 52.34471504116879
    damping: 0.885130632300643
  - re: -476.76305880514576
    im: -302.09761277086966
    freq_hz: 89.8296754315896
    damping: 0.8447007865483966
  - re: -476.76305880514576
    im: 302.09761277086966
    freq_hz: 89.8296754315896
    damping: 0.8447007865483966
  - re: -1547.6586289394618
    im: -103.42535316073415
    freq_hz: 246.8669162953391
    damping: 0.9977745285231293
  - re: -1547.6586289394618
    im: 103.42535316073415
    freq_hz: 246.8669162953391
    damping: 0.9977745285231293
  - re: -29.418805962206626
    im: -2059.635738242071
    freq_hz: 327.83464573659523
    damping: 0.014282042638374667
  - re: -29.418805962206626
    im: 2059.635738242071
    freq_hz: 327.83464573659523
    damping: 0.014282042638374667
  loop_at_a_time:
    gain_margin_db: 17.133973094040392
    gain_margin_hz: 185.87652917989791
    phase_margin_deg: 61.49117480673601
    phase_margin_hz: 327.75244473718794
    gain_crossings:
    - freq_hz: 33.077066449404974
      phase_margin_deg: 67.77237071323913
    - freq_hz: 327.75244473718794
      phase_margin_deg: -61.49117480673601
    - freq_hz: 334.9654799313323
      phase_margin_deg: -178.51214734464284
    phase_crossings:
    - freq_hz: 185.87652917989791
      gain_margin_db: 17.133973094040392
  simultaneous:
    gain_margin_db: 13.700850688819024
    gain_margin_hz: 185.87652917989791
    phase_margin_deg: 30.54780205016573
    phase_margin_hz: 326.43650399897604
    gain_crossings:
    - freq_hz: -30.33459079253507
      phase_margin_deg: -68.74427237705277
    - freq_hz: 36.700789997155766
      phase_margin_deg: 65.46904693338533
    - freq_hz: 326.43650399897604
      phase_margin_deg: -30.54780205016573
    - freq_hz: 342.6943547369246
      phase_margin_deg: 147.08993562915043
    phase_crossings:
    - freq_hz: -185.87652917989791
      gain_margin_db: 24.562006563477393
    - freq_hz: 185.87652917989791
      gain_margin_db: 13.700850688819024
  freq_range_hz:
  - 0.0015188270461334097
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
  convex_solves: 53
  clarabel_iterations: 427
  outer_iterations: 14
  evaluations: 538
  grid_refinements: 0
  grid_points: 385

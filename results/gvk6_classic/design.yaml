generated_by: dtg-synth 0.1.0 from specs/gvk6_classic.yaml; regenerate with `dtg-synth specs/gvk6_classic.yaml`
name: gvk6_classic
gyro: GVK-6
controller:
  structure: pi_double_lag
  params:
    K: 4.4991477469160435
    T1: 0.2999999999999999
    T2: 0.0007327481846431112
  num:
  - 1.3497443240748126
  - 4.4991477469160435
  den:
  - 1.6107597062933243e-7
  - 0.00043964891078586654
  - 0.2999999999999999
  - 0.0
  implied_amplifier_gain_a_per_v: 31.55082571469876
loop:
  K: 4.4991477469160435
  T1: 0.2999999999999999
  T2: 0.0007327481846431112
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
  value: 5.511367962393527
  unit: '%'
implied_amplifier_gain_a_per_v: 31.55082571469876
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.3839857659597006
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.00000009578533
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 16.350065203386098
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 216.7 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.011474904946226
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 324.5 Hz
- requirement: cross_error_pct
  kind: max
  limit: 6.0
  value: 5.511367962393527
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.11797959484815117
  unit: dB
  met: true
  note: max |main| (loop outputs), at 2.306 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.00000009578533
  unit: Hz
  sensitivity: 0.030603777194673637
  sensitivity_unit: '% per Hz'
  relaxed_limit: 46.8
  objective_change: -0.1591396414123029
- constraint: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.011474904946226
  unit: deg
  sensitivity: 0.0038527929738922336
  sensitivity_unit: '% per deg'
  relaxed_limit: 40.5
  objective_change: -0.017337568382515052
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.2999999999999999
  unit: s
  sensitivity: -0.1314118561516552
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.012524887638234342
metrics:
  stable: true
  bandwidth_hz: 52.00000009578533
  bandwidth_above_range: false
  peak_db: 0.11797959484815117
  peak_hz: 2.3060816485339983
  gain_margin_db: 16.350065203386098
  gain_margin_hz: 216.6716145182503
  phase_margin_deg: 45.011474904946226
  phase_margin_hz: 324.5276048158441
  simultaneous_gain_margin_db: 12.600839672804621
  simultaneous_phase_margin_deg: 22.34518529250238
  disk_margin_db: 3.4742225734907044
  disk_margin_deg: 22.32970804633596
  sensitivity_peak_db: 8.468461222326123
  complementary_peak_db: 8.347792310632205
  min_damping: 0.014832464624229848
  min_decay_rate_per_s: 3.3839857659597006
  simultaneous_gain_margin_hz: 216.6716145182503
  simultaneous_phase_margin_hz: 323.5442410473909
  disk_margin_alpha: 0.39473589358152134
  disk_margin_hz: 323.3533871142634
  sensitivity_peak_hz: 322.30310203270267
  complementary_peak_hz: 324.3357284258923
  cross_error_pct:
    '20': 5.511367962393527
  overshoot_pct: 1.6771335632915445
  settling_time_s: 0.010658621880945525
  settling_time_0p1_pct_s: 0.8085871669548199
  peak_time_s: 0.01889204860258472
  poles:
  - re: -3.3839857659597006
    im: -0.00008392454524474273
    freq_hz: 0.5385780621707302
    damping: 0.9999999996924676
  - re: -3.3839857659597006
    im: 0.00008392454524474273
    freq_hz: 0.5385780621707302
    damping: 0.9999999996924676
  - re: -318.91058695867144
    im: -136.83627102258106
    freq_hz: 55.23115159571274
    damping: 0.9189776937902956
  - re: -318.91058695867144
    im: 136.83627102258106
    freq_hz: 55.23115159571274
    damping: 0.9189776937902956
  - re: -612.4253048982227
    im: -326.7152789982864
    freq_hz: 110.47320842337027
    damping: 0.8823000249578495
  - re: -612.4253048982227
    im: 326.7152789982864
    freq_hz: 110.47320842337027
    damping: 0.8823000249578495
  - re: -1764.483994909098
    im: -123.61880942725944
    freq_hz: 281.5147002277747
    damping: 0.9975548330836717
  - re: -1764.483994909098
    im: 123.61880942725944
    freq_hz: 281.5147002277747
    damping: 0.9975548330836717
  - re: -30.246765375954013
    im: -2039.0028754217612
    freq_hz: 324.55308973129115
    damping: 0.014832464624229848
  - re: -30.246765375954013
    im: 2039.0028754217612
    freq_hz: 324.55308973129115
    damping: 0.014832464624229848
  loop_at_a_time:
    gain_margin_db: 16.350065203386098
    gain_margin_hz: 216.6716145182503
    phase_margin_deg: 45.011474904946226
    phase_margin_hz: 324.5276048158441
    gain_crossings:
    - freq_hz: 35.08936541317646
      phase_margin_deg: 71.22469337338977
    - freq_hz: 324.5276048158441
      phase_margin_deg: -45.011474904946226
    - freq_hz: 334.89512435262407
      phase_margin_deg: -178.47139796420058
    phase_crossings:
    - freq_hz: 216.6716145182503
      gain_margin_db: 16.350065203386098
  simultaneous:
    gain_margin_db: 12.600839672804621
    gain_margin_hz: 216.6716145182503
    phase_margin_deg: 22.34518529250238
    phase_margin_hz: 323.5442410473909
    gain_crossings:
    - freq_hz: -31.99284308097789
      phase_margin_deg: -72.2917471010428
    - freq_hz: 39.27665310437764
      phase_margin_deg: 68.72614716663618
    - freq_hz: 323.5442410473909
      phase_margin_deg: -22.34518529250238
    - freq_hz: 344.93751400841023
      phase_margin_deg: 154.30808096645345
    phase_crossings:
    - freq_hz: -216.67161451825027
      gain_margin_db: 25.969040047454914
    - freq_hz: 216.6716145182503
      gain_margin_db: 12.600839672804621
  freq_range_hz:
  - 0.0005305164769729847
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
  convex_solves: 161
  clarabel_iterations: 247
  outer_iterations: 24
  evaluations: 2062
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/mg4_robust.yaml; regenerate with `dtg-synth specs/mg4_robust.yaml`
name: mg4_robust
gyro: MG-4
loop:
  K: 0.40999628507146996
  T1: 0.2999999988475487
  T2: 0.0005541533281171455
compensator:
  num:
  - 1.309286739524096e-6
  - 0.0003607064873535486
  - 0.002212704089194941
  den:
  - 0.000012745220113769958
  - 0.007140089667159638
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - 0.10128618772674523
  - -0.1998181950425449
  - 0.0985336957939304
  a:
  - 1.0
  - -1.9447520654593047
  - 0.9455151490270579
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 0.35
  cross_error_at_hz: 20.0
  peak_db: 3.0
  cross_error_band_hz:
  - 0.1
  - 20.0
status: met
objective:
  name: min_cross_error
  value: 3.946628411461424
  unit: '%'
implied_amplifier_gain_a_per_v: 5.256362629121409
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.374847254117216
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 62.13758818280115
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.086624724827594
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 286.7 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 53.673178184165806
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 466.6 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.35
  value: 0.2244816633023138
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 1.406 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.09689910668019018
  unit: dB
  met: true
  note: max |main| (compensated outputs), at 2.312 Hz
metrics:
  stable: true
  bandwidth_hz: 62.13758818280115
  bandwidth_above_range: false
  peak_db: 0.09689910668019018
  peak_hz: 2.312051301854668
  gain_margin_db: 18.086624724827594
  gain_margin_hz: 286.67279529461405
  phase_margin_deg: 53.673178184165806
  phase_margin_hz: 466.5825358432616
  simultaneous_gain_margin_db: 14.414456591199777
  simultaneous_gain_margin_hz: 286.672795294614
  simultaneous_phase_margin_deg: 26.678196104844574
  simultaneous_phase_margin_hz: 465.1392200875063
  cross_error_pct:
    '20': 0.00722214816718059
  overshoot_pct: 1.2060592719576047
  settling_time_s: 0.00919923858829967
  peak_time_s: 0.019667237935218393
  loop_cross_error_pct:
    '20': 3.946628411461424
  loop_bandwidth_hz: 61.65323984501983
  loop_peak_db: 0.09710828728999574
  loop_peak_hz: 2.336870669187235
  loop_overshoot_pct: 1.263978722184489
  loop_settling_time_s: 0.009176843161035324
  poles:
  - re: -3.374847254117216
    im: -0.00004787669018700267
    freq_hz: 0.5371236227269134
    damping: 0.999999999899374
  - re: -3.374847254117216
    im: 0.00004787669018700267
    freq_hz: 0.5371236227269134
    damping: 0.999999999899374
  - re: -401.50296226951286
    im: -131.94894832034336
    freq_hz: 67.26347223179837
    damping: 0.9500131199147768
  - re: -401.50296226951286
    im: 131.94894832034336
    freq_hz: 67.26347223179837
    damping: 0.9500131199147768
  - re: -843.4829495249138
    im: -352.1971029003573
    freq_hz: 145.47721967755527
    damping: 0.9227869568044363
  - re: -843.4829495249138
    im: 352.1971029003573
    freq_hz: 145.47721967755527
    damping: 0.9227869568044363
  - re: -2323.514163560371
    im: -152.03609677639548
    freq_hz: 370.5895780465056
    damping: 0.9978660663475466
  - re: -2323.514163560371
    im: 152.03609677639548
    freq_hz: 370.5895780465056
    damping: 0.9978660663475466
  - re: -37.23450346893026
    im: -2931.78789431968
    freq_hz: 466.6461652173653
    damping: 0.012699247786365497
  - re: -37.23450346893026
    im: 2931.78789431968
    freq_hz: 466.6461652173653
    damping: 0.012699247786365497
  loop_at_a_time:
    gain_margin_db: 18.086624724827594
    gain_margin_hz: 286.67279529461405
    phase_margin_deg: 53.673178184165806
    phase_margin_hz: 466.5825358432616
    gain_crossings:
    - freq_hz: 42.73447948012538
      phase_margin_deg: 72.67733276830705
    - freq_hz: 466.5825358432616
      phase_margin_deg: -53.673178184165806
    - freq_hz: 477.324711611397
      phase_margin_deg: -178.66863007272835
    phase_crossings:
    - freq_hz: 286.67279529461405
      gain_margin_db: 18.086624724827594
  simultaneous:
    gain_margin_db: 14.414456591199777
    gain_margin_hz: 286.672795294614
    phase_margin_deg: 26.678196104844574
    phase_margin_hz: 465.1392200875063
    gain_crossings:
    - freq_hz: -39.44231232734068
      phase_margin_deg: -73.59011901550434
    - freq_hz: 46.99595968395583
      phase_margin_deg: 70.76702247912357
    - freq_hz: 465.1392200875063
      phase_margin_deg: -26.678196104844574
    - freq_hz: 488.39276821269505
      phase_margin_deg: 150.85384957240097
    phase_crossings:
    - freq_hz: -286.67279529461405
      gain_margin_db: 26.46668351231134
    - freq_hz: 286.672795294614
      gain_margin_db: 14.414456591199777
  freq_range_hz:
  - 0.0005305164790109658
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 3.946628411461424
  loop_worst_at_hz: 20.0
  compensated_worst_pct: 0.2244816633023138
  compensated_worst_at_hz: 1.4059018106403733
robust:
  tolerances:
    A_pct: 5.0
    H_pct: 2.0
    K_pct: 0.0
  design_plants: 5
  samples_per_axis: 9
  samples: 81
  all_stable: true
  worst_checks:
  - requirement: stable
    kind: max
    limit: 0.0
    value: -3.373996505236629
    unit: 1/s
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: bandwidth_hz
    kind: min
    limit: 60.0
    value: 60.485857624564986
    unit: Hz
    met: true
    note: worst over the box at A×1.0500, H×1.0200, K×1.0000
  - requirement: gain_margin_db
    kind: min
    limit: 10.0
    value: 17.03557925143488
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: phase_margin_deg
    kind: min
    limit: 45.0
    value: 45.86803553694597
    unit: deg
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: cross_error_pct
    kind: max
    limit: 0.35
    value: 0.28871941111457305
    unit: '%'
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  - requirement: peak_db
    kind: max
    limit: 3.0
    value: 0.09863709863749805
    unit: dB
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  worst_band_cross_pct: 0.28871941111457305
  worst_band_cross_at:
    A_factor: 0.95
    H_factor: 1.02
    K_factor: 1.0
    freq_hz: 16.162957986691456
catalog_metrics:
  loop:
    K: 0.312
    T1: 0.015
    T2: 0.001
  met: false
  metrics:
    stable: true
    bandwidth_hz: 60.29307754702355
    bandwidth_above_range: false
    peak_db: 2.4842353338988357
    peak_hz: 20.985891450024322
    gain_margin_db: 17.409759620127346
    gain_margin_hz: 148.16518863250744
    phase_margin_deg: 48.990258354404716
    phase_margin_hz: 33.358138864812624
    simultaneous_gain_margin_db: 15.189372487356273
    simultaneous_gain_margin_hz: 148.16518863250744
    simultaneous_phase_margin_deg: 48.19843323505296
    simultaneous_phase_margin_hz: 35.5523509244601
    cross_error_pct:
      '20': 7.41290218562352
    overshoot_pct: 27.770969174338546
    settling_time_s: 0.03789509263500419
    peak_time_s: 0.013652032010005602
    poles:
    - re: -118.75715409605628
      im: -8.868327042752908
      freq_hz: 18.953415215825903
      damping: 0.9972233440088056
    - re: -118.75715409605628
      im: 8.868327042752908
      freq_hz: 18.953415215825903
      damping: 0.9972233440088056
    - re: -194.51514517090556
      im: -127.1462342055847
      freq_hz: 36.98505651423771
      damping: 0.8370420320506924
    - re: -194.51514517090556
      im: 127.1462342055847
      freq_hz: 36.98505651423771
      damping: 0.8370420320506924
    - re: -314.3458006270741
      im: -196.71001054219377
      freq_hz: 59.01797295819665
      damping: 0.8477025811343107
    - re: -314.3458006270741
      im: 196.71001054219377
      freq_hz: 59.01797295819665
      damping: 0.8477025811343107
    - re: -1355.0464849898663
      im: -66.38419095847401
      freq_hz: 215.92099170568613
      damping: 0.9988021289722322
    - re: -1355.0464849898663
      im: 66.38419095847401
      freq_hz: 215.92099170568613
      damping: 0.9988021289722322
    - re: -17.335415116096495
      im: -2987.952087579125
      freq_hz: 475.55534798566407
      damping: 0.005801673807188249
    - re: -17.335415116096495
      im: 2987.952087579125
      freq_hz: 475.55534798566407
      damping: 0.005801673807188249
    loop_at_a_time:
      gain_margin_db: 17.409759620127346
      gain_margin_hz: 148.16518863250744
      phase_margin_deg: 48.990258354404716
      phase_margin_hz: 33.358138864812624
      gain_crossings:
      - freq_hz: 33.358138864812624
        phase_margin_deg: 48.990258354404716
      - freq_hz: 475.5165705273608
        phase_margin_deg: -108.53510966371346
      - freq_hz: 477.45334579111284
        phase_margin_deg: -179.35115583227537
      phase_crossings:
      - freq_hz: 148.16518863250744
        gain_margin_db: 17.409759620127346
    simultaneous:
      gain_margin_db: 15.189372487356273
      gain_margin_hz: 148.16518863250744
      phase_margin_deg: 48.19843323505296
      phase_margin_hz: 35.5523509244601
      gain_crossings:
      - freq_hz: -31.527867133181097
        phase_margin_deg: -48.99001607041566
      - freq_hz: 35.5523509244601
        phase_margin_deg: 48.19843323505296
      - freq_hz: 474.08712771362644
        phase_margin_deg: -54.16744680531053
      - freq_hz: 480.71375066085227
        phase_margin_deg: 125.3729704598205
      phase_crossings:
      - freq_hz: -148.16518863250747
        gain_margin_db: 20.763898914333573
      - freq_hz: 148.16518863250744
        gain_margin_db: 15.189372487356273
    freq_range_hz:
    - 0.010610329539459692
    - 477464.829275686
search_record:
  convex_solves: 166
  clarabel_iterations: 1201
  outer_iterations: 17
  evaluations: 1054
  grid_refinements: 4
  grid_points: 4776

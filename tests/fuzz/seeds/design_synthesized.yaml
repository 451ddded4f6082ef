generated_by: dtg-synth 0.1.0 from specs/mg4_comp.yaml; regenerate with `dtg-synth specs/mg4_comp.yaml`
name: mg4_comp
gyro: MG-4
loop:
  K: 0.4090575279772679
  T1: 0.29999999984836334
  T2: 0.0005164066345309188
compensator:
  num:
  - -8.084177431051654e-8
  - 0.0003373129078443899
  - -6.454206488390171e-6
  den:
  - 2.9762752905452683e-6
  - 0.0034503769594322695
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - -0.020301546679461303
  - 0.05130702157371289
  - -0.031005495375381584
  a:
  - 1.0
  - -1.8873359069838143
  - 0.8905092064476043
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 0.2
  cross_error_at_hz: 20.0
  peak_db: 3.0
  cross_error_band_hz:
  - 0.1
  - 20.0
status: met
objective:
  name: min_cross_error
  value: 3.913161052562586
  unit: '%'
implied_amplifier_gain_a_per_v: 5.244327281759845
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.374955808883319
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.699314551199144
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 17.87480395421062
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 307.7 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.9803858860962
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 465.0 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.2
  value: 0.0006483253535330614
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 12.12 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.09661935162674809
  unit: dB
  met: true
  note: max |main| (compensated outputs), at 2.252 Hz
metrics:
  stable: true
  bandwidth_hz: 60.699314551199144
  bandwidth_above_range: false
  peak_db: 0.09661935162674809
  peak_hz: 2.251815356275164
  gain_margin_db: 17.87480395421062
  gain_margin_hz: 307.6659632920741
  phase_margin_deg: 45.9803858860962
  phase_margin_hz: 464.9716991123047
  simultaneous_gain_margin_db: 14.036814422675906
  simultaneous_gain_margin_hz: 307.66596329207414
  simultaneous_phase_margin_deg: 22.854523740069112
  simultaneous_phase_margin_hz: 463.77693931584804
  cross_error_pct:
    '20': 0.000646205487993821
  overshoot_pct: 1.201264601755847
  settling_time_s: 0.009574395553671084
  peak_time_s: 0.02180687448871381
  loop_cross_error_pct:
    '20': 3.9131610525625846
  loop_bandwidth_hz: 60.030018460872206
  loop_peak_db: 0.09681782617780235
  loop_peak_hz: 2.273705120029341
  loop_overshoot_pct: 1.2401182874784755
  loop_settling_time_s: 0.009554533918171937
  poles:
  - re: -3.374955808883319
    im: -0.00004800671117959509
    freq_hz: 0.537140899754827
    damping: 0.9999999998988333
  - re: -3.374955808883319
    im: 0.00004800671117959509
    freq_hz: 0.537140899754827
    damping: 0.9999999998988333
  - re: -391.1951189024293
    im: -105.84305911526647
    freq_hz: 64.49927098946033
    damping: 0.9652921022458878
  - re: -391.1951189024293
    im: 105.84305911526647
    freq_hz: 64.49927098946033
    damping: 0.9652921022458878
  - re: -974.6234262687585
    im: -347.6754353265568
    freq_hz: 164.69030456063055
    damping: 0.9418656207944923
  - re: -974.6234262687585
    im: 347.6754353265568
    freq_hz: 164.69030456063055
    damping: 0.9418656207944923
  - re: -2467.6179662325085
    im: -163.2861297798884
    freq_hz: 393.5924842731926
    damping: 0.9978178260021777
  - re: -2467.6179662325085
    im: 163.2861297798884
    freq_hz: 393.5924842731926
    damping: 0.9978178260021777
  - re: -36.105467359170376
    im: -2921.453705561862
    freq_hz: 464.99930578628414
    damping: 0.012357789638284109
  - re: -36.105467359170376
    im: 2921.453705561862
    freq_hz: 464.99930578628414
    damping: 0.012357789638284109
  loop_at_a_time:
    gain_margin_db: 17.87480395421062
    gain_margin_hz: 307.6659632920741
    phase_margin_deg: 45.9803858860962
    phase_margin_hz: 464.9716991123047
    gain_crossings:
    - freq_hz: 42.7578116574395
      phase_margin_deg: 73.80102196352424
    - freq_hz: 464.9716991123047
      phase_margin_deg: -45.9803858860962
    - freq_hz: 477.29386524092894
      phase_margin_deg: -178.70363516791141
    phase_crossings:
    - freq_hz: 307.6659632920741
      gain_margin_db: 17.87480395421062
  simultaneous:
    gain_margin_db: 14.036814422675906
    gain_margin_hz: 307.66596329207414
    phase_margin_deg: 22.854523740069112
    phase_margin_hz: 463.77693931584804
    gain_crossings:
    - freq_hz: -39.447527053730276
      phase_margin_deg: -74.64171713996018
    - freq_hz: 47.05347077040829
      phase_margin_deg: 71.99301163709825
    - freq_hz: 463.77693931584804
      phase_margin_deg: -22.854523740069112
    - freq_hz: 489.48396445974873
      phase_margin_deg: 154.32992736265984
    phase_crossings:
    - freq_hz: -307.6659632920741
      gain_margin_db: 27.33695892535269
    - freq_hz: 307.66596329207414
      gain_margin_db: 14.036814422675906
  freq_range_hz:
  - 0.000530516477241137
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 3.913161052562586
  loop_worst_at_hz: 20.000000000000004
  compensated_worst_pct: 0.0006483253535330614
  compensated_worst_at_hz: 12.121458513947024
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
  convex_solves: 239
  clarabel_iterations: 1925
  outer_iterations: 17
  evaluations: 1283
  grid_refinements: 4
  grid_points: 4299

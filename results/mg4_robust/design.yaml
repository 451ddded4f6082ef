generated_by: dtg-synth 0.1.0 from specs/mg4_robust.yaml; regenerate with `dtg-synth specs/mg4_robust.yaml`
name: mg4_robust
gyro: MG-4
loop:
  K: 0.40999920974144843
  T1: 0.29999999880980477
  T2: 0.0005541533281171377
compensator:
  num:
  - 1.3079528318557192e-6
  - 0.00036070007277603166
  - 0.0022140852750526904
  den:
  - 0.000012730836991505559
  - 0.007136059694679006
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - 0.10129711165156198
  - -0.19983702221926497
  - 0.09854160198221731
  a:
  - 1.0
  - -1.9447212962748033
  - 0.9454852300461877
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
  value: 3.9466356997136125
  unit: '%'
implied_amplifier_gain_a_per_v: 5.256400124890365
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.374846950958901
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 62.13816644483998
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.08655950414911
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 286.7 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 53.67316000430719
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 466.6 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.35
  value: 0.22462006400393547
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 1.405 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.09689849859594435
  unit: dB
  met: true
  note: max |main| (compensated outputs), at 2.312 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 62.13816644483998
  unit: Hz
  sensitivity: 0.013791564999805231
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.08274938999883139
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.29999999880980477
  unit: s
  sensitivity: -0.08784207011325618
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.008372243496878564
metrics:
  stable: true
  bandwidth_hz: 62.13816644483998
  bandwidth_above_range: false
  peak_db: 0.09689849859594435
  peak_hz: 2.3120624978888866
  gain_margin_db: 18.08655950414911
  gain_margin_hz: 286.67279529455124
  phase_margin_deg: 53.67316000430719
  phase_margin_hz: 466.582452827449
  simultaneous_gain_margin_db: 14.414394631442049
  simultaneous_gain_margin_hz: 286.6727952945513
  simultaneous_phase_margin_deg: 26.67818576339789
  simultaneous_phase_margin_hz: 465.13912606483103
  cross_error_pct:
    '20': 0.0072221099791393364
  overshoot_pct: 1.2060575144065
  settling_time_s: 0.009199146141092029
  peak_time_s: 0.01966724027757656
  loop_cross_error_pct:
    '20': 3.9466356997136116
  loop_bandwidth_hz: 61.65381005944521
  loop_peak_db: 0.0971076737501226
  loop_peak_hz: 2.3368817034141247
  loop_overshoot_pct: 1.2639766875024216
  loop_settling_time_s: 0.009176744759021017
  poles:
  - re: -3.374846950958901
    im: -0.00004787632575145829
    freq_hz: 0.5371235744777682
    damping: 0.9999999998993756
  - re: -3.374846950958901
    im: 0.00004787632575145829
    freq_hz: 0.5371235744777682
    damping: 0.9999999998993756
  - re: -401.5058571593953
    im: -131.9529018485842
    freq_hz: 67.26410638848374
    damping: 0.9500110129792314
  - re: -401.5058571593953
    im: 131.9529018485842
    freq_hz: 67.26410638848374
    damping: 0.9500110129792314
  - re: -843.4781859506247
    im: -352.2020618728465
    freq_hz: 145.47682417796122
    damping: 0.9227842540747726
  - re: -843.4781859506247
    im: 352.2020618728465
    freq_hz: 145.47682417796122
    damping: 0.9227842540747726
  - re: -2323.515741253541
    im: -152.03658334621213
    freq_hz: 370.5898336647226
    damping: 0.9978660556211918
  - re: -2323.515741253541
    im: 152.03658334621213
    freq_hz: 370.5898336647226
    damping: 0.9978660556211918
  - re: -37.23479476337734
    im: -2931.7873754456273
    freq_hz: 466.64608323140584
    damping: 0.012699349366798434
  - re: -37.23479476337734
    im: 2931.7873754456273
    freq_hz: 466.64608323140584
    damping: 0.012699349366798434
  loop_at_a_time:
    gain_margin_db: 18.08655950414911
    gain_margin_hz: 286.67279529455124
    phase_margin_deg: 53.67316000430719
    phase_margin_hz: 466.582452827449
    gain_crossings:
    - freq_hz: 42.734773900123955
      phase_margin_deg: 72.67722773481302
    - freq_hz: 466.582452827449
      phase_margin_deg: -53.67316000430719
    - freq_hz: 477.3247096091619
      phase_margin_deg: -178.66862036393394
    phase_crossings:
    - freq_hz: 286.67279529455124
      gain_margin_db: 18.08655950414911
  simultaneous:
    gain_margin_db: 14.414394631442049
    gain_margin_hz: 286.6727952945513
    phase_margin_deg: 26.67818576339789
    phase_margin_hz: 465.13912606483103
    gain_crossings:
    - freq_hz: -39.4425650044514
      phase_margin_deg: -73.5900250019489
    - freq_hz: 46.996315148241194
      phase_margin_deg: 70.76688924216786
    - freq_hz: 465.13912606483103
      phase_margin_deg: -26.67818576339789
    - freq_hz: 488.39284205828
      phase_margin_deg: 150.85384201096585
    phase_crossings:
    - freq_hz: -286.67279529455124
      gain_margin_db: 26.466621552550038
    - freq_hz: 286.6727952945513
      gain_margin_db: 14.414394631442049
  freq_range_hz:
  - 0.0005305164790777117
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 3.9466356997136125
  loop_worst_at_hz: 20.000000000000004
  compensated_worst_pct: 0.22462006400393547
  compensated_worst_at_hz: 1.405067494197307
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
    value: -3.373996208451042
    unit: 1/s
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: bandwidth_hz
    kind: min
    limit: 60.0
    value: 60.48641659949771
    unit: Hz
    met: true
    note: worst over the box at A×1.0500, H×1.0200, K×1.0000
  - requirement: gain_margin_db
    kind: min
    limit: 10.0
    value: 17.035513052530437
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: phase_margin_deg
    kind: min
    limit: 45.0
    value: 45.86801128940613
    unit: deg
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: cross_error_pct
    kind: max
    limit: 0.35
    value: 0.2887218280322845
    unit: '%'
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  - requirement: peak_db
    kind: max
    limit: 3.0
    value: 0.09863647873829215
    unit: dB
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  worst_band_cross_pct: 0.2887218280322845
  worst_band_cross_at:
    A_factor: 0.95
    H_factor: 1.02
    K_factor: 1.0
    freq_hz: 16.153594573478784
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
  convex_solves: 149
  clarabel_iterations: 1093
  outer_iterations: 17
  evaluations: 1014
  grid_refinements: 0
  grid_points: 862

generated_by: dtg-synth 0.1.0 from specs/mg4_robust.yaml; regenerate with `dtg-synth specs/mg4_robust.yaml`
name: mg4_robust
gyro: MG-4
loop:
  K: 0.3699789753062071
  T1: 0.10402074518541347
  T2: 0.0007800465097289815
compensator:
  num:
  - -1.4806732304519578e-7
  - 0.00035468179730689973
  - -0.00008274954285445598
  den:
  - 3.5989015244871596e-6
  - 0.003794154200602374
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - -0.0343787087080078
  - 0.07811281976431471
  - -0.04373432932894887
  a:
  - 1.0
  - -1.8972819309676732
  - 0.8999196813941057
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 0.35
  cross_error_at_hz: 20.0
  peak_db: 3.0
  simultaneous_phase_margin_deg: 40.0
  disk_margin_deg: 40.0
  sensitivity_peak_db: 4.5
  complementary_peak_db: 4.5
  min_decay_rate_per_s: 10.0
  cross_error_band_hz:
  - 0.1
  - 20.0
status: met
objective:
  name: min_cross_error
  value: 4.239276015507699
  unit: '%'
implied_amplifier_gain_a_per_v: 4.743320196233425
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.01367848744452
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 62.25556962821546
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.274222741035917
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 202.5 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 66.83105790958817
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 38.09 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.35
  value: 0.03967421124409636
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 11.27 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.30501057100628304
  unit: dB
  met: true
  note: max |main| (compensated outputs), at 5.597 Hz
- requirement: simultaneous_phase_margin_deg
  kind: min
  limit: 40.0
  value: 43.35875555795758
  unit: deg
  met: true
  note: simultaneous, minimum over gain crossovers, at 471.2 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 43.35600138681262
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7950, at 471.1 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.3022493748830795
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 468.6 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.241631636987443
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.9 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.01367848744452
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 62.25556962821546
  unit: Hz
  sensitivity: 0.014998523994975844
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.08999114396985507
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.01367848744452
  unit: 1/s
  sensitivity: 0.03130754971415462
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.03130754971415462
metrics:
  stable: true
  bandwidth_hz: 62.25556962821546
  bandwidth_above_range: false
  peak_db: 0.30501057100628304
  peak_hz: 5.597293978945113
  gain_margin_db: 18.274222741035917
  gain_margin_hz: 202.4968217745682
  phase_margin_deg: 66.83105790958817
  phase_margin_hz: 38.08614823706062
  simultaneous_gain_margin_db: 15.412032940041964
  simultaneous_phase_margin_deg: 43.35875555795758
  disk_margin_db: 7.307970297977018
  disk_margin_deg: 43.35600138681262
  sensitivity_peak_db: 3.3022493748830795
  complementary_peak_db: 3.241631636987443
  min_damping: 0.009346611875451372
  min_decay_rate_per_s: 10.01367848744452
  simultaneous_gain_margin_hz: 202.49682177456816
  simultaneous_phase_margin_hz: 471.1836403536314
  disk_margin_alpha: 0.7950072695458549
  disk_margin_hz: 471.1209272555419
  sensitivity_peak_hz: 468.6103900462627
  complementary_peak_hz: 472.9238187655722
  cross_error_pct:
    '20': 0.007805240675397503
  overshoot_pct: 4.343879046003973
  settling_time_s: 0.07733873732713761
  peak_time_s: 0.013219344806316619
  loop_cross_error_pct:
    '20': 4.2392760155076985
  loop_bandwidth_hz: 61.58703711647986
  loop_peak_db: 0.30628731305409285
  loop_peak_hz: 5.675474798051968
  loop_overshoot_pct: 4.4623603254583255
  loop_settling_time_s: 0.07733661613796709
  poles:
  - re: -10.01367848744452
    im: -0.0014509291464936361
    freq_hz: 1.593726446539498
    damping: 0.9999999895027603
  - re: -10.01367848744452
    im: 0.0014509291464936361
    freq_hz: 1.593726446539498
    damping: 0.9999999895027603
  - re: -337.83905754186935
    im: -205.90174018003495
    freq_hz: 62.9680105580701
    damping: 0.8539059039781696
  - re: -337.83905754186935
    im: 205.90174018003495
    freq_hz: 62.9680105580701
    damping: 0.8539059039781696
  - re: -471.9089437816646
    im: -332.79422527064145
    freq_hz: 91.90423481521408
    damping: 0.8172272065932473
  - re: -471.9089437816646
    im: 332.79422527064145
    freq_hz: 91.90423481521408
    damping: 0.8172272065932473
  - re: -1716.4069415742965
    im: -99.07752183290636
    freq_hz: 273.6293845716285
    damping: 0.9983381336637177
  - re: -1716.4069415742965
    im: 99.07752183290636
    freq_hz: 273.6293845716285
    damping: 0.9983381336637177
  - re: -27.781059890624228
    im: -2972.1835858131535
    freq_hz: 473.0583728995711
    damping: 0.009346611875451372
  - re: -27.781059890624228
    im: 2972.1835858131535
    freq_hz: 473.0583728995711
    damping: 0.009346611875451372
  loop_at_a_time:
    gain_margin_db: 18.274222741035917
    gain_margin_hz: 202.4968217745682
    phase_margin_deg: 66.83105790958817
    phase_margin_hz: 38.08614823706062
    gain_crossings:
    - freq_hz: 38.08614823706062
      phase_margin_deg: 66.83105790958817
    - freq_hz: 472.97541996039297
      phase_margin_deg: -87.03288404780454
    - freq_hz: 477.42633436889616
      phase_margin_deg: -178.98167796491367
    phase_crossings:
    - freq_hz: 202.4968217745682
      gain_margin_db: 18.274222741035917
  simultaneous:
    gain_margin_db: 15.412032940041964
    gain_margin_hz: 202.49682177456816
    phase_margin_deg: 43.35875555795758
    phase_margin_hz: 471.1836403536314
    gain_crossings:
    - freq_hz: -35.498695980551254
      phase_margin_deg: -67.79235964828234
    - freq_hz: 41.310119354039564
      phase_margin_deg: 64.98717534003127
    - freq_hz: 471.1836403536314
      phase_margin_deg: -43.35875555795758
    - freq_hz: 483.3302249204973
      phase_margin_deg: 135.5916535078054
    phase_crossings:
    - freq_hz: -202.49682177456816
      gain_margin_db: 23.276078002097563
    - freq_hz: 202.49682177456816
      gain_margin_db: 15.412032940041964
  freq_range_hz:
  - 0.0015300307915330448
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 4.239276015507699
  loop_worst_at_hz: 20.000000000000004
  compensated_worst_pct: 0.03967421124409636
  compensated_worst_at_hz: 11.269227202763636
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
    value: -10.005000003156141
    unit: 1/s
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: bandwidth_hz
    kind: min
    limit: 60.0
    value: 60.68581126792209
    unit: Hz
    met: true
    note: worst over the box at A×1.0500, H×1.0200, K×1.0000
  - requirement: gain_margin_db
    kind: min
    limit: 10.0
    value: 17.76703760519178
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: phase_margin_deg
    kind: min
    limit: 45.0
    value: 66.4767615890479
    unit: deg
    met: true
    note: loop-at-a-time, minimum over gain crossovers, at 38.81 Hz
  - requirement: cross_error_pct
    kind: max
    limit: 0.35
    value: 0.310658265810637
    unit: '%'
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: peak_db
    kind: max
    limit: 3.0
    value: 0.30967849482861143
    unit: dB
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  - requirement: simultaneous_phase_margin_deg
    kind: min
    limit: 40.0
    value: 40.28353588430912
    unit: deg
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: disk_margin_deg
    kind: min
    limit: 40.0
    value: 40.27927044464243
    unit: deg
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: sensitivity_peak_db
    kind: max
    limit: 4.5
    value: 3.8313945483480754
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: complementary_peak_db
    kind: max
    limit: 4.5
    value: 3.7563812309749975
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: min_decay_rate_per_s
    kind: min
    limit: 10.0
    value: 10.005000003156141
    unit: 1/s
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  worst_band_cross_pct: 0.310658265810637
  worst_band_cross_at:
    A_factor: 1.05
    H_factor: 0.98
    K_factor: 1.0
    freq_hz: 20.0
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
    simultaneous_phase_margin_deg: 48.19843323505296
    disk_margin_db: 8.08032226961098
    disk_margin_deg: 46.9472165979365
    sensitivity_peak_db: 3.598347963577071
    complementary_peak_db: 2.525966548509307
    min_damping: 0.005801673807188249
    min_decay_rate_per_s: 17.335415116096495
    simultaneous_gain_margin_hz: 148.16518863250744
    simultaneous_phase_margin_hz: 35.5523509244601
    disk_margin_alpha: 0.8685295529588655
    disk_margin_hz: 46.68720895494831
    sensitivity_peak_hz: 63.73219662583137
    complementary_peak_hz: -20.405279455341525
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
  convex_solves: 103
  clarabel_iterations: 715
  outer_iterations: 12
  evaluations: 623
  grid_refinements: 0
  grid_points: 862

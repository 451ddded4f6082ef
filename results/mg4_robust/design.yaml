generated_by: dtg-synth 0.1.0 from specs/mg4_robust.yaml; regenerate with `dtg-synth specs/mg4_robust.yaml`
name: mg4_robust
gyro: MG-4
loop:
  K: 0.37462060041362066
  T1: 0.2999999999256366
  T2: 0.0007811284668619958
compensator:
  num:
  - -2.455151402297497e-7
  - 0.00034180668488722674
  - -0.000016421950523785662
  den:
  - 2.842379553676104e-6
  - 0.0033718716189535475
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - -0.07580118913812134
  - 0.16294493974675822
  - -0.08714380510373206
  a:
  - 1.0
  - -1.8847883666503304
  - 0.8881067967651051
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
  cross_error_band_hz:
  - 0.1
  - 20.0
status: met
objective:
  name: min_cross_error
  value: 4.0493518447499675
  unit: '%'
implied_amplifier_gain_a_per_v: 4.802828210431034
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.378803869398078
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 62.366588113492355
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.223398096764992
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 203.2 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 68.08457954365316
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 38.51 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.35
  value: 0.019888800141439136
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 11.99 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.10843908901205904
  unit: dB
  met: true
  note: max |main| (compensated outputs), at 2.613 Hz
- requirement: simultaneous_phase_margin_deg
  kind: min
  limit: 40.0
  value: 43.289237133834035
  unit: deg
  met: true
  note: simultaneous, minimum over gain crossovers, at 471.1 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 43.286416275365156
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7936, at 471.1 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.3138465389589062
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 468.5 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.2524998582599878
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.9 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 62.366588113492355
  unit: Hz
  sensitivity: 0.01565932671213531
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.09395596027281186
- constraint: simultaneous_phase_margin_deg
  kind: min
  limit: 40.0
  value: 43.289237133834035
  unit: deg
  sensitivity: 0.005336398420708534
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.021345593682834136
- constraint: disk_margin_deg
  kind: min
  limit: 40.0
  value: 43.286416275365156
  unit: deg
  sensitivity: 0.005313328131852944
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.021253312527411777
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.2999999999256366
  unit: s
  sensitivity: -0.10116149674107838
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.009641720443666811
metrics:
  stable: true
  bandwidth_hz: 62.366588113492355
  bandwidth_above_range: false
  peak_db: 0.10843908901205904
  peak_hz: 2.6132871968307114
  gain_margin_db: 18.223398096764992
  gain_margin_hz: 203.21881405307496
  phase_margin_deg: 68.08457954365316
  phase_margin_hz: 38.506802230252
  simultaneous_gain_margin_db: 15.354771317225946
  simultaneous_phase_margin_deg: 43.289237133834035
  disk_margin_db: 7.293470437279356
  disk_margin_deg: 43.286416275365156
  sensitivity_peak_db: 3.3138465389589062
  complementary_peak_db: 3.2524998582599878
  min_damping: 0.009437379421607996
  min_decay_rate_per_s: 3.378803869398078
  simultaneous_gain_margin_hz: 203.21881405307494
  simultaneous_phase_margin_hz: 471.11730199333493
  disk_margin_alpha: 0.7936012190528968
  disk_margin_hz: 471.05320798423827
  sensitivity_peak_hz: 468.5251022866747
  complementary_peak_hz: 472.8706879193026
  cross_error_pct:
    '20': 0.007607754182276825
  overshoot_pct: 2.010433031627934
  settling_time_s: 0.013214591801163392
  peak_time_s: 0.012901815313807736
  loop_cross_error_pct:
    '20': 4.049351844749966
  loop_bandwidth_hz: 61.62536917867326
  loop_peak_db: 0.10871102739787608
  loop_peak_hz: 2.6545843427458635
  loop_overshoot_pct: 2.136121413125103
  loop_settling_time_s: 0.014528187780563846
  poles:
  - re: -3.378803869398078
    im: -0.00005262467759569996
    freq_hz: 0.5377533376179506
    damping: 0.9999999998787106
  - re: -3.378803869398078
    im: 0.00005262467759569996
    freq_hz: 0.5377533376179506
    damping: 0.9999999998787106
  - re: -342.2852647525138
    im: -218.69774251799737
    freq_hz: 64.64667397912133
    damping: 0.8426789574738939
  - re: -342.2852647525138
    im: 218.69774251799737
    freq_hz: 64.64667397912133
    damping: 0.8426789574738939
  - re: -469.3126535726292
    im: -346.45981390610694
    freq_hz: 92.84188292656393
    damping: 0.8045229837781209
  - re: -469.3126535726292
    im: 346.45981390610694
    freq_hz: 92.84188292656393
    damping: 0.8045229837781209
  - re: -1717.3737218282056
    im: -99.6261780945212
    freq_hz: 273.7880400625063
    damping: 0.998321610040684
  - re: -1717.3737218282056
    im: 99.6261780945212
    freq_hz: 273.7880400625063
    damping: 0.998321610040684
  - re: -28.047857724647866
    im: -2971.8640540817405
    freq_hz: 473.00791889273364
    damping: 0.009437379421607996
  - re: -28.047857724647866
    im: 2971.8640540817405
    freq_hz: 473.00791889273364
    damping: 0.009437379421607996
  loop_at_a_time:
    gain_margin_db: 18.223398096764992
    gain_margin_hz: 203.21881405307496
    phase_margin_deg: 68.08457954365316
    phase_margin_hz: 38.506802230252
    gain_crossings:
    - freq_hz: 38.506802230252
      phase_margin_deg: 68.08457954365316
    - freq_hz: 472.9234265146778
      phase_margin_deg: -86.89706430341965
    - freq_hz: 477.42554702807115
      phase_margin_deg: -178.97238036026482
    phase_crossings:
    - freq_hz: 203.21881405307496
      gain_margin_db: 18.223398096764992
  simultaneous:
    gain_margin_db: 15.354771317225946
    gain_margin_hz: 203.21881405307494
    phase_margin_deg: 43.289237133834035
    phase_margin_hz: 471.11730199333493
    gain_crossings:
    - freq_hz: -35.864261557549526
      phase_margin_deg: -69.18654185601912
    - freq_hz: 41.80623022453173
      phase_margin_deg: 66.08248347878674
    - freq_hz: 471.11730199333493
      phase_margin_deg: -43.289237133834035
    - freq_hz: 483.3879159772359
      phase_margin_deg: 135.64837019343176
    phase_crossings:
    - freq_hz: -203.21881405307496
      gain_margin_db: 23.25087109147678
    - freq_hz: 203.21881405307494
      gain_margin_db: 15.354771317225946
  freq_range_hz:
  - 0.0005305164771044878
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 4.0493518447499675
  loop_worst_at_hz: 20.000000000000004
  compensated_worst_pct: 0.019888800141439136
  compensated_worst_at_hz: 11.99048392311808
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
    value: -3.377869891557938
    unit: 1/s
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: bandwidth_hz
    kind: min
    limit: 60.0
    value: 60.75337915778652
    unit: Hz
    met: true
    note: worst over the box at A×1.0500, H×1.0200, K×1.0000
  - requirement: gain_margin_db
    kind: min
    limit: 10.0
    value: 17.712981229035204
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: phase_margin_deg
    kind: min
    limit: 45.0
    value: 67.6979170904535
    unit: deg
    met: true
    note: loop-at-a-time, minimum over gain crossovers, at 39.24 Hz
  - requirement: cross_error_pct
    kind: max
    limit: 0.35
    value: 0.29767033022795886
    unit: '%'
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  - requirement: peak_db
    kind: max
    limit: 3.0
    value: 0.11028927103219632
    unit: dB
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  - requirement: simultaneous_phase_margin_deg
    kind: min
    limit: 40.0
    value: 40.20589192134554
    unit: deg
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: disk_margin_deg
    kind: min
    limit: 40.0
    value: 40.20152069723914
    unit: deg
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: sensitivity_peak_db
    kind: max
    limit: 4.5
    value: 3.8458257032440124
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: complementary_peak_db
    kind: max
    limit: 4.5
    value: 3.7698998281860114
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  worst_band_cross_pct: 0.29767033022795886
  worst_band_cross_at:
    A_factor: 0.95
    H_factor: 1.02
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
  convex_solves: 98
  clarabel_iterations: 681
  outer_iterations: 12
  evaluations: 602
  grid_refinements: 0
  grid_points: 862

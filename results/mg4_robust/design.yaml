generated_by: dtg-synth 0.1.0 from specs/mg4_robust.yaml; regenerate with `dtg-synth specs/mg4_robust.yaml`
name: mg4_robust
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.5549043787117318
    T1: 0.05131121791601476
    T2: 0.0007831731901646545
  num:
  - 0.028472819498628454
  - 0.5549043787117318
  den:
  - 3.1472261232888684e-8
  - 0.00008037114045303811
  - 0.05131121791601476
  - 0.0
  implied_amplifier_gain_a_per_v: 7.114158701432459
loop:
  K: 0.5549043787117318
  T1: 0.05131121791601476
  T2: 0.0007831731901646545
compensator:
  num:
  - 2.4276709561445387e-6
  - 0.00036368968901457374
  - 0.0013850485787007996
  den:
  - 0.00002002535722087386
  - 0.00894994016088909
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - 0.11945380167158777
  - -0.23713069540886203
  - 0.11767757018397366
  a:
  - 1.0
  - -1.9558008127248543
  - 0.9562892047638001
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 0.35
  cross_error_at_hz: 20.0
  peak_db: 3.0
  disk_margin_deg: 40.0
  sensitivity_peak_db: 4.5
  complementary_peak_db: 4.5
  settling_time_s: 0.2
  settling_band_pct: 0.1
  cross_error_band_hz:
  - 0.1
  - 20.0
status: met
objective:
  name: min_cross_error
  value: 4.7459765066864845
  unit: '%'
implied_amplifier_gain_a_per_v: 7.114158701432459
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -20.599225445101357
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 100.98814721978457
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 14.502853670816297
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 200.1 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 57.07564058113083
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 55.28 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.35
  value: 0.1556259027498985
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 3.796 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.594635647924959
  unit: dB
  met: true
  note: max |main| (compensated outputs), at 36.44 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 43.423417627383216
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7964, at 467.8 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 4.305389102472993
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 114.1 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.2168255632692566
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 470.6 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19899752904480683
  unit: s
  met: true
  note: main-channel unit step (compensated outputs) to ±0.1000 %
active_constraints:
- constraint: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 4.305389102472993
  unit: dB
  sensitivity: -0.04239795096533826
  sensitivity_unit: '% per dB'
  relaxed_limit: 4.95
  objective_change: -0.019079077934402215
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19899752904480683
  unit: s
  sensitivity: -3.569234823865054
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.0713846964773011
metrics:
  stable: true
  bandwidth_hz: 100.98814721978457
  bandwidth_above_range: false
  peak_db: 0.594635647924959
  peak_hz: 36.43790936055373
  gain_margin_db: 14.502853670816297
  gain_margin_hz: 200.09227163185432
  phase_margin_deg: 57.07564058113083
  phase_margin_hz: 55.27877335978984
  simultaneous_gain_margin_db: 11.79406772149128
  simultaneous_phase_margin_deg: 43.43013545616395
  disk_margin_db: 7.322034084739335
  disk_margin_deg: 43.423417627383216
  sensitivity_peak_db: 4.305389102472993
  complementary_peak_db: 3.2168255632692566
  min_damping: 0.014445947467038972
  min_decay_rate_per_s: 20.599225445101357
  simultaneous_gain_margin_hz: 200.09227163185432
  simultaneous_phase_margin_hz: 467.93167395897007
  disk_margin_alpha: 0.7963701429318537
  disk_margin_hz: 467.77886275837
  sensitivity_peak_hz: 114.14711956078578
  complementary_peak_hz: 470.6023206018757
  cross_error_pct:
    '20': 0.006818544073784237
  overshoot_pct: 12.652479272723216
  settling_time_s: 0.05367669890912647
  settling_time_0p1_pct_s: 0.19899752904480683
  peak_time_s: 0.007662903198930647
  loop_cross_error_pct:
    '20': 4.7459765066864845
  loop_bandwidth_hz: 99.64595458561531
  loop_peak_db: 0.6104907593143906
  loop_peak_hz: 35.32418746156771
  loop_overshoot_pct: 12.521252343004585
  loop_settling_time_s: 0.05366907326182519
  loop_settling_time_0p1_pct_s: 0.19899314232756107
  poles:
  - re: -20.599225445101357
    im: -0.00852818261590691
    freq_hz: 3.2784688344172204
    damping: 0.9999999142999353
  - re: -20.599225445101357
    im: 0.00852818261590691
    freq_hz: 3.2784688344172204
    damping: 0.9999999142999353
  - re: -316.90491163403044
    im: -374.1202277910687
    freq_hz: 78.03376238671233
    damping: 0.6463482169000825
  - re: -316.90491163403044
    im: 374.1202277910687
    freq_hz: 78.03376238671233
    damping: 0.6463482169000825
  - re: -383.4802445802182
    im: -534.4096335941464
    freq_hz: 104.68606228361188
    damping: 0.5830076628317803
  - re: -383.4802445802182
    im: 534.4096335941464
    freq_hz: 104.68606228361188
    damping: 0.5830076628317803
  - re: -1789.9848351869214
    im: -118.90543531754898
    freq_hz: 285.51279901898965
    damping: 0.9978009236657102
  - re: -1789.9848351869214
    im: 118.90543531754898
    freq_hz: 285.51279901898965
    damping: 0.9978009236657102
  - re: -42.74434883326784
    im: -2958.60750133184
    freq_hz: 470.9261487750164
    damping: 0.014445947467038972
  - re: -42.74434883326784
    im: 2958.60750133184
    freq_hz: 470.9261487750164
    damping: 0.014445947467038972
  loop_at_a_time:
    gain_margin_db: 14.502853670816297
    gain_margin_hz: 200.09227163185432
    phase_margin_deg: 57.07564058113083
    phase_margin_hz: 55.27877335978984
    gain_crossings:
    - freq_hz: 55.27877335978984
      phase_margin_deg: 57.07564058113083
    - freq_hz: 470.72379012215845
      phase_margin_deg: -87.35292940679676
    - freq_hz: 477.37934794645514
      phase_margin_deg: -178.46620188445272
    phase_crossings:
    - freq_hz: 200.09227163185432
      gain_margin_db: 14.502853670816297
  simultaneous:
    gain_margin_db: 11.79406772149128
    gain_margin_hz: 200.09227163185432
    phase_margin_deg: 43.43013545616395
    phase_margin_hz: 467.93167395897007
    gain_crossings:
    - freq_hz: -50.28859198875018
      phase_margin_deg: -58.67200206529094
    - freq_hz: 61.97951607023704
      phase_margin_deg: 53.21264728340873
    - freq_hz: 467.93167395897007
      phase_margin_deg: -43.43013545616395
    - freq_hz: 486.07007860547475
      phase_margin_deg: 135.01242160438272
    phase_crossings:
    - freq_hz: -200.09227163185432
      gain_margin_db: 19.551715920795672
    - freq_hz: 200.09227163185432
      gain_margin_db: 11.79406772149128
  freq_range_hz:
  - 0.0031017572678239125
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 4.7459765066864845
  loop_worst_at_hz: 20.0
  compensated_worst_pct: 0.1556259027498985
  compensated_worst_at_hz: 3.7956269628335444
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
    value: -20.5744445739132
    unit: 1/s
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: bandwidth_hz
    kind: min
    limit: 60.0
    value: 98.85884233234592
    unit: Hz
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  - requirement: gain_margin_db
    kind: min
    limit: 10.0
    value: 13.976659406579184
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: phase_margin_deg
    kind: min
    limit: 45.0
    value: 56.60643771524032
    unit: deg
    met: true
    note: loop-at-a-time, minimum over gain crossovers, at 56.26 Hz
  - requirement: cross_error_pct
    kind: max
    limit: 0.35
    value: 0.33395714269098314
    unit: '%'
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: peak_db
    kind: max
    limit: 3.0
    value: 0.6273886535457194
    unit: dB
    met: true
    note: max |main| (compensated outputs), at 39.49 Hz
  - requirement: disk_margin_deg
    kind: min
    limit: 40.0
    value: 40.27479026236387
    unit: deg
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: sensitivity_peak_db
    kind: max
    limit: 4.5
    value: 4.494917539788031
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: complementary_peak_db
    kind: max
    limit: 4.5
    value: 3.73869804376402
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: settling_time_s
    kind: max
    limit: 0.2
    value: 0.19990447400027572
    unit: s
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  worst_band_cross_pct: 0.33395714269098314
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
    peak_hz: 20.985891093680184
    gain_margin_db: 17.409759620127346
    gain_margin_hz: 148.16518863250744
    phase_margin_deg: 48.99025835440469
    phase_margin_hz: 33.358138864812624
    simultaneous_gain_margin_db: 15.189372487356279
    simultaneous_phase_margin_deg: 48.19843323505296
    disk_margin_db: 8.080322269610981
    disk_margin_deg: 46.94721659793652
    sensitivity_peak_db: 3.598347963577071
    complementary_peak_db: 2.525966548509305
    min_damping: 0.005801673807188284
    min_decay_rate_per_s: 17.335415116096602
    simultaneous_gain_margin_hz: 148.16518863250747
    simultaneous_phase_margin_hz: 35.5523509244601
    disk_margin_alpha: 0.8685295529588657
    disk_margin_hz: 46.68720845868136
    sensitivity_peak_hz: 63.73219677306775
    complementary_peak_hz: -20.405279074852995
    cross_error_pct:
      '20': 7.41290218562352
    overshoot_pct: 27.7709691743405
    settling_time_s: 0.03789509263500446
    settling_time_0p1_pct_s: 0.06277983520279387
    peak_time_s: 0.013652031925690275
    poles:
    - re: -118.75715409605573
      im: -8.868327042755325
      freq_hz: 18.953415215825842
      damping: 0.9972233440088042
    - re: -118.75715409605573
      im: 8.868327042755325
      freq_hz: 18.953415215825842
      damping: 0.9972233440088042
    - re: -194.51514517090618
      im: -127.14623420558556
      freq_hz: 36.985056514237876
      damping: 0.8370420320506915
    - re: -194.51514517090618
      im: 127.14623420558556
      freq_hz: 36.985056514237876
      damping: 0.8370420320506915
    - re: -314.3458006270751
      im: -196.71001054219664
      freq_hz: 59.017972958197035
      damping: 0.8477025811343081
    - re: -314.3458006270751
      im: 196.71001054219664
      freq_hz: 59.017972958197035
      damping: 0.8477025811343081
    - re: -1355.0464849898656
      im: -66.38419095847631
      freq_hz: 215.92099170568602
      damping: 0.9988021289722322
    - re: -1355.0464849898656
      im: 66.38419095847631
      freq_hz: 215.92099170568602
      damping: 0.9988021289722322
    - re: -17.335415116096602
      im: -2987.952087579125
      freq_hz: 475.55534798566407
      damping: 0.005801673807188284
    - re: -17.335415116096602
      im: 2987.952087579125
      freq_hz: 475.55534798566407
      damping: 0.005801673807188284
    loop_at_a_time:
      gain_margin_db: 17.409759620127346
      gain_margin_hz: 148.16518863250744
      phase_margin_deg: 48.99025835440469
      phase_margin_hz: 33.358138864812624
      gain_crossings:
      - freq_hz: 33.358138864812624
        phase_margin_deg: 48.99025835440469
      - freq_hz: 475.51657052736084
        phase_margin_deg: -108.53510966371584
      - freq_hz: 477.4533457911128
        phase_margin_deg: -179.3511558322718
      phase_crossings:
      - freq_hz: 148.16518863250744
        gain_margin_db: 17.409759620127346
    simultaneous:
      gain_margin_db: 15.189372487356279
      gain_margin_hz: 148.16518863250747
      phase_margin_deg: 48.19843323505296
      phase_margin_hz: 35.5523509244601
      gain_crossings:
      - freq_hz: -31.527867133181104
        phase_margin_deg: -48.99001607041566
      - freq_hz: 35.5523509244601
        phase_margin_deg: 48.19843323505296
      - freq_hz: 474.08712771362644
        phase_margin_deg: -54.16744680531053
      - freq_hz: 480.7137506608522
        phase_margin_deg: 125.3729704598205
      phase_crossings:
      - freq_hz: -148.16518863250747
        gain_margin_db: 20.763898914333573
      - freq_hz: 148.16518863250747
        gain_margin_db: 15.189372487356279
    freq_range_hz:
    - 0.010610329539459692
    - 477464.829275686
search_record:
  convex_solves: 115
  clarabel_iterations: 0
  outer_iterations: 12
  evaluations: 839
  grid_refinements: 0
  grid_points: 862

generated_by: dtg-synth 0.1.0 from specs/mg4_robust.yaml; regenerate with `dtg-synth specs/mg4_robust.yaml`
name: mg4_robust
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.554904379013467
    T1: 0.05131121792364224
    T2: 0.0007831731894262596
  num:
  - 0.028472819518343375
  - 0.554904379013467
  den:
  - 3.1472261178221436e-8
  - 0.0000803711403892095
  - 0.05131121792364224
  - 0.0
  implied_amplifier_gain_a_per_v: 7.114158705300859
loop:
  K: 0.554904379013467
  T1: 0.05131121792364224
  T2: 0.0007831731894262596
compensator:
  num:
  - 2.38974818635673e-6
  - 0.00036426389456281546
  - 0.0012164965082799772
  den:
  - 0.00001972298539026723
  - 0.008882113575105247
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - 0.11938588214732913
  - -0.23696515580682784
  - 0.11757987679344631
  a:
  - 1.0
  - -1.955467051640425
  - 0.955962847512824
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
  value: 4.745976505973093
  unit: '%'
implied_amplifier_gain_a_per_v: 7.114158705300859
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -20.599225441223744
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 100.98671925164722
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 14.502853670413787
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 200.1 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 57.07564059423305
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 55.28 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.35
  value: 0.140826249439795
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 4.053 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.5946554250683034
  unit: dB
  met: true
  note: max |main| (compensated outputs), at 36.43 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 43.42341758591468
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7964, at 467.8 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 4.305389101854665
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 114.1 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.216825569802839
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 470.6 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19899768160179448
  unit: s
  met: true
  note: main-channel unit step (compensated outputs) to ±0.1000 %
active_constraints:
- constraint: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 4.305389101854665
  unit: dB
  sensitivity: -0.042397941206678495
  sensitivity_unit: '% per dB'
  relaxed_limit: 4.95
  objective_change: -0.019079073543005323
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19899768160179448
  unit: s
  sensitivity: -3.5692345775891066
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.07138469155178215
metrics:
  stable: true
  bandwidth_hz: 100.98671925164722
  bandwidth_above_range: false
  peak_db: 0.5946554250683034
  peak_hz: 36.432684258429305
  gain_margin_db: 14.502853670413787
  gain_margin_hz: 200.09227182394457
  phase_margin_deg: 57.07564059423305
  phase_margin_hz: 55.27877339280025
  simultaneous_gain_margin_db: 11.794067719240735
  simultaneous_phase_margin_deg: 43.4301354147276
  disk_margin_db: 7.322034076083717
  disk_margin_deg: 43.42341758591468
  sensitivity_peak_db: 4.305389101854665
  complementary_peak_db: 3.216825569802839
  min_damping: 0.014445947491175636
  min_decay_rate_per_s: 20.599225441223744
  simultaneous_gain_margin_hz: 200.0922718239446
  simultaneous_phase_margin_hz: 467.93167393748865
  disk_margin_alpha: 0.7963701420933377
  disk_margin_hz: 467.77886263201015
  sensitivity_peak_hz: 114.1471198577597
  complementary_peak_hz: 470.6023205567038
  cross_error_pct:
    '20': 0.006816593164393971
  overshoot_pct: 12.651762584863956
  settling_time_s: 0.05367676183016844
  settling_time_0p1_pct_s: 0.19899768160179448
  peak_time_s: 0.007663014634640991
  loop_cross_error_pct:
    '20': 4.745976505973093
  loop_bandwidth_hz: 99.64595463681349
  loop_peak_db: 0.6104907582163698
  loop_peak_hz: 35.32418872046134
  loop_overshoot_pct: 12.521252327445653
  loop_settling_time_s: 0.05366907323502475
  loop_settling_time_0p1_pct_s: 0.1989931423274665
  poles:
  - re: -20.599225441223744
    im: -0.008528182611333295
    freq_hz: 3.278468833800079
    damping: 0.9999999142999353
  - re: -20.599225441223744
    im: 0.008528182611333295
    freq_hz: 3.278468833800079
    damping: 0.9999999142999353
  - re: -316.90491195006433
    im: -374.1202279515391
    freq_hz: 78.03376243871043
    damping: 0.6463482171139576
  - re: -316.90491195006433
    im: 374.1202279515391
    freq_hz: 78.03376243871043
    damping: 0.6463482171139576
  - re: -383.48024507841706
    im: -534.4096340364699
    freq_hz: 104.68606238703504
    damping: 0.5830076630132209
  - re: -383.48024507841706
    im: 534.4096340364699
    freq_hz: 104.68606238703504
    damping: 0.5830076630132209
  - re: -1789.9848367146012
    im: -118.90543547733672
    freq_hz: 285.5127992632784
    damping: 0.9978009236635607
  - re: -1789.9848367146012
    im: 118.90543547733672
    freq_hz: 285.5127992632784
    damping: 0.9978009236635607
  - re: -42.74434890293786
    im: -2958.607501209794
    freq_hz: 470.92614875575435
    damping: 0.014445947491175636
  - re: -42.74434890293786
    im: 2958.607501209794
    freq_hz: 470.92614875575435
    damping: 0.014445947491175636
  loop_at_a_time:
    gain_margin_db: 14.502853670413787
    gain_margin_hz: 200.09227182394457
    phase_margin_deg: 57.07564059423305
    phase_margin_hz: 55.27877339280025
    gain_crossings:
    - freq_hz: 55.27877339280025
      phase_margin_deg: 57.07564059423305
    - freq_hz: 470.72379010240553
      phase_margin_deg: -87.352929324586
    - freq_hz: 477.3793479460888
      phase_margin_deg: -178.46620188217875
    phase_crossings:
    - freq_hz: 200.09227182394457
      gain_margin_db: 14.502853670413787
  simultaneous:
    gain_margin_db: 11.794067719240735
    gain_margin_hz: 200.0922718239446
    phase_margin_deg: 43.4301354147276
    phase_margin_hz: 467.93167393748865
    gain_crossings:
    - freq_hz: -50.288592015748
      phase_margin_deg: -58.672002078552
    - freq_hz: 61.979516112859244
      phase_margin_deg: 53.21264729395898
    - freq_hz: 467.93167393748865
      phase_margin_deg: -43.4301354147276
    - freq_hz: 486.07007862312184
      phase_margin_deg: 135.01242164141883
    phase_crossings:
    - freq_hz: -200.0922718239446
      gain_margin_db: 19.551715927022897
    - freq_hz: 200.0922718239446
      gain_margin_db: 11.794067719240735
  freq_range_hz:
  - 0.003101757267362832
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 4.745976505973093
  loop_worst_at_hz: 20.0
  compensated_worst_pct: 0.140826249439795
  compensated_worst_at_hz: 4.0534367047031505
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
    value: -20.574444570059416
    unit: 1/s
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: bandwidth_hz
    kind: min
    limit: 60.0
    value: 98.85750583677851
    unit: Hz
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  - requirement: gain_margin_db
    kind: min
    limit: 10.0
    value: 13.976659405350036
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: phase_margin_deg
    kind: min
    limit: 45.0
    value: 56.60643772840773
    unit: deg
    met: true
    note: loop-at-a-time, minimum over gain crossovers, at 56.26 Hz
  - requirement: cross_error_pct
    kind: max
    limit: 0.35
    value: 0.33395714167178164
    unit: '%'
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: peak_db
    kind: max
    limit: 3.0
    value: 0.627393847556459
    unit: dB
    met: true
    note: max |main| (compensated outputs), at 39.48 Hz
  - requirement: disk_margin_deg
    kind: min
    limit: 40.0
    value: 40.27479021831293
    unit: deg
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: sensitivity_peak_db
    kind: max
    limit: 4.5
    value: 4.494917539314722
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: complementary_peak_db
    kind: max
    limit: 4.5
    value: 3.7386980515132433
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: settling_time_s
    kind: max
    limit: 0.2
    value: 0.19990461517099736
    unit: s
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  worst_band_cross_pct: 0.33395714167178164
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
  convex_solves: 142
  clarabel_iterations: 0
  outer_iterations: 12
  evaluations: 776
  grid_refinements: 0
  grid_points: 862

generated_by: dtg-synth 0.1.0 from specs/mg4_lead_lag.yaml; regenerate with `dtg-synth specs/mg4_lead_lag.yaml`
name: mg4_lead_lag
gyro: MG-4
controller:
  structure: pi_lead_lag
  params:
    K: 0.360530670380906
    T1: 0.04635481003099583
    T2: 0.0007188750304968067
    T3: 0.0
    T4: 0.0007188750320239517
  num:
  - 0.016712330735854472
  - 0.360530670380906
  den:
  - 2.3955299479023384e-8
  - 0.00006664663102020214
  - 0.04635481003099583
  - 0.0
  implied_amplifier_gain_a_per_v: 4.622188081806487
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 5.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
  disk_margin_deg: 40.0
  sensitivity_peak_db: 4.5
  complementary_peak_db: 4.5
  settling_time_s: 0.2
  settling_band_pct: 0.1
status: met
objective:
  name: min_cross_error
  value: 4.5836400024609585
  unit: '%'
implied_amplifier_gain_a_per_v: 4.622188081806487
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -23.860880892818805
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.000000000039485
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.740967217029457
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 217.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 65.83080210749182
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 37.46 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 4.5836400024609585
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.6623272746002383
  unit: dB
  met: true
  note: max |main| (loop outputs), at 9.325 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.00884070328326
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7281, at 470.4 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.8754379504665875
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 468.1 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.8082024585705847
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.1 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19999999997400086
  unit: s
  met: true
  note: main-channel unit step (loop outputs) to ±0.1000 %
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.000000000039485
  unit: Hz
  sensitivity: 0.0107332344802399
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.0643994068814394
- constraint: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.00884070328326
  unit: deg
  sensitivity: 0.0144484103034623
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.0577936412138492
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19999999997400086
  unit: s
  sensitivity: -5.148366592234589
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.1029673318446918
metrics:
  stable: true
  bandwidth_hz: 60.000000000039485
  bandwidth_above_range: false
  peak_db: 0.6623272746002383
  peak_hz: 9.324604093985922
  gain_margin_db: 18.740967217029457
  gain_margin_hz: 217.93400012856168
  phase_margin_deg: 65.83080210749182
  phase_margin_hz: 37.460161548434854
  simultaneous_gain_margin_db: 15.701794465764642
  simultaneous_phase_margin_deg: 40.01227980791498
  disk_margin_db: 6.628298697545186
  disk_margin_deg: 40.00884070328326
  sensitivity_peak_db: 3.8754379504665875
  complementary_peak_db: 3.8082024585705847
  min_damping: 0.00988721277645543
  min_decay_rate_per_s: 23.860880892818805
  simultaneous_gain_margin_hz: 217.93400012856165
  simultaneous_phase_margin_hz: 470.4244170046575
  disk_margin_alpha: 0.7281152135273791
  disk_margin_hz: 470.35002455791374
  sensitivity_peak_hz: 468.0518112048444
  complementary_peak_hz: 472.0946780050315
  cross_error_pct:
    '20': 4.5836400024609585
  overshoot_pct: 8.213416090247394
  settling_time_s: 0.07449080028362678
  settling_time_0p1_pct_s: 0.19999999997400086
  peak_time_s: 0.015089977268359245
  poles:
  - re: -23.860880892818805
    im: -0.02242546491367969
    freq_hz: 3.7975788178253427
    damping: 0.9999995583485286
  - re: -23.860880892818805
    im: 0.02242546491367969
    freq_hz: 3.7975788178253427
    damping: 0.9999995583485286
  - re: -338.98612710072797
    im: -147.59394028995362
    freq_hz: 58.843343937371245
    damping: 0.9168635593701199
  - re: -338.98612710072797
    im: 147.59394028995362
    freq_hz: 58.843343937371245
    damping: 0.9168635593701199
  - re: -555.6565405616869
    im: -287.92368769408426
    freq_hz: 99.60280025820231
    damping: 0.8878815139984184
  - re: -555.6565405616869
    im: 287.92368769408426
    freq_hz: 99.60280025820231
    damping: 0.8878815139984184
  - re: -1834.2839228366656
    im: -107.3988165582114
    freq_hz: 292.43533128309053
    damping: 0.9982902957469305
  - re: -1834.2839228366656
    im: 107.3988165582114
    freq_hz: 292.43533128309053
    damping: 0.9982902957469305
  - re: -29.337255479566753
    im: -2967.046643689201
    freq_hz: 472.2432228263161
    damping: 0.00988721277645543
  - re: -29.337255479566753
    im: 2967.046643689201
    freq_hz: 472.2432228263161
    damping: 0.00988721277645543
  loop_at_a_time:
    gain_margin_db: 18.740967217029457
    gain_margin_hz: 217.93400012856168
    phase_margin_deg: 65.83080210749182
    phase_margin_hz: 37.460161548434854
    gain_crossings:
    - freq_hz: 37.460161548434854
      phase_margin_deg: 65.83080210749182
    - freq_hz: 472.1586527551508
      phase_margin_deg: -80.3460358322489
    - freq_hz: 477.4168127494784
      phase_margin_deg: -178.9297662256654
    phase_crossings:
    - freq_hz: 217.93400012856168
      gain_margin_db: 18.740967217029457
  simultaneous:
    gain_margin_db: 15.701794465764642
    gain_margin_hz: 217.93400012856165
    phase_margin_deg: 40.01227980791498
    phase_margin_hz: 470.4244170046575
    gain_crossings:
    - freq_hz: -34.94563408606182
      phase_margin_deg: -66.44919687060315
    - freq_hz: 40.59254748834317
      phase_margin_deg: 64.3858032138342
    - freq_hz: 470.4244170046575
      phase_margin_deg: -40.01227980791498
    - freq_hz: 483.9949417804623
      phase_margin_deg: 138.75523925976077
    phase_crossings:
    - freq_hz: -217.93400012856165
      gain_margin_db: 24.262694486977253
    - freq_hz: 217.93400012856165
      gain_margin_db: 15.701794465764642
  freq_range_hz:
  - 0.003433407298734998
  - 477464.829275686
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
  convex_solves: 435
  clarabel_iterations: 83
  outer_iterations: 85
  evaluations: 2633
  grid_refinements: 0
  grid_points: 385

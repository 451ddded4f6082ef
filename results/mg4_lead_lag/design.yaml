generated_by: dtg-synth 0.1.0 from specs/mg4_lead_lag.yaml; regenerate with `dtg-synth specs/mg4_lead_lag.yaml`
name: mg4_lead_lag
gyro: MG-4
controller:
  structure: pi_lead_lag
  params:
    K: 0.3605306703801842
    T1: 0.04635481002851919
    T2: 0.0007188750304919267
    T3: 0.0
    T4: 0.000718875032026067
  num:
  - 0.01671233073492811
  - 0.3605306703801842
  den:
  - 2.3955299477651373e-8
  - 0.0000666466310165132
  - 0.04635481002851919
  - 0.0
  implied_amplifier_gain_a_per_v: 4.622188081797233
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
  value: 4.583640002502462
  unit: '%'
implied_amplifier_gain_a_per_v: 4.622188081797233
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -23.860880894244833
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.000000000039456
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.740967217044144
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 217.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 65.83080210726895
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 37.46 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 4.583640002502462
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.6623272746343335
  unit: dB
  met: true
  note: max |main| (loop outputs), at 9.325 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.00884070321991
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7281, at 470.4 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.875437950478038
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 468.1 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.8082024585819902
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.1 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19999999996576567
  unit: s
  met: true
  note: main-channel unit step (loop outputs) to ±0.1000 %
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.000000000039456
  unit: Hz
  sensitivity: 0.010733233313633246
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.06439939988179948
- constraint: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.00884070321991
  unit: deg
  sensitivity: 0.014448417797099192
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.05779367118839677
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19999999996576567
  unit: s
  sensitivity: -5.148365716564102
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.10296731433128206
metrics:
  stable: true
  bandwidth_hz: 60.000000000039456
  bandwidth_above_range: false
  peak_db: 0.6623272746343335
  peak_hz: 9.32460486144325
  gain_margin_db: 18.740967217044144
  gain_margin_hz: 217.9340001288011
  phase_margin_deg: 65.83080210726895
  phase_margin_hz: 37.46016154838351
  simultaneous_gain_margin_db: 15.7017944657764
  simultaneous_phase_margin_deg: 40.012279807851655
  disk_margin_db: 6.628298697532646
  disk_margin_deg: 40.00884070321991
  sensitivity_peak_db: 3.875437950478038
  complementary_peak_db: 3.8082024585819902
  min_damping: 0.009887212776455155
  min_decay_rate_per_s: 23.860880894244833
  simultaneous_gain_margin_hz: 217.93400012880107
  simultaneous_phase_margin_hz: 470.42441700464906
  disk_margin_alpha: 0.7281152135261268
  disk_margin_hz: 470.3500246074258
  sensitivity_peak_hz: 468.0518113548926
  complementary_peak_hz: 472.0946779851836
  cross_error_pct:
    '20': 4.583640002502462
  overshoot_pct: 8.213416090627348
  settling_time_s: 0.07449080028216637
  settling_time_0p1_pct_s: 0.19999999996576567
  peak_time_s: 0.015089977028757338
  poles:
  - re: -23.860880894244833
    im: -0.022425464921550134
    freq_hz: 3.797578818052303
    damping: 0.9999995583485283
  - re: -23.860880894244833
    im: 0.022425464921550134
    freq_hz: 3.797578818052303
    damping: 0.9999995583485283
  - re: -338.9861270990717
    im: -147.59394028653224
    freq_hz: 58.843343936912184
    damping: 0.916863559372793
  - re: -338.9861270990717
    im: 147.59394028653224
    freq_hz: 58.843343936912184
    damping: 0.916863559372793
  - re: -555.6565405647424
    im: -287.92368769084874
    freq_hz: 99.60280025839717
    damping: 0.8878815140015637
  - re: -555.6565405647424
    im: 287.92368769084874
    freq_hz: 99.60280025839717
    damping: 0.8878815140015637
  - re: -1834.2839228391927
    im: -107.39881655836952
    freq_hz: 292.4353312834935
    damping: 0.9982902957469302
  - re: -1834.2839228391927
    im: 107.39881655836952
    freq_hz: 292.4353312834935
    damping: 0.9982902957469302
  - re: -29.33725547956522
    im: -2967.0466436891284
    freq_hz: 472.24322282630453
    damping: 0.009887212776455155
  - re: -29.33725547956522
    im: 2967.0466436891284
    freq_hz: 472.24322282630453
    damping: 0.009887212776455155
  loop_at_a_time:
    gain_margin_db: 18.740967217044144
    gain_margin_hz: 217.9340001288011
    phase_margin_deg: 65.83080210726895
    phase_margin_hz: 37.46016154838351
    gain_crossings:
    - freq_hz: 37.46016154838351
      phase_margin_deg: 65.83080210726895
    - freq_hz: 472.1586527551393
      phase_margin_deg: -80.34603583212152
    - freq_hz: 477.4168127494785
      phase_margin_deg: -178.9297662256665
    phase_crossings:
    - freq_hz: 217.9340001288011
      gain_margin_db: 18.740967217044144
  simultaneous:
    gain_margin_db: 15.7017944657764
    gain_margin_hz: 217.93400012880107
    phase_margin_deg: 40.012279807851655
    phase_margin_hz: 470.42441700464906
    gain_crossings:
    - freq_hz: -34.94563408601845
      phase_margin_deg: -66.44919687035417
    - freq_hz: 40.59254748828109
      phase_margin_deg: 64.38580321363993
    - freq_hz: 470.42441700464906
      phase_margin_deg: -40.012279807851655
    - freq_hz: 483.99494178046973
      phase_margin_deg: 138.75523925982176
    phase_crossings:
    - freq_hz: -217.93400012880107
      gain_margin_db: 24.262694487000008
    - freq_hz: 217.93400012880107
      gain_margin_db: 15.7017944657764
  freq_range_hz:
  - 0.0034334072989184367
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
  convex_solves: 428
  clarabel_iterations: 92
  outer_iterations: 85
  evaluations: 2612
  grid_refinements: 0
  grid_points: 385

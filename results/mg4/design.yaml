generated_by: dtg-synth 0.1.0 from specs/mg4.yaml; regenerate with `dtg-synth specs/mg4.yaml`
name: mg4
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.36053067028667785
    T1: 0.046354810029033806
    T2: 0.000718875032026067
  num:
  - 0.016712330730779174
  - 0.36053067028667785
  den:
  - 2.395529952903996e-8
  - 0.00006664663108836786
  - 0.046354810029033806
  - 0.0
  implied_amplifier_gain_a_per_v: 4.622188080598434
loop:
  K: 0.36053067028667785
  T1: 0.046354810029033806
  T2: 0.000718875032026067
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
  value: 4.58364000317357
  unit: '%'
implied_amplifier_gain_a_per_v: 4.622188080598434
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -23.860880894575953
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.00000000003965
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.740967215107215
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 217.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 65.83080209124347
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 37.46 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 4.58364000317357
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.6623272749341782
  unit: dB
  met: true
  note: max |main| (loop outputs), at 9.325 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.00884075170751
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7281, at 470.4 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.875437941660234
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 468.1 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.808202449891873
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.1 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19999999997390172
  unit: s
  met: true
  note: main-channel unit step (loop outputs) to ±0.1000 %
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.00000000003965
  unit: Hz
  sensitivity: 0.010733233279732315
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.06439939967839389
- constraint: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.00884075170751
  unit: deg
  sensitivity: 0.014448417937393461
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.057793671749573845
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19999999997390172
  unit: s
  sensitivity: -5.148366615521391
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.10296733231042784
metrics:
  stable: true
  bandwidth_hz: 60.00000000003965
  bandwidth_above_range: false
  peak_db: 0.6623272749341782
  peak_hz: 9.32460418548857
  gain_margin_db: 18.740967215107215
  gain_margin_hz: 217.93399989257315
  phase_margin_deg: 65.83080209124347
  phase_margin_hz: 37.46016153709214
  simultaneous_gain_margin_db: 15.701794466373354
  simultaneous_phase_margin_deg: 40.01227985632511
  disk_margin_db: 6.628298707129405
  disk_margin_deg: 40.00884075170751
  sensitivity_peak_db: 3.875437941660234
  complementary_peak_db: 3.808202449891873
  min_damping: 0.009887212764410598
  min_decay_rate_per_s: 23.860880894575953
  simultaneous_gain_margin_hz: 217.93399989257324
  simultaneous_phase_margin_hz: 470.42441701935593
  disk_margin_alpha: 0.7281152144845576
  disk_margin_hz: 470.35002461730886
  sensitivity_peak_hz: 468.0518113740892
  complementary_peak_hz: 472.09467804915687
  cross_error_pct:
    '20': 4.58364000317357
  overshoot_pct: 8.213416096437687
  settling_time_s: 0.07449080029378419
  settling_time_0p1_pct_s: 0.19999999997390172
  peak_time_s: 0.015089977301141519
  poles:
  - re: -23.860880894575953
    im: -0.02242546491998944
    freq_hz: 3.7975788181050025
    damping: 0.9999995583485284
  - re: -23.860880894575953
    im: 0.02242546491998944
    freq_hz: 3.7975788181050025
    damping: 0.9999995583485284
  - re: -338.9861269501947
    im: -147.59394058357378
    freq_hz: 58.84334393406001
    damping: 0.9168635590145628
  - re: -338.9861269501947
    im: 147.59394058357378
    freq_hz: 58.84334393406001
    damping: 0.9168635590145628
  - re: -555.6565395063833
    im: -287.9236877494591
    freq_hz: 99.60280011313127
    damping: 0.8878815136053481
  - re: -555.6565395063833
    im: 287.9236877494591
    freq_hz: 99.60280011313127
    damping: 0.8878815136053481
  - re: -1834.2839211122734
    im: -107.3988164133788
    freq_hz: 292.4353310077669
    damping: 0.9982902957483236
  - re: -1834.2839211122734
    im: 107.3988164133788
    freq_hz: 292.4353310077669
    damping: 0.9982902957483236
  - re: -29.337255444746987
    im: -2967.046643782555
    freq_hz: 472.2432228411183
    damping: 0.009887212764410598
  - re: -29.337255444746987
    im: 2967.046643782555
    freq_hz: 472.2432228411183
    damping: 0.009887212764410598
  loop_at_a_time:
    gain_margin_db: 18.740967215107215
    gain_margin_hz: 217.93399989257315
    phase_margin_deg: 65.83080209124347
    phase_margin_hz: 37.46016153709214
    gain_crossings:
    - freq_hz: 37.46016153709214
      phase_margin_deg: 65.83080209124347
    - freq_hz: 472.15865277003485
      phase_margin_deg: -80.34603592886549
    - freq_hz: 477.4168127496721
      phase_margin_deg: -178.92976622684046
    phase_crossings:
    - freq_hz: 217.93399989257315
      gain_margin_db: 18.740967215107215
  simultaneous:
    gain_margin_db: 15.701794466373354
    gain_margin_hz: 217.93399989257324
    phase_margin_deg: 40.01227985632511
    phase_margin_hz: 470.42441701935593
    gain_crossings:
    - freq_hz: -34.94563407635916
      phase_margin_deg: -66.44919685492204
    - freq_hz: 40.59254747464938
      phase_margin_deg: 64.38580319721389
    - freq_hz: 470.42441701935593
      phase_margin_deg: -40.01227985632511
    - freq_hz: 483.9949417677086
      phase_margin_deg: 138.75523921470477
    phase_crossings:
    - freq_hz: -217.93399989257318
      gain_margin_db: 24.262694476740364
    - freq_hz: 217.93399989257324
      gain_margin_db: 15.701794466373354
  freq_range_hz:
  - 0.0034334072988803205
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
  convex_solves: 254
  clarabel_iterations: 185
  outer_iterations: 30
  evaluations: 2068
  grid_refinements: 0
  grid_points: 385

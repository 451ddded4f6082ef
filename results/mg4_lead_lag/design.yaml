generated_by: dtg-synth 0.1.0 from specs/mg4_lead_lag.yaml; regenerate with `dtg-synth specs/mg4_lead_lag.yaml`
name: mg4_lead_lag
gyro: MG-4
controller:
  structure: pi_lead_lag
  params:
    K: 0.36007865989071547
    T1: 0.04631751320828368
    T2: 0.0006697938253946078
    T3: 1.5964827135516441e-6
    T4: 0.0007835313055300894
  num:
  - 2.6626055816027333e-8
  - 0.016678522944865333
  - 0.36007865989071547
  den:
  - 2.4307636139014625e-8
  - 0.00006731440594753527
  - 0.04631751320828368
  - 0.0
  implied_amplifier_gain_a_per_v: 4.6163930755219935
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
  value: 4.591444122807497
  unit: '%'
implied_amplifier_gain_a_per_v: 4.6163930755219935
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -23.88486632858172
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.030453091695136
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.7757701333135
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 216.7 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 65.67334674794951
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 37.39 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 4.591444122807497
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.665146258518205
  unit: dB
  met: true
  note: max |main| (loop outputs), at 9.372 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.002130528105475
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7280, at 470.5 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.8755268120033577
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 468.2 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.8102514572887918
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.2 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.1999000000000075
  unit: s
  met: true
  note: main-channel unit step (loop outputs) to ±0.1000 %
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.030453091695136
  unit: Hz
  sensitivity: 0.010970209339077521
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.06582125603446512
- constraint: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.002130528105475
  unit: deg
  sensitivity: 0.012404283005242772
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.04961713202097109
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.1999000000000075
  unit: s
  sensitivity: -5.177785954061893
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.10355571908123787
metrics:
  stable: true
  bandwidth_hz: 60.030453091695136
  bandwidth_above_range: false
  peak_db: 0.665146258518205
  peak_hz: 9.37181156185386
  gain_margin_db: 18.7757701333135
  gain_margin_hz: 216.70106218075475
  phase_margin_deg: 65.67334674794951
  phase_margin_hz: 37.38886105548678
  simultaneous_gain_margin_db: 15.748587333175333
  simultaneous_phase_margin_deg: 40.00537314304813
  disk_margin_db: 6.626970671904812
  disk_margin_deg: 40.002130528105475
  sensitivity_peak_db: 3.8755268120033577
  complementary_peak_db: 3.8102514572887918
  min_damping: 0.009718150740825743
  min_decay_rate_per_s: 23.88486632858172
  simultaneous_gain_margin_hz: 216.70106218075475
  simultaneous_phase_margin_hz: 470.53839183363516
  disk_margin_alpha: 0.7279825795699035
  disk_margin_hz: 470.4674029770499
  sensitivity_peak_hz: 468.21022266112203
  complementary_peak_hz: 472.18108945216727
  cross_error_pct:
    '20': 4.591444122807497
  overshoot_pct: 8.275512038587161
  settling_time_s: 0.07451312096375147
  settling_time_0p1_pct_s: 0.1999000000000075
  peak_time_s: 0.015030286480533813
  poles:
  - re: -23.88486632858172
    im: -0.02252171760303923
    freq_hz: 3.8013962312188885
    damping: 0.9999995554433595
  - re: -23.88486632858172
    im: 0.02252171760303923
    freq_hz: 3.8013962312188885
    damping: 0.9999995554433595
  - re: -337.3569212625684
    im: -151.29719650610045
    freq_hz: 58.844413305021206
    damping: 0.9124404270442362
  - re: -337.3569212625684
    im: 151.29719650610045
    freq_hz: 58.844413305021206
    damping: 0.9124404270442362
  - re: -543.3302795614759
    im: -287.6641247239776
    freq_hz: 97.84579276128883
    damping: 0.883775349796361
  - re: -543.3302795614759
    im: 287.6641247239776
    freq_hz: 97.84579276128883
    damping: 0.883775349796361
  - re: -1835.8572790099317
    im: -103.95267842650951
    freq_hz: 292.6537920619792
    damping: 0.9984007338739266
  - re: -1835.8572790099317
    im: 103.95267842650951
    freq_hz: 292.6537920619792
    damping: 0.9984007338739266
  - re: -28.84058870754753
    im: -2967.563228491037
    freq_hz: 472.32466102871626
    damping: 0.009718150740825743
  - re: -28.84058870754753
    im: 2967.563228491037
    freq_hz: 472.32466102871626
    damping: 0.009718150740825743
  loop_at_a_time:
    gain_margin_db: 18.7757701333135
    gain_margin_hz: 216.70106218075475
    phase_margin_deg: 65.67334674794951
    phase_margin_hz: 37.38886105548678
    gain_crossings:
    - freq_hz: 37.38886105548678
      phase_margin_deg: 65.67334674794951
    - freq_hz: 472.2424561694887
      phase_margin_deg: -80.32282048666144
    - freq_hz: 477.41829916273076
      phase_margin_deg: -178.94716550936846
    phase_crossings:
    - freq_hz: 216.70106218075475
      gain_margin_db: 18.7757701333135
  simultaneous:
    gain_margin_db: 15.748587333175333
    gain_margin_hz: 216.70106218075475
    phase_margin_deg: 40.00537314304813
    phase_margin_hz: 470.53839183363516
    gain_crossings:
    - freq_hz: -34.886160575243565
      phase_margin_deg: -66.29716008489254
    - freq_hz: 40.503807267235004
      phase_margin_deg: 64.22357331481271
    - freq_hz: 470.53839183363516
      phase_margin_deg: -40.00537314304813
    - freq_hz: 483.89642256734544
      phase_margin_deg: 138.7958492663608
    phase_crossings:
    - freq_hz: -216.70106218075477
      gain_margin_db: 24.25290781237721
    - freq_hz: 216.70106218075475
      gain_margin_db: 15.748587333175333
  freq_range_hz:
  - 0.003436172023661909
  - 99690990.5387127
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
    overshoot_pct: 27.770969174340564
    settling_time_s: 0.03789509263500436
    settling_time_0p1_pct_s: 0.06277983520279384
    peak_time_s: 0.013652031957403728
    poles:
    - re: -118.75715409605601
      im: -8.868327042753902
      freq_hz: 18.95341521582587
      damping: 0.997223344008805
    - re: -118.75715409605601
      im: 8.868327042753902
      freq_hz: 18.95341521582587
      damping: 0.997223344008805
    - re: -194.51514517090595
      im: -127.14623420558564
      freq_hz: 36.985056514237854
      damping: 0.837042032050691
    - re: -194.51514517090595
      im: 127.14623420558564
      freq_hz: 36.985056514237854
      damping: 0.837042032050691
    - re: -314.34580062707425
      im: -196.710010542195
      freq_hz: 59.01797295819678
      damping: 0.8477025811343094
    - re: -314.34580062707425
      im: 196.710010542195
      freq_hz: 59.01797295819678
      damping: 0.8477025811343094
    - re: -1355.0464849898658
      im: -66.38419095847216
      freq_hz: 215.92099170568602
      damping: 0.9988021289722323
    - re: -1355.0464849898658
      im: 66.38419095847216
      freq_hz: 215.92099170568602
      damping: 0.9988021289722323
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
      - freq_hz: 148.16518863250747
        gain_margin_db: 15.189372487356279
    freq_range_hz:
    - 0.010610329539459692
    - 477464.829275686
search_record:
  convex_solves: 102
  clarabel_iterations: 0
  outer_iterations: 116
  evaluations: 687
  grid_refinements: 0
  grid_points: 436

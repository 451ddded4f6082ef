generated_by: dtg-synth 0.1.0 from specs/mg4_lead_lag.yaml; regenerate with `dtg-synth specs/mg4_lead_lag.yaml`
name: mg4_lead_lag
gyro: MG-4
controller:
  structure: pi_lead_lag
  params:
    K: 0.36053067038071074
    T1: 0.04635481003035759
    T2: 0.0007188750307434441
    T3: 0.0
    T4: 0.0007188750317767586
  num:
  - 0.016712330735615316
  - 0.36053067038071074
  den:
  - 2.3955299478675035e-8
  - 0.00006664663101925875
  - 0.04635481003035759
  - 0.0
  implied_amplifier_gain_a_per_v: 4.6221880818039836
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
  value: 4.583640002471723
  unit: '%'
implied_amplifier_gain_a_per_v: 4.6221880818039836
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -23.86088089318635
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.00000000003954
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.740967217033035
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 217.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 65.83080210743273
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 37.46 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 4.583640002471723
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.6623272746090575
  unit: dB
  met: true
  note: max |main| (loop outputs), at 9.325 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.008840703271886
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7281, at 470.4 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.875437950468638
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 468.1 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.8082024585726346
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.1 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19999999997187803
  unit: s
  met: true
  note: main-channel unit step (loop outputs) to ±0.1000 %
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.00000000003954
  unit: Hz
  sensitivity: 0.010733235754550707
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.06439941452730424
- constraint: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.008840703271886
  unit: deg
  sensitivity: 0.014448416833484712
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.05779366733393885
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19999999997187803
  unit: s
  sensitivity: -5.148366733394385
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.10296733466788772
metrics:
  stable: true
  bandwidth_hz: 60.00000000003954
  bandwidth_above_range: false
  peak_db: 0.6623272746090575
  peak_hz: 9.32460486132058
  gain_margin_db: 18.740967217033035
  gain_margin_hz: 217.93400012859914
  phase_margin_deg: 65.83080210743273
  phase_margin_hz: 37.460161548420494
  simultaneous_gain_margin_db: 15.701794465767724
  simultaneous_phase_margin_deg: 40.01227980790361
  disk_margin_db: 6.6282986975429345
  disk_margin_deg: 40.008840703271886
  sensitivity_peak_db: 3.875437950468638
  complementary_peak_db: 3.8082024585726346
  min_damping: 0.009887212776454084
  min_decay_rate_per_s: 23.86088089318635
  simultaneous_gain_margin_hz: 217.93400012859914
  simultaneous_phase_margin_hz: 470.42441700465673
  disk_margin_alpha: 0.7281152135271542
  disk_margin_hz: 470.35002454503314
  sensitivity_peak_hz: 468.05181120484355
  complementary_peak_hz: 472.0946780350688
  cross_error_pct:
    '20': 4.583640002471723
  overshoot_pct: 8.21341609034587
  settling_time_s: 0.07449080028325124
  settling_time_0p1_pct_s: 0.19999999997187803
  peak_time_s: 0.015089977183374464
  poles:
  - re: -23.86088089318635
    im: -0.02242546491475831
    freq_hz: 3.7975788178838394
    damping: 0.9999995583485286
  - re: -23.86088089318635
    im: 0.02242546491475831
    freq_hz: 3.7975788178838394
    damping: 0.9999995583485286
  - re: -338.98612710028397
    im: -147.59394028910336
    freq_hz: 58.84334393725243
    damping: 0.9168635593707702
  - re: -338.98612710028397
    im: 147.59394028910336
    freq_hz: 58.84334393725243
    damping: 0.9168635593707702
  - re: -555.6565405623675
    im: -287.92368769325867
    freq_hz: 99.602800258238
    damping: 0.8878815139991876
  - re: -555.6565405623675
    im: 287.92368769325867
    freq_hz: 99.602800258238
    damping: 0.8878815139991876
  - re: -1834.2839228371422
    im: -107.39881655826274
    freq_hz: 292.43533128316676
    damping: 0.9982902957469297
  - re: -1834.2839228371422
    im: 107.39881655826274
    freq_hz: 292.43533128316676
    damping: 0.9982902957469297
  - re: -29.33725547956267
    im: -2967.046643689192
    freq_hz: 472.24322282631465
    damping: 0.009887212776454084
  - re: -29.33725547956267
    im: 2967.046643689192
    freq_hz: 472.24322282631465
    damping: 0.009887212776454084
  loop_at_a_time:
    gain_margin_db: 18.740967217033035
    gain_margin_hz: 217.93400012859914
    phase_margin_deg: 65.83080210743273
    phase_margin_hz: 37.460161548420494
    gain_crossings:
    - freq_hz: 37.460161548420494
      phase_margin_deg: 65.83080210743273
    - freq_hz: 472.15865275514926
      phase_margin_deg: -80.34603583222565
    - freq_hz: 477.41681274947854
      phase_margin_deg: -178.92976622566698
    phase_crossings:
    - freq_hz: 217.93400012859914
      gain_margin_db: 18.740967217033035
  simultaneous:
    gain_margin_db: 15.701794465767724
    gain_margin_hz: 217.93400012859914
    phase_margin_deg: 40.01227980790361
    phase_margin_hz: 470.42441700465673
    gain_crossings:
    - freq_hz: -34.94563408604969
      phase_margin_deg: -66.44919687053743
    - freq_hz: 40.592547488325806
      phase_margin_deg: 64.38580321378244
    - freq_hz: 470.42441700465673
      phase_margin_deg: -40.01227980790361
    - freq_hz: 483.99494178046285
      phase_margin_deg: 138.75523925977188
    phase_crossings:
    - freq_hz: -217.93400012859922
      gain_margin_db: 24.262694486982063
    - freq_hz: 217.93400012859914
      gain_margin_db: 15.701794465767724
  freq_range_hz:
  - 0.0034334072987822705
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
  convex_solves: 198
  clarabel_iterations: 92
  outer_iterations: 63
  evaluations: 1497
  grid_refinements: 0
  grid_points: 385

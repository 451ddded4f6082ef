generated_by: dtg-synth 0.1.0 from specs/mg4_lead_lag.yaml; regenerate with `dtg-synth specs/mg4_lead_lag.yaml`
name: mg4_lead_lag
gyro: MG-4
controller:
  structure: pi_lead_lag
  params:
    K: 0.3739455431220021
    T1: 0.3
    T2: 0.0007326797625336298
    T3: 1.006018508219265e-7
    T4: 0.0007201299055448875
  num:
  - 1.128588412340518e-8
  - 0.11218370055621436
  - 0.3739455431220021
  den:
  - 1.5828738245639803e-7
  - 0.00043584290042355514
  - 0.3
  - 0.0
  implied_amplifier_gain_a_per_v: 4.794173629769258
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
status: met
objective:
  name: min_cross_error
  value: 3.9964666654458867
  unit: '%'
implied_amplifier_gain_a_per_v: 4.794173629769258
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.378905597580293
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.03071608534882
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.546617457301235
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 218.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 69.49745927792215
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 38.61 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 3.9964666654458867
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.10789745148532134
  unit: dB
  met: true
  note: max |main| (loop outputs), at 2.503 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.08049753483894
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7295, at 470.2 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.8634958640330703
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 467.8 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.7945876659630873
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.0 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.03071608534882
  unit: Hz
  sensitivity: 0.01529587118016892
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.09177522708101352
- constraint: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.08049753483894
  unit: deg
  sensitivity: 0.008516191281649306
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.03406476512659722
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.3
  unit: s
  sensitivity: -0.09254272488892602
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.008820263748745715
metrics:
  stable: true
  bandwidth_hz: 60.03071608534882
  bandwidth_above_range: false
  peak_db: 0.10789745148532134
  peak_hz: 2.5028071013087607
  gain_margin_db: 18.546617457301235
  gain_margin_hz: 218.60678485860637
  phase_margin_deg: 69.49745927792215
  phase_margin_hz: 38.61174852523656
  simultaneous_gain_margin_db: 15.505975268501192
  simultaneous_phase_margin_deg: 40.08410674865189
  disk_margin_db: 6.642488609795933
  disk_margin_deg: 40.08049753483894
  sensitivity_peak_db: 3.8634958640330703
  complementary_peak_db: 3.7945876659630873
  min_damping: 0.010113087847129453
  min_decay_rate_per_s: 3.378905597580293
  simultaneous_gain_margin_hz: 218.6067848586064
  simultaneous_phase_margin_hz: 470.28029873455523
  disk_margin_alpha: 0.7295319421414851
  disk_margin_hz: 470.20233181146335
  sensitivity_peak_hz: 467.84243348940703
  complementary_peak_hz: 471.99127027306633
  cross_error_pct:
    '20': 3.9964666654458867
  overshoot_pct: 1.6772664844843082
  settling_time_s: 0.009063041347729516
  settling_time_0p1_pct_s: 0.778069378925059
  peak_time_s: 0.01504173121873401
  poles:
  - re: -3.378905597580293
    im: -0.000052747479914092416
    freq_hz: 0.5377695281613047
    damping: 0.9999999998781512
  - re: -3.378905597580293
    im: 0.000052747479914092416
    freq_hz: 0.5377695281613047
    damping: 0.9999999998781512
  - re: -360.50602467445447
    im: -193.58058979860397
    freq_hz: 65.12491891550349
    damping: 0.8810193823932632
  - re: -360.50602467445447
    im: 193.58058979860397
    freq_hz: 65.12491891550349
    damping: 0.8810193823932632
  - re: -532.5577464703476
    im: -335.4331411839823
    freq_hz: 100.1707032832892
    damping: 0.84614757663158
  - re: -532.5577464703476
    im: 335.4331411839823
    freq_hz: 100.1707032832892
    damping: 0.84614757663158
  - re: -1827.047075250723
    im: -108.2882035424791
    freq_hz: 291.2938688509506
    damping: 0.9982481760937129
  - re: -1827.047075250723
    im: 108.2882035424791
    freq_hz: 291.2938688509506
    damping: 0.9982481760937129
  - re: -30.001358036544236
    im: -2966.43559940964
    freq_hz: 472.1470339389067
    damping: 0.010113087847129453
  - re: -30.001358036544236
    im: 2966.43559940964
    freq_hz: 472.1470339389067
    damping: 0.010113087847129453
  loop_at_a_time:
    gain_margin_db: 18.546617457301235
    gain_margin_hz: 218.60678485860637
    phase_margin_deg: 69.49745927792215
    phase_margin_hz: 38.61174852523656
    gain_crossings:
    - freq_hz: 38.61174852523656
      phase_margin_deg: 69.49745927792215
    - freq_hz: 472.0581049049685
      phase_margin_deg: -80.49823018804739
    - freq_hz: 477.4149154186431
      phase_margin_deg: -178.90671326020316
    phase_crossings:
    - freq_hz: 218.60678485860637
      gain_margin_db: 18.546617457301235
  simultaneous:
    gain_margin_db: 15.505975268501192
    gain_margin_hz: 218.6067848586064
    phase_margin_deg: 40.08410674865189
    phase_margin_hz: 470.28029873455523
    gain_crossings:
    - freq_hz: -35.936740274346185
      phase_margin_deg: -70.52611991440767
    - freq_hz: 41.96401986404454
      phase_margin_deg: 67.59222317791361
    - freq_hz: 470.28029873455523
      phase_margin_deg: -40.08410674865189
    - freq_hz: 484.1176095487371
      phase_margin_deg: 138.65804591366398
    phase_crossings:
    - freq_hz: -218.60678485860637
      gain_margin_db: 24.097820421438534
    - freq_hz: 218.6067848586064
      gain_margin_db: 15.505975268501192
  freq_range_hz:
  - 0.0005305164769729845
  - 1582027982.503151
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
  convex_solves: 89
  clarabel_iterations: 0
  outer_iterations: 41
  evaluations: 584
  grid_refinements: 0
  grid_points: 484

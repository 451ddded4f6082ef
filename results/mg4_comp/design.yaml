generated_by: dtg-synth 0.1.0 from specs/mg4_comp.yaml; regenerate with `dtg-synth specs/mg4_comp.yaml`
name: mg4_comp
gyro: MG-4
loop:
  K: 0.3739288594229527
  T1: 0.29999999995476173
  T2: 0.0007264280412262578
compensator:
  num:
  - -2.6610825759435473e-7
  - 0.00033803741915327157
  - -0.000025094180836405546
  den:
  - 2.705228502166314e-6
  - 0.003289515771153143
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - -0.08676487608384152
  - 0.18529893275232667
  - -0.09853414403755192
  a:
  - 1.0
  - -1.8819890429765087
  - 0.8854706894709087
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 0.2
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
  value: 3.99648487116814
  unit: '%'
implied_amplifier_gain_a_per_v: 4.793959736191701
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.378907664374544
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.76608853639056
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.54466821420771
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 218.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 69.49616712741403
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 38.61 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.2
  value: 0.0024920896541639165
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 13.26 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.10766267276827064
  unit: dB
  met: true
  note: max |main| (compensated outputs), at 2.472 Hz
- requirement: simultaneous_phase_margin_deg
  kind: min
  limit: 40.0
  value: 40.10532501177312
  unit: deg
  met: true
  note: simultaneous, minimum over gain crossovers, at 470.3 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.10171160164927
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7300, at 470.2 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.8597069643844795
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 467.8 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.7907536890351667
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.0 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.76608853639056
  unit: Hz
  sensitivity: 0.015345447579002533
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.0920726854740152
- constraint: simultaneous_phase_margin_deg
  kind: min
  limit: 40.0
  value: 40.10532501177312
  unit: deg
  sensitivity: 0.004006889475396197
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.016027557901584787
- constraint: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.10171160164927
  unit: deg
  sensitivity: 0.00418864021167804
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.01675456084671216
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.29999999995476173
  unit: s
  sensitivity: -0.09254121166023141
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.008820119522646747
metrics:
  stable: true
  bandwidth_hz: 60.76608853639056
  bandwidth_above_range: false
  peak_db: 0.10766267276827064
  peak_hz: 2.4717345919260003
  gain_margin_db: 18.54466821420771
  gain_margin_hz: 218.56134994207227
  phase_margin_deg: 69.49616712741403
  phase_margin_hz: 38.61012073663434
  simultaneous_gain_margin_db: 15.5045567240936
  simultaneous_phase_margin_deg: 40.10532501177312
  disk_margin_db: 6.6466924096605595
  disk_margin_deg: 40.10171160164927
  sensitivity_peak_db: 3.8597069643844795
  complementary_peak_db: 3.7907536890351667
  min_damping: 0.010115869007313313
  min_decay_rate_per_s: 3.378907664374544
  simultaneous_gain_margin_hz: 218.5613499420723
  simultaneous_phase_margin_hz: 470.2813213895633
  disk_margin_alpha: 0.7299514898207835
  disk_margin_hz: 470.20329062053503
  sensitivity_peak_hz: 467.8405376915901
  complementary_peak_hz: 471.99380234111237
  cross_error_pct:
    '20': 0.0024751298680278084
  overshoot_pct: 1.5194111322723636
  settling_time_s: 0.00899359136604375
  peak_time_s: 0.015036727765289564
  loop_cross_error_pct:
    '20': 3.99648487116814
  loop_bandwidth_hz: 60.0307126704804
  loop_peak_db: 0.10790280575179478
  loop_peak_hz: 2.5028736111108576
  loop_overshoot_pct: 1.6774265866237315
  loop_settling_time_s: 0.009063099010606004
  poles:
  - re: -3.378907664374544
    im: -0.00005274993373023819
    freq_hz: 0.5377698571018322
    damping: 0.99999999987814
  - re: -3.378907664374544
    im: 0.00005274993373023819
    freq_hz: 0.5377698571018322
    damping: 0.99999999987814
  - re: -360.49382537787955
    im: -193.5873593690358
    freq_hz: 65.12371807571512
    damping: 0.8810058141381089
  - re: -360.49382537787955
    im: 193.5873593690358
    freq_hz: 65.12371807571512
    damping: 0.8810058141381089
  - re: -532.5215815505003
    im: -335.45101222946084
    freq_hz: 100.16734900220878
    damping: 0.8461184492863746
  - re: -532.5215815505003
    im: 335.45101222946084
    freq_hz: 100.16734900220878
    damping: 0.8461184492863746
  - re: -1826.793593229322
    im: -108.31569263253432
    freq_hz: 291.25385553761157
    damping: 0.9982468037526325
  - re: -1826.793593229322
    im: 108.31569263253432
    freq_hz: 291.25385553761157
    damping: 0.9982468037526325
  - re: -30.00977521872326
    im: -2966.4519870221516
    freq_hz: 472.1496555247496
    damping: 0.010115869007313313
  - re: -30.00977521872326
    im: 2966.4519870221516
    freq_hz: 472.1496555247496
    damping: 0.010115869007313313
  loop_at_a_time:
    gain_margin_db: 18.54466821420771
    gain_margin_hz: 218.56134994207227
    phase_margin_deg: 69.49616712741403
    phase_margin_hz: 38.61012073663434
    gain_crossings:
    - freq_hz: 38.61012073663434
      phase_margin_deg: 69.49616712741403
    - freq_hz: 472.06065647058387
      phase_margin_deg: -80.54106467646983
    - freq_hz: 477.41492916462283
      phase_margin_deg: -178.9063964031649
    phase_crossings:
    - freq_hz: 218.56134994207227
      gain_margin_db: 18.54466821420771
  simultaneous:
    gain_margin_db: 15.5045567240936
    gain_margin_hz: 218.5613499420723
    phase_margin_deg: 40.10532501177312
    phase_margin_hz: 470.2813213895633
    gain_crossings:
    - freq_hz: -35.93531776235529
      phase_margin_deg: -70.5248889299665
    - freq_hz: 41.96210706371844
      phase_margin_deg: 67.59090314073624
    - freq_hz: 470.2813213895633
      phase_margin_deg: -40.10532501177312
    - freq_hz: 484.11672022408936
      phase_margin_deg: 138.63655050579447
    phase_crossings:
    - freq_hz: -218.56134994207227
      gain_margin_db: 24.094310482841983
    - freq_hz: 218.5613499420723
      gain_margin_db: 15.5045567240936
  freq_range_hz:
  - 0.0005305164770529834
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 3.99648487116814
  loop_worst_at_hz: 20.0
  compensated_worst_pct: 0.0024920896541639165
  compensated_worst_at_hz: 13.255298830020402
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
  convex_solves: 137
  clarabel_iterations: 1002
  outer_iterations: 11
  evaluations: 727
  grid_refinements: 0
  grid_points: 385

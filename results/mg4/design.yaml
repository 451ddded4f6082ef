generated_by: dtg-synth 0.1.0 from specs/mg4.yaml; regenerate with `dtg-synth specs/mg4.yaml`
name: mg4
gyro: MG-4
loop:
  K: 0.37392885950032045
  T1: 0.299999999964366
  T2: 0.0007264280412262578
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
  value: 3.996484871406654
  unit: '%'
implied_amplifier_gain_a_per_v: 4.793959737183595
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.378907664255189
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.03071268661765
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.544668212357664
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 218.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 69.49616712387441
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 38.61 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 3.996484871406654
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.1079028057293519
  unit: dB
  met: true
  note: max |main| (loop outputs), at 2.503 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.101711601501286
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7300, at 470.2 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.8597069644202326
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 467.8 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.7907536890550357
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.0 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.03071268661765
  unit: Hz
  sensitivity: 0.015296111163648457
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.09177666698189074
- constraint: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.101711601501286
  unit: deg
  sensitivity: 0.008358958541588118
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.03343583416635247
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.299999999964366
  unit: s
  sensitivity: -0.0925570008015068
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.008821624388540662
metrics:
  stable: true
  bandwidth_hz: 60.03071268661765
  bandwidth_above_range: false
  peak_db: 0.1079028057293519
  peak_hz: 2.50287328385922
  gain_margin_db: 18.544668212357664
  gain_margin_hz: 218.56134994208935
  phase_margin_deg: 69.49616712387441
  phase_margin_hz: 38.61012074421458
  simultaneous_gain_margin_db: 15.504556722297224
  simultaneous_phase_margin_deg: 40.10532501162686
  disk_margin_db: 6.646692409631231
  disk_margin_deg: 40.101711601501286
  sensitivity_peak_db: 3.8597069644202326
  complementary_peak_db: 3.7907536890550357
  min_damping: 0.010115869009557658
  min_decay_rate_per_s: 3.378907664255189
  simultaneous_gain_margin_hz: 218.56134994208927
  simultaneous_phase_margin_hz: 470.28132138801436
  disk_margin_alpha: 0.7299514898178566
  disk_margin_hz: 470.2032904866978
  sensitivity_peak_hz: 467.8405376893519
  complementary_peak_hz: 471.99380222175137
  cross_error_pct:
    '20': 3.996484871406654
  overshoot_pct: 1.67742658696437
  settling_time_s: 0.009063099007851799
  peak_time_s: 0.015041565715531204
  poles:
  - re: -3.378907664255189
    im: -0.00005274992774079535
    freq_hz: 0.5377698570828362
    damping: 0.99999999987814
  - re: -3.378907664255189
    im: 0.00005274992774079535
    freq_hz: 0.5377698570828362
    damping: 0.99999999987814
  - re: -360.49382539508656
    im: -193.58735948080385
    freq_hz: 65.12371808654365
    damping: 0.8810058140336706
  - re: -360.49382539508656
    im: 193.58735948080385
    freq_hz: 65.12371808654365
    damping: 0.8810058140336706
  - re: -532.5215814871832
    im: -335.45101235872056
    freq_hz: 100.16734900464719
    damping: 0.8461184491651733
  - re: -532.5215814871832
    im: 335.45101235872056
    freq_hz: 100.16734900464719
    damping: 0.8461184491651733
  - re: -1826.7935932689654
    im: -108.31569264295045
    freq_hz: 291.2538555440081
    damping: 0.9982468037523721
  - re: -1826.7935932689654
    im: 108.31569264295045
    freq_hz: 291.2538555440081
    damping: 0.9982468037523721
  - re: -30.009775225310328
    im: -2966.451987015065
    freq_hz: 472.14965552363236
    damping: 0.010115869009557658
  - re: -30.009775225310328
    im: 2966.451987015065
    freq_hz: 472.14965552363236
    damping: 0.010115869009557658
  loop_at_a_time:
    gain_margin_db: 18.544668212357664
    gain_margin_hz: 218.56134994208935
    phase_margin_deg: 69.49616712387441
    phase_margin_hz: 38.61012074421458
    gain_crossings:
    - freq_hz: 38.61012074421458
      phase_margin_deg: 69.49616712387441
    - freq_hz: 472.0606564694266
      phase_margin_deg: -80.54106467625184
    - freq_hz: 477.4149291646021
      phase_margin_deg: -178.90639640293574
    phase_crossings:
    - freq_hz: 218.56134994208935
      gain_margin_db: 18.544668212357664
  simultaneous:
    gain_margin_db: 15.504556722297224
    gain_margin_hz: 218.56134994208927
    phase_margin_deg: 40.10532501162686
    phase_margin_hz: 470.28132138801436
    gain_crossings:
    - freq_hz: -35.93531776897822
      phase_margin_deg: -70.52488892677621
    - freq_hz: 41.962107072626885
      phase_margin_deg: 67.59090313641869
    - freq_hz: 470.28132138801436
      phase_margin_deg: -40.10532501162686
    - freq_hz: 484.11672022541717
      phase_margin_deg: 138.6365505056786
    phase_crossings:
    - freq_hz: -218.5613499420893
      gain_margin_db: 24.0943104810464
    - freq_hz: 218.56134994208927
      gain_margin_db: 15.504556722297224
  freq_range_hz:
  - 0.0005305164770359992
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
  convex_solves: 116
  clarabel_iterations: 1003
  outer_iterations: 11
  evaluations: 730
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/mg4_classic.yaml; regenerate with `dtg-synth specs/mg4_classic.yaml`
name: mg4_classic
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.40980674481224033
    T1: 0.3
    T2: 0.0005119542460701395
  num:
  - 0.1229420234436721
  - 0.40980674481224033
  den:
  - 7.86291450207735e-8
  - 0.00030717254764208373
  - 0.3
  - 0.0
  implied_amplifier_gain_a_per_v: 5.253932625797953
loop:
  K: 0.40980674481224033
  T1: 0.3
  T2: 0.0005119542460701395
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 5.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
status: met
objective:
  name: min_cross_error
  value: 3.9114207221468105
  unit: '%'
implied_amplifier_gain_a_per_v: 5.253932625797953
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.374879077025989
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.000000093629865
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 17.814507678468104
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 310.3 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.01143937757172
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 464.7 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 3.9114207221468105
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.09660408585366285
  unit: dB
  met: true
  note: max |main| (loop outputs), at 2.270 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.000000093629865
  unit: Hz
  sensitivity: 0.013619360659218514
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.08171616395531109
- constraint: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.01143937757172
  unit: deg
  sensitivity: 0.0014097767907915277
  sensitivity_unit: '% per deg'
  relaxed_limit: 40.5
  objective_change: -0.0063439955585618745
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.3
  unit: s
  sensitivity: -0.08065986861044268
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.007687706580254516
metrics:
  stable: true
  bandwidth_hz: 60.000000093629865
  bandwidth_above_range: false
  peak_db: 0.09660408585366285
  peak_hz: 2.269602476428378
  gain_margin_db: 17.814507678468104
  gain_margin_hz: 310.3463092794602
  phase_margin_deg: 45.01143937757172
  phase_margin_hz: 464.7365342995155
  simultaneous_gain_margin_db: 13.958188066266004
  simultaneous_phase_margin_deg: 22.37295102423684
  disk_margin_db: 3.4795672419139905
  disk_margin_deg: 22.362316189412777
  sensitivity_peak_db: 8.445666575268543
  complementary_peak_db: 8.34574317398456
  min_damping: 0.012314730043591482
  min_decay_rate_per_s: 3.374879077025989
  simultaneous_gain_margin_hz: 310.3463092794602
  simultaneous_phase_margin_hz: 463.5719735993779
  disk_margin_alpha: 0.39532721580754326
  disk_margin_hz: 463.3844167920914
  sensitivity_peak_hz: 462.13944831744845
  complementary_peak_hz: 464.5466998375821
  cross_error_pct:
    '20': 3.9114207221468105
  overshoot_pct: 1.2377330504418138
  settling_time_s: 0.009569913326758312
  settling_time_0p1_pct_s: 0.7512326448706222
  peak_time_s: 0.019657858706444487
  poles:
  - re: -3.374879077025989
    im: -0.000047914969610741214
    freq_hz: 0.5371286875002341
    damping: 0.999999999899215
  - re: -3.374879077025989
    im: 0.000047914969610741214
    freq_hz: 0.5371286875002341
    damping: 0.999999999899215
  - re: -390.66911566379156
    im: -104.06733193121251
    freq_hz: 64.34513840441839
    damping: 0.9663033200805473
  - re: -390.66911566379156
    im: 104.06733193121251
    freq_hz: 64.34513840441839
    damping: 0.9663033200805473
  - re: -990.1794897374654
    im: -348.9742888483256
    freq_hz: 167.09286868540391
    damping: 0.9431399531277209
  - re: -990.1794897374654
    im: 348.9742888483256
    freq_hz: 167.09286868540391
    damping: 0.9431399531277209
  - re: -2486.414533707245
    im: -164.85415490890233
    freq_hz: 396.5940037927149
    damping: 0.9978092453003125
  - re: -2486.414533707245
    im: 164.85415490890233
    freq_hz: 396.5940037927149
    damping: 0.9978092453003125
  - re: -35.96108779394081
    im: -2919.9471500768636
    freq_hz: 464.7592648078973
    damping: 0.012314730043591482
  - re: -35.96108779394081
    im: 2919.9471500768636
    freq_hz: 464.7592648078973
    damping: 0.012314730043591482
  loop_at_a_time:
    gain_margin_db: 17.814507678468104
    gain_margin_hz: 310.3463092794602
    phase_margin_deg: 45.01143937757172
    phase_margin_hz: 464.7365342995155
    gain_crossings:
    - freq_hz: 42.84739462197349
      phase_margin_deg: 73.90532129235856
    - freq_hz: 464.7365342995155
      phase_margin_deg: -45.01143937757172
    - freq_hz: 477.2889936729408
      phase_margin_deg: -178.70774807230077
    phase_crossings:
    - freq_hz: 310.3463092794602
      gain_margin_db: 17.814507678468104
  simultaneous:
    gain_margin_db: 13.958188066266004
    gain_margin_hz: 310.3463092794602
    phase_margin_deg: 22.37295102423684
    phase_margin_hz: 463.5719735993779
    gain_crossings:
    - freq_hz: -39.52258006496423
      phase_margin_deg: -74.74039092877581
    - freq_hz: 47.16531076363434
      phase_margin_deg: 72.10167689656862
    - freq_hz: 463.5719735993779
      phase_margin_deg: -22.37295102423684
    - freq_hz: 489.6460814413958
      phase_margin_deg: 154.76101360633936
    phase_crossings:
    - freq_hz: -310.3463092794602
      gain_margin_db: 27.426138785575787
    - freq_hz: 310.3463092794602
      gain_margin_db: 13.958188066266004
  freq_range_hz:
  - 0.0005305164769729845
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
  convex_solves: 366
  clarabel_iterations: 161
  outer_iterations: 75
  evaluations: 2496
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/mg4.yaml; regenerate with `dtg-synth specs/mg4.yaml`
name: mg4
gyro: MG-4
loop:
  K: 0.3690228424049771
  T1: 0.10412319491299833
  T2: 0.0007264280412262578
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 5.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
  simultaneous_phase_margin_deg: 40.0
  disk_margin_deg: 40.0
  sensitivity_peak_db: 4.5
  complementary_peak_db: 4.5
  min_decay_rate_per_s: 10.0
status: met
objective:
  name: min_cross_error
  value: 4.181541306486132
  unit: '%'
implied_amplifier_gain_a_per_v: 4.731062082115091
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.00500000119458
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.03062553045122
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.60431710674666
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 217.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 68.22047490062567
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 38.15 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 4.181541306486132
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.30211985190616175
  unit: dB
  met: true
  note: max |main| (loop outputs), at 5.366 Hz
- requirement: simultaneous_phase_margin_deg
  kind: min
  limit: 40.0
  value: 40.23602683510558
  unit: deg
  met: true
  note: simultaneous, minimum over gain crossovers, at 470.4 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.232521783887584
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7325, at 470.3 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.8356616088932687
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 468.0 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.7677279865053275
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.1 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.00500000119458
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.03062553045122
  unit: Hz
  sensitivity: 0.015008949905396137
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.09005369943237682
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.00500000119458
  unit: 1/s
  sensitivity: 0.028610163970934743
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.028610163970934743
metrics:
  stable: true
  bandwidth_hz: 60.03062553045122
  bandwidth_above_range: false
  peak_db: 0.30211985190616175
  peak_hz: 5.365888473739185
  gain_margin_db: 18.60431710674666
  gain_margin_hz: 217.55861543358128
  phase_margin_deg: 68.22047490062567
  phase_margin_hz: 38.154531448135614
  simultaneous_gain_margin_db: 15.572963818035428
  simultaneous_phase_margin_deg: 40.23602683510558
  disk_margin_db: 6.672642898729011
  disk_margin_deg: 40.232521783887584
  sensitivity_peak_db: 3.8356616088932687
  complementary_peak_db: 3.7677279865053275
  min_damping: 0.009997303191044494
  min_decay_rate_per_s: 10.00500000119458
  simultaneous_gain_margin_hz: 217.5586154335813
  simultaneous_phase_margin_hz: 470.37944603358113
  disk_margin_alpha: 0.732539759037894
  disk_margin_hz: 470.3035243478305
  sensitivity_peak_hz: 467.95597903380127
  complementary_peak_hz: 472.07904654138605
  cross_error_pct:
    '20': 4.181541306486132
  overshoot_pct: 4.034991398238819
  settling_time_s: 0.07765886307740755
  peak_time_s: 0.015146121040672427
  poles:
  - re: -10.00500000119458
    im: -0.0014529213595362784
    freq_hz: 1.5923452226147898
    damping: 0.9999999894556448
  - re: -10.00500000119458
    im: 0.0014529213595362784
    freq_hz: 1.5923452226147898
    damping: 0.9999999894556448
  - re: -353.81151026659484
    im: -179.45242535079456
    freq_hz: 63.13974830649952
    damping: 0.8918447141788952
  - re: -353.81151026659484
    im: 179.45242535079456
    freq_hz: 63.13974830649952
    damping: 0.8918447141788952
  - re: -536.1130877244098
    im: -320.00368974654236
    freq_hz: 99.36924035223197
    damping: 0.8586666021109641
  - re: -536.1130877244098
    im: 320.00368974654236
    freq_hz: 99.36924035223197
    damping: 0.8586666021109641
  - re: -1823.6049229378968
    im: -107.52082347402559
    freq_hz: 290.73978074048455
    damping: 0.9982663431646003
  - re: -1823.6049229378968
    im: 107.52082347402559
    freq_hz: 290.73978074048455
    damping: 0.9982663431646003
  - re: -29.663162110705166
    im: -2966.968106156914
    freq_hz: 472.2312395090725
    damping: 0.009997303191044494
  - re: -29.663162110705166
    im: 2966.968106156914
    freq_hz: 472.2312395090725
    damping: 0.009997303191044494
  loop_at_a_time:
    gain_margin_db: 18.60431710674666
    gain_margin_hz: 217.55861543358128
    phase_margin_deg: 68.22047490062567
    phase_margin_hz: 38.154531448135614
    gain_crossings:
    - freq_hz: 38.154531448135614
      phase_margin_deg: 68.22047490062567
    - freq_hz: 472.14404940052793
      phase_margin_deg: -80.79872029114699
    - freq_hz: 477.41623030315293
      phase_margin_deg: -178.91830793289216
    phase_crossings:
    - freq_hz: 217.55861543358128
      gain_margin_db: 18.60431710674666
  simultaneous:
    gain_margin_db: 15.572963818035428
    gain_margin_hz: 217.5586154335813
    phase_margin_deg: 40.23602683510558
    phase_margin_hz: 470.37944603358113
    gain_crossings:
    - freq_hz: -35.540426880958016
      phase_margin_deg: -69.10921289998043
    - freq_hz: 41.42260857649329
      phase_margin_deg: 66.47425413634612
    - freq_hz: 470.37944603358113
      phase_margin_deg: -40.23602683510558
    - freq_hz: 484.03251320038555
      phase_margin_deg: 138.52589219718553
    phase_crossings:
    - freq_hz: -217.55861543358128
      gain_margin_db: 24.116619654541328
    - freq_hz: 217.5586154335813
      gain_margin_db: 15.572963818035428
  freq_range_hz:
  - 0.0015285253513866875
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
  convex_solves: 121
  clarabel_iterations: 989
  outer_iterations: 11
  evaluations: 743
  grid_refinements: 0
  grid_points: 385

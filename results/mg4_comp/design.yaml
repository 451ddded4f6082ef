generated_by: dtg-synth 0.1.0 from specs/mg4_comp.yaml; regenerate with `dtg-synth specs/mg4_comp.yaml`
name: mg4_comp
gyro: MG-4
loop:
  K: 0.3690228429028865
  T1: 0.1041231948813159
  T2: 0.0007264280412262578
compensator:
  num:
  - -2.8107789637957406e-7
  - 0.00034653297609589094
  - -0.00006743986341627624
  den:
  - 2.8313989913876382e-6
  - 0.003365352279561614
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - -0.08785369063230529
  - 0.18724991962641266
  - -0.09939645363141862
  a:
  - 1.0
  - -1.8845716199304845
  - 0.8879025476618526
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
  min_decay_rate_per_s: 10.0
  cross_error_band_hz:
  - 0.1
  - 20.0
status: met
objective:
  name: min_cross_error
  value: 4.181541308080067
  unit: '%'
implied_amplifier_gain_a_per_v: 4.731062088498545
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.005000003781689
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.755047216746945
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.60431709465413
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 217.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 68.22047487887622
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 38.15 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.2
  value: 0.006747371711243426
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 8.536 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.3009957371597896
  unit: dB
  met: true
  note: max |main| (compensated outputs), at 5.306 Hz
- requirement: simultaneous_phase_margin_deg
  kind: min
  limit: 40.0
  value: 40.236026834237805
  unit: deg
  met: true
  note: simultaneous, minimum over gain crossovers, at 470.4 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.23252178300935
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7325, at 470.3 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.835661609109175
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 468.0 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.7677279866193416
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.1 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.005000003781689
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.755047216746945
  unit: Hz
  sensitivity: 0.01500894981541236
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.09005369889247417
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.005000003781689
  unit: 1/s
  sensitivity: 0.02861016396604545
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.02861016396604545
metrics:
  stable: true
  bandwidth_hz: 60.755047216746945
  bandwidth_above_range: false
  peak_db: 0.3009957371597896
  peak_hz: 5.305535536036763
  gain_margin_db: 18.60431709465413
  gain_margin_hz: 217.55861543311286
  phase_margin_deg: 68.22047487887622
  phase_margin_hz: 38.154531496994174
  simultaneous_gain_margin_db: 15.572963806294123
  simultaneous_phase_margin_deg: 40.236026834237805
  disk_margin_db: 6.672642898554619
  disk_margin_deg: 40.23252178300935
  sensitivity_peak_db: 3.835661609109175
  complementary_peak_db: 3.7677279866193416
  min_damping: 0.009997303205506342
  min_decay_rate_per_s: 10.005000003781689
  simultaneous_gain_margin_hz: 217.55861543311292
  simultaneous_phase_margin_hz: 470.3794460236246
  disk_margin_alpha: 0.7325397590205096
  disk_margin_hz: 470.3035244134487
  sensitivity_peak_hz: 467.95597906210185
  complementary_peak_hz: 472.0790465045078
  cross_error_pct:
    '20': 0.006740722053251853
  overshoot_pct: 3.8746901571024672
  settling_time_s: 0.0776653065562313
  peak_time_s: 0.015121169891868578
  loop_cross_error_pct:
    '20': 4.1815413080800665
  loop_bandwidth_hz: 60.03062563381323
  loop_peak_db: 0.30211985168129
  loop_peak_hz: 5.365887980082474
  loop_overshoot_pct: 4.034991399550714
  loop_settling_time_s: 0.07765886295515037
  poles:
  - re: -10.005000003781689
    im: -0.0014529213527369868
    freq_hz: 1.592345223026541
    damping: 0.9999999894556448
  - re: -10.005000003781689
    im: 0.0014529213527369868
    freq_hz: 1.592345223026541
    damping: 0.9999999894556448
  - re: -353.811510414721
    im: -179.45242609565793
    freq_hz: 63.13974838114928
    damping: 0.8918447134978505
  - re: -353.811510414721
    im: 179.45242609565793
    freq_hz: 63.13974838114928
    damping: 0.8918447134978505
  - re: -536.1130872746155
    im: -320.00369060417324
    freq_hz: 99.36924036072163
    damping: 0.8586666013171895
  - re: -536.1130872746155
    im: 320.00369060417324
    freq_hz: 99.36924036072163
    damping: 0.8586666013171895
  - re: -1823.6049231945171
    im: -107.52082354136786
    freq_hz: 290.7397807818869
    damping: 0.998266343162921
  - re: -1823.6049231945171
    im: 107.52082354136786
    freq_hz: 290.7397807818869
    damping: 0.998266343162921
  - re: -29.663162153165135
    im: -2966.9681061114734
    freq_hz: 472.2312395019083
    damping: 0.009997303205506342
  - re: -29.663162153165135
    im: 2966.9681061114734
    freq_hz: 472.2312395019083
    damping: 0.009997303205506342
  loop_at_a_time:
    gain_margin_db: 18.60431709465413
    gain_margin_hz: 217.55861543311286
    phase_margin_deg: 68.22047487887622
    phase_margin_hz: 38.154531496994174
    gain_crossings:
    - freq_hz: 38.154531496994174
      phase_margin_deg: 68.22047487887622
    - freq_hz: 472.1440493931078
      phase_margin_deg: -80.79872028989041
    - freq_hz: 477.4162303030218
      phase_margin_deg: -178.91830793141654
    phase_crossings:
    - freq_hz: 217.55861543311286
      gain_margin_db: 18.60431709465413
  simultaneous:
    gain_margin_db: 15.572963806294123
    gain_margin_hz: 217.55861543311292
    phase_margin_deg: 40.236026834237805
    phase_margin_hz: 470.3794460236246
    gain_crossings:
    - freq_hz: -35.540426923699656
      phase_margin_deg: -69.10921288040811
    - freq_hz: 41.42260863381127
      phase_margin_deg: 66.47425410968096
    - freq_hz: 470.3794460236246
      phase_margin_deg: -40.236026834237805
    - freq_hz: 484.0325132089384
      phase_margin_deg: 138.525892196373
    phase_crossings:
    - freq_hz: -217.5586154331129
      gain_margin_db: 24.11661964277851
    - freq_hz: 217.55861543311292
      gain_margin_db: 15.572963806294123
  freq_range_hz:
  - 0.0015285253518517849
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 4.181541308080067
  loop_worst_at_hz: 20.000000000000004
  compensated_worst_pct: 0.006747371711243426
  compensated_worst_at_hz: 8.535928210458481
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
  convex_solves: 145
  clarabel_iterations: 1025
  outer_iterations: 11
  evaluations: 759
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/mg4_classic.yaml; regenerate with `dtg-synth specs/mg4_classic.yaml`
name: mg4_classic
gyro: MG-4
loop:
  K: 0.40986534506118655
  T1: 0.2999999962791812
  T2: 0.0005124616658854875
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
  value: 3.911983689750577
  unit: '%'
implied_amplifier_gain_a_per_v: 5.254683911040853
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.3748728836756294
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.03054387829077
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 17.81834212990009
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 310.0 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.12139837956545
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 464.8 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 3.911983689750577
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.096598111223428
  unit: dB
  met: true
  note: max |main| (loop outputs), at 2.271 Hz
active_constraints:
- constraint: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.12139837956545
  unit: deg
  sensitivity: 0.0014119364033479292
  sensitivity_unit: '% per deg'
  relaxed_limit: 40.5
  objective_change: -0.006353713815065681
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.03054387829077
  unit: Hz
  sensitivity: 0.013732476600040375
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.08239485960024226
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.2999999962791812
  unit: s
  sensitivity: -0.08068073747322696
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.0076896955953187985
metrics:
  stable: true
  bandwidth_hz: 60.03054387829077
  bandwidth_above_range: false
  peak_db: 0.096598111223428
  peak_hz: 2.2705439413522974
  gain_margin_db: 17.81834212990009
  gain_margin_hz: 310.0384901074273
  phase_margin_deg: 45.12139837956545
  phase_margin_hz: 464.7587493275753
  simultaneous_gain_margin_db: 13.964295949269195
  simultaneous_phase_margin_deg: 22.427542533514043
  disk_margin_db: 3.4885195439753196
  disk_margin_deg: 22.41691761741922
  sensitivity_peak_db: 8.42561085365418
  complementary_peak_db: 8.325637535945987
  min_damping: 0.0123249187241082
  min_decay_rate_per_s: 3.3748728836756294
  simultaneous_gain_margin_hz: 310.0384901074273
  simultaneous_phase_margin_hz: 463.59027346384056
  disk_margin_alpha: 0.3963175174290782
  disk_margin_hz: 463.4028096604061
  sensitivity_peak_hz: 462.15302953114644
  complementary_peak_hz: 464.56907570274643
  cross_error_pct:
    '20': 3.911983689750577
  overshoot_pct: 1.237752535609804
  settling_time_s: 0.009563001510575693
  peak_time_s: 0.0196572402224984
  poles:
  - re: -3.3748728836756294
    im: -0.00004790747688201236
    freq_hz: 0.5371277017978933
    damping: 0.9999999998992462
  - re: -3.3748728836756294
    im: 0.00004790747688201236
    freq_hz: 0.5371277017978933
    damping: 0.9999999998992462
  - re: -390.9005205140628
    im: -104.4219162725799
    freq_hz: 64.39526878390602
    damping: 0.9661229974174237
  - re: -390.9005205140628
    im: 104.4219162725799
    freq_hz: 64.39526878390602
    damping: 0.9661229974174237
  - re: -988.1258783852857
    im: -349.0319585190147
    freq_hz: 166.78770267463543
    damping: 0.9429059542167052
  - re: -988.1258783852857
    im: 349.0319585190147
    freq_hz: 166.78770267463543
    damping: 0.9429059542167052
  - re: -2484.337064215191
    im: -164.70010629371117
    freq_hz: 396.26246660891195
    damping: 0.9978096776611611
  - re: -2484.337064215191
    im: 164.70010629371117
    freq_hz: 396.26246660891195
    damping: 0.9978096776611611
  - re: -35.99260592341994
    im: -2920.0900161397876
    freq_hz: 464.7820627219112
    damping: 0.0123249187241082
  - re: -35.99260592341994
    im: 2920.0900161397876
    freq_hz: 464.7820627219112
    damping: 0.0123249187241082
  loop_at_a_time:
    gain_margin_db: 17.81834212990009
    gain_margin_hz: 310.0384901074273
    phase_margin_deg: 45.12139837956545
    phase_margin_hz: 464.7587493275753
    gain_crossings:
    - freq_hz: 42.851807509472344
      phase_margin_deg: 73.88859387776905
    - freq_hz: 464.7587493275753
      phase_margin_deg: -45.12139837956545
    - freq_hz: 477.28943306280325
      phase_margin_deg: -178.70677841864725
    phase_crossings:
    - freq_hz: 310.0384901074273
      gain_margin_db: 17.81834212990009
  simultaneous:
    gain_margin_db: 13.964295949269195
    gain_margin_hz: 310.0384901074273
    phase_margin_deg: 22.427542533514043
    phase_margin_hz: 463.59027346384056
    gain_crossings:
    - freq_hz: -39.52655353354843
      phase_margin_deg: -74.72481610583219
    - freq_hz: 47.1702696193327
      phase_margin_deg: 72.08311280553919
    - freq_hz: 463.59027346384056
      phase_margin_deg: -22.427542533514043
    - freq_hz: 489.6315057634715
      phase_margin_deg: 154.71119762266318
    phase_crossings:
    - freq_hz: -310.0384901074274
      gain_margin_db: 27.412868183247447
    - freq_hz: 310.0384901074273
      gain_margin_db: 13.964295949269195
  freq_range_hz:
  - 0.0005305164835528367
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
  convex_solves: 56
  clarabel_iterations: 511
  outer_iterations: 12
  evaluations: 547
  grid_refinements: 0
  grid_points: 385

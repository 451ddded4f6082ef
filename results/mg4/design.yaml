generated_by: dtg-synth 0.1.0 from specs/mg4.yaml; regenerate with `dtg-synth specs/mg4.yaml`
name: mg4
gyro: MG-4
loop:
  K: 0.40986534499767463
  T1: 0.29999999627918705
  T2: 0.000512461666195623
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
  value: 3.911983689843198
  unit: '%'
implied_amplifier_gain_a_per_v: 5.254683910226598
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.3748728836820727
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.03054387829087
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 17.818342134464388
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 310.0 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.121398447480715
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 464.8 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 3.911983689843198
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.09659811124066638
  unit: dB
  met: true
  note: max |main| (loop outputs), at 2.271 Hz
active_constraints:
- constraint: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.121398447480715
  unit: deg
  sensitivity: 0.0014119364038267998
  sensitivity_unit: '% per deg'
  relaxed_limit: 40.5
  objective_change: -0.006353713817220599
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.03054387829087
  unit: Hz
  sensitivity: 0.013732476603095055
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.08239485961857033
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.29999999627918705
  unit: s
  sensitivity: -0.08068073748012831
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.0076896955959765674
metrics:
  stable: true
  bandwidth_hz: 60.03054387829087
  bandwidth_above_range: false
  peak_db: 0.09659811124066638
  peak_hz: 2.2705443372888117
  gain_margin_db: 17.818342134464388
  gain_margin_hz: 310.0384899194742
  phase_margin_deg: 45.121398447480715
  phase_margin_hz: 464.75874934446443
  simultaneous_gain_margin_db: 13.964295955091323
  simultaneous_gain_margin_hz: 310.0384899194742
  simultaneous_phase_margin_deg: 22.427542567270166
  simultaneous_phase_margin_hz: 463.5902734786359
  cross_error_pct:
    '20': 3.911983689843198
  overshoot_pct: 1.2377525357921026
  settling_time_s: 0.009563001509904084
  peak_time_s: 0.019657240186821173
  poles:
  - re: -3.3748728836820727
    im: -0.000047907483075171865
    freq_hz: 0.5371277017989187
    damping: 0.9999999998992462
  - re: -3.3748728836820727
    im: 0.000047907483075171865
    freq_hz: 0.5371277017989187
    damping: 0.9999999998992462
  - re: -390.90052053817607
    im: -104.42191638340094
    freq_hz: 64.39526879216572
    damping: 0.9661229973530998
  - re: -390.90052053817607
    im: 104.42191638340094
    freq_hz: 64.39526879216572
    damping: 0.9661229973530998
  - re: -988.125877313413
    im: -349.03195840982045
    freq_hz: 166.78770250799332
    damping: 0.9429059541359678
  - re: -988.125877313413
    im: 349.03195840982045
    freq_hz: 166.78770250799332
    damping: 0.9429059541359678
  - re: -2484.3370628914445
    im: -164.70010618183093
    freq_hz: 396.26246639751474
    damping: 0.9978096776618006
  - re: -2484.3370628914445
    im: 164.70010618183093
    freq_hz: 396.26246639751474
    damping: 0.9978096776618006
  - re: -35.992605933037204
    im: -2920.090016247954
    freq_hz: 464.782062739144
    damping: 0.01232491872694446
  - re: -35.992605933037204
    im: 2920.090016247954
    freq_hz: 464.782062739144
    damping: 0.01232491872694446
  loop_at_a_time:
    gain_margin_db: 17.818342134464388
    gain_margin_hz: 310.0384899194742
    phase_margin_deg: 45.121398447480715
    phase_margin_hz: 464.75874934446443
    gain_crossings:
    - freq_hz: 42.85180750208041
      phase_margin_deg: 73.88859387086447
    - freq_hz: 464.75874934446443
      phase_margin_deg: -45.121398447480715
    - freq_hz: 477.2894330631566
      phase_margin_deg: -178.70677841837832
    phase_crossings:
    - freq_hz: 310.0384899194742
      gain_margin_db: 17.818342134464388
  simultaneous:
    gain_margin_db: 13.964295955091323
    gain_margin_hz: 310.0384899194742
    phase_margin_deg: 22.427542567270166
    phase_margin_hz: 463.5902734786359
    gain_crossings:
    - freq_hz: -39.526553527335125
      phase_margin_deg: -74.72481609928184
    - freq_hz: 47.17026961014419
      phase_margin_deg: 72.08311279843203
    - freq_hz: 463.5902734786359
      phase_margin_deg: -22.427542567270166
    - freq_hz: 489.6315057517893
      phase_margin_deg: 154.71119759253062
    phase_crossings:
    - freq_hz: -310.0384899194742
      gain_margin_db: 27.412868177245716
    - freq_hz: 310.0384899194742
      gain_margin_db: 13.964295955091323
  freq_range_hz:
  - 0.0005305164835528266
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
    simultaneous_gain_margin_hz: 148.16518863250744
    simultaneous_phase_margin_deg: 48.19843323505296
    simultaneous_phase_margin_hz: 35.5523509244601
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
  convex_solves: 87
  clarabel_iterations: 754
  outer_iterations: 17
  evaluations: 896
  grid_refinements: 0
  grid_points: 385

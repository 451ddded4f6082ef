generated_by: dtg-synth 0.1.0 from specs/mg4_comp.yaml; regenerate with `dtg-synth specs/mg4_comp.yaml`
name: mg4_comp
gyro: MG-4
loop:
  K: 0.40906033034660433
  T1: 0.2999999996637258
  T2: 0.0005164066345309183
compensator:
  num:
  - -7.359940425590216e-8
  - 0.00033745355000068777
  - -6.885196721449008e-6
  den:
  - 3.013340781804298e-6
  - 0.0034717953751938193
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - -0.017785853326960997
  - 0.04615205496786611
  - -0.028366223228447503
  a:
  - 1.0
  - -1.8880115017847865
  - 0.8911468577179114
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 0.2
  cross_error_at_hz: 20.0
  peak_db: 3.0
  cross_error_band_hz:
  - 0.1
  - 20.0
status: met
objective:
  name: min_cross_error
  value: 3.913168178794314
  unit: '%'
implied_amplifier_gain_a_per_v: 5.24436320957185
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.374955518643409
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.6958416653974
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 17.87474079540673
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 307.7 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.9803649660405
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 465.0 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.2
  value: 0.0006928830467384909
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 15.02 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.09661867639612301
  unit: dB
  met: true
  note: max |main| (compensated outputs), at 2.252 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.6958416653974
  unit: Hz
  sensitivity: 0.013731898921873894
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.08239139353124336
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.2999999996637258
  unit: s
  sensitivity: -0.08109572945356942
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.007729248555582591
metrics:
  stable: true
  bandwidth_hz: 60.6958416653974
  bandwidth_above_range: false
  peak_db: 0.09661867639612301
  peak_hz: 2.2518157364208737
  gain_margin_db: 17.87474079540673
  gain_margin_hz: 307.66596329174735
  phase_margin_deg: 45.9803649660405
  phase_margin_hz: 464.9716068319733
  simultaneous_gain_margin_db: 14.036754917627226
  simultaneous_gain_margin_hz: 307.66596329174735
  simultaneous_phase_margin_deg: 22.854512264243397
  simultaneous_phase_margin_hz: 463.776838434806
  cross_error_pct:
    '20': 0.000691925389731857
  overshoot_pct: 1.201232191209689
  settling_time_s: 0.009574198524273053
  peak_time_s: 0.021807653306391134
  loop_cross_error_pct:
    '20': 3.913168178794313
  loop_bandwidth_hz: 60.03054678724822
  loop_peak_db: 0.09681723470888878
  loop_peak_hz: 2.2737147116881955
  loop_overshoot_pct: 1.2401133973905187
  loop_settling_time_s: 0.009554433572520046
  poles:
  - re: -3.374955518643409
    im: -0.00004800635841289733
    freq_hz: 0.5371408535617099
    damping: 0.9999999998988347
  - re: -3.374955518643409
    im: 0.00004800635841289733
    freq_hz: 0.5371408535617099
    damping: 0.9999999998988347
  - re: -391.19840646577546
    im: -105.84612089302095
    freq_hz: 64.49990333066927
    damping: 0.9652907508947518
  - re: -391.19840646577546
    im: 105.84612089302095
    freq_hz: 64.49990333066927
    damping: 0.9652907508947518
  - re: -974.6183133453485
    im: -347.6795759055191
    freq_hz: 164.68975953783934
    damping: 0.9418637967053346
  - re: -974.6183133453485
    im: 347.6795759055191
    freq_hz: 164.68975953783934
    damping: 0.9418637967053346
  - re: -2467.619520783975
    im: -163.28662796046572
    freq_hz: 393.5927363830014
    damping: 0.9978178154707052
  - re: -2467.619520783975
    im: 163.28662796046572
    freq_hz: 393.5927363830014
    damping: 0.9978178154707052
  - re: -36.10573845800942
    im: -2921.4531249415945
    freq_hz: 464.99921391795505
    damping: 0.012357884868573666
  - re: -36.10573845800942
    im: 2921.4531249415945
    freq_hz: 464.99921391795505
    damping: 0.012357884868573666
  loop_at_a_time:
    gain_margin_db: 17.87474079540673
    gain_margin_hz: 307.66596329174735
    phase_margin_deg: 45.9803649660405
    phase_margin_hz: 464.9716068319733
    gain_crossings:
    - freq_hz: 42.758096095414516
      phase_margin_deg: 73.80092761483165
    - freq_hz: 464.9716068319733
      phase_margin_deg: -45.9803649660405
    - freq_hz: 477.29386289396683
      phase_margin_deg: -178.703626062655
    phase_crossings:
    - freq_hz: 307.66596329174735
      gain_margin_db: 17.87474079540673
  simultaneous:
    gain_margin_db: 14.036754917627226
    gain_margin_hz: 307.66596329174735
    phase_margin_deg: 22.854512264243397
    phase_margin_hz: 463.776838434806
    gain_crossings:
    - freq_hz: -39.44777079777258
      phase_margin_deg: -74.64163273342751
    - freq_hz: 47.05381503256059
      phase_margin_deg: 71.99289127702343
    - freq_hz: 463.776838434806
      phase_margin_deg: -22.854512264243397
    - freq_hz: 489.4840421599213
      phase_margin_deg: 154.32991917079522
    phase_crossings:
    - freq_hz: -307.6659632917473
      gain_margin_db: 27.33689942028368
    - freq_hz: 307.66596329174735
      gain_margin_db: 14.036754917627226
  freq_range_hz:
  - 0.0005305164775676478
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 3.913168178794314
  loop_worst_at_hz: 20.000000000000004
  compensated_worst_pct: 0.0006928830467384909
  compensated_worst_at_hz: 15.020350986556583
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
  convex_solves: 225
  clarabel_iterations: 1853
  outer_iterations: 17
  evaluations: 1255
  grid_refinements: 0
  grid_points: 385

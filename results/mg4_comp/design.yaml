generated_by: dtg-synth 0.1.0 from specs/mg4_comp.yaml; regenerate with `dtg-synth specs/mg4_comp.yaml`
name: mg4_comp
gyro: MG-4
loop:
  K: 0.37392886249221746
  T1: 0.2999999998864373
  T2: 0.0007264280412262578
compensator:
  num:
  - -2.661082623326383e-7
  - 0.00033803741910938523
  - -0.000025094181419735524
  den:
  - 2.7052284251346063e-6
  - 0.0032895157243184635
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - -0.0867648801320586
  - 0.1852989411724725
  - -0.09853414840948509
  a:
  - 1.0
  - -1.8819890413458906
  - 0.8854706879365061
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 0.2
  cross_error_at_hz: 20.0
  peak_db: 3.0
  disk_margin_deg: 40.0
  sensitivity_peak_db: 4.5
  complementary_peak_db: 4.5
  cross_error_band_hz:
  - 0.1
  - 20.0
status: met
objective:
  name: min_cross_error
  value: 3.996484880781906
  unit: '%'
implied_amplifier_gain_a_per_v: 4.793959775541249
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.3789076647702716
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.766089202276014
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.54466814076788
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 218.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 69.49616698581622
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 38.61 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.2
  value: 0.002492089715755649
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 13.26 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.10766267203089852
  unit: dB
  met: true
  note: max |main| (compensated outputs), at 2.472 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.10171159587562
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7300, at 470.2 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.8597069657854552
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 467.8 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.790753689806061
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.0 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.766089202276014
  unit: Hz
  sensitivity: 0.015296110586638788
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.09177666351983273
- constraint: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.10171159587562
  unit: deg
  sensitivity: 0.008358958836092419
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.033435835344369676
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.2999999998864373
  unit: s
  sensitivity: -0.09255700073438893
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.008821624382143643
metrics:
  stable: true
  bandwidth_hz: 60.766089202276014
  bandwidth_above_range: false
  peak_db: 0.10766267203089852
  peak_hz: 2.4717342563210583
  gain_margin_db: 18.54466814076788
  gain_margin_hz: 218.56134994195122
  phase_margin_deg: 69.49616698581622
  phase_margin_hz: 38.61012103736026
  simultaneous_gain_margin_db: 15.504556652792928
  simultaneous_phase_margin_deg: 40.105325006065186
  disk_margin_db: 6.646692408516268
  disk_margin_deg: 40.10171159587562
  sensitivity_peak_db: 3.8597069657854552
  complementary_peak_db: 3.790753689806061
  min_damping: 0.010115869096360832
  min_decay_rate_per_s: 3.3789076647702716
  simultaneous_gain_margin_hz: 218.56134994195114
  simultaneous_phase_margin_hz: 470.28132132811896
  disk_margin_alpha: 0.729951489706591
  disk_margin_hz: 470.20329042677196
  sensitivity_peak_hz: 467.8405375830185
  complementary_peak_hz: 471.99380233943896
  cross_error_pct:
    '20': 0.002475129926067936
  overshoot_pct: 1.5194111439756686
  settling_time_s: 0.008993591255681131
  peak_time_s: 0.015036727652855466
  loop_cross_error_pct:
    '20': 3.9964848807819044
  loop_bandwidth_hz: 60.03071331148162
  loop_peak_db: 0.10790280501805843
  loop_peak_hz: 2.5028736296817424
  loop_overshoot_pct: 1.6774266020749389
  loop_settling_time_s: 0.009063098900665699
  poles:
  - re: -3.3789076647702716
    im: -0.000052749981341297895
    freq_hz: 0.5377698571648143
    damping: 0.9999999998781397
  - re: -3.3789076647702716
    im: 0.000052749981341297895
    freq_hz: 0.5377698571648143
    damping: 0.9999999998781397
  - re: -360.49382605644666
    im: -193.58736379769766
    freq_hz: 65.12371850432665
    damping: 0.8810058099981128
  - re: -360.49382605644666
    im: 193.58736379769766
    freq_hz: 65.12371850432665
    damping: 0.8810058099981128
  - re: -532.5215790380649
    im: -335.4510173517466
    freq_hz: 100.16734909839158
    damping: 0.8461184444819294
  - re: -532.5215790380649
    im: 335.4510173517466
    freq_hz: 100.16734909839158
    damping: 0.8461184444819294
  - re: -1826.793594801443
    im: -108.31569304508214
    freq_hz: 291.2538557912701
    damping: 0.9982468037423222
  - re: -1826.793594801443
    im: 108.31569304508214
    freq_hz: 291.2538557912701
    damping: 0.9982468037423222
  - re: -30.009775480075472
    im: -2966.4519867410704
    freq_hz: 472.1496554804372
    damping: 0.010115869096360832
  - re: -30.009775480075472
    im: 2966.4519867410704
    freq_hz: 472.1496554804372
    damping: 0.010115869096360832
  loop_at_a_time:
    gain_margin_db: 18.54466814076788
    gain_margin_hz: 218.56134994195122
    phase_margin_deg: 69.49616698581622
    phase_margin_hz: 38.61012103736026
    gain_crossings:
    - freq_hz: 38.61012103736026
      phase_margin_deg: 69.49616698581622
    - freq_hz: 472.06065642468354
      phase_margin_deg: -80.54106466800306
    - freq_hz: 477.41492916380304
      phase_margin_deg: -178.90639639408508
    phase_crossings:
    - freq_hz: 218.56134994195122
      gain_margin_db: 18.54466814076788
  simultaneous:
    gain_margin_db: 15.504556652792928
    gain_margin_hz: 218.56134994195114
    phase_margin_deg: 40.105325006065186
    phase_margin_hz: 470.28132132811896
    gain_crossings:
    - freq_hz: -35.93531802510457
      phase_margin_deg: -70.52488880213218
    - freq_hz: 41.96210741713673
      phase_margin_deg: 67.59090296836428
    - freq_hz: 470.28132132811896
      phase_margin_deg: -40.105325006065186
    - freq_hz: 484.1167202767639
      phase_margin_deg: 138.6365505011036
    phase_crossings:
    - freq_hz: -218.56134994195114
      gain_margin_db: 24.094310411535744
    - freq_hz: 218.56134994195114
      gain_margin_db: 15.504556652792928
  freq_range_hz:
  - 0.0005305164771738075
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 3.996484880781906
  loop_worst_at_hz: 20.000000000000004
  compensated_worst_pct: 0.002492089715755649
  compensated_worst_at_hz: 13.255298192655339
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
  clarabel_iterations: 990
  outer_iterations: 11
  evaluations: 727
  grid_refinements: 0
  grid_points: 385

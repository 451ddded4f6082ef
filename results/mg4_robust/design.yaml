generated_by: dtg-synth 0.1.0 from specs/mg4_robust.yaml; regenerate with `dtg-synth specs/mg4_robust.yaml`
name: mg4_robust
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.3746206000167247
    T1: 0.3
    T2: 0.0007811284668619958
  num:
  - 0.1123861800050174
  - 0.3746206000167247
  den:
  - 1.8304850452265158e-7
  - 0.0004686770801171974
  - 0.3
  - 0.0
  implied_amplifier_gain_a_per_v: 4.802828205342625
loop:
  K: 0.3746206000167247
  T1: 0.3
  T2: 0.0007811284668619958
compensator:
  num:
  - -2.455142222061557e-7
  - 0.0003418067198500925
  - -0.000016421759603788128
  den:
  - 2.84238431562037e-6
  - 0.00337187444346338
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - -0.0758007605840398
  - 0.16294406534419048
  - -0.08714335925452364
  a:
  - 1.0
  - -1.884788460379639
  - 0.8881068850950626
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 0.35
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
  value: 4.049351843511309
  unit: '%'
implied_amplifier_gain_a_per_v: 4.802828205342625
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.3788038685985304
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 62.36658748716033
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.223398106227528
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 203.2 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 68.0845795632479
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 38.51 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.35
  value: 0.019888965455911924
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 11.99 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.10843908905714962
  unit: dB
  met: true
  note: max |main| (compensated outputs), at 2.613 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 43.286416275973096
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7936, at 471.1 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.3138465388188667
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 468.5 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.2524998581917375
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.9 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 62.36658748716033
  unit: Hz
  sensitivity: 0.015666388317755714
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.09399832990653428
- constraint: disk_margin_deg
  kind: min
  limit: 40.0
  value: 43.286416275973096
  unit: deg
  sensitivity: 0.010626957748491473
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.04250783099396589
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.3
  unit: s
  sensitivity: -0.10115945449079516
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.009641525796425113
metrics:
  stable: true
  bandwidth_hz: 62.36658748716033
  bandwidth_above_range: false
  peak_db: 0.10843908905714962
  peak_hz: 2.61328775082667
  gain_margin_db: 18.223398106227528
  gain_margin_hz: 203.21881405320684
  phase_margin_deg: 68.0845795632479
  phase_margin_hz: 38.50680219185777
  simultaneous_gain_margin_db: 15.354771326435408
  simultaneous_phase_margin_deg: 43.28923713443538
  disk_margin_db: 7.293470437405965
  disk_margin_deg: 43.286416275973096
  sensitivity_peak_db: 3.3138465388188667
  complementary_peak_db: 3.2524998581917375
  min_damping: 0.009437379410981899
  min_decay_rate_per_s: 3.3788038685985304
  simultaneous_gain_margin_hz: 203.21881405320684
  simultaneous_phase_margin_hz: 471.1173020003123
  disk_margin_alpha: 0.7936012190651781
  disk_margin_hz: 471.0532079574118
  sensitivity_peak_hz: 468.5251024307115
  complementary_peak_hz: 472.87068793406957
  cross_error_pct:
    '20': 0.007607754563918764
  overshoot_pct: 2.0104331127407615
  settling_time_s: 0.013214593107910292
  settling_time_0p1_pct_s: 0.7774215738455273
  peak_time_s: 0.0129018155333998
  loop_cross_error_pct:
    '20': 4.049351843511309
  loop_bandwidth_hz: 61.625369094800014
  loop_peak_db: 0.10871102746802686
  loop_peak_hz: 2.6545844730350896
  loop_overshoot_pct: 2.136121406323088
  loop_settling_time_s: 0.014528187758067418
  loop_settling_time_0p1_pct_s: 0.777420768020813
  poles:
  - re: -3.3788038685985304
    im: -0.00005262463369504901
    freq_hz: 0.5377533374906986
    damping: 0.9999999998787107
  - re: -3.3788038685985304
    im: 0.00005262463369504901
    freq_hz: 0.5377533374906986
    damping: 0.9999999998787107
  - re: -342.28526473449955
    im: -218.69774201154962
    freq_hz: 64.646673933307
    damping: 0.8426789580267409
  - re: -342.28526473449955
    im: 218.69774201154962
    freq_hz: 64.646673933307
    damping: 0.8426789580267409
  - re: -469.31265381942853
    im: -346.4598133200963
    freq_hz: 92.84188290277207
    damping: 0.8045229844073675
  - re: -469.31265381942853
    im: 346.4598133200963
    freq_hz: 92.84188290277207
    damping: 0.8045229844073675
  - re: -1717.37372163152
    im: -99.62617804512175
    freq_hz: 273.7880400308
    damping: 0.9983216100419607
  - re: -1717.37372163152
    im: 99.62617804512175
    freq_hz: 273.7880400308
    damping: 0.9983216100419607
  - re: -28.047857693349208
    im: -2971.864054111925
    freq_hz: 473.0079188974904
    damping: 0.009437379410981899
  - re: -28.047857693349208
    im: 2971.864054111925
    freq_hz: 473.0079188974904
    damping: 0.009437379410981899
  loop_at_a_time:
    gain_margin_db: 18.223398106227528
    gain_margin_hz: 203.21881405320684
    phase_margin_deg: 68.0845795632479
    phase_margin_hz: 38.50680219185777
    gain_crossings:
    - freq_hz: 38.50680219185777
      phase_margin_deg: 68.0845795632479
    - freq_hz: 472.923426519627
      phase_margin_deg: -86.89706430425645
    - freq_hz: 477.4255470281544
      phase_margin_deg: -178.9723803613637
    phase_crossings:
    - freq_hz: 203.21881405320684
      gain_margin_db: 18.223398106227528
  simultaneous:
    gain_margin_db: 15.354771326435408
    gain_margin_hz: 203.21881405320684
    phase_margin_deg: 43.28923713443538
    phase_margin_hz: 471.1173020003123
    gain_crossings:
    - freq_hz: -35.864261523927965
      phase_margin_deg: -69.1865418737757
    - freq_hz: 41.806230179563435
      phase_margin_deg: 66.08248350245398
    - freq_hz: 471.1173020003123
      phase_margin_deg: -43.28923713443538
    - freq_hz: 483.38791597116136
      phase_margin_deg: 135.64837019396194
    phase_crossings:
    - freq_hz: -203.21881405320684
      gain_margin_db: 23.250871100692095
    - freq_hz: 203.21881405320684
      gain_margin_db: 15.354771326435408
  freq_range_hz:
  - 0.0005305164769729845
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 4.049351843511309
  loop_worst_at_hz: 20.0
  compensated_worst_pct: 0.019888965455911924
  compensated_worst_at_hz: 11.990476369578241
robust:
  tolerances:
    A_pct: 5.0
    H_pct: 2.0
    K_pct: 0.0
  design_plants: 5
  samples_per_axis: 9
  samples: 81
  all_stable: true
  worst_checks:
  - requirement: stable
    kind: max
    limit: 0.0
    value: -3.3778698907578204
    unit: 1/s
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: bandwidth_hz
    kind: min
    limit: 60.0
    value: 60.753378561825436
    unit: Hz
    met: true
    note: worst over the box at A×1.0500, H×1.0200, K×1.0000
  - requirement: gain_margin_db
    kind: min
    limit: 10.0
    value: 17.712981238553283
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: phase_margin_deg
    kind: min
    limit: 45.0
    value: 67.69791711038593
    unit: deg
    met: true
    note: loop-at-a-time, minimum over gain crossovers, at 39.24 Hz
  - requirement: cross_error_pct
    kind: max
    limit: 0.35
    value: 0.2976703301711541
    unit: '%'
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  - requirement: peak_db
    kind: max
    limit: 3.0
    value: 0.11028927108158297
    unit: dB
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  - requirement: disk_margin_deg
    kind: min
    limit: 40.0
    value: 40.20152069804279
    unit: deg
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: sensitivity_peak_db
    kind: max
    limit: 4.5
    value: 3.845825703047776
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: complementary_peak_db
    kind: max
    limit: 4.5
    value: 3.7698998280803053
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  worst_band_cross_pct: 0.2976703301711541
  worst_band_cross_at:
    A_factor: 0.95
    H_factor: 1.02
    K_factor: 1.0
    freq_hz: 19.999999999999996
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
  convex_solves: 114
  clarabel_iterations: 0
  outer_iterations: 12
  evaluations: 603
  grid_refinements: 0
  grid_points: 862

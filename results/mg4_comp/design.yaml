generated_by: dtg-synth 0.1.0 from specs/mg4_comp.yaml; regenerate with `dtg-synth specs/mg4_comp.yaml`
name: mg4_comp
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.3597503499188101
    T1: 0.04630979316773453
    T2: 0.0007264280412262578
  num:
  - 0.01665996429676022
  - 0.3597503499188101
  den:
  - 2.443757129947577e-8
  - 0.00006728146468086106
  - 0.04630979316773453
  - 0.0
  implied_amplifier_gain_a_per_v: 4.6121839733180785
loop:
  K: 0.3597503499188101
  T1: 0.04630979316773453
  T2: 0.0007264280412262578
compensator:
  num:
  - -3.7087714780163714e-7
  - 0.00036160094582770626
  - -0.0002927699653958932
  den:
  - 2.712440055842484e-6
  - 0.003293897421500848
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - -0.12251477752869662
  - 0.25758571852976114
  - -0.13507195769232166
  a:
  - 1.0
  - -1.8821413995997818
  - 0.8856140620218562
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
  settling_time_s: 0.2
  settling_band_pct: 0.1
  cross_error_band_hz:
  - 0.1
  - 20.0
status: met
objective:
  name: min_cross_error
  value: 4.591537960877845
  unit: '%'
implied_amplifier_gain_a_per_v: 4.6121839733180785
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -23.891815682047124
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.767543133053636
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.717721034783466
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 215.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 65.66298247017802
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 37.36 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.2
  value: 0.029276276143943306
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 8.059 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.6623546722143909
  unit: dB
  met: true
  note: max |main| (compensated outputs), at 9.291 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.48223573021625
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7375, at 470.5 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.790072598085027
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 468.2 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.7240601282379524
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.2 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.1999029141863594
  unit: s
  met: true
  note: main-channel unit step (compensated outputs) to ±0.1000 %
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.767543133053636
  unit: Hz
  sensitivity: 0.010590503829185166
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.063543022975111
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.1999029141863594
  unit: s
  sensitivity: -5.217889850571182
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.10435779701142366
metrics:
  stable: true
  bandwidth_hz: 60.767543133053636
  bandwidth_above_range: false
  peak_db: 0.6623546722143909
  peak_hz: 9.290698599058828
  gain_margin_db: 18.717721034783466
  gain_margin_hz: 215.62837927765702
  phase_margin_deg: 65.66298247017802
  phase_margin_hz: 37.36312676281722
  simultaneous_gain_margin_db: 15.703458434095545
  simultaneous_phase_margin_deg: 40.485541418829655
  disk_margin_db: 6.722321437925225
  disk_margin_deg: 40.48223573021625
  sensitivity_peak_db: 3.790072598085027
  complementary_peak_db: 3.7240601282379524
  min_damping: 0.009772651575899962
  min_decay_rate_per_s: 23.891815682047124
  simultaneous_gain_margin_hz: 215.628379277657
  simultaneous_phase_margin_hz: 470.5645130543014
  disk_margin_alpha: 0.7374867317496474
  disk_margin_hz: 470.4924908164076
  sensitivity_peak_hz: 468.1742305684778
  complementary_peak_hz: 472.239316294905
  cross_error_pct:
    '20': 0.029275083742505984
  overshoot_pct: 8.11011002567492
  settling_time_s: 0.07455570532999327
  settling_time_0p1_pct_s: 0.1999029141863594
  peak_time_s: 0.0149507451566889
  loop_cross_error_pct:
    '20': 4.591537960877845
  loop_bandwidth_hz: 60.03045756300493
  loop_peak_db: 0.6657983519121592
  loop_peak_hz: 9.369745454253108
  loop_overshoot_pct: 8.278134757097265
  loop_settling_time_s: 0.07455179975512645
  loop_settling_time_0p1_pct_s: 0.19989999998523597
  poles:
  - re: -23.891815682047124
    im: -0.02256720929031746
    freq_hz: 3.8025022615145723
    damping: 0.9999995539052463
  - re: -23.891815682047124
    im: 0.02256720929031746
    freq_hz: 3.8025022615145723
    damping: 0.9999995539052463
  - re: -337.51389454905205
    im: -150.67305187855695
    freq_hz: 58.82664621847215
    damping: 0.91314069614274
  - re: -337.51389454905205
    im: 150.67305187855695
    freq_hz: 58.82664621847215
    damping: 0.91314069614274
  - re: -545.272411540447
    im: -288.71511759087275
    freq_hz: 98.19723557117909
    damping: 0.8837601091671785
  - re: -545.272411540447
    im: 288.71511759087275
    freq_hz: 98.19723557117909
    damping: 0.8837601091671785
  - re: -1817.5135438556752
    im: -106.00348242123681
    freq_hz: 289.7578329661755
    damping: 0.9983035201497595
  - re: -1817.5135438556752
    im: 106.00348242123681
    freq_hz: 289.7578329661755
    damping: 0.9983035201497595
  - re: -29.0060174135785
    im: -2967.9388494996265
    freq_hz: 472.3846967147689
    damping: 0.009772651575899962
  - re: -29.0060174135785
    im: 2967.9388494996265
    freq_hz: 472.3846967147689
    damping: 0.009772651575899962
  loop_at_a_time:
    gain_margin_db: 18.717721034783466
    gain_margin_hz: 215.62837927765702
    phase_margin_deg: 65.66298247017802
    phase_margin_hz: 37.36312676281722
    gain_crossings:
    - freq_hz: 37.36312676281722
      phase_margin_deg: 65.66298247017802
    - freq_hz: 472.30090023206986
      phase_margin_deg: -81.29062623798023
    - freq_hz: 477.4186413603616
      phase_margin_deg: -178.94094284476625
    phase_crossings:
    - freq_hz: 215.62837927765702
      gain_margin_db: 18.717721034783466
  simultaneous:
    gain_margin_db: 15.703458434095545
    gain_margin_hz: 215.628379277657
    phase_margin_deg: 40.485541418829655
    phase_margin_hz: 470.5645130543014
    gain_crossings:
    - freq_hz: -34.86293440332757
      phase_margin_deg: -66.28734954889899
    - freq_hz: 40.47487694443807
      phase_margin_deg: 64.21313554606817
    - freq_hz: 470.5645130543014
      phase_margin_deg: -40.485541418829655
    - freq_hz: 483.8732234326886
      phase_margin_deg: 138.31405596613695
    phase_crossings:
    - freq_hz: -215.628379277657
      gain_margin_db: 24.158689217868663
    - freq_hz: 215.628379277657
      gain_margin_db: 15.703458434095545
  freq_range_hz:
  - 0.003436744848231875
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 4.591537960877845
  loop_worst_at_hz: 20.0
  compensated_worst_pct: 0.029276276143943306
  compensated_worst_at_hz: 8.059490890605858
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
  convex_solves: 145
  clarabel_iterations: 0
  outer_iterations: 11
  evaluations: 801
  grid_refinements: 0
  grid_points: 385

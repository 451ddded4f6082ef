generated_by: dtg-synth 0.1.0 from specs/mg4_comp.yaml; regenerate with `dtg-synth specs/mg4_comp.yaml`
name: mg4_comp
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.35975034991881
    T1: 0.046309793167734176
    T2: 0.0007264280412262578
  num:
  - 0.016659964296760085
  - 0.35975034991881
  den:
  - 2.4437571299475585e-8
  - 0.00006728146468086054
  - 0.046309793167734176
  - 0.0
  implied_amplifier_gain_a_per_v: 4.612183973318077
loop:
  K: 0.35975034991881
  T1: 0.046309793167734176
  T2: 0.0007264280412262578
compensator:
  num:
  - -3.708771478039164e-7
  - 0.0003616009458273384
  - -0.00029276996542484913
  den:
  - 2.7124400558424117e-6
  - 0.0032938974215008044
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - -0.12251477752949774
  - 0.2575857185313508
  - -0.13507195769311034
  a:
  - 1.0
  - -1.8821413995997802
  - 0.8856140620218549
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
  value: 4.591537960877849
  unit: '%'
implied_amplifier_gain_a_per_v: 4.612183973318077
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -23.89181568204732
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.767543133053735
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.717721034783462
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 215.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 65.66298247017798
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 37.36 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.2
  value: 0.029276276141613416
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 8.059 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.6623546722143963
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
  value: 3.7240601282379537
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.2 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19990291418633394
  unit: s
  met: true
  note: main-channel unit step (compensated outputs) to ±0.1000 %
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.767543133053735
  unit: Hz
  sensitivity: 0.01059050170748728
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.06354301024492368
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19990291418633394
  unit: s
  sensitivity: -5.217894725408143
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.10435789450816288
metrics:
  stable: true
  bandwidth_hz: 60.767543133053735
  bandwidth_above_range: false
  peak_db: 0.6623546722143963
  peak_hz: 9.290697679015027
  gain_margin_db: 18.717721034783462
  gain_margin_hz: 215.62837927765693
  phase_margin_deg: 65.66298247017798
  phase_margin_hz: 37.3631267628172
  simultaneous_gain_margin_db: 15.70345843409555
  simultaneous_phase_margin_deg: 40.485541418829655
  disk_margin_db: 6.7223214379252285
  disk_margin_deg: 40.48223573021625
  sensitivity_peak_db: 3.790072598085027
  complementary_peak_db: 3.7240601282379537
  min_damping: 0.009772651575900028
  min_decay_rate_per_s: 23.89181568204732
  simultaneous_gain_margin_hz: 215.628379277657
  simultaneous_phase_margin_hz: 470.56451305430136
  disk_margin_alpha: 0.7374867317496475
  disk_margin_hz: 470.492490832085
  sensitivity_peak_hz: 468.17423072307736
  complementary_peak_hz: 472.2393163499711
  cross_error_pct:
    '20': 0.029275083740847366
  overshoot_pct: 8.110110025675098
  settling_time_s: 0.07455570532999302
  settling_time_0p1_pct_s: 0.19990291418633394
  peak_time_s: 0.014950745156691253
  loop_cross_error_pct:
    '20': 4.591537960877849
  loop_bandwidth_hz: 60.030457563004944
  loop_peak_db: 0.6657983519121645
  loop_peak_hz: 9.369745371302129
  loop_overshoot_pct: 8.27813475709748
  loop_settling_time_s: 0.07455179975512682
  loop_settling_time_0p1_pct_s: 0.19989999998523988
  poles:
  - re: -23.89181568204732
    im: -0.02256720929903612
    freq_hz: 3.8025022615146047
    damping: 0.999999553905246
  - re: -23.89181568204732
    im: 0.02256720929903612
    freq_hz: 3.8025022615146047
    damping: 0.999999553905246
  - re: -337.5138945490486
    im: -150.6730518785578
    freq_hz: 58.82664621847171
    damping: 0.9131406961427375
  - re: -337.5138945490486
    im: 150.6730518785578
    freq_hz: 58.82664621847171
    damping: 0.9131406961427375
  - re: -545.2724115404488
    im: -288.71511759087616
    freq_hz: 98.1972355711796
    damping: 0.883760109167177
  - re: -545.2724115404488
    im: 288.71511759087616
    freq_hz: 98.1972355711796
    damping: 0.883760109167177
  - re: -1817.5135438556747
    im: -106.00348242123216
    freq_hz: 289.7578329661754
    damping: 0.9983035201497596
  - re: -1817.5135438556747
    im: 106.00348242123216
    freq_hz: 289.7578329661754
    damping: 0.9983035201497596
  - re: -29.006017413578697
    im: -2967.9388494996265
    freq_hz: 472.3846967147689
    damping: 0.009772651575900028
  - re: -29.006017413578697
    im: 2967.9388494996265
    freq_hz: 472.3846967147689
    damping: 0.009772651575900028
  loop_at_a_time:
    gain_margin_db: 18.717721034783462
    gain_margin_hz: 215.62837927765693
    phase_margin_deg: 65.66298247017798
    phase_margin_hz: 37.3631267628172
    gain_crossings:
    - freq_hz: 37.3631267628172
      phase_margin_deg: 65.66298247017798
    - freq_hz: 472.30090023206986
      phase_margin_deg: -81.29062623798023
    - freq_hz: 477.4186413603617
      phase_margin_deg: -178.9409428447677
    phase_crossings:
    - freq_hz: 215.62837927765693
      gain_margin_db: 18.717721034783462
  simultaneous:
    gain_margin_db: 15.70345843409555
    gain_margin_hz: 215.628379277657
    phase_margin_deg: 40.485541418829655
    phase_margin_hz: 470.56451305430136
    gain_crossings:
    - freq_hz: -34.86293440332756
      phase_margin_deg: -66.28734954889899
    - freq_hz: 40.47487694443809
      phase_margin_deg: 64.21313554606812
    - freq_hz: 470.56451305430136
      phase_margin_deg: -40.485541418829655
    - freq_hz: 483.8732234326886
      phase_margin_deg: 138.31405596613695
    phase_crossings:
    - freq_hz: -215.62837927765693
      gain_margin_db: 24.158689217868666
    - freq_hz: 215.628379277657
      gain_margin_db: 15.70345843409555
  freq_range_hz:
  - 0.003436744848231901
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 4.591537960877849
  loop_worst_at_hz: 20.0
  compensated_worst_pct: 0.029276276141613416
  compensated_worst_at_hz: 8.05949113535528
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
  convex_solves: 144
  clarabel_iterations: 0
  outer_iterations: 11
  evaluations: 798
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/mg4_robust.yaml; regenerate with `dtg-synth specs/mg4_robust.yaml`
name: mg4_robust
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.5547049431550628
    T1: 0.05130605474805388
    T2: 0.000783438514210627
  num:
  - 0.02845972218252977
  - 0.5547049431550628
  den:
  - 3.14904202131105e-8
  - 0.00008039027860364883
  - 0.05130605474805388
  - 0.0
  implied_amplifier_gain_a_per_v: 7.111601835321318
loop:
  K: 0.5547049431550628
  T1: 0.05130605474805388
  T2: 0.000783438514210627
compensator:
  num:
  - 2.7019573575317227e-6
  - 0.00035596934891302844
  - 0.0005490312263003727
  den:
  - 0.000023807920588934504
  - 0.009758672161505274
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - 0.11193174547970586
  - -0.2223982713435109
  - 0.11046675181788479
  a:
  - 1.0
  - -1.9594265846914087
  - 0.9598381351988596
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
  settling_time_s: 0.2
  settling_band_pct: 0.1
  cross_error_band_hz:
  - 0.1
  - 20.0
status: met
objective:
  name: min_cross_error
  value: 4.746259402725932
  unit: '%'
implied_amplifier_gain_a_per_v: 7.111601835321318
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -20.60185218768368
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 100.88095253456164
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 14.504478077478817
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 200.0 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 57.074271173476646
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 55.26 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.35
  value: 0.07008508145047154
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 3.616 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.5963676607970885
  unit: dB
  met: true
  note: max |main| (compensated outputs), at 36.56 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 43.43848075503007
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7967, at 467.8 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 4.30492162904317
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 114.1 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.214459872943759
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 470.6 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19899821234237922
  unit: s
  met: true
  note: main-channel unit step (compensated outputs) to ±0.1000 %
active_constraints:
- constraint: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 4.30492162904317
  unit: dB
  sensitivity: -0.042357714616412655
  sensitivity_unit: '% per dB'
  relaxed_limit: 4.95
  objective_change: -0.019060971577385694
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19899821234237922
  unit: s
  sensitivity: -3.5714604305282354
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.07142920861056472
metrics:
  stable: true
  bandwidth_hz: 100.88095253456164
  bandwidth_above_range: false
  peak_db: 0.5963676607970885
  peak_hz: 36.55636861161106
  gain_margin_db: 14.504478077478817
  gain_margin_hz: 200.0231232723773
  phase_margin_deg: 57.074271173476646
  phase_margin_hz: 55.25887751278518
  simultaneous_gain_margin_db: 11.796292836451418
  simultaneous_phase_margin_deg: 43.44518449684466
  disk_margin_db: 7.325178562605336
  disk_margin_deg: 43.43848075503007
  sensitivity_peak_db: 4.30492162904317
  complementary_peak_db: 3.214459872943759
  min_damping: 0.014434688784321813
  min_decay_rate_per_s: 20.60185218768368
  simultaneous_gain_margin_hz: 200.0231232723773
  simultaneous_phase_margin_hz: 467.94104193559536
  disk_margin_alpha: 0.7966747433861964
  disk_margin_hz: 467.78851127002025
  sensitivity_peak_hz: 114.0982878917948
  complementary_peak_hz: 470.61081123166724
  cross_error_pct:
    '20': 0.006814143279059665
  overshoot_pct: 12.662176412952908
  settling_time_s: 0.05369668575047092
  settling_time_0p1_pct_s: 0.19899821234237922
  peak_time_s: 0.007670916937920233
  loop_cross_error_pct:
    '20': 4.746259402725932
  loop_bandwidth_hz: 99.6109410426937
  loop_peak_db: 0.6107006879706861
  loop_peak_hz: 35.311713312333666
  loop_overshoot_pct: 12.523883674058922
  loop_settling_time_s: 0.0536871938849583
  loop_settling_time_0p1_pct_s: 0.19899330359350947
  poles:
  - re: -20.60185218768368
    im: -0.00853485192674812
    freq_hz: 3.2788868938871665
    damping: 0.9999999141877288
  - re: -20.60185218768368
    im: 0.00853485192674812
    freq_hz: 3.2788868938871665
    damping: 0.9999999141877288
  - re: -316.8024839181044
    im: -373.99775979693067
    freq_hz: 78.00835293955633
    damping: 0.6463497740866897
  - re: -316.8024839181044
    im: 373.99775979693067
    freq_hz: 78.00835293955633
    damping: 0.6463497740866897
  - re: -383.33170217345645
    im: -534.1699477519011
    freq_hz: 104.64128597573323
    damping: 0.5830312068114695
  - re: -383.33170217345645
    im: 534.1699477519011
    freq_hz: 104.64128597573323
    damping: 0.5830312068114695
  - re: -1789.4009105021435
    im: -118.83895508420315
    freq_hz: 285.4193676147383
    damping: 0.9978019447649019
  - re: -1789.4009105021435
    im: 118.83895508420315
    freq_hz: 285.4193676147383
    damping: 0.9978019447649019
  - re: -42.711760750271544
    im: -2958.6582322773047
    freq_hz: 470.93414711839927
    damping: 0.014434688784321813
  - re: -42.711760750271544
    im: 2958.6582322773047
    freq_hz: 470.93414711839927
    damping: 0.014434688784321813
  loop_at_a_time:
    gain_margin_db: 14.504478077478817
    gain_margin_hz: 200.0231232723773
    phase_margin_deg: 57.074271173476646
    phase_margin_hz: 55.25887751278518
    gain_crossings:
    - freq_hz: 55.25887751278518
      phase_margin_deg: 57.074271173476646
    - freq_hz: 470.7320385223603
      phase_margin_deg: -87.38269877069547
    - freq_hz: 477.379507475738
      phase_margin_deg: -178.46727289732559
    phase_crossings:
    - freq_hz: 200.0231232723773
      gain_margin_db: 14.504478077478817
  simultaneous:
    gain_margin_db: 11.796292836451418
    gain_margin_hz: 200.0231232723773
    phase_margin_deg: 43.44518449684466
    phase_margin_hz: 467.94104193559536
    gain_crossings:
    - freq_hz: -50.272106971409286
      phase_margin_deg: -58.67020298803345
    - freq_hz: 61.954278577139874
      phase_margin_deg: 53.21338604908125
    - freq_hz: 467.94104193559536
      phase_margin_deg: -43.44518449684466
    - freq_hz: 486.06239395373876
      phase_margin_deg: 134.99921189553402
    phase_crossings:
    - freq_hz: -200.02312327237726
      gain_margin_db: 19.550889445565332
    - freq_hz: 200.0231232723773
      gain_margin_db: 11.796292836451418
  freq_range_hz:
  - 0.0031020694121473517
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 4.746259402725932
  loop_worst_at_hz: 20.0
  compensated_worst_pct: 0.07008508145047154
  compensated_worst_at_hz: 3.615801752766026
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
    value: -20.577055130519625
    unit: 1/s
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: bandwidth_hz
    kind: min
    limit: 60.0
    value: 98.76133400848873
    unit: Hz
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  - requirement: gain_margin_db
    kind: min
    limit: 10.0
    value: 13.978596049622665
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: phase_margin_deg
    kind: min
    limit: 45.0
    value: 56.6051078590347
    unit: deg
    met: true
    note: loop-at-a-time, minimum over gain crossovers, at 56.24 Hz
  - requirement: cross_error_pct
    kind: max
    limit: 0.35
    value: 0.3342357197391247
    unit: '%'
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  - requirement: peak_db
    kind: max
    limit: 3.0
    value: 0.6293790692275615
    unit: dB
    met: true
    note: max |main| (compensated outputs), at 39.57 Hz
  - requirement: disk_margin_deg
    kind: min
    limit: 40.0
    value: 40.29083219707235
    unit: deg
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: sensitivity_peak_db
    kind: max
    limit: 4.5
    value: 4.494353980507366
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: complementary_peak_db
    kind: max
    limit: 4.5
    value: 3.73588603298049
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: settling_time_s
    kind: max
    limit: 0.2
    value: 0.19990493243064822
    unit: s
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  worst_band_cross_pct: 0.3342357197391247
  worst_band_cross_at:
    A_factor: 0.95
    H_factor: 1.02
    K_factor: 1.0
    freq_hz: 19.65842526373221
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
  convex_solves: 180
  clarabel_iterations: 0
  outer_iterations: 12
  evaluations: 848
  grid_refinements: 0
  grid_points: 862

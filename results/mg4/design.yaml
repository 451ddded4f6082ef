generated_by: dtg-synth 0.1.0 from specs/mg4.yaml; regenerate with `dtg-synth specs/mg4.yaml`
name: mg4
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.37392885935590214
    T1: 0.2999999999999999
    T2: 0.0007264280412262578
  num:
  - 0.1121786578067706
  - 0.37392885935590214
  den:
  - 1.5830930972394524e-7
  - 0.0004358568247357545
  - 0.2999999999999999
  - 0.0
  implied_amplifier_gain_a_per_v: 4.793959735332079
loop:
  K: 0.37392885935590214
  T1: 0.2999999999999999
  T2: 0.0007264280412262578
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 5.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
  disk_margin_deg: 40.0
  sensitivity_peak_db: 4.5
  complementary_peak_db: 4.5
status: met
objective:
  name: min_cross_error
  value: 3.9964848709433536
  unit: '%'
implied_amplifier_gain_a_per_v: 4.793959735332079
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.378907663866396
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.03071265639754
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.544668215816568
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 218.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 69.49616713062203
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 38.61 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 3.9964848709433536
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.10790280575258147
  unit: dB
  met: true
  note: max |main| (loop outputs), at 2.503 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.10171160176597
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7300, at 470.2 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.859706964355566
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 467.8 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.790753689020019
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.0 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.03071265639754
  unit: Hz
  sensitivity: 0.015296111191531238
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.09177666714918743
- constraint: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.10171160176597
  unit: deg
  sensitivity: 0.008358958527310646
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.033435834109242585
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.2999999999999999
  unit: s
  sensitivity: -0.09255700079366046
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.008821624387792824
metrics:
  stable: true
  bandwidth_hz: 60.03071265639754
  bandwidth_above_range: false
  peak_db: 0.10790280575258147
  peak_hz: 2.5028741531519154
  gain_margin_db: 18.544668215816568
  gain_margin_hz: 218.5613499421525
  phase_margin_deg: 69.49616713062203
  phase_margin_hz: 38.610120730063734
  simultaneous_gain_margin_db: 15.504556725654774
  simultaneous_phase_margin_deg: 40.1053250118884
  disk_margin_db: 6.646692409683689
  disk_margin_deg: 40.10171160176597
  sensitivity_peak_db: 3.859706964355566
  complementary_peak_db: 3.790753689020019
  min_damping: 0.010115869005366084
  min_decay_rate_per_s: 3.378907663866396
  simultaneous_gain_margin_hz: 218.56134994215242
  simultaneous_phase_margin_hz: 470.2813213909055
  disk_margin_alpha: 0.7299514898230917
  disk_margin_hz: 470.2032905611218
  sensitivity_peak_hz: 467.8405375703034
  complementary_peak_hz: 471.99380226753715
  cross_error_pct:
    '20': 3.9964848709433536
  overshoot_pct: 1.6774265860977193
  settling_time_s: 0.009063099013073728
  settling_time_0p1_pct_s: 0.7780825046295877
  peak_time_s: 0.015041565719522506
  poles:
  - re: -3.378907663866396
    im: -0.000052749943871489464
    freq_hz: 0.5377698570209579
    damping: 0.99999999987814
  - re: -3.378907663866396
    im: 0.000052749943871489464
    freq_hz: 0.5377698570209579
    damping: 0.99999999987814
  - re: -360.49382536344876
    im: -193.58735927280657
    freq_hz: 65.12371806644592
    damping: 0.8810058142282373
  - re: -360.49382536344876
    im: 193.58735927280657
    freq_hz: 65.12371806644592
    damping: 0.8810058142282373
  - re: -532.5215816054443
    im: -335.4510121181002
    freq_hz: 100.16734900016118
    damping: 0.8461184493909709
  - re: -532.5215816054443
    im: 335.4510121181002
    freq_hz: 100.16734900016118
    damping: 0.8461184493909709
  - re: -1826.7935931950317
    im: -108.31569262355953
    freq_hz: 291.25385553207917
    damping: 0.9982468037528567
  - re: -1826.7935931950317
    im: 108.31569262355953
    freq_hz: 291.25385553207917
    damping: 0.9982468037528567
  - re: -30.00977521300808
    im: -2966.451987028287
    freq_hz: 472.14965552571687
    damping: 0.010115869005366084
  - re: -30.00977521300808
    im: 2966.451987028287
    freq_hz: 472.14965552571687
    damping: 0.010115869005366084
  loop_at_a_time:
    gain_margin_db: 18.544668215816568
    gain_margin_hz: 218.5613499421525
    phase_margin_deg: 69.49616713062203
    phase_margin_hz: 38.610120730063734
    gain_crossings:
    - freq_hz: 38.610120730063734
      phase_margin_deg: 69.49616713062203
    - freq_hz: 472.06065647158596
      phase_margin_deg: -80.54106467663763
    - freq_hz: 477.4149291646407
      phase_margin_deg: -178.9063964033627
    phase_crossings:
    - freq_hz: 218.5613499421525
      gain_margin_db: 18.544668215816568
  simultaneous:
    gain_margin_db: 15.504556725654774
    gain_margin_hz: 218.56134994215242
    phase_margin_deg: 40.1053250118884
    phase_margin_hz: 470.2813213909055
    gain_crossings:
    - freq_hz: -35.93531775661431
      phase_margin_deg: -70.52488893288296
    - freq_hz: 41.96210705599673
      phase_margin_deg: 67.59090314460794
    - freq_hz: 470.2813213909055
      phase_margin_deg: -40.1053250118884
    - freq_hz: 484.1167202229387
      phase_margin_deg: 138.63655050590614
    phase_crossings:
    - freq_hz: -218.56134994215245
      gain_margin_db: 24.094310484406854
    - freq_hz: 218.56134994215242
      gain_margin_db: 15.504556725654774
  freq_range_hz:
  - 0.0005305164769729847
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
  convex_solves: 117
  clarabel_iterations: 0
  outer_iterations: 11
  evaluations: 673
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/mg4_classic.yaml; regenerate with `dtg-synth specs/mg4_classic.yaml`
name: mg4_classic
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.4097028446392818
    T1: 0.3
    T2: 0.0005124616672294931
  num:
  - 0.12291085339178454
  - 0.4097028446392818
  den:
  - 7.878508811388951e-8
  - 0.00030747700033769587
  - 0.3
  - 0.0
  implied_amplifier_gain_a_per_v: 5.252600572298484
loop:
  K: 0.4097028446392818
  T1: 0.3
  T2: 0.0005124616672294931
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
  value: 3.9115720752066347
  unit: '%'
implied_amplifier_gain_a_per_v: 5.252600572298484
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.374889732355154
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.000000093718455
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 17.822002473775495
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 310.0 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.12263572087147
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 464.8 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 3.9115720752066347
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.096632298987281
  unit: dB
  met: true
  note: max |main| (loop outputs), at 2.270 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.000000093718455
  unit: Hz
  sensitivity: 0.013624308670488666
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.081745852022932
- constraint: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.12263572087147
  unit: deg
  sensitivity: 0.0014105104183462622
  sensitivity_unit: '% per deg'
  relaxed_limit: 40.5
  objective_change: -0.00634729688255818
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.3
  unit: s
  sensitivity: -0.0806861053859077
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.007690207212041574
metrics:
  stable: true
  bandwidth_hz: 60.000000093718455
  bandwidth_above_range: false
  peak_db: 0.096632298987281
  peak_hz: 2.2700070025953076
  gain_margin_db: 17.822002473775495
  gain_margin_hz: 310.0384892995035
  phase_margin_deg: 45.12263572087147
  phase_margin_hz: 464.7641865594992
  simultaneous_gain_margin_db: 13.967740369702417
  simultaneous_phase_margin_deg: 22.428218777386405
  disk_margin_db: 3.488632060331589
  disk_margin_deg: 22.417603735044704
  sensitivity_peak_db: 8.425335162498657
  complementary_peak_db: 8.325407445491305
  min_damping: 0.012319421259189525
  min_decay_rate_per_s: 3.374889732355154
  simultaneous_gain_margin_hz: 310.0384892995035
  simultaneous_phase_margin_hz: 463.59619617608854
  disk_margin_alpha: 0.39632996267697285
  disk_margin_hz: 463.4089038604596
  sensitivity_peak_hz: 462.1596327792912
  complementary_peak_hz: 464.5746844532444
  cross_error_pct:
    '20': 3.9115720752066347
  overshoot_pct: 1.2380310634097387
  settling_time_s: 0.009568813590577048
  settling_time_0p1_pct_s: 0.7513072004254694
  peak_time_s: 0.019657232206473807
  poles:
  - re: -3.374889732355154
    im: -0.00004792769044214626
    freq_hz: 0.5371303833485696
    damping: 0.9999999998991621
  - re: -3.374889732355154
    im: 0.00004792769044214626
    freq_hz: 0.5371303833485696
    damping: 0.9999999998991621
  - re: -390.70889112298767
    im: -104.24801854835381
    freq_hz: 64.35866313610848
    damping: 0.9661986172812325
  - re: -390.70889112298767
    im: 104.24801854835381
    freq_hz: 64.35866313610848
    damping: 0.9661986172812325
  - re: -988.4234198420702
    im: -348.7947672290777
    freq_hz: 166.81978904083516
    damping: 0.9430084646441637
  - re: -988.4234198420702
    im: 348.7947672290777
    freq_hz: 166.81978904083516
    damping: 0.9430084646441637
  - re: -2484.2467600393193
    im: -164.6710467645567
    freq_hz: 396.2478198074973
    damping: 0.9978102893092621
  - re: -2484.2467600393193
    im: 164.6710467645567
    freq_hz: 396.2478198074973
    damping: 0.9978102893092621
  - re: -35.97697094942587
    im: -2920.1242501561414
    freq_hz: 464.7874801588971
    damping: 0.012319421259189525
  - re: -35.97697094942587
    im: 2920.1242501561414
    freq_hz: 464.7874801588971
    damping: 0.012319421259189525
  loop_at_a_time:
    gain_margin_db: 17.822002473775495
    gain_margin_hz: 310.0384892995035
    phase_margin_deg: 45.12263572087147
    phase_margin_hz: 464.7641865594992
    gain_crossings:
    - freq_hz: 42.83530285474408
      phase_margin_deg: 73.89402491106472
    - freq_hz: 464.7641865594992
      phase_margin_deg: -45.12263572087147
    - freq_hz: 477.28957238780475
      phase_margin_deg: -178.70730427424456
    phase_crossings:
    - freq_hz: 310.0384892995035
      gain_margin_db: 17.822002473775495
  simultaneous:
    gain_margin_db: 13.967740369702417
    gain_margin_hz: 310.0384892995035
    phase_margin_deg: 22.428218777386405
    phase_margin_hz: 463.59619617608854
    gain_crossings:
    - freq_hz: -39.51241583686386
      phase_margin_deg: -74.72967427276592
    - freq_hz: 47.150281020480605
      phase_margin_deg: 72.09004863276807
    - freq_hz: 463.59619617608854
      phase_margin_deg: -22.428218777386405
    - freq_hz: 489.62695614466946
      phase_margin_deg: 154.71167852716374
    phase_crossings:
    - freq_hz: -310.0384892995035
      gain_margin_db: 27.416312552855366
    - freq_hz: 310.0384892995035
      gain_margin_db: 13.967740369702417
  freq_range_hz:
  - 0.0005305164769729845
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
  convex_solves: 98
  clarabel_iterations: 0
  outer_iterations: 20
  evaluations: 1090
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/mg4_classic.yaml; regenerate with `dtg-synth specs/mg4_classic.yaml`
name: mg4_classic
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.4098653439717757
    T1: 0.3
    T2: 0.0005124616672162839
  num:
  - 0.12295960319153271
  - 0.4098653439717757
  den:
  - 7.8785088109828e-8
  - 0.00030747700032977035
  - 0.3
  - 0.0
  implied_amplifier_gain_a_per_v: 5.254683897074048
loop:
  K: 0.4098653439717757
  T1: 0.3
  T2: 0.0005124616672162839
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
  value: 3.9119836869758133
  unit: '%'
implied_amplifier_gain_a_per_v: 5.254683897074048
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.374872841404451
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.030543717228824
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 17.818342167968456
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 310.0 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.12139867556823
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 464.8 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 3.9119836869758133
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.09659811032048334
  unit: dB
  met: true
  note: max |main| (loop outputs), at 2.271 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.030543717228824
  unit: Hz
  sensitivity: 0.01373247673471861
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.08239486040831165
- constraint: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.12139867556823
  unit: deg
  sensitivity: 0.0014119363946681128
  sensitivity_unit: '% per deg'
  relaxed_limit: 40.5
  objective_change: -0.006353713776006508
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.3
  unit: s
  sensitivity: -0.08068073653014142
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.007689695505433146
metrics:
  stable: true
  bandwidth_hz: 60.030543717228824
  bandwidth_above_range: false
  peak_db: 0.09659811032048334
  peak_hz: 2.270544546901237
  gain_margin_db: 17.818342167968456
  gain_margin_hz: 310.03848930750866
  phase_margin_deg: 45.12139867556823
  phase_margin_hz: 464.7587494272968
  simultaneous_gain_margin_db: 13.964295991590781
  simultaneous_phase_margin_deg: 22.42754268094768
  disk_margin_db: 3.488519568169574
  disk_margin_deg: 22.416917764954615
  sensitivity_peak_db: 8.425610799351272
  complementary_peak_db: 8.325637481864165
  min_damping: 0.012324918708227182
  min_decay_rate_per_s: 3.374872841404451
  simultaneous_gain_margin_hz: 310.03848930750877
  simultaneous_phase_margin_hz: 463.5902735571016
  disk_margin_alpha: 0.396317520105168
  disk_margin_hz: 463.40280975556993
  sensitivity_peak_hz: 462.15302961301506
  complementary_peak_hz: 464.5690758820222
  cross_error_pct:
    '20': 3.9119836869758133
  overshoot_pct: 1.2377525236539455
  settling_time_s: 0.009563001546450395
  settling_time_0p1_pct_s: 0.7511889844696734
  peak_time_s: 0.01965724012174481
  poles:
  - re: -3.374872841404451
    im: -0.00004790748993169801
    freq_hz: 0.5371276950702262
    damping: 0.9999999998992462
  - re: -3.374872841404451
    im: 0.00004790748993169801
    freq_hz: 0.5371276950702262
    damping: 0.9999999998992462
  - re: -390.9005197143604
    im: -104.4219159040971
    freq_hz: 64.39526864580573
    damping: 0.9661229975128541
  - re: -390.9005197143604
    im: 104.4219159040971
    freq_hz: 64.39526864580573
    damping: 0.9661229975128541
  - re: -988.1258752611476
    im: -349.03195688984385
    freq_hz: 166.78770211944274
    damping: 0.9429059543742256
  - re: -988.1258752611476
    im: 349.03195688984385
    freq_hz: 166.78770211944274
    damping: 0.9429059543742256
  - re: -2484.3370580849664
    im: -164.70010566864335
    freq_hz: 396.26246562881266
    damping: 0.9978096776669578
  - re: -2484.3370580849664
    im: 164.70010566864335
    freq_hz: 396.26246562881266
    damping: 0.9978096776669578
  - re: -35.99260588487052
    im: -2920.0900167754558
    freq_hz: 464.78206282299766
    damping: 0.012324918708227182
  - re: -35.99260588487052
    im: 2920.0900167754558
    freq_hz: 464.78206282299766
    damping: 0.012324918708227182
  loop_at_a_time:
    gain_margin_db: 17.818342167968456
    gain_margin_hz: 310.03848930750866
    phase_margin_deg: 45.12139867556823
    phase_margin_hz: 464.7587494272968
    gain_crossings:
    - freq_hz: 42.85180739470782
      phase_margin_deg: 73.88859388421523
    - freq_hz: 464.7587494272968
      phase_margin_deg: -45.12139867556823
    - freq_hz: 477.2894330650199
      phase_margin_deg: -178.70677842017778
    phase_crossings:
    - freq_hz: 310.03848930750866
      gain_margin_db: 17.818342167968456
  simultaneous:
    gain_margin_db: 13.964295991590781
    gain_margin_hz: 310.03848930750877
    phase_margin_deg: 22.42754268094768
    phase_margin_hz: 463.5902735571016
    gain_crossings:
    - freq_hz: -39.5265534357409
      phase_margin_deg: -74.72481611170917
    - freq_hz: 47.17026947934189
      phase_margin_deg: 72.08311281792814
    - freq_hz: 463.5902735571016
      phase_margin_deg: -22.42754268094768
    - freq_hz: 489.6315056904724
      phase_margin_deg: 154.71119749655202
    phase_crossings:
    - freq_hz: -310.03848930750866
      gain_margin_db: 27.412868175247326
    - freq_hz: 310.03848930750877
      gain_margin_db: 13.964295991590781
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
  convex_solves: 57
  clarabel_iterations: 0
  outer_iterations: 12
  evaluations: 538
  grid_refinements: 0
  grid_points: 385

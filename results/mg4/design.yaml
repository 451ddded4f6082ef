generated_by: dtg-synth 0.1.0 from specs/mg4.yaml; regenerate with `dtg-synth specs/mg4.yaml`
name: mg4
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.36037161946857843
    T1: 0.04635155051460875
    T2: 0.0007201695757443853
  num:
  - 0.016703783323829175
  - 0.36037161946857843
  den:
  - 2.4039963661757236e-8
  - 0.00006676195293840045
  - 0.04635155051460875
  - 0.0
  implied_amplifier_gain_a_per_v: 4.620148967545878
loop:
  K: 0.36037161946857843
  T1: 0.04635155051460875
  T2: 0.0007201695757443853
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
  settling_time_s: 0.2
  settling_band_pct: 0.1
status: met
objective:
  name: min_cross_error
  value: 4.584844880510251
  unit: '%'
implied_amplifier_gain_a_per_v: 4.620148967545878
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -23.863817475427535
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.00000000003751
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.737697145163715
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 217.5 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 65.8033447746044
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 37.44 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 4.584844880510251
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.6628911503239117
  unit: dB
  met: true
  note: max |main| (loop outputs), at 9.331 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.090585113485346
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7297, at 470.4 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.860593297299963
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 468.1 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.7935733897840866
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.1 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19999999997487922
  unit: s
  met: true
  note: main-channel unit step (loop outputs) to ±0.1000 %
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.00000000003751
  unit: Hz
  sensitivity: 0.010785910520705398
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.06471546312423239
- constraint: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.090585113485346
  unit: deg
  sensitivity: 0.014381558069022428
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.05752623227608971
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19999999997487922
  unit: s
  sensitivity: -5.156459345775833
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.10312918691551667
metrics:
  stable: true
  bandwidth_hz: 60.00000000003751
  bandwidth_above_range: false
  peak_db: 0.6628911503239117
  peak_hz: 9.33109763110703
  gain_margin_db: 18.737697145163715
  gain_margin_hz: 217.53573664772242
  phase_margin_deg: 65.8033447746044
  phase_margin_hz: 37.44101127276935
  simultaneous_gain_margin_db: 15.70279820435702
  simultaneous_phase_margin_deg: 40.094000453641
  disk_margin_db: 6.644487410685272
  disk_margin_deg: 40.090585113485346
  sensitivity_peak_db: 3.860593297299963
  complementary_peak_db: 3.7935733897840866
  min_damping: 0.009866851795041234
  min_decay_rate_per_s: 23.863817475427535
  simultaneous_gain_margin_hz: 217.53573664772247
  simultaneous_phase_margin_hz: 470.4492055439657
  disk_margin_alpha: 0.7297314357280346
  disk_margin_hz: 470.37523599927135
  sensitivity_peak_hz: 468.07368641290077
  complementary_peak_hz: 472.1201937843347
  cross_error_pct:
    '20': 4.584844880510251
  overshoot_pct: 8.223890690688783
  settling_time_s: 0.07450787698978283
  settling_time_0p1_pct_s: 0.19999999997487922
  peak_time_s: 0.015082858234317707
  poles:
  - re: -23.863817475427535
    im: -0.022444549928256844
    freq_hz: 3.7980461921125386
    damping: 0.9999995577053552
  - re: -23.863817475427535
    im: 0.022444549928256844
    freq_hz: 3.7980461921125386
    damping: 0.9999995577053552
  - re: -338.7302573997052
    im: -148.08960302830764
    freq_hz: 58.83756507261333
    damping: 0.9162614865761414
  - re: -338.7302573997052
    im: 148.08960302830764
    freq_hz: 58.83756507261333
    damping: 0.9162614865761414
  - re: -553.8777874633033
    im: -288.0174500585151
    freq_hz: 99.35841251419232
    damping: 0.8872161451955091
  - re: -553.8777874633033
    im: 288.0174500585151
    freq_hz: 99.35841251419232
    damping: 0.8872161451955091
  - re: -1831.3734547514257
    im: -107.15428995942725
    freq_hz: 291.9706333370822
    damping: 0.9982926523794066
  - re: -1831.3734547514257
    im: 107.15428995942725
    freq_hz: 291.9706333370822
    damping: 0.9982926523794066
  - re: -29.278387327600655
    im: -2967.203998379291
    freq_hz: 472.2681728419818
    damping: 0.009866851795041234
  - re: -29.278387327600655
    im: 2967.203998379291
    freq_hz: 472.2681728419818
    damping: 0.009866851795041234
  loop_at_a_time:
    gain_margin_db: 18.737697145163715
    gain_margin_hz: 217.53573664772242
    phase_margin_deg: 65.8033447746044
    phase_margin_hz: 37.44101127276935
    gain_crossings:
    - freq_hz: 37.44101127276935
      phase_margin_deg: 65.8033447746044
    - freq_hz: 472.183742641263
      phase_margin_deg: -80.5091320111203
    - freq_hz: 477.41713869337786
      phase_margin_deg: -178.9317527488344
    phase_crossings:
    - freq_hz: 217.53573664772242
      gain_margin_db: 18.737697145163715
  simultaneous:
    gain_margin_db: 15.70279820435702
    gain_margin_hz: 217.53573664772247
    phase_margin_deg: 40.094000453641
    phase_margin_hz: 470.4492055439657
    gain_crossings:
    - freq_hz: -34.92925239740152
      phase_margin_deg: -66.42269822065555
    - freq_hz: 40.56942878955582
      phase_margin_deg: 64.35771668393734
    - freq_hz: 470.4492055439657
      phase_margin_deg: -40.094000453641
    - freq_hz: 483.97342881679606
      phase_margin_deg: 138.67917327488323
    phase_crossings:
    - freq_hz: -217.53573664772247
      gain_margin_db: 24.245403554112773
    - freq_hz: 217.53573664772247
      gain_margin_db: 15.70279820435702
  freq_range_hz:
  - 0.003433648741518022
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
  convex_solves: 173
  clarabel_iterations: 0
  outer_iterations: 22
  evaluations: 1233
  grid_refinements: 0
  grid_points: 385

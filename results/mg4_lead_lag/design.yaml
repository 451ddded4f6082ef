generated_by: dtg-synth 0.1.0 from specs/mg4_lead_lag.yaml; regenerate with `dtg-synth specs/mg4_lead_lag.yaml`
name: mg4_lead_lag
gyro: MG-4
controller:
  structure: pi_lead_lag
  params:
    K: 0.3604015034408039
    T1: 0.046352195454852016
    T2: 0.00071489215776306
    T3: 1.4898012124484611e-7
    T4: 0.0007252363106833362
  num:
  - 2.48877265595206e-9
  - 0.016705454622370344
  - 0.3604015034408039
  den:
  - 2.4032025828506528e-8
  - 0.00006675311624952405
  - 0.046352195454852016
  - 0.0
  implied_amplifier_gain_a_per_v: 4.620532095394922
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
  value: 4.584690866788891
  unit: '%'
implied_amplifier_gain_a_per_v: 4.620532095394922
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -23.86323803631108
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.00000000003552
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.74048366435514
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 217.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 65.80708328663351
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 37.44 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 4.584690866788891
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.662800612327814
  unit: dB
  met: true
  note: max |main| (loop outputs), at 9.330 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.05680021071133
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7291, at 470.4 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.8666416329069597
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 468.1 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.7996757036240965
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.1 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.1999999999767144
  unit: s
  met: true
  note: main-channel unit step (loop outputs) to ±0.1000 %
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.00000000003552
  unit: Hz
  sensitivity: 0.010723537591797798
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.0643412255507868
- constraint: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.05680021071133
  unit: deg
  sensitivity: 0.014209073514467032
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.05683629405786813
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.1999999999767144
  unit: s
  sensitivity: -5.156934346202229
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.1031386869240446
metrics:
  stable: true
  bandwidth_hz: 60.00000000003552
  bandwidth_above_range: false
  peak_db: 0.662800612327814
  peak_hz: 9.330340933788461
  gain_margin_db: 18.74048366435514
  gain_margin_hz: 217.6187754955557
  phase_margin_deg: 65.80708328663351
  phase_margin_hz: 37.44418272046452
  simultaneous_gain_margin_db: 15.704634107412133
  simultaneous_phase_margin_deg: 40.060210834911345
  disk_margin_db: 6.637794273692369
  disk_margin_deg: 40.05680021071133
  sensitivity_peak_db: 3.8666416329069597
  complementary_peak_db: 3.7996757036240965
  min_damping: 0.009863937417285046
  min_decay_rate_per_s: 23.86323803631108
  simultaneous_gain_margin_hz: 217.6187754955557
  simultaneous_phase_margin_hz: 470.4466514430643
  disk_margin_alpha: 0.7290633504176655
  disk_margin_hz: 470.37275038410854
  sensitivity_peak_hz: 468.07528584972187
  complementary_peak_hz: 472.1155237749742
  cross_error_pct:
    '20': 4.584690866788891
  overshoot_pct: 8.222486864915336
  settling_time_s: 0.0745045841682783
  settling_time_0p1_pct_s: 0.1999999999767144
  peak_time_s: 0.015083358196249298
  poles:
  - re: -23.86323803631108
    im: -0.022440783481737184
    freq_hz: 3.79795397098996
    damping: 0.9999995578323143
  - re: -23.86323803631108
    im: 0.022440783481737184
    freq_hz: 3.79795397098996
    damping: 0.9999995578323143
  - re: -338.76083984537945
    im: -148.04588314854993
    freq_hz: 58.83923809000666
    damping: 0.9163181566844781
  - re: -338.76083984537945
    im: 148.04588314854993
    freq_hz: 58.83923809000666
    damping: 0.9163181566844781
  - re: -554.0489493276781
    im: -287.99276947355924
    freq_hz: 99.38077047791113
    damping: 0.8872906556904815
  - re: -554.0489493276781
    im: 287.99276947355924
    freq_hz: 99.38077047791113
    damping: 0.8872906556904815
  - re: -1831.73081871708
    im: -107.14348158569798
    freq_hz: 292.02731203665934
    damping: 0.9982936602039159
  - re: -1831.73081871708
    im: 107.14348158569798
    freq_hz: 292.02731203665934
    damping: 0.9982936602039159
  - re: -29.269444118963875
    im: -2967.1741544772253
    freq_hz: 472.263409226625
    damping: 0.009863937417285046
  - re: -29.269444118963875
    im: 2967.1741544772253
    freq_hz: 472.263409226625
    damping: 0.009863937417285046
  loop_at_a_time:
    gain_margin_db: 18.74048366435514
    gain_margin_hz: 217.6187754955557
    phase_margin_deg: 65.80708328663351
    phase_margin_hz: 37.44418272046452
    gain_crossings:
    - freq_hz: 37.44418272046452
      phase_margin_deg: 65.80708328663351
    - freq_hz: 472.1790644359798
      phase_margin_deg: -80.44101186882983
    - freq_hz: 477.4171051411435
      phase_margin_deg: -178.93210064224434
    phase_crossings:
    - freq_hz: 217.6187754955557
      gain_margin_db: 18.74048366435514
  simultaneous:
    gain_margin_db: 15.704634107412133
    gain_margin_hz: 217.6187754955557
    phase_margin_deg: 40.060210834911345
    phase_margin_hz: 470.4466514430643
    gain_crossings:
    - freq_hz: -34.93200358522796
      phase_margin_deg: -66.42630399347877
    - freq_hz: 40.57318951742527
      phase_margin_deg: 64.36153077562021
    - freq_hz: 470.4466514430643
      phase_margin_deg: -40.060210834911345
    - freq_hz: 483.9756479054791
      phase_margin_deg: 138.71312187970943
    phase_crossings:
    - freq_hz: -217.61877549555578
      gain_margin_db: 24.251052488645463
    - freq_hz: 217.6187754955557
      gain_margin_db: 15.704634107412133
  freq_range_hz:
  - 0.003433600966040875
  - 1068296506.6884801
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
  convex_solves: 219
  clarabel_iterations: 0
  outer_iterations: 50
  evaluations: 1374
  grid_refinements: 0
  grid_points: 478

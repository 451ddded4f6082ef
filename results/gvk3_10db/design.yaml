generated_by: dtg-synth 0.1.0 from specs/gvk3_10db.yaml; regenerate with `dtg-synth specs/gvk3_10db.yaml`
name: gvk3_10db
gyro: GVK-3
controller:
  structure: pi_double_lag
  params:
    K: 10.128564394765693
    T1: 0.3
    T2: 0.0010777891684742157
  num:
  - 3.038569318429708
  - 10.128564394765693
  den:
  - 3.4848884750410236e-7
  - 0.0006466735010845294
  - 0.3
  - 0.0
  implied_amplifier_gain_a_per_v: 4.710960183611951
loop:
  K: 10.128564394765693
  T1: 0.3
  T2: 0.0010777891684742157
requirements:
  bandwidth_hz: 97.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 9.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
status: infeasible
objective:
  name: min_cross_error
  value: 8.247590421188018
  unit: '%'
implied_amplifier_gain_a_per_v: 4.710960183611951
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.364398203798283
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.0494257466374
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 9.882650602191518
  unit: dB
  met: false
  note: loop-at-a-time, minimum over phase crossovers, at 147.1 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 52.90413327092115
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 52.21 Hz
- requirement: cross_error_pct
  kind: max
  limit: 9.0
  value: 8.247590421188018
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.9224782993963001
  unit: dB
  met: true
  note: max |main| (loop outputs), at 45.20 Hz
infeasibility:
  binding:
  - requirement: bandwidth_hz
    limit: 97.0
    achieved: 97.0494257466374
    shortfall: 0.0
    unit: Hz
    met: true
  - requirement: gain_margin_db
    limit: 10.0
    achieved: 9.882650602191518
    shortfall: 0.11734939780848208
    unit: dB
    met: false
  search_bounds_hit:
  - search.T1 max 0.3000
metrics:
  stable: true
  bandwidth_hz: 97.0494257466374
  bandwidth_above_range: false
  peak_db: 0.9224782993963001
  peak_hz: 45.20361802273457
  gain_margin_db: 9.882650602191518
  gain_margin_hz: 147.13650127990465
  phase_margin_deg: 52.90413327092115
  phase_margin_hz: 52.210787005515066
  simultaneous_gain_margin_db: 7.048068190416674
  simultaneous_phase_margin_deg: 28.49980241781566
  disk_margin_db: 4.497448821791512
  disk_margin_deg: 28.423888869151117
  sensitivity_peak_db: 6.608351051068022
  complementary_peak_db: 6.311008898624404
  min_damping: 0.036267706500173795
  min_decay_rate_per_s: 3.364398203798283
  simultaneous_gain_margin_hz: 147.13650127990462
  simultaneous_phase_margin_hz: 247.60252089918447
  disk_margin_alpha: 0.5065214608352975
  disk_margin_hz: 246.83409938802495
  sensitivity_peak_hz: 243.88926883225525
  complementary_peak_hz: 249.4069517065187
  cross_error_pct:
    '20': 8.247590421188018
  overshoot_pct: 14.606644568989694
  settling_time_s: 0.01368016215334822
  settling_time_0p1_pct_s: 0.6662098659560781
  peak_time_s: 0.008290181675682958
  poles:
  - re: -3.364398203798283
    im: -0.00006426447617399536
    freq_hz: 0.535460604761675
    damping: 0.9999999998175696
  - re: -3.364398203798283
    im: 0.00006426447617399536
    freq_hz: 0.535460604761675
    damping: 0.9999999998175696
  - re: -214.43310530609423
    im: -345.0889747810657
    freq_hz: 64.66235535755881
    damping: 0.5277891360946284
  - re: -214.43310530609423
    im: 345.0889747810657
    freq_hz: 64.66235535755881
    damping: 0.5277891360946284
  - re: -251.69890554467318
    im: -543.7433389438523
    freq_hz: 95.36146076432011
    damping: 0.4200766710910441
  - re: -251.69890554467318
    im: 543.7433389438523
    freq_hz: 95.36146076432011
    damping: 0.4200766710910441
  - re: -1329.0669606857803
    im: -114.86243908715475
    freq_hz: 212.31605646858608
    damping: 0.9962862913505598
  - re: -1329.0669606857803
    im: 114.86243908715475
    freq_hz: 212.31605646858608
    damping: 0.9962862913505598
  - re: -57.08712156244055
    im: -1573.012744387703
    freq_hz: 250.51756673686543
    damping: 0.036267706500173795
  - re: -57.08712156244055
    im: 1573.012744387703
    freq_hz: 250.51756673686543
    damping: 0.036267706500173795
  loop_at_a_time:
    gain_margin_db: 9.882650602191518
    gain_margin_hz: 147.13650127990465
    phase_margin_deg: 52.90413327092115
    phase_margin_hz: 52.210787005515066
    gain_crossings:
    - freq_hz: 52.210787005515066
      phase_margin_deg: 52.90413327092115
    - freq_hz: 250.07772337205756
      phase_margin_deg: -57.997677015223644
    - freq_hz: 263.32771488391427
      phase_margin_deg: -176.71841659115321
    phase_crossings:
    - freq_hz: 147.13650127990465
      gain_margin_db: 9.882650602191518
  simultaneous:
    gain_margin_db: 7.048068190416674
    gain_margin_hz: 147.13650127990462
    phase_margin_deg: 28.49980241781566
    phase_margin_hz: 247.60252089918447
    gain_crossings:
    - freq_hz: -45.002511301535186
      phase_margin_deg: -55.42689988115603
    - freq_hz: 64.00372392893745
      phase_margin_deg: 42.65838819455041
    - freq_hz: 247.60252089918447
      phase_margin_deg: -28.49980241781566
    - freq_hz: 275.936909547068
      phase_margin_deg: 146.1968773368148
    phase_crossings:
    - freq_hz: -147.13650127990462
      gain_margin_db: 17.99080227838307
    - freq_hz: 147.13650127990462
      gain_margin_db: 7.048068190416674
  freq_range_hz:
  - 0.0005305164769729845
  - 263688.6631108325
catalog_metrics:
  loop:
    K: 9.674999999999999
    T1: 0.02
    T2: 0.001
  met: false
  metrics:
    stable: true
    bandwidth_hz: 97.5437719748445
    bandwidth_above_range: false
    peak_db: 1.935127726986547
    peak_hz: 39.11891841227549
    gain_margin_db: 9.81482797336151
    gain_margin_hz: 150.9876363134611
    phase_margin_deg: 48.06155708352367
    phase_margin_hz: 51.38162086628496
    simultaneous_gain_margin_db: 6.952319544434865
    simultaneous_phase_margin_deg: 26.11993645728421
    disk_margin_db: 4.090515627090947
    disk_margin_deg: 26.037346312969454
    sensitivity_peak_db: 7.311468578170014
    complementary_peak_db: 7.010565319484127
    min_damping: 0.03695943152032055
    min_decay_rate_per_s: 57.82759064123295
    simultaneous_gain_margin_hz: 150.98763631346114
    simultaneous_phase_margin_hz: 246.34467938853365
    disk_margin_alpha: 0.4624229919407459
    disk_margin_hz: 245.51436670453614
    sensitivity_peak_hz: 242.8799708805363
    complementary_peak_hz: 247.88775138140107
    cross_error_pct:
      '20': 10.613040407427174
    overshoot_pct: 25.58104809547974
    settling_time_s: 0.039465020569158515
    settling_time_0p1_pct_s: 0.0905488380182749
    peak_time_s: 0.008611682867309591
    poles:
    - re: -58.87912792426086
      im: -0.44035864302217004
      freq_hz: 9.3711663352107
      damping: 0.9999720332437647
    - re: -58.87912792426086
      im: 0.44035864302217004
      freq_hz: 9.3711663352107
      damping: 0.9999720332437647
    - re: -210.66487799025492
      im: -310.08422211832305
      freq_hz: 59.663347271771656
      damping: 0.5619590284681073
    - re: -210.66487799025492
      im: 310.08422211832305
      freq_hz: 59.663347271771656
      damping: 0.5619590284681073
    - re: -273.37060470915407
      im: -523.0288956655011
      freq_hz: 93.92713574241579
      damping: 0.46321313528391656
    - re: -273.37060470915407
      im: 523.0288956655011
      freq_hz: 93.92713574241579
      damping: 0.46321313528391656
    - re: -1399.2577987350974
      im: -120.13467510550412
      freq_hz: 223.51807284379075
      damping: 0.9963346251835835
    - re: -1399.2577987350974
      im: 120.13467510550412
      freq_hz: 223.51807284379075
      damping: 0.9963346251835835
    - re: -57.82759064123295
      im: -1563.5543766431097
      freq_hz: 249.0175448880126
      damping: 0.03695943152032055
    - re: -57.82759064123295
      im: 1563.5543766431097
      freq_hz: 249.0175448880126
      damping: 0.03695943152032055
    loop_at_a_time:
      gain_margin_db: 9.81482797336151
      gain_margin_hz: 150.9876363134611
      phase_margin_deg: 48.06155708352367
      phase_margin_hz: 51.38162086628496
      gain_crossings:
      - freq_hz: 51.38162086628496
        phase_margin_deg: 48.06155708352367
      - freq_hz: 248.63776676114094
        phase_margin_deg: -53.17181710698253
      - freq_hz: 263.2759086628904
        phase_margin_deg: -176.69109662651593
      phase_crossings:
      - freq_hz: 150.9876363134611
        gain_margin_db: 9.81482797336151
    simultaneous:
      gain_margin_db: 6.952319544434865
      gain_margin_hz: 150.98763631346114
      phase_margin_deg: 26.11993645728421
      phase_margin_hz: 246.34467938853365
      gain_crossings:
      - freq_hz: -44.37388402117472
        phase_margin_deg: -48.675057667342685
      - freq_hz: 62.96443831389139
        phase_margin_deg: 39.627664654065825
      - freq_hz: 246.34467938853365
        phase_margin_deg: -26.11993645728421
      - freq_hz: 276.72006610437285
        phase_margin_deg: 148.16330985542848
      phase_crossings:
      - freq_hz: -150.9876363134611
        gain_margin_db: 18.26794637232582
      - freq_hz: 150.98763631346114
        gain_margin_db: 6.952319544434865
    freq_range_hz:
    - 0.007957747154594767
    - 263688.6631108325
search_record:
  convex_solves: 174
  clarabel_iterations: 176
  outer_iterations: 20
  evaluations: 2147
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/gvk3.yaml; regenerate with `dtg-synth specs/gvk3.yaml`
name: gvk3
gyro: GVK-3
controller:
  structure: pi_double_lag
  params:
    K: 10.052679516134349
    T1: 0.10280272192702611
    T2: 0.0010649250750344387
  num:
  - 1.033442816918671
  - 10.052679516134349
  den:
  - 1.1658501155023804e-7
  - 0.00021895439272376564
  - 0.10280272192702611
  - 0.0
  implied_amplifier_gain_a_per_v: 4.675664891225279
loop:
  K: 10.052679516134349
  T1: 0.10280272192702611
  T2: 0.0010649250750344387
requirements:
  bandwidth_hz: 97.0
  gain_margin_db: 8.0
  phase_margin_deg: 45.0
  cross_error_pct: 9.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
  disk_margin_deg: 28.0
  sensitivity_peak_db: 7.0
  min_decay_rate_per_s: 10.0
status: met
objective:
  name: min_cross_error
  value: 8.543611432375553
  unit: '%'
implied_amplifier_gain_a_per_v: 4.675664891225279
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.000000000000522
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.00000000001943
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 9.883933943532384
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 147.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 52.35957104520641
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 52.01 Hz
- requirement: cross_error_pct
  kind: max
  limit: 9.0
  value: 8.543611432375553
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 1.030325153127233
  unit: dB
  met: true
  note: max |main| (loop outputs), at 44.16 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 28.0
  value: 28.011354343267175
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.4989, at 246.6 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 7.0
  value: 6.7248888044392565
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 243.7 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.000000000000522
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.00000000001943
  unit: Hz
  sensitivity: 0.0029920509279545565
  sensitivity_unit: '% per Hz'
  relaxed_limit: 87.3
  objective_change: -0.0290228940011592
- constraint: disk_margin_deg
  kind: min
  limit: 28.0
  value: 28.011354343267175
  unit: deg
  sensitivity: 0.02991548587079179
  sensitivity_unit: '% per deg'
  relaxed_limit: 25.2
  objective_change: -0.08376336043821703
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.000000000000522
  unit: 1/s
  sensitivity: 0.046960224706393335
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.046960224706393335
metrics:
  stable: true
  bandwidth_hz: 97.00000000001943
  bandwidth_above_range: false
  peak_db: 1.030325153127233
  peak_hz: 44.160489555511006
  gain_margin_db: 9.883933943532384
  gain_margin_hz: 147.89551373712638
  phase_margin_deg: 52.35957104520641
  phase_margin_hz: 52.01189680536141
  simultaneous_gain_margin_db: 7.041727760420247
  simultaneous_phase_margin_deg: 28.08839781571197
  disk_margin_db: 4.426474765143445
  disk_margin_deg: 28.011354343267175
  sensitivity_peak_db: 6.7248888044392565
  complementary_peak_db: 6.42679898004719
  min_damping: 0.036366909943339465
  min_decay_rate_per_s: 10.000000000000522
  simultaneous_gain_margin_hz: 147.89551373712638
  simultaneous_phase_margin_hz: 247.4065815333136
  disk_margin_alpha: 0.4988665007332674
  disk_margin_hz: 246.62837922304314
  sensitivity_peak_hz: 243.74016895008816
  complementary_peak_hz: 249.1657927007035
  cross_error_pct:
    '20': 8.543611432375553
  overshoot_pct: 16.098317938321372
  settling_time_s: 0.037282554977582455
  settling_time_0p1_pct_s: 0.33609462082675895
  peak_time_s: 0.008351869873673801
  poles:
  - re: -10.000000000000522
    im: -0.0017393480012719374
    freq_hz: 1.5915494549938594
    damping: 0.999999984873343
  - re: -10.000000000000522
    im: 0.0017393480012719374
    freq_hz: 1.5915494549938594
    damping: 0.999999984873343
  - re: -215.12812009974647
    im: -340.5279907443026
    freq_hz: 64.10594770057894
    damping: 0.5340955861359549
  - re: -215.12812009974647
    im: 340.5279907443026
    freq_hz: 64.10594770057894
    damping: 0.5340955861359549
  - re: -255.6735489104134
    im: -541.5419280726679
    freq_hz: 95.31197090054683
    damping: 0.4269317772202978
  - re: -255.6735489104134
    im: 541.5419280726679
    freq_hz: 95.31197090054683
    damping: 0.4269317772202978
  - re: -1340.0759743798367
    im: -115.7199001424209
    freq_hz: 214.07343932616308
    damping: 0.9962922822774167
  - re: -1340.0759743798367
    im: 115.7199001424209
    freq_hz: 214.07343932616308
    damping: 0.9962922822774167
  - re: -57.18875478859924
    im: -1571.5089571938634
    freq_hz: 250.27897690666626
    damping: 0.036366909943339465
  - re: -57.18875478859924
    im: 1571.5089571938634
    freq_hz: 250.27897690666626
    damping: 0.036366909943339465
  loop_at_a_time:
    gain_margin_db: 9.883933943532384
    gain_margin_hz: 147.89551373712638
    phase_margin_deg: 52.35957104520641
    phase_margin_hz: 52.01189680536141
    gain_crossings:
    - freq_hz: 52.01189680536141
      phase_margin_deg: 52.35957104520641
    - freq_hz: 249.84919969880437
      phase_margin_deg: -57.16400350736774
    - freq_hz: 263.3198376951757
      phase_margin_deg: -176.7154081822819
    phase_crossings:
    - freq_hz: 147.89551373712638
      gain_margin_db: 9.883933943532384
  simultaneous:
    gain_margin_db: 7.041727760420247
    gain_margin_hz: 147.89551373712638
    phase_margin_deg: 28.08839781571197
    phase_margin_hz: 247.4065815333136
    gain_crossings:
    - freq_hz: -44.83207638045015
      phase_margin_deg: -54.626168363743716
    - freq_hz: 63.77765310511623
      phase_margin_deg: 42.38930376844462
    - freq_hz: 247.4065815333136
      phase_margin_deg: -28.08839781571197
    - freq_hz: 276.0597407852005
      phase_margin_deg: 146.538677220117
    phase_crossings:
    - freq_hz: -147.89551373712635
      gain_margin_db: 18.057243840848855
    - freq_hz: 147.89551373712638
      gain_margin_db: 7.041727760420247
  freq_range_hz:
  - 0.0015481588435457044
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
  convex_solves: 130
  clarabel_iterations: 77
  outer_iterations: 22
  evaluations: 1987
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/gvk3_10db.yaml; regenerate with `dtg-synth specs/gvk3_10db.yaml`
name: gvk3_10db
gyro: GVK-3
controller:
  structure: pi_double_lag
  params:
    K: 10.132373688694784
    T1: 0.2999999999999999
    T2: 0.0010816986955165936
  num:
  - 3.039712106608434
  - 10.132373688694784
  den:
  - 3.510216203646899e-7
  - 0.0006490192173099559
  - 0.2999999999999999
  - 0.0
  implied_amplifier_gain_a_per_v: 4.712731948230132
loop:
  K: 10.132373688694784
  T1: 0.2999999999999999
  T2: 0.0010816986955165936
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
  value: 8.253544675078626
  unit: '%'
implied_amplifier_gain_a_per_v: 4.712731948230132
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.3643854708262872
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.04941211714441
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 9.882042978667434
  unit: dB
  met: false
  note: loop-at-a-time, minimum over phase crossovers, at 146.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 52.791172593776096
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 52.19 Hz
- requirement: cross_error_pct
  kind: max
  limit: 9.0
  value: 8.253544675078626
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.9371999001753042
  unit: dB
  met: true
  note: max |main| (loop outputs), at 45.32 Hz
infeasibility:
  binding:
  - requirement: bandwidth_hz
    limit: 97.0
    achieved: 97.04941211714441
    shortfall: 0.0
    unit: Hz
    met: true
  - requirement: gain_margin_db
    limit: 10.0
    achieved: 9.882042978667434
    shortfall: 0.11795702133256647
    unit: dB
    met: false
  search_bounds_hit:
  - search.T1 max 0.3000
metrics:
  stable: true
  bandwidth_hz: 97.04941211714441
  bandwidth_above_range: false
  peak_db: 0.9371999001753042
  peak_hz: 45.32133239673526
  gain_margin_db: 9.882042978667434
  gain_margin_hz: 146.60278915932886
  phase_margin_deg: 52.791172593776096
  phase_margin_hz: 52.191756033820226
  simultaneous_gain_margin_db: 7.052807613982692
  simultaneous_phase_margin_deg: 28.701421924147326
  disk_margin_db: 4.532368633099933
  disk_margin_deg: 28.62627236140943
  sensitivity_peak_db: 6.5812435732419985
  complementary_peak_db: 6.255141764848037
  min_damping: 0.03621183191971936
  min_decay_rate_per_s: 3.3643854708262872
  simultaneous_gain_margin_hz: 146.60278915932886
  simultaneous_phase_margin_hz: 247.6974856780827
  disk_margin_alpha: 0.5102819676487786
  disk_margin_hz: 246.93509792477803
  sensitivity_peak_hz: 102.00242715980382
  complementary_peak_hz: 249.52429950601882
  cross_error_pct:
    '20': 8.253544675078626
  overshoot_pct: 14.74597860518534
  settling_time_s: 0.013673787430412221
  settling_time_0p1_pct_s: 0.666089320658919
  peak_time_s: 0.008294115252824657
  poles:
  - re: -3.3643854708262872
    im: -0.00006423739859926585
    freq_hz: 0.5354585782461596
    damping: 0.999999999817722
  - re: -3.3643854708262872
    im: 0.00006423739859926585
    freq_hz: 0.5354585782461596
    damping: 0.999999999817722
  - re: -213.43674159881877
    im: -345.04805781487886
    freq_hz: 64.57326270298095
    damping: 0.5260615778256379
  - re: -213.43674159881877
    im: 345.04805781487886
    freq_hz: 64.57326270298095
    damping: 0.5260615778256379
  - re: -249.89216134889102
    im: -542.5732867544003
    freq_hz: 95.07185020003402
    damping: 0.4183317420972969
  - re: -249.89216134889102
    im: 542.5732867544003
    freq_hz: 95.07185020003402
    damping: 0.4183317420972969
  - re: -1325.2251316770398
    im: -114.45728655981634
    freq_hz: 211.7013293832705
    damping: 0.9962910059679401
  - re: -1325.2251316770398
    im: 114.45728655981634
    freq_hz: 211.7013293832705
    damping: 0.9962910059679401
  - re: -57.02529065268195
    im: -1573.736727110722
    freq_hz: 250.63235985263915
    damping: 0.03621183191971936
  - re: -57.02529065268195
    im: 1573.736727110722
    freq_hz: 250.63235985263915
    damping: 0.03621183191971936
  loop_at_a_time:
    gain_margin_db: 9.882042978667434
    gain_margin_hz: 146.60278915932886
    phase_margin_deg: 52.791172593776096
    phase_margin_hz: 52.191756033820226
    gain_crossings:
    - freq_hz: 52.191756033820226
      phase_margin_deg: 52.791172593776096
    - freq_hz: 250.1881054955465
      phase_margin_deg: -58.40477067372677
    - freq_hz: 263.3314328901841
      phase_margin_deg: -176.7199703712584
    phase_crossings:
    - freq_hz: 146.60278915932886
      gain_margin_db: 9.882042978667434
  simultaneous:
    gain_margin_db: 7.052807613982692
    gain_margin_hz: 146.60278915932886
    phase_margin_deg: 28.701421924147326
    phase_margin_hz: 247.6974856780827
    gain_crossings:
    - freq_hz: -44.994262183460684
      phase_margin_deg: -55.3167764058623
    - freq_hz: 63.954172821138485
      phase_margin_deg: 42.53889349333633
    - freq_hz: 247.6974856780827
      phase_margin_deg: -28.701421924147326
    - freq_hz: 275.87919721864773
      phase_margin_deg: 146.0343716184336
    phase_crossings:
    - freq_hz: -146.60278915932886
      gain_margin_db: 17.944566960416036
    - freq_hz: 146.60278915932886
      gain_margin_db: 7.052807613982692
  freq_range_hz:
  - 0.0005305164769729847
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
    min_damping: 0.03695943152032056
    min_decay_rate_per_s: 57.82759064123296
    simultaneous_gain_margin_hz: 150.98763631346114
    simultaneous_phase_margin_hz: 246.3446793885337
    disk_margin_alpha: 0.4624229919407459
    disk_margin_hz: 245.51436670453614
    sensitivity_peak_hz: 242.8799708805363
    complementary_peak_hz: 247.88775138140107
    cross_error_pct:
      '20': 10.613040407427174
    overshoot_pct: 25.581048095479808
    settling_time_s: 0.03946502056915846
    settling_time_0p1_pct_s: 0.09054883801827487
    peak_time_s: 0.00861168282440921
    poles:
    - re: -58.879127924260864
      im: -0.4403586430220463
      freq_hz: 9.3711663352107
      damping: 0.9999720332437647
    - re: -58.879127924260864
      im: 0.4403586430220463
      freq_hz: 9.3711663352107
      damping: 0.9999720332437647
    - re: -210.6648779902549
      im: -310.08422211832317
      freq_hz: 59.66334727177166
      damping: 0.5619590284681071
    - re: -210.6648779902549
      im: 310.08422211832317
      freq_hz: 59.66334727177166
      damping: 0.5619590284681071
    - re: -273.370604709154
      im: -523.0288956655007
      freq_hz: 93.92713574241573
      damping: 0.4632131352839167
    - re: -273.370604709154
      im: 523.0288956655007
      freq_hz: 93.92713574241573
      damping: 0.4632131352839167
    - re: -1399.2577987350974
      im: -120.13467510550002
      freq_hz: 223.5180728437907
      damping: 0.9963346251835838
    - re: -1399.2577987350974
      im: 120.13467510550002
      freq_hz: 223.5180728437907
      damping: 0.9963346251835838
    - re: -57.82759064123296
      im: -1563.5543766431097
      freq_hz: 249.0175448880126
      damping: 0.03695943152032056
    - re: -57.82759064123296
      im: 1563.5543766431097
      freq_hz: 249.0175448880126
      damping: 0.03695943152032056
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
      - freq_hz: 263.27590866289034
        phase_margin_deg: -176.69109662651584
      phase_crossings:
      - freq_hz: 150.9876363134611
        gain_margin_db: 9.81482797336151
    simultaneous:
      gain_margin_db: 6.952319544434865
      gain_margin_hz: 150.98763631346114
      phase_margin_deg: 26.11993645728421
      phase_margin_hz: 246.3446793885337
      gain_crossings:
      - freq_hz: -44.37388402117472
        phase_margin_deg: -48.675057667342685
      - freq_hz: 62.96443831389139
        phase_margin_deg: 39.627664654065825
      - freq_hz: 246.3446793885337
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
  convex_solves: 75
  clarabel_iterations: 0
  outer_iterations: 11
  evaluations: 585
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/gvk3.yaml; regenerate with `dtg-synth specs/gvk3.yaml`
name: gvk3
gyro: GVK-3
loop:
  K: 10.122984839364998
  T1: 0.29999999971102653
  T2: 0.0009660775441921617
requirements:
  bandwidth_hz: 97.0
  gain_margin_db: 8.0
  phase_margin_deg: 45.0
  cross_error_pct: 9.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
status: met
objective:
  name: min_cross_error
  value: 8.084370888480953
  unit: '%'
implied_amplifier_gain_a_per_v: 4.7083650415651155
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.364439544494117
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.04948191812441
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 9.578227637592668
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 164.2 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.090760405882975
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 246.2 Hz
- requirement: cross_error_pct
  kind: max
  limit: 9.0
  value: 8.084370888480953
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.5601598915305308
  unit: dB
  met: true
  note: max |main| (loop outputs), at 41.40 Hz
active_constraints:
- constraint: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.090760405882975
  unit: deg
  sensitivity: 0.010961803538770225
  sensitivity_unit: '% per deg'
  relaxed_limit: 40.5
  objective_change: -0.049328115924466016
- constraint: bandwidth_hz
  kind: min
  limit: 97.0
  value: 97.04948191812441
  unit: Hz
  sensitivity: 0.006024567286517541
  sensitivity_unit: '% per Hz'
  relaxed_limit: 87.3
  objective_change: -0.05843830267922016
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.29999999971102653
  unit: s
  sensitivity: -0.1504264335083201
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.014337170425001319
metrics:
  stable: true
  bandwidth_hz: 97.04948191812441
  bandwidth_above_range: false
  peak_db: 0.5601598915305308
  peak_hz: 41.403475821025374
  gain_margin_db: 9.578227637592668
  gain_margin_hz: 164.21207189648902
  phase_margin_deg: 45.090760405882975
  phase_margin_hz: 246.19265699841515
  simultaneous_gain_margin_db: 6.6338152496073945
  simultaneous_gain_margin_hz: 164.212071896489
  simultaneous_phase_margin_deg: 22.13013543327395
  simultaneous_phase_margin_hz: 244.2683976994278
  cross_error_pct:
    '20': 8.084370888480953
  overshoot_pct: 10.89315173197103
  settling_time_s: 0.013828928015193328
  peak_time_s: 0.008227536358185718
  poles:
  - re: -3.364439544494117
    im: -0.00006435283629348486
    freq_hz: 0.5354671843380353
    damping: 0.9999999998170721
  - re: -3.364439544494117
    im: 0.00006435283629348486
    freq_hz: 0.5354671843380353
    damping: 0.9999999998170721
  - re: -245.0499114214757
    im: -347.16633688894876
    freq_hz: 67.63128671519803
    damping: 0.5766695652441981
  - re: -245.0499114214757
    im: 347.16633688894876
    freq_hz: 67.63128671519803
    damping: 0.5766695652441981
  - re: -311.6392388066979
    im: -584.8675612091221
    freq_hz: 105.47411691898836
    damping: 0.47024736273048956
  - re: -311.6392388066979
    im: 584.8675612091221
    freq_hz: 105.47411691898836
    damping: 0.47024736273048956
  - re: -1452.7008467256978
    im: -128.1183955762395
    freq_hz: 232.1019388271352
    damping: 0.9961335168439633
  - re: -1452.7008467256978
    im: 128.1183955762395
    freq_hz: 232.1019388271352
    damping: 0.9961335168439633
  - re: -57.472753879409346
    im: -1547.2218406310417
    freq_hz: 246.41783298747362
    damping: 0.03712017414533827
  - re: -57.472753879409346
    im: 1547.2218406310417
    freq_hz: 246.41783298747362
    damping: 0.03712017414533827
  loop_at_a_time:
    gain_margin_db: 9.578227637592668
    gain_margin_hz: 164.21207189648902
    phase_margin_deg: 45.090760405882975
    phase_margin_hz: 246.19265699841515
    gain_crossings:
    - freq_hz: 53.20263162992685
      phase_margin_deg: 55.98862410358785
    - freq_hz: 246.19265699841515
      phase_margin_deg: -45.090760405882975
    - freq_hz: 263.18876483991204
      phase_margin_deg: -176.72509940033422
    phase_crossings:
    - freq_hz: 164.21207189648902
      gain_margin_db: 9.578227637592668
  simultaneous:
    gain_margin_db: 6.6338152496073945
    gain_margin_hz: 164.212071896489
    phase_margin_deg: 22.13013543327395
    phase_margin_hz: 244.2683976994278
    gain_crossings:
    - freq_hz: -45.57577109644297
      phase_margin_deg: -58.405203295506396
    - freq_hz: 66.14616263148672
      phase_margin_deg: 45.78855572019532
    - freq_hz: 244.2683976994278
      phase_margin_deg: -22.13013543327395
    - freq_hz: 277.88795296076984
      phase_margin_deg: 151.21303993900318
    phase_crossings:
    - freq_hz: -164.21207189648902
      gain_margin_db: 19.306258003279748
    - freq_hz: 164.212071896489
      gain_margin_db: 6.6338152496073945
  freq_range_hz:
  - 0.0005305164774840017
  - 263688.6631108325
catalog_metrics:
  loop:
    K: 9.674999999999999
    T1: 0.02
    T2: 0.001
  met: false
  metrics:
    stable: true
    bandwidth_hz: 97.54377197484452
    bandwidth_above_range: false
    peak_db: 1.935127726986547
    peak_hz: 39.11891858607363
    gain_margin_db: 9.81482797336151
    gain_margin_hz: 150.9876363134611
    phase_margin_deg: 48.06155708352367
    phase_margin_hz: 51.38162086628496
    simultaneous_gain_margin_db: 6.952319544434865
    simultaneous_gain_margin_hz: 150.9876363134611
    simultaneous_phase_margin_deg: 26.11993645728421
    simultaneous_phase_margin_hz: 246.34467938853368
    cross_error_pct:
      '20': 10.613040407427174
    overshoot_pct: 25.58104809547972
    settling_time_s: 0.039465020569158696
    peak_time_s: 0.008611682871393817
    poles:
    - re: -58.879127924260835
      im: -0.44035864302349936
      freq_hz: 9.371166335210699
      damping: 0.9999720332437645
    - re: -58.879127924260835
      im: 0.44035864302349936
      freq_hz: 9.371166335210699
      damping: 0.9999720332437645
    - re: -210.664877990255
      im: -310.08422211832294
      freq_hz: 59.66334727177165
      damping: 0.5619590284681075
    - re: -210.664877990255
      im: 310.08422211832294
      freq_hz: 59.66334727177165
      damping: 0.5619590284681075
    - re: -273.37060470915424
      im: -523.0288956655016
      freq_hz: 93.92713574241587
      damping: 0.4632131352839164
    - re: -273.37060470915424
      im: 523.0288956655016
      freq_hz: 93.92713574241587
      damping: 0.4632131352839164
    - re: -1399.2577987350976
      im: -120.1346751055008
      freq_hz: 223.51807284379072
      damping: 0.9963346251835838
    - re: -1399.2577987350976
      im: 120.1346751055008
      freq_hz: 223.51807284379072
      damping: 0.9963346251835838
    - re: -57.82759064123289
      im: -1563.5543766431094
      freq_hz: 249.01754488801254
      damping: 0.03695943152032052
    - re: -57.82759064123289
      im: 1563.5543766431094
      freq_hz: 249.01754488801254
      damping: 0.03695943152032052
    loop_at_a_time:
      gain_margin_db: 9.81482797336151
      gain_margin_hz: 150.9876363134611
      phase_margin_deg: 48.06155708352367
      phase_margin_hz: 51.38162086628496
      gain_crossings:
      - freq_hz: 51.38162086628496
        phase_margin_deg: 48.06155708352367
      - freq_hz: 248.6377667611409
        phase_margin_deg: -53.17181710698242
      - freq_hz: 263.27590866289034
        phase_margin_deg: -176.69109662651584
      phase_crossings:
      - freq_hz: 150.9876363134611
        gain_margin_db: 9.81482797336151
    simultaneous:
      gain_margin_db: 6.952319544434865
      gain_margin_hz: 150.9876363134611
      phase_margin_deg: 26.11993645728421
      phase_margin_hz: 246.34467938853368
      gain_crossings:
      - freq_hz: -44.37388402117472
        phase_margin_deg: -48.675057667342685
      - freq_hz: 62.96443831389139
        phase_margin_deg: 39.627664654065825
      - freq_hz: 246.34467938853368
        phase_margin_deg: -26.11993645728421
      - freq_hz: 276.72006610437296
        phase_margin_deg: 148.16330985542848
      phase_crossings:
      - freq_hz: -150.98763631346108
        gain_margin_db: 18.267946372325817
      - freq_hz: 150.9876363134611
        gain_margin_db: 6.952319544434865
    freq_range_hz:
    - 0.007957747154594767
    - 263688.6631108325
search_record:
  convex_solves: 84
  clarabel_iterations: 711
  outer_iterations: 18
  evaluations: 925
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/kind0591.yaml; regenerate with `dtg-synth specs/kind0591.yaml`
name: kind0591
gyro: KIND 05-91
loop:
  K: 3.1436331654305185
  T1: 0.012967000001016367
  T2: 0.00041092964437369664
requirements:
  bandwidth_hz: 198.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 3.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
status: met
objective:
  name: min_gain
  value: 3.1436331654305185
  unit: N·m/rad
implied_amplifier_gain_a_per_v: 31.562581982234118
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -86.84446650124752
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.0992368640066
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 13.33901897230806
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 374.8 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 53.4171591488669
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 108.1 Hz
- requirement: cross_error_pct
  kind: max
  limit: 3.0
  value: 2.9984999994088324
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 1.1737050665653757
  unit: dB
  met: true
  note: max |main| (loop outputs), at 71.59 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.0992368640066
  unit: Hz
  sensitivity: 0.014953428639011966
  sensitivity_unit: N·m/rad per Hz
  relaxed_limit: 178.2
  objective_change: -0.2960778870524369
- constraint: cross_error_pct
  kind: max
  limit: 3.0
  value: 2.9984999994088324
  unit: '%'
  sensitivity: -0.4420871861603314
  sensitivity_unit: N·m/rad per %
  relaxed_limit: 3.3
  objective_change: -0.13262615584809945
metrics:
  stable: true
  bandwidth_hz: 198.0992368640066
  bandwidth_above_range: false
  peak_db: 1.1737050665653757
  peak_hz: 71.5927857232881
  gain_margin_db: 13.33901897230806
  gain_margin_hz: 374.8298588080289
  phase_margin_deg: 53.4171591488669
  phase_margin_hz: 108.14698731608965
  simultaneous_gain_margin_db: 10.45965543187771
  simultaneous_gain_margin_hz: 374.8298588080289
  simultaneous_phase_margin_deg: 37.45674342640507
  simultaneous_phase_margin_hz: 769.1071991884223
  cross_error_pct:
    '20': 2.9984999994088324
  overshoot_pct: 18.308335640185902
  settling_time_s: 0.022613646103532305
  peak_time_s: 0.004064717992468162
  poles:
  - re: -86.84446650124752
    im: -0.21615178619738318
    freq_hz: 13.821768935798092
    damping: 0.9999969025711376
  - re: -86.84446650124752
    im: 0.21615178619738318
    freq_hz: 13.821768935798092
    damping: 0.9999969025711376
  - re: -570.5599798959669
    im: -690.4164591156554
    freq_hz: 142.5493153474932
    damping: 0.6370247440999193
  - re: -570.5599798959669
    im: 690.4164591156554
    freq_hz: 142.5493153474932
    damping: 0.6370247440999193
  - re: -719.2725080529791
    im: -1050.6506345927157
    freq_hz: 202.64741463016023
    damping: 0.5649012364438978
  - re: -719.2725080529791
    im: 1050.6506345927157
    freq_hz: 202.64741463016023
    damping: 0.5649012364438978
  - re: -3392.4755190879737
    im: -247.115668162949
    freq_hz: 541.3597849660175
    damping: 0.9973575119086233
  - re: -3392.4755190879737
    im: 247.115668162949
    freq_hz: 541.3597849660175
    damping: 0.9973575119086233
  - re: -97.86071809522521
    im: -4869.522483756857
    freq_hz: 775.1650602281788
    damping: 0.020092516830922297
  - re: -97.86071809522521
    im: 4869.522483756857
    freq_hz: 775.1650602281788
    damping: 0.020092516830922297
  loop_at_a_time:
    gain_margin_db: 13.33901897230806
    gain_margin_hz: 374.8298588080289
    phase_margin_deg: 53.4171591488669
    phase_margin_hz: 108.14698731608965
    gain_crossings:
    - freq_hz: 108.14698731608965
      phase_margin_deg: 53.4171591488669
    - freq_hz: 774.6056948797454
      phase_margin_deg: -75.5549630471902
    - freq_hz: 792.7376767858883
      phase_margin_deg: -177.95210610709006
    phase_crossings:
    - freq_hz: 374.8298588080289
      gain_margin_db: 13.33901897230806
  simultaneous:
    gain_margin_db: 10.45965543187771
    gain_margin_hz: 374.8298588080289
    phase_margin_deg: 37.45674342640507
    phase_margin_hz: 769.1071991884223
    gain_crossings:
    - freq_hz: -96.98349723238205
      phase_margin_deg: -54.67092098458568
    - freq_hz: 123.97836128683998
      phase_margin_deg: 48.84583025160862
    - freq_hz: 769.1071991884223
      phase_margin_deg: -37.45674342640507
    - freq_hz: 813.7063017448852
      phase_margin_deg: 140.04246965297722
    phase_crossings:
    - freq_hz: -374.8298588080289
      gain_margin_db: 19.379568645848277
    - freq_hz: 374.8298588080289
      gain_margin_db: 10.45965543187771
  freq_range_hz:
  - 0.012273844611661958
  - 793046.3450064728
catalog_metrics:
  loop:
    K: 3.486
    T1: 0.1
    T2: 0.0006
  met: true
  metrics:
    stable: true
    bandwidth_hz: 198.75342443098157
    bandwidth_above_range: false
    peak_db: 2.140271488859329
    peak_hz: 113.10965948414177
    gain_margin_db: 10.925326268445318
    gain_margin_hz: 263.66188554271037
    phase_margin_deg: 45.58650419317743
    phase_margin_hz: 109.72518013194377
    simultaneous_gain_margin_db: 8.785348330774703
    simultaneous_gain_margin_hz: 263.66188554271037
    simultaneous_phase_margin_deg: 39.2162467404481
    simultaneous_phase_margin_hz: 123.82544561963297
    cross_error_pct:
      '20': 2.6462306331988135
    overshoot_pct: 24.082720345755064
    settling_time_s: 0.008741915365885379
    peak_time_s: 0.004089369320169153
    poles:
    - re: -10.126707374599526
      im: -0.00026407660759869333
      freq_hz: 1.611715536460666
      damping: 0.9999999996599888
    - re: -10.126707374599526
      im: 0.00026407660759869333
      freq_hz: 1.611715536460666
      damping: 0.9999999996599888
    - re: -361.3090048857772
      im: -758.235575959151
      freq_hz: 133.6773988880855
      damping: 0.4301708036623869
    - re: -361.3090048857772
      im: 758.235575959151
      freq_hz: 133.6773988880855
      damping: 0.4301708036623869
    - re: -371.4535446734073
      im: -974.479274233566
      freq_hz: 165.9786598571983
      damping: 0.3561823418422729
    - re: -371.4535446734073
      im: 974.479274233566
      freq_hz: 165.9786598571983
      damping: 0.3561823418422729
    - re: -2522.1779604768058
      im: -168.47166320870406
      freq_hz: 402.31159836629547
      damping: 0.9977765776512306
    - re: -2522.1779604768058
      im: 168.47166320870406
      freq_hz: 402.31159836629547
      damping: 0.9977765776512306
    - re: -68.26611592274362
      im: -4935.084843714846
      freq_hz: 785.5182898662799
      damping: 0.013831491812416667
    - re: -68.26611592274362
      im: 4935.084843714846
      freq_hz: 785.5182898662799
      damping: 0.013831491812416667
    loop_at_a_time:
      gain_margin_db: 10.925326268445318
      gain_margin_hz: 263.66188554271037
      phase_margin_deg: 45.58650419317743
      phase_margin_hz: 109.72518013194377
      gain_crossings:
      - freq_hz: 109.72518013194377
        phase_margin_deg: 45.58650419317743
      - freq_hz: 785.1520687082162
        phase_margin_deg: -105.5635362033664
      - freq_hz: 792.942900252074
        phase_margin_deg: -178.50510820534566
      phase_crossings:
      - freq_hz: 263.66188554271037
        gain_margin_db: 10.925326268445318
    simultaneous:
      gain_margin_db: 8.785348330774703
      gain_margin_hz: 263.66188554271037
      phase_margin_deg: 39.2162467404481
      phase_margin_hz: 123.82544561963297
      gain_crossings:
      - freq_hz: -99.2283672802538
        phase_margin_deg: -48.06124692779758
      - freq_hz: 123.82544561963297
        phase_margin_deg: 39.2162467404481
      - freq_hz: 779.6161224618651
        phase_margin_deg: -52.536032409819256
      - freq_hz: 805.3114918334544
        phase_margin_deg: 126.34907247414102
      phase_crossings:
      - freq_hz: -263.6618855427104
        gain_margin_db: 14.789026371370987
      - freq_hz: 263.66188554271037
        gain_margin_db: 8.785348330774703
    freq_range_hz:
    - 0.0015915494309189536
    - 793046.3450064728
search_record:
  convex_solves: 81
  clarabel_iterations: 656
  outer_iterations: 14
  evaluations: 766
  grid_refinements: 0
  grid_points: 385

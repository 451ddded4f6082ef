generated_by: dtg-synth 0.1.0 from specs/kind0591_classic.yaml; regenerate with `dtg-synth specs/kind0591_classic.yaml`
name: kind0591_classic
gyro: KIND 05-91
loop:
  K: 2.908399281383177
  T1: 0.003948547860473535
  T2: 0.0003230954874290726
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
  value: 2.908399281383177
  unit: N·m/rad
implied_amplifier_gain_a_per_v: 29.20079599782306
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -104.96768290069377
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.0987720091862
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 13.779614813530866
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 450.5 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 46.079898324334096
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 109.0 Hz
- requirement: cross_error_pct
  kind: max
  limit: 3.0
  value: 2.9627109134788197
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 2.9931601024296532
  unit: dB
  met: true
  note: max |main| (loop outputs), at 73.43 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.0987720091862
  unit: Hz
  sensitivity: 0.014767964092591868
  sensitivity_unit: N·m/rad per Hz
  relaxed_limit: 178.2
  objective_change: -0.292405689033319
- constraint: peak_db
  kind: max
  limit: 3.0
  value: 2.9931601024296532
  unit: dB
  sensitivity: -0.13595643199120044
  sensitivity_unit: N·m/rad per dB
  relaxed_limit: 3.3
  objective_change: -0.04078692959736014
metrics:
  stable: true
  bandwidth_hz: 198.0987720091862
  bandwidth_above_range: false
  peak_db: 2.9931601024296532
  peak_hz: 73.42922598363457
  gain_margin_db: 13.779614813530866
  gain_margin_hz: 450.4872863404897
  phase_margin_deg: 46.079898324334096
  phase_margin_hz: 108.95245075288791
  simultaneous_gain_margin_db: 10.507101033645757
  simultaneous_phase_margin_deg: 27.153790472606715
  disk_margin_db: 4.275391690652779
  disk_margin_deg: 27.127926222823696
  sensitivity_peak_db: 6.910635275403565
  complementary_peak_db: 6.7422338250696345
  min_damping: 0.02184254458248321
  min_decay_rate_per_s: 104.96768290069377
  simultaneous_gain_margin_hz: 450.48728634048985
  simultaneous_phase_margin_hz: 760.2545939782548
  disk_margin_alpha: 0.48251957588571803
  disk_margin_hz: 759.445591110715
  sensitivity_peak_hz: 754.6883546524591
  complementary_peak_hz: 763.7009577907824
  cross_error_pct:
    '20': 2.9627109134788197
  overshoot_pct: 31.54973744749716
  settling_time_s: 0.009915833339024026
  peak_time_s: 0.004191977282151074
  poles:
  - re: -471.8476998651709
    im: -125.30642395117839
    freq_hz: 77.69988523653913
    damping: 0.9664994174890742
  - re: -471.8476998651709
    im: 125.30642395117839
    freq_hz: 77.69988523653913
    damping: 0.9664994174890742
  - re: -432.7385609615511
    im: -444.3092511165623
    freq_hz: 98.71114608395443
    damping: 0.6977173680561655
  - re: -432.7385609615511
    im: 444.3092511165623
    freq_hz: 98.71114608395443
    damping: 0.6977173680561655
  - re: -1087.0713247983012
    im: -800.648610170219
    freq_hz: 214.87463199576882
    damping: 0.805180086770372
  - re: -1087.0713247983012
    im: 800.648610170219
    freq_hz: 214.87463199576882
    damping: 0.805180086770372
  - re: -4093.4952308794254
    im: -303.294802270682
    freq_hz: 653.2857929534928
    damping: 0.9972664453211828
  - re: -4093.4952308794254
    im: 303.294802270682
    freq_hz: 653.2857929534928
    damping: 0.9972664453211828
  - re: -104.96768290069377
    im: -4804.506162122957
    freq_hz: 764.8433787309577
    damping: 0.02184254458248321
  - re: -104.96768290069377
    im: 4804.506162122957
    freq_hz: 764.8433787309577
    damping: 0.02184254458248321
  loop_at_a_time:
    gain_margin_db: 13.779614813530866
    gain_margin_hz: 450.4872863404897
    phase_margin_deg: 46.079898324334096
    phase_margin_hz: 108.95245075288791
    gain_crossings:
    - freq_hz: 108.95245075288791
      phase_margin_deg: 46.079898324334096
    - freq_hz: 764.4714852554043
      phase_margin_deg: -54.85201758229266
    - freq_hz: 792.4920318695711
      phase_margin_deg: -177.84101598870907
    phase_crossings:
    - freq_hz: 450.4872863404897
      gain_margin_db: 13.779614813530866
  simultaneous:
    gain_margin_db: 10.507101033645757
    gain_margin_hz: 450.48728634048985
    phase_margin_deg: 27.153790472606715
    phase_margin_hz: 760.2545939782548
    gain_crossings:
    - freq_hz: -98.21050405017651
      phase_margin_deg: -45.135055209500706
    - freq_hz: 124.42699893010877
      phase_margin_deg: 43.69842214203405
    - freq_hz: 760.2545939782548
      phase_margin_deg: -27.153790472606715
    - freq_hz: 820.283366091469
      phase_margin_deg: 149.15792201641707
    phase_crossings:
    - freq_hz: -450.4872863404897
      gain_margin_db: 21.705542608007615
    - freq_hz: 450.48728634048985
      gain_margin_db: 10.507101033645757
  freq_range_hz:
  - 0.040307208805823745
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
    simultaneous_phase_margin_deg: 39.2162467404481
    disk_margin_db: 5.131443971107595
    disk_margin_deg: 32.036261373302764
    sensitivity_peak_db: 6.523304328748183
    complementary_peak_db: 3.847690863860892
    min_damping: 0.013831491812416667
    min_decay_rate_per_s: 10.126707374599526
    simultaneous_gain_margin_hz: 263.66188554271037
    simultaneous_phase_margin_hz: 123.82544561963297
    disk_margin_alpha: 0.5741757513179035
    disk_margin_hz: 164.10702057997548
    sensitivity_peak_hz: 174.22593184788553
    complementary_peak_hz: 144.4813886805599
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
  convex_solves: 68
  clarabel_iterations: 606
  outer_iterations: 11
  evaluations: 583
  grid_refinements: 0
  grid_points: 385

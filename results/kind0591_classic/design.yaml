generated_by: dtg-synth 0.1.0 from specs/kind0591_classic.yaml; regenerate with `dtg-synth specs/kind0591_classic.yaml`
name: kind0591_classic
gyro: KIND 05-91
controller:
  structure: pi_double_lag
  params:
    K: 2.9060920699695454
    T1: 0.003944557169962327
    T2: 0.0003235435502764695
  num:
  - 0.01146324631116903
  - 2.9060920699695454
  den:
  - 4.1291793647282203e-10
  - 2.5524720620762285e-6
  - 0.003944557169962327
  - 0.0
  implied_amplifier_gain_a_per_v: 29.177631224593828
loop:
  K: 2.9060920699695454
  T1: 0.003944557169962327
  T2: 0.0003235435502764695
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
  value: 2.9060920699695454
  unit: N·m/rad
implied_amplifier_gain_a_per_v: 29.177631224593828
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -104.89178759260211
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.0065311487297
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 13.786112962479432
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 449.8 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 46.031038578978894
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 108.9 Hz
- requirement: cross_error_pct
  kind: max
  limit: 3.0
  value: 2.9628155964313856
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 2.9999959883271736
  unit: dB
  met: true
  note: max |main| (loop outputs), at 73.47 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.0065311487297
  unit: Hz
  sensitivity: 0.014820934310860831
  sensitivity_unit: N·m/rad per Hz
  relaxed_limit: 178.2
  objective_change: -0.2934544993550445
- constraint: peak_db
  kind: max
  limit: 3.0
  value: 2.9999959883271736
  unit: dB
  sensitivity: -0.1361652877697963
  sensitivity_unit: N·m/rad per dB
  relaxed_limit: 3.3
  objective_change: -0.040849586330938895
metrics:
  stable: true
  bandwidth_hz: 198.0065311487297
  bandwidth_above_range: false
  peak_db: 2.9999959883271736
  peak_hz: 73.46524736673054
  gain_margin_db: 13.786112962479432
  gain_margin_hz: 449.7577841378095
  phase_margin_deg: 46.031038578978894
  phase_margin_hz: 108.879421427177
  simultaneous_gain_margin_db: 10.5163548065815
  simultaneous_phase_margin_deg: 27.235795603286988
  disk_margin_db: 4.289386969320549
  disk_margin_deg: 27.210058837570813
  sensitivity_peak_db: 6.88628401376672
  complementary_peak_db: 6.718126500276211
  min_damping: 0.021823547187311103
  min_decay_rate_per_s: 104.89178759260211
  simultaneous_gain_margin_hz: 449.7577841378095
  simultaneous_phase_margin_hz: 760.3548420455321
  disk_margin_alpha: 0.48403676086010305
  disk_margin_hz: 759.5491581268034
  sensitivity_peak_hz: 754.7761452364776
  complementary_peak_hz: 763.8148053630896
  cross_error_pct:
    '20': 2.9628155964313856
  overshoot_pct: 31.61099944402894
  settling_time_s: 0.009908227815327702
  settling_time_0p1_pct_s: 0.015448474768620775
  peak_time_s: 0.004193505189351579
  poles:
  - re: -472.64475268532567
    im: -126.23001440753227
    freq_hz: 77.86029620332853
    damping: 0.9661374588130598
  - re: -472.64475268532567
    im: 126.23001440753227
    freq_hz: 77.86029620332853
    damping: 0.9661374588130598
  - re: -431.6049647675613
    im: -444.6371088967282
    freq_hz: 98.62278530907983
    damping: 0.6965131170295238
  - re: -431.6049647675613
    im: 444.6371088967282
    freq_hz: 98.62278530907983
    damping: 0.6965131170295238
  - re: -1084.0742928436327
    im: -798.8000885887241
    freq_hz: 214.31610177120848
    damping: 0.8050528213185975
  - re: -1084.0742928436327
    im: 798.8000885887241
    freq_hz: 214.31610177120848
    damping: 0.8050528213185975
  - re: -4088.332244997192
    im: -302.7494793539088
    freq_hz: 652.4599120237665
    damping: 0.9972693705810192
  - re: -4088.332244997192
    im: 302.7494793539088
    freq_hz: 652.4599120237665
    damping: 0.9972693705810192
  - re: -104.89178759260211
    im: -4805.213628111491
    freq_hz: 764.9556848766641
    damping: 0.021823547187311103
  - re: -104.89178759260211
    im: 4805.213628111491
    freq_hz: 764.9556848766641
    damping: 0.021823547187311103
  loop_at_a_time:
    gain_margin_db: 13.786112962479432
    gain_margin_hz: 449.7577841378095
    phase_margin_deg: 46.031038578978894
    phase_margin_hz: 108.879421427177
    gain_crossings:
    - freq_hz: 108.879421427177
      phase_margin_deg: 46.031038578978894
    - freq_hz: 764.5816125343456
      phase_margin_deg: -55.01683588130879
    - freq_hz: 792.4951290359254
      phase_margin_deg: -177.84231218223505
    phase_crossings:
    - freq_hz: 449.7577841378095
      gain_margin_db: 13.786112962479432
  simultaneous:
    gain_margin_db: 10.5163548065815
    gain_margin_hz: 449.7577841378095
    phase_margin_deg: 27.235795603286988
    phase_margin_hz: 760.3548420455321
    gain_crossings:
    - freq_hz: -98.15490945163103
      phase_margin_deg: -45.08527580438806
    - freq_hz: 124.32261460902231
      phase_margin_deg: 43.652440497659796
    - freq_hz: 760.3548420455321
      phase_margin_deg: -27.235795603286988
    - freq_hz: 820.2122476766436
      phase_margin_deg: 149.08915323009094
    phase_crossings:
    - freq_hz: -449.7577841378094
      gain_margin_db: 21.69122191629649
    - freq_hz: 449.7577841378095
      gain_margin_db: 10.5163548065815
  freq_range_hz:
  - 0.040347987425269176
  - 793046.3450064728
catalog_metrics:
  loop:
    K: 3.486
    T1: 0.1
    T2: 0.0006
  met: true
  metrics:
    stable: true
    bandwidth_hz: 198.75342443098165
    bandwidth_above_range: false
    peak_db: 2.140271488859329
    peak_hz: 113.10966111570055
    gain_margin_db: 10.925326268445318
    gain_margin_hz: 263.66188554271037
    phase_margin_deg: 45.58650419317743
    phase_margin_hz: 109.72518013194377
    simultaneous_gain_margin_db: 8.785348330774706
    simultaneous_phase_margin_deg: 39.2162467404481
    disk_margin_db: 5.131443971107598
    disk_margin_deg: 32.036261373302764
    sensitivity_peak_db: 6.523304328748183
    complementary_peak_db: 3.847690863860888
    min_damping: 0.01383149181241669
    min_decay_rate_per_s: 10.126707374599524
    simultaneous_gain_margin_hz: 263.66188554271037
    simultaneous_phase_margin_hz: 123.82544561963297
    disk_margin_alpha: 0.5741757513179037
    disk_margin_hz: 164.1070212862261
    sensitivity_peak_hz: 174.22593203114127
    complementary_peak_hz: 144.48138967561562
    cross_error_pct:
      '20': 2.6462306331988135
    overshoot_pct: 24.08272034575493
    settling_time_s: 0.008741915365885403
    settling_time_0p1_pct_s: 0.251995605789973
    peak_time_s: 0.004089369320175657
    poles:
    - re: -10.126707374599524
      im: -0.0002640766247874646
      freq_hz: 1.611715536460666
      damping: 0.9999999996599886
    - re: -10.126707374599524
      im: 0.0002640766247874646
      freq_hz: 1.611715536460666
      damping: 0.9999999996599886
    - re: -361.3090048857773
      im: -758.2355759591504
      freq_hz: 133.67739888808543
      damping: 0.43017080366238725
    - re: -361.3090048857773
      im: 758.2355759591504
      freq_hz: 133.67739888808543
      damping: 0.43017080366238725
    - re: -371.4535446734075
      im: -974.479274233566
      freq_hz: 165.9786598571983
      damping: 0.3561823418422731
    - re: -371.4535446734075
      im: 974.479274233566
      freq_hz: 165.9786598571983
      damping: 0.3561823418422731
    - re: -2522.1779604768058
      im: -168.47166320870363
      freq_hz: 402.31159836629547
      damping: 0.9977765776512306
    - re: -2522.1779604768058
      im: 168.47166320870363
      freq_hz: 402.31159836629547
      damping: 0.9977765776512306
    - re: -68.26611592274375
      im: -4935.084843714846
      freq_hz: 785.5182898662799
      damping: 0.01383149181241669
    - re: -68.26611592274375
      im: 4935.084843714846
      freq_hz: 785.5182898662799
      damping: 0.01383149181241669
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
      - freq_hz: 792.9429002520737
        phase_margin_deg: -178.50510820534532
      phase_crossings:
      - freq_hz: 263.66188554271037
        gain_margin_db: 10.925326268445318
    simultaneous:
      gain_margin_db: 8.785348330774706
      gain_margin_hz: 263.66188554271037
      phase_margin_deg: 39.2162467404481
      phase_margin_hz: 123.82544561963297
      gain_crossings:
      - freq_hz: -99.2283672802538
        phase_margin_deg: -48.06124692779758
      - freq_hz: 123.82544561963297
        phase_margin_deg: 39.2162467404481
      - freq_hz: 779.6161224618653
        phase_margin_deg: -52.536032409819256
      - freq_hz: 805.3114918334543
        phase_margin_deg: 126.34907247414102
      phase_crossings:
      - freq_hz: -263.66188554271037
        gain_margin_db: 14.789026371370984
      - freq_hz: 263.66188554271037
        gain_margin_db: 8.785348330774706
    freq_range_hz:
    - 0.0015915494309189536
    - 793046.3450064728
search_record:
  convex_solves: 221
  clarabel_iterations: 153
  outer_iterations: 30
  evaluations: 2148
  grid_refinements: 1
  grid_points: 385

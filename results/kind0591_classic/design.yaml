generated_by: dtg-synth 0.1.0 from specs/kind0591_classic.yaml; regenerate with `dtg-synth specs/kind0591_classic.yaml`
name: kind0591_classic
gyro: KIND 05-91
controller:
  structure: pi_double_lag
  params:
    K: 2.9060920699695467
    T1: 0.003944557169962334
    T2: 0.0003235435502764695
  num:
  - 0.011463246311169056
  - 2.9060920699695467
  den:
  - 4.1291793647282275e-10
  - 2.552472062076233e-6
  - 0.003944557169962334
  - 0.0
  implied_amplifier_gain_a_per_v: 29.17763122459384
loop:
  K: 2.9060920699695467
  T1: 0.003944557169962334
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
  value: 2.9060920699695467
  unit: N·m/rad
implied_amplifier_gain_a_per_v: 29.17763122459384
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -104.89178759260207
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.00653114872978
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 13.786112962479422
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
  value: 2.9999959883271705
  unit: dB
  met: true
  note: max |main| (loop outputs), at 73.47 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.00653114872978
  unit: Hz
  sensitivity: 0.014820934310854364
  sensitivity_unit: N·m/rad per Hz
  relaxed_limit: 178.2
  objective_change: -0.2934544993549164
- constraint: peak_db
  kind: max
  limit: 3.0
  value: 2.9999959883271705
  unit: dB
  sensitivity: -0.13616528777376494
  sensitivity_unit: N·m/rad per dB
  relaxed_limit: 3.3
  objective_change: -0.040849586332129484
metrics:
  stable: true
  bandwidth_hz: 198.00653114872978
  bandwidth_above_range: false
  peak_db: 2.9999959883271705
  peak_hz: 73.46524612391498
  gain_margin_db: 13.786112962479422
  gain_margin_hz: 449.7577841378094
  phase_margin_deg: 46.031038578978894
  phase_margin_hz: 108.879421427177
  simultaneous_gain_margin_db: 10.516354806581496
  simultaneous_phase_margin_deg: 27.235795603286988
  disk_margin_db: 4.289386969320546
  disk_margin_deg: 27.210058837570802
  sensitivity_peak_db: 6.886284013766724
  complementary_peak_db: 6.718126500276213
  min_damping: 0.021823547187311092
  min_decay_rate_per_s: 104.89178759260207
  simultaneous_gain_margin_hz: 449.75778413780955
  simultaneous_phase_margin_hz: 760.3548420455321
  disk_margin_alpha: 0.48403676086010283
  disk_margin_hz: 759.5491582322047
  sensitivity_peak_hz: 754.7761453352665
  complementary_peak_hz: 763.8148056363585
  cross_error_pct:
    '20': 2.9628155964313856
  overshoot_pct: 31.610999444029673
  settling_time_s: 0.009908227815327702
  settling_time_0p1_pct_s: 0.015448474768620745
  peak_time_s: 0.004193505204551541
  poles:
  - re: -472.64475268531993
    im: -126.23001440753234
    freq_hz: 77.86029620332765
    damping: 0.966137458813059
  - re: -472.64475268531993
    im: 126.23001440753234
    freq_hz: 77.86029620332765
    damping: 0.966137458813059
  - re: -431.60496476755935
    im: -444.63710889673007
    freq_hz: 98.62278530907983
    damping: 0.6965131170295206
  - re: -431.60496476755935
    im: 444.63710889673007
    freq_hz: 98.62278530907983
    damping: 0.6965131170295206
  - re: -1084.074292843635
    im: -798.8000885887434
    freq_hz: 214.3161017712106
    damping: 0.8050528213185911
  - re: -1084.074292843635
    im: 798.8000885887434
    freq_hz: 214.3161017712106
    damping: 0.8050528213185911
  - re: -4088.3322449971965
    im: -302.7494793539331
    freq_hz: 652.4599120237675
    damping: 0.9972693705810188
  - re: -4088.3322449971965
    im: 302.7494793539331
    freq_hz: 652.4599120237675
    damping: 0.9972693705810188
  - re: -104.89178759260207
    im: -4805.213628111492
    freq_hz: 764.9556848766643
    damping: 0.021823547187311092
  - re: -104.89178759260207
    im: 4805.213628111492
    freq_hz: 764.9556848766643
    damping: 0.021823547187311092
  loop_at_a_time:
    gain_margin_db: 13.786112962479422
    gain_margin_hz: 449.7577841378094
    phase_margin_deg: 46.031038578978894
    phase_margin_hz: 108.879421427177
    gain_crossings:
    - freq_hz: 108.879421427177
      phase_margin_deg: 46.031038578978894
    - freq_hz: 764.5816125343456
      phase_margin_deg: -55.01683588130874
    - freq_hz: 792.4951290359252
      phase_margin_deg: -177.8423121822349
    phase_crossings:
    - freq_hz: 449.7577841378094
      gain_margin_db: 13.786112962479422
  simultaneous:
    gain_margin_db: 10.516354806581496
    gain_margin_hz: 449.75778413780955
    phase_margin_deg: 27.235795603286988
    phase_margin_hz: 760.3548420455321
    gain_crossings:
    - freq_hz: -98.15490945163106
      phase_margin_deg: -45.08527580438812
    - freq_hz: 124.32261460902238
      phase_margin_deg: 43.652440497659825
    - freq_hz: 760.3548420455321
      phase_margin_deg: -27.235795603286988
    - freq_hz: 820.2122476766438
      phase_margin_deg: 149.08915323009097
    phase_crossings:
    - freq_hz: -449.7577841378095
      gain_margin_db: 21.691221916296488
    - freq_hz: 449.75778413780955
      gain_margin_db: 10.516354806581496
  freq_range_hz:
  - 0.040347987425269106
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

generated_by: dtg-synth 0.1.0 from specs/kind0591_classic.yaml; regenerate with `dtg-synth specs/kind0591_classic.yaml`
name: kind0591_classic
gyro: KIND 05-91
controller:
  structure: pi_double_lag
  params:
    K: 2.90644024310202
    T1: 0.003940328645932572
    T2: 0.0003230954808342688
  num:
  - 0.011452329747586119
  - 2.90644024310202
  den:
  - 4.113336251335578e-10
  - 2.5462047570052555e-6
  - 0.003940328645932572
  - 0.0
  implied_amplifier_gain_a_per_v: 29.1811269387753
loop:
  K: 2.90644024310202
  T1: 0.003940328645932572
  T2: 0.0003230954808342688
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
  value: 2.90644024310202
  unit: N·m/rad
implied_amplifier_gain_a_per_v: 29.1811269387753
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -104.90701147700528
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.0301467923296
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 13.784207472904953
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 450.4 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 46.04322342266573
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 108.9 Hz
- requirement: cross_error_pct
  kind: max
  limit: 3.0
  value: 2.9623972792415603
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 2.9999978202404627
  unit: dB
  met: true
  note: max |main| (loop outputs), at 73.46 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 198.0
  value: 198.0301467923296
  unit: Hz
  sensitivity: 0.01476207864760137
  sensitivity_unit: N·m/rad per Hz
  relaxed_limit: 178.2
  objective_change: -0.29228915722250715
- constraint: peak_db
  kind: max
  limit: 3.0
  value: 2.9999978202404627
  unit: dB
  sensitivity: -0.13593743914442682
  sensitivity_unit: N·m/rad per dB
  relaxed_limit: 3.3
  objective_change: -0.04078123174332805
metrics:
  stable: true
  bandwidth_hz: 198.0301467923296
  bandwidth_above_range: false
  peak_db: 2.9999978202404627
  peak_hz: 73.46379915013071
  gain_margin_db: 13.784207472904953
  gain_margin_hz: 450.39535069396044
  phase_margin_deg: 46.04322342266573
  phase_margin_hz: 108.91393422595175
  simultaneous_gain_margin_db: 10.51173866037788
  simultaneous_phase_margin_deg: 27.16169117234091
  disk_margin_db: 4.276744969360277
  disk_margin_deg: 27.135870705039704
  sensitivity_peak_db: 6.9082204953021495
  complementary_peak_db: 6.739946603531823
  min_damping: 0.02182926506770846
  min_decay_rate_per_s: 104.90701147700528
  simultaneous_gain_margin_hz: 450.39535069396055
  simultaneous_phase_margin_hz: 760.279028777221
  disk_margin_alpha: 0.48266630644278946
  disk_margin_hz: 759.4712654827779
  sensitivity_peak_hz: 754.7151053913677
  complementary_peak_hz: 763.7253004544707
  cross_error_pct:
    '20': 2.9623972792415603
  overshoot_pct: 31.600426814434755
  settling_time_s: 0.009904254393141302
  settling_time_0p1_pct_s: 0.015459986782262635
  peak_time_s: 0.004192993564364869
  poles:
  - re: -473.2092885544298
    im: -127.31864841726942
    freq_hz: 77.99194200106926
    damping: 0.965658700861738
  - re: -473.2092885544298
    im: 127.31864841726942
    freq_hz: 77.99194200106926
    damping: 0.965658700861738
  - re: -431.2719068914747
    im: -444.34232373040425
    freq_hz: 98.55220015397074
    damping: 0.6964741090631077
  - re: -431.2719068914747
    im: 444.34232373040425
    freq_hz: 98.55220015397074
    damping: 0.6964741090631077
  - re: -1087.5798960540847
    im: -798.4190149135093
    freq_hz: 214.7296264224756
    damping: 0.806100766569674
  - re: -1087.5798960540847
    im: 798.4190149135093
    freq_hz: 214.7296264224756
    damping: 0.806100766569674
  - re: -4093.1525227766556
    im: -303.18980530370857
    freq_hz: 653.2301637359976
    damping: 0.9972678743173402
  - re: -4093.1525227766556
    im: 303.18980530370857
    freq_hz: 653.2301637359976
    damping: 0.9972678743173402
  - re: -104.90701147700528
    im: -4804.651608560451
    freq_hz: 764.8663108801724
    damping: 0.02182926506770846
  - re: -104.90701147700528
    im: 4804.651608560451
    freq_hz: 764.8663108801724
    damping: 0.02182926506770846
  loop_at_a_time:
    gain_margin_db: 13.784207472904953
    gain_margin_hz: 450.39535069396044
    phase_margin_deg: 46.04322342266573
    phase_margin_hz: 108.91393422595175
    gain_crossings:
    - freq_hz: 108.91393422595175
      phase_margin_deg: 46.04322342266573
    - freq_hz: 764.4946403650262
      phase_margin_deg: -54.86756111260593
    - freq_hz: 792.4927751672161
      phase_margin_deg: -177.8421046159885
    phase_crossings:
    - freq_hz: 450.39535069396044
      gain_margin_db: 13.784207472904953
  simultaneous:
    gain_margin_db: 10.51173866037788
    gain_margin_hz: 450.39535069396055
    phase_margin_deg: 27.16169117234091
    phase_margin_hz: 760.279028777221
    gain_crossings:
    - freq_hz: -98.18300120880521
      phase_margin_deg: -45.09359654366733
    - freq_hz: 124.36952362313704
      phase_margin_deg: 43.668183990022385
    - freq_hz: 760.279028777221
      phase_margin_deg: -27.16169117234091
    - freq_hz: 820.2665380824176
      phase_margin_deg: 149.15304433153594
    phase_crossings:
    - freq_hz: -450.39535069396044
      gain_margin_db: 21.70720725742231
    - freq_hz: 450.39535069396055
      gain_margin_db: 10.51173866037788
  freq_range_hz:
  - 0.04039128646190058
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
  convex_solves: 231
  clarabel_iterations: 160
  outer_iterations: 26
  evaluations: 1676
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/mg4_comp.yaml; regenerate with `dtg-synth specs/mg4_comp.yaml`
name: mg4_comp
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.60732466921189
    T1: 0.0530097274124302
    T2: 0.0007326797625336298
  num:
  - 0.03219411516576663
  - 0.60732466921189
  den:
  - 2.8456662490580512e-8
  - 0.00007767830898502361
  - 0.0530097274124302
  - 0.0
  implied_amplifier_gain_a_per_v: 7.786213707844744
loop:
  K: 0.60732466921189
  T1: 0.0530097274124302
  T2: 0.0007326797625336298
compensator:
  num:
  - -5.123064386695672e-7
  - 0.0003482814532273824
  - -0.00014406497746823107
  den:
  - 2.7427756847640824e-7
  - 0.0010474303193557235
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - -1.5035518844183455
  - 3.1129120676255893
  - -1.6093645600985758
  a:
  - 1.0
  - -1.6513949533557748
  - 0.6817763229922306
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 0.2
  cross_error_at_hz: 20.0
  peak_db: 3.0
  disk_margin_deg: 40.0
  sensitivity_peak_db: 4.5
  complementary_peak_db: 4.5
  settling_time_s: 0.2
  settling_band_pct: 0.1
  cross_error_band_hz:
  - 0.1
  - 20.0
status: met
objective:
  name: min_cross_error
  value: 4.686314615238895
  unit: '%'
implied_amplifier_gain_a_per_v: 7.786213707844744
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -19.80534554449791
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 112.8164034821636
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 13.977202511939842
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 214.2 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 56.95382492647252
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 60.38 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.2
  value: 0.014422919805606596
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 9.340 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.5742800247584637
  unit: dB
  met: true
  note: max |main| (compensated outputs), at 42.44 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.34181444868081
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7347, at 465.4 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 4.490909517400224
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 125.2 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.726880674352972
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 468.5 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.1999068772402605
  unit: s
  met: true
  note: main-channel unit step (compensated outputs) to ±0.1000 %
active_constraints:
- constraint: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 4.490909517400224
  unit: dB
  sensitivity: -0.04272228446286875
  sensitivity_unit: '% per dB'
  relaxed_limit: 4.95
  objective_change: -0.01922502800829094
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.1999068772402605
  unit: s
  sensitivity: -2.9706168580099703
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.05941233716019942
metrics:
  stable: true
  bandwidth_hz: 112.8164034821636
  bandwidth_above_range: false
  peak_db: 0.5742800247584637
  peak_hz: 42.439381779249494
  gain_margin_db: 13.977202511939842
  gain_margin_hz: 214.199651140621
  phase_margin_deg: 56.95382492647252
  phase_margin_hz: 60.37651417008895
  simultaneous_gain_margin_db: 11.161276325076042
  simultaneous_phase_margin_deg: 40.352414285284
  disk_margin_db: 6.69436314127431
  disk_margin_deg: 40.34181444868081
  sensitivity_peak_db: 4.490909517400224
  complementary_peak_db: 3.726880674352972
  min_damping: 0.01715911191444755
  min_decay_rate_per_s: 19.80534554449791
  simultaneous_gain_margin_hz: 214.199651140621
  simultaneous_phase_margin_hz: 465.6559722480749
  disk_margin_alpha: 0.7347039328596787
  disk_margin_hz: 465.426861897772
  sensitivity_peak_hz: 125.20694864000578
  complementary_peak_hz: 468.5311402470823
  cross_error_pct:
    '20': 0.014403854011726128
  overshoot_pct: 12.911665818793105
  settling_time_s: 0.04870827632249847
  settling_time_0p1_pct_s: 0.1999068772402605
  peak_time_s: 0.006888872187773027
  loop_cross_error_pct:
    '20': 4.686314615238895
  loop_bandwidth_hz: 108.92278919980319
  loop_peak_db: 0.5925315933242992
  loop_peak_hz: 40.42678591591291
  loop_overshoot_pct: 12.374704357990263
  loop_settling_time_s: 0.04849957212900599
  loop_settling_time_0p1_pct_s: 0.19989999997819635
  poles:
  - re: -19.80534554449791
    im: -0.006853097708086969
    freq_hz: 3.1521188317540796
    damping: 0.9999999401341759
  - re: -19.80534554449791
    im: 0.006853097708086969
    freq_hz: 3.1521188317540796
    damping: 0.9999999401341759
  - re: -336.31418743860615
    im: -407.0861437819186
    freq_hz: 84.04019416409044
    damping: 0.6369103010195037
  - re: -336.31418743860615
    im: 407.0861437819186
    freq_hz: 84.04019416409044
    damping: 0.6369103010195037
  - re: -410.1406710571979
    im: -594.5874943305603
    freq_hz: 114.96118144956533
    damping: 0.5678083187620798
  - re: -410.1406710571979
    im: 594.5874943305603
    freq_hz: 114.96118144956533
    damping: 0.5678083187620798
  - re: -1912.8822634475782
    im: -133.79231893330194
    freq_hz: 305.1884299559012
    damping: 0.9975629411130907
  - re: -1912.8822634475782
    im: 133.79231893330194
    freq_hz: 305.1884299559012
    damping: 0.9975629411130907
  - re: -50.56306318480661
    im: -2946.2841152869614
    freq_hz: 468.9847285717698
    damping: 0.01715911191444755
  - re: -50.56306318480661
    im: 2946.2841152869614
    freq_hz: 468.9847285717698
    damping: 0.01715911191444755
  loop_at_a_time:
    gain_margin_db: 13.977202511939842
    gain_margin_hz: 214.199651140621
    phase_margin_deg: 56.95382492647252
    phase_margin_hz: 60.37651417008895
    gain_crossings:
    - freq_hz: 60.37651417008895
      phase_margin_deg: 56.95382492647252
    - freq_hz: 468.71865774969933
      phase_margin_deg: -81.27439705310343
    - freq_hz: 477.33674948888626
      phase_margin_deg: -178.21318206619355
    phase_crossings:
    - freq_hz: 214.199651140621
      gain_margin_db: 13.977202511939842
  simultaneous:
    gain_margin_db: 11.161276325076042
    gain_margin_hz: 214.199651140621
    phase_margin_deg: 40.352414285284
    phase_margin_hz: 465.6559722480749
    gain_crossings:
    - freq_hz: -54.495672966757375
      phase_margin_deg: -58.6797911690241
    - freq_hz: 68.49365235885269
      phase_margin_deg: 52.48841404258252
    - freq_hz: 465.6559722480749
      phase_margin_deg: -40.352414285284
    - freq_hz: 487.89732362887986
      phase_margin_deg: 137.64687085840328
    phase_crossings:
    - freq_hz: -214.19965114062103
      gain_margin_db: 19.551317414123503
    - freq_hz: 214.199651140621
      gain_margin_db: 11.161276325076042
  freq_range_hz:
  - 0.0030023724108902937
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 4.686314615238895
  loop_worst_at_hz: 20.0
  compensated_worst_pct: 0.014422919805606596
  compensated_worst_at_hz: 9.340016671038985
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
    overshoot_pct: 27.7709691743405
    settling_time_s: 0.03789509263500446
    settling_time_0p1_pct_s: 0.06277983520279387
    peak_time_s: 0.013652031925690275
    poles:
    - re: -118.75715409605573
      im: -8.868327042755325
      freq_hz: 18.953415215825842
      damping: 0.9972233440088042
    - re: -118.75715409605573
      im: 8.868327042755325
      freq_hz: 18.953415215825842
      damping: 0.9972233440088042
    - re: -194.51514517090618
      im: -127.14623420558556
      freq_hz: 36.985056514237876
      damping: 0.8370420320506915
    - re: -194.51514517090618
      im: 127.14623420558556
      freq_hz: 36.985056514237876
      damping: 0.8370420320506915
    - re: -314.3458006270751
      im: -196.71001054219664
      freq_hz: 59.017972958197035
      damping: 0.8477025811343081
    - re: -314.3458006270751
      im: 196.71001054219664
      freq_hz: 59.017972958197035
      damping: 0.8477025811343081
    - re: -1355.0464849898656
      im: -66.38419095847631
      freq_hz: 215.92099170568602
      damping: 0.9988021289722322
    - re: -1355.0464849898656
      im: 66.38419095847631
      freq_hz: 215.92099170568602
      damping: 0.9988021289722322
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
      - freq_hz: -31.527867133181104
        phase_margin_deg: -48.99001607041566
      - freq_hz: 35.5523509244601
        phase_margin_deg: 48.19843323505296
      - freq_hz: 474.08712771362644
        phase_margin_deg: -54.16744680531053
      - freq_hz: 480.7137506608522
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
  convex_solves: 120
  clarabel_iterations: 0
  outer_iterations: 11
  evaluations: 866
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/mg4_comp.yaml; regenerate with `dtg-synth specs/mg4_comp.yaml`
name: mg4_comp
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.6073246692118901
    T1: 0.05300972741243055
    T2: 0.0007326797625336298
  num:
  - 0.03219411516576685
  - 0.6073246692118901
  den:
  - 2.84566624905807e-8
  - 0.00007767830898502413
  - 0.05300972741243055
  - 0.0
  implied_amplifier_gain_a_per_v: 7.786213707844745
loop:
  K: 0.6073246692118901
  T1: 0.05300972741243055
  T2: 0.0007326797625336298
compensator:
  num:
  - -5.123064386695085e-7
  - 0.0003482814532275015
  - -0.0001440649774673885
  den:
  - 2.7427756847640824e-7
  - 0.0010474303193557235
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - -1.5035518844181492
  - 3.1129120676252326
  - -1.6093645600984154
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
  value: 4.686314615238891
  unit: '%'
implied_amplifier_gain_a_per_v: 7.786213707844745
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -19.805345544497786
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 112.81640348216443
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 13.977202511939845
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 214.2 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 56.95382492647255
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 60.38 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.2
  value: 0.014422919805632334
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 9.340 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.5742800247584439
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
  value: 3.726880674352973
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 468.5 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19990687724026573
  unit: s
  met: true
  note: main-channel unit step (compensated outputs) to ±0.1000 %
active_constraints:
- constraint: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 4.490909517400224
  unit: dB
  sensitivity: -0.04272231297720454
  sensitivity_unit: '% per dB'
  relaxed_limit: 4.95
  objective_change: -0.019225040839742042
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19990687724026573
  unit: s
  sensitivity: -2.9706195826049724
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.05941239165209946
metrics:
  stable: true
  bandwidth_hz: 112.81640348216443
  bandwidth_above_range: false
  peak_db: 0.5742800247584439
  peak_hz: 42.43938043550711
  gain_margin_db: 13.977202511939845
  gain_margin_hz: 214.19965114062106
  phase_margin_deg: 56.95382492647255
  phase_margin_hz: 60.37651417008898
  simultaneous_gain_margin_db: 11.161276325076043
  simultaneous_phase_margin_deg: 40.352414285284
  disk_margin_db: 6.69436314127431
  disk_margin_deg: 40.34181444868081
  sensitivity_peak_db: 4.490909517400224
  complementary_peak_db: 3.726880674352973
  min_damping: 0.017159111914447512
  min_decay_rate_per_s: 19.805345544497786
  simultaneous_gain_margin_hz: 214.19965114062103
  simultaneous_phase_margin_hz: 465.655972248075
  disk_margin_alpha: 0.7347039328596788
  disk_margin_hz: 465.42686178644817
  sensitivity_peak_hz: 125.20694877483271
  complementary_peak_hz: 468.53114031727534
  cross_error_pct:
    '20': 0.014403854011794712
  overshoot_pct: 12.911665818793283
  settling_time_s: 0.0487082763224948
  settling_time_0p1_pct_s: 0.19990687724026573
  peak_time_s: 0.006888872187772891
  loop_cross_error_pct:
    '20': 4.686314615238891
  loop_bandwidth_hz: 108.92278919980329
  loop_peak_db: 0.5925315933242956
  loop_peak_hz: 40.42678572928412
  loop_overshoot_pct: 12.374704357990174
  loop_settling_time_s: 0.04849957212900614
  loop_settling_time_0p1_pct_s: 0.19989999997819566
  poles:
  - re: -19.805345544497786
    im: -0.006853097697591923
    freq_hz: 3.152118831754059
    damping: 0.999999940134176
  - re: -19.805345544497786
    im: 0.006853097697591923
    freq_hz: 3.152118831754059
    damping: 0.999999940134176
  - re: -336.31418743860803
    im: -407.0861437819186
    freq_hz: 84.04019416409062
    damping: 0.636910301019506
  - re: -336.31418743860803
    im: 407.0861437819186
    freq_hz: 84.04019416409062
    damping: 0.636910301019506
  - re: -410.1406710571966
    im: -594.587494330559
    freq_hz: 114.96118144956506
    damping: 0.5678083187620794
  - re: -410.1406710571966
    im: 594.587494330559
    freq_hz: 114.96118144956506
    damping: 0.5678083187620794
  - re: -1912.8822634475785
    im: -133.7923189332966
    freq_hz: 305.18842995590114
    damping: 0.997562941113091
  - re: -1912.8822634475785
    im: 133.7923189332966
    freq_hz: 305.18842995590114
    damping: 0.997562941113091
  - re: -50.5630631848065
    im: -2946.2841152869614
    freq_hz: 468.9847285717698
    damping: 0.017159111914447512
  - re: -50.5630631848065
    im: 2946.2841152869614
    freq_hz: 468.9847285717698
    damping: 0.017159111914447512
  loop_at_a_time:
    gain_margin_db: 13.977202511939845
    gain_margin_hz: 214.19965114062106
    phase_margin_deg: 56.95382492647255
    phase_margin_hz: 60.37651417008898
    gain_crossings:
    - freq_hz: 60.37651417008898
      phase_margin_deg: 56.95382492647255
    - freq_hz: 468.71865774969933
      phase_margin_deg: -81.27439705310343
    - freq_hz: 477.3367494888862
      phase_margin_deg: -178.21318206619296
    phase_crossings:
    - freq_hz: 214.19965114062106
      gain_margin_db: 13.977202511939845
  simultaneous:
    gain_margin_db: 11.161276325076043
    gain_margin_hz: 214.19965114062103
    phase_margin_deg: 40.352414285284
    phase_margin_hz: 465.655972248075
    gain_crossings:
    - freq_hz: -54.495672966757375
      phase_margin_deg: -58.679791169024156
    - freq_hz: 68.4936523588527
      phase_margin_deg: 52.48841404258255
    - freq_hz: 465.655972248075
      phase_margin_deg: -40.352414285284
    - freq_hz: 487.8973236288799
      phase_margin_deg: 137.64687085840328
    phase_crossings:
    - freq_hz: -214.19965114062103
      gain_margin_db: 19.551317414123503
    - freq_hz: 214.19965114062103
      gain_margin_db: 11.161276325076043
  freq_range_hz:
  - 0.003002372410890274
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 4.686314615238891
  loop_worst_at_hz: 20.0
  compensated_worst_pct: 0.014422919805632334
  compensated_worst_at_hz: 9.340017392764887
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
  convex_solves: 119
  clarabel_iterations: 0
  outer_iterations: 11
  evaluations: 863
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/gvk6_classic.yaml; regenerate with `dtg-synth specs/gvk6_classic.yaml`
name: gvk6_classic
gyro: GVK-6
controller:
  structure: pi_double_lag
  params:
    K: 4.499046211330864
    T1: 0.2999999999999999
    T2: 0.0007328093895671374
  num:
  - 1.3497138633992587
  - 4.499046211330864
  den:
  - 1.611028804313281e-7
  - 0.00043968563374028225
  - 0.2999999999999999
  - 0.0
  implied_amplifier_gain_a_per_v: 31.55011368394715
loop:
  K: 4.499046211330864
  T1: 0.2999999999999999
  T2: 0.0007328093895671374
requirements:
  bandwidth_hz: 52.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 6.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
status: met
objective:
  name: min_cross_error
  value: 5.511404537183608
  unit: '%'
implied_amplifier_gain_a_per_v: 31.55011368394715
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.383986922602187
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.00000009579184
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 16.35071056137146
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 216.7 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.02096672357152
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 324.5 Hz
- requirement: cross_error_pct
  kind: max
  limit: 6.0
  value: 5.511404537183608
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.11798286237159271
  unit: dB
  met: true
  note: max |main| (loop outputs), at 2.306 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 52.0
  value: 52.00000009579184
  unit: Hz
  sensitivity: 0.030534139795012214
  sensitivity_unit: '% per Hz'
  relaxed_limit: 46.8
  objective_change: -0.15877752693406352
- constraint: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.02096672357152
  unit: deg
  sensitivity: 0.003945146482976261
  sensitivity_unit: '% per deg'
  relaxed_limit: 40.5
  objective_change: -0.017753159173393172
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.2999999999999999
  unit: s
  sensitivity: -0.1314436672066726
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.012527919555607815
metrics:
  stable: true
  bandwidth_hz: 52.00000009579184
  bandwidth_above_range: false
  peak_db: 0.11798286237159271
  peak_hz: 2.306138921660904
  gain_margin_db: 16.35071056137146
  gain_margin_hz: 216.65347348496314
  phase_margin_deg: 45.02096672357152
  phase_margin_hz: 324.5295803702649
  simultaneous_gain_margin_db: 12.60163748116997
  simultaneous_phase_margin_deg: 22.349897981048798
  disk_margin_db: 3.4749953589074773
  disk_margin_deg: 22.334423328281925
  sensitivity_peak_db: 8.466722257318455
  complementary_peak_db: 8.346053385423966
  min_damping: 0.014832868324456438
  min_decay_rate_per_s: 3.383986922602187
  simultaneous_gain_margin_hz: 216.65347348496311
  simultaneous_phase_margin_hz: 323.54597409342523
  disk_margin_alpha: 0.3948213972847942
  disk_margin_hz: 323.35514483597524
  sensitivity_peak_hz: 322.30455294978543
  complementary_peak_hz: 324.3377344493887
  cross_error_pct:
    '20': 5.511404537183608
  overshoot_pct: 1.6772343424312326
  settling_time_s: 0.010658466367270358
  settling_time_0p1_pct_s: 0.8085937401169857
  peak_time_s: 0.018891945357666414
  poles:
  - re: -3.383986922602187
    im: -0.00008392655571081628
    freq_hz: 0.5385782462561072
    damping: 0.999999999692453
  - re: -3.383986922602187
    im: 0.00008392655571081628
    freq_hz: 0.5385782462561072
    damping: 0.999999999692453
  - re: -318.90277403604335
    im: -136.85352235336094
    freq_hz: 55.23109159094075
    damping: 0.9189561783326965
  - re: -318.90277403604335
    im: 136.85352235336094
    freq_hz: 55.23109159094075
    damping: 0.9189561783326965
  - re: -612.3331855689994
    im: -326.7082439846956
    freq_hz: 110.45974595481727
    damping: 0.8822748274505056
  - re: -612.3331855689994
    im: 326.7082439846956
    freq_hz: 110.45974595481727
    damping: 0.8822748274505056
  - re: -1764.3549478778618
    im: -123.60722621444096
    freq_hz: 281.4940831345343
    damping: 0.9975549332921491
  - re: -1764.3549478778618
    im: 123.60722621444096
    freq_hz: 281.4940831345343
    damping: 0.9975549332921491
  - re: -30.247777238178543
    im: -2039.0155785512889
    freq_hz: 324.55511366342887
    damping: 0.014832868324456438
  - re: -30.247777238178543
    im: 2039.0155785512889
    freq_hz: 324.55511366342887
    damping: 0.014832868324456438
  loop_at_a_time:
    gain_margin_db: 16.35071056137146
    gain_margin_hz: 216.65347348496314
    phase_margin_deg: 45.02096672357152
    phase_margin_hz: 324.5295803702649
    gain_crossings:
    - freq_hz: 35.088460632611906
      phase_margin_deg: 71.22361499753518
    - freq_hz: 324.5295803702649
      phase_margin_deg: -45.02096672357152
    - freq_hz: 334.8951715405745
      phase_margin_deg: -178.47136037122704
    phase_crossings:
    - freq_hz: 216.65347348496314
      gain_margin_db: 16.35071056137146
  simultaneous:
    gain_margin_db: 12.60163748116997
    gain_margin_hz: 216.65347348496311
    phase_margin_deg: 22.349897981048798
    phase_margin_hz: 323.54597409342523
    gain_crossings:
    - freq_hz: -31.992103640484004
      phase_margin_deg: -72.29072710148739
    - freq_hz: 39.27547753043546
      phase_margin_deg: 68.72504860730797
    - freq_hz: 323.54597409342523
      phase_margin_deg: -22.349897981048798
    - freq_hz: 344.9362014346494
      phase_margin_deg: 154.30396164827818
    phase_crossings:
    - freq_hz: -216.65347348496311
      gain_margin_db: 25.968221428398735
    - freq_hz: 216.65347348496311
      gain_margin_db: 12.60163748116997
  freq_range_hz:
  - 0.0005305164769729847
  - 335063.0380882007
catalog_metrics:
  loop:
    K: 4.278
    T1: 0.05
    T2: 0.0008
  met: false
  metrics:
    stable: true
    bandwidth_hz: 52.97758290505053
    bandwidth_above_range: false
    peak_db: 0.6866855495770129
    peak_hz: 8.48895170102076
    gain_margin_db: 16.998781199711182
    gain_margin_hz: 195.7346994397237
    phase_margin_deg: 55.773945173184075
    phase_margin_hz: 326.7475282154163
    simultaneous_gain_margin_db: 13.45035036010038
    simultaneous_phase_margin_deg: 27.69957674635623
    disk_margin_db: 4.370997351900075
    disk_margin_deg: 27.687788322059266
    sensitivity_peak_db: 6.71803760093865
    complementary_peak_db: 6.604103069990925
    min_damping: 0.014607049452167974
    min_decay_rate_per_s: 22.228457496551194
    simultaneous_gain_margin_hz: 195.7346994397237
    simultaneous_phase_margin_hz: 325.53452105750637
    disk_margin_alpha: 0.49287205704895964
    disk_margin_hz: 325.3810244394576
    sensitivity_peak_hz: 324.01149893126683
    complementary_peak_hz: 326.59912758062853
    cross_error_pct:
      '20': 6.393657152969541
    overshoot_pct: 8.48968301977737
    settling_time_s: 0.08236780470006952
    settling_time_0p1_pct_s: 0.21716363454270954
    peak_time_s: 0.016214929472345627
    poles:
    - re: -22.228457496551194
      im: -0.029298477516598313
      freq_hz: 3.5377719609420044
      damping: 0.9999991313578662
    - re: -22.228457496551194
      im: 0.029298477516598313
      freq_hz: 3.5377719609420044
      damping: 0.9999991313578662
    - re: -285.515745306933
      im: -124.71090314270663
      freq_hz: 49.586931299767436
      damping: 0.9163955301339272
    - re: -285.515745306933
      im: 124.71090314270663
      freq_hz: 49.586931299767436
      damping: 0.9163955301339272
    - re: -534.3484758627474
      im: -286.829816732866
      freq_hz: 96.52188172508761
      damping: 0.8810872700285555
    - re: -534.3484758627474
      im: 286.829816732866
      freq_hz: 96.52188172508761
      damping: 0.8810872700285555
    - re: -1627.9125877775598
      im: -110.10829800093994
      freq_hz: 259.6823101686106
      damping: 0.997720388031404
    - re: -1627.9125877775598
      im: 110.10829800093994
      freq_hz: 259.6823101686106
      damping: 0.997720388031404
    - re: -29.994733556209187
      im: -2053.2232438280075
      freq_hz: 326.81549602657844
      damping: 0.014607049452167974
    - re: -29.994733556209187
      im: 2053.2232438280075
      freq_hz: 326.81549602657844
      damping: 0.014607049452167974
    loop_at_a_time:
      gain_margin_db: 16.998781199711182
      gain_margin_hz: 195.7346994397237
      phase_margin_deg: 55.773945173184075
      phase_margin_hz: 326.7475282154163
      gain_crossings:
      - freq_hz: 33.425160799240466
        phase_margin_deg: 65.93092046037911
      - freq_hz: 326.7475282154163
        phase_margin_deg: -55.773945173184075
      - freq_hz: 334.94530669545225
        phase_margin_deg: -178.4865445718238
      phase_crossings:
      - freq_hz: 195.7346994397237
        gain_margin_db: 16.998781199711182
    simultaneous:
      gain_margin_db: 13.45035036010038
      gain_margin_hz: 195.7346994397237
      phase_margin_deg: 27.69957674635623
      phase_margin_hz: 325.53452105750637
      gain_crossings:
      - freq_hz: -30.63318989529064
        phase_margin_deg: -66.56045934314761
      - freq_hz: 37.13302914707973
        phase_margin_deg: 63.955189497591576
      - freq_hz: 325.53452105750637
        phase_margin_deg: -27.69957674635623
      - freq_hz: 343.4098115032247
        phase_margin_deg: 149.6379533714257
      phase_crossings:
      - freq_hz: -195.7346994397237
        gain_margin_db: 25.068142449031853
      - freq_hz: 195.7346994397237
        gain_margin_db: 13.45035036010038
    freq_range_hz:
    - 0.003183098861837907
    - 335063.0380882007
search_record:
  convex_solves: 578
  clarabel_iterations: 89
  outer_iterations: 103
  evaluations: 3226
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/gvk16_classic.yaml; regenerate with `dtg-synth specs/gvk16_classic.yaml`
name: gvk16_classic
gyro: GVK-16
loop:
  K: 0.5130618780267251
  T1: 0.29999999876922323
  T2: 0.0011016662601493468
requirements:
  bandwidth_hz: 93.0
  gain_margin_db: 8.0
  phase_margin_deg: 40.0
  cross_error_pct: 11.0
  cross_error_at_hz: 20.0
  peak_db: 3.5
status: met
objective:
  name: min_cross_error
  value: 9.710670475328289
  unit: '%'
implied_amplifier_gain_a_per_v: 4.589104454621871
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.3662168838102233
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 93.0
  value: 93.0472301322022
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 8.257578334845007
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 143.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 40.0
  value: 40.07731728953843
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 205.9 Hz
- requirement: cross_error_pct
  kind: max
  limit: 11.0
  value: 9.710670475328289
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.5
  value: 0.7527955608062555
  unit: dB
  met: true
  note: max |main| (loop outputs), at 40.30 Hz
active_constraints:
- constraint: phase_margin_deg
  kind: min
  limit: 40.0
  value: 40.07731728953843
  unit: deg
  sensitivity: 0.01550421606326122
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.06201686425304488
- constraint: bandwidth_hz
  kind: min
  limit: 93.0
  value: 93.0472301322022
  unit: Hz
  sensitivity: 0.007560711699537437
  sensitivity_unit: '% per Hz'
  relaxed_limit: 83.7
  objective_change: -0.07031461880569817
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.29999999876922323
  unit: s
  sensitivity: -0.1925450624054465
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.018351504518298072
metrics:
  stable: true
  bandwidth_hz: 93.0472301322022
  bandwidth_above_range: false
  peak_db: 0.7527955608062555
  peak_hz: 40.30324410945319
  gain_margin_db: 8.257578334845007
  gain_margin_hz: 143.9359810178287
  phase_margin_deg: 40.07731728953843
  phase_margin_hz: 205.90394004833394
  simultaneous_gain_margin_db: 5.509058213732322
  simultaneous_phase_margin_deg: 19.60113517130253
  disk_margin_db: 3.0063204440085096
  disk_margin_deg: 19.446469500498065
  sensitivity_peak_db: 9.743252548103076
  complementary_peak_db: 9.372899492364091
  min_damping: 0.043075181523129454
  min_decay_rate_per_s: 3.3662168838102233
  simultaneous_gain_margin_hz: 143.93598101782868
  simultaneous_phase_margin_hz: 204.23634215035545
  disk_margin_alpha: 0.34270106163613306
  disk_margin_hz: 203.02008997637853
  sensitivity_peak_hz: 201.23276476537382
  complementary_peak_hz: 204.75169333500102
  cross_error_pct:
    '20': 9.710670475328289
  overshoot_pct: 11.647772098743804
  settling_time_s: 0.015893202942270583
  peak_time_s: 0.008918998940101928
  poles:
  - re: -3.3662168838102233
    im: -0.00008015228004477563
    freq_hz: 0.5357500567296661
    damping: 0.9999999997165231
  - re: -3.3662168838102233
    im: 0.00008015228004477563
    freq_hz: 0.5357500567296661
    damping: 0.9999999997165231
  - re: -210.1071640451068
    im: -321.6071395492216
    freq_hz: 61.14039680202955
    damping: 0.5469312514453368
  - re: -210.1071640451068
    im: 321.6071395492216
    freq_hz: 61.14039680202955
    damping: 0.5469312514453368
  - re: -263.74508033935405
    im: -554.1024599496204
    freq_hz: 97.66863138471415
    damping: 0.4297831622809743
  - re: -263.74508033935405
    im: 554.1024599496204
    freq_hz: 97.66863138471415
    damping: 0.4297831622809743
  - re: -1282.4452229850062
    im: -117.51314971819964
    freq_hz: 204.96259365547814
    damping: 0.9958280330201921
  - re: -1282.4452229850062
    im: 117.51314971819964
    freq_hz: 204.96259365547814
    damping: 0.9958280330201921
  - re: -55.768150546557024
    im: -1293.4684533908958
    freq_hz: 206.05314969622677
    damping: 0.043075181523129454
  - re: -55.768150546557024
    im: 1293.4684533908958
    freq_hz: 206.05314969622677
    damping: 0.043075181523129454
  loop_at_a_time:
    gain_margin_db: 8.257578334845007
    gain_margin_hz: 143.9359810178287
    phase_margin_deg: 40.07731728953843
    phase_margin_hz: 205.90394004833394
    gain_crossings:
    - freq_hz: 49.891112188392015
      phase_margin_deg: 54.317613780160144
    - freq_hz: 205.90394004833394
      phase_margin_deg: -40.07731728953843
    - freq_hz: 223.58476348124276
      phase_margin_deg: -176.36937555437612
    phase_crossings:
    - freq_hz: 143.9359810178287
      gain_margin_db: 8.257578334845007
  simultaneous:
    gain_margin_db: 5.509058213732322
    gain_margin_hz: 143.93598101782868
    phase_margin_deg: 19.60113517130253
    phase_margin_hz: 204.23634215035545
    gain_crossings:
    - freq_hz: -42.21105622828123
      phase_margin_deg: -56.70491851741235
    - freq_hz: 63.6695901566762
      phase_margin_deg: 41.95458579293131
    - freq_hz: 204.23634215035545
      phase_margin_deg: -19.60113517130253
    - freq_hz: 237.97112237587075
      phase_margin_deg: 152.39445740457154
    phase_crossings:
    - freq_hz: -143.9359810178287
      gain_margin_db: 18.742031254261544
    - freq_hz: 143.93598101782868
      gain_margin_db: 5.509058213732322
  freq_range_hz:
  - 0.0005305164791494757
  - 224161.89167872586
catalog_metrics:
  loop:
    K: 0.5589999999999999
    T1: 0.03
    T2: 0.0015
  met: false
  metrics:
    stable: true
    bandwidth_hz: 93.0486470446698
    bandwidth_above_range: false
    peak_db: 3.518992635849024
    peak_hz: 46.405975933946586
    gain_margin_db: 7.152143474519873
    gain_margin_hz: 100.65842420897407
    phase_margin_deg: 38.31474549719471
    phase_margin_hz: 50.05127027550573
    simultaneous_gain_margin_db: 4.979561305299506
    simultaneous_phase_margin_deg: 24.933105627148507
    disk_margin_db: 3.1127040688088043
    disk_margin_deg: 20.10682585580663
    sensitivity_peak_db: 10.036878973298247
    complementary_peak_db: 8.233213445458611
    min_damping: 0.04082939121232029
    min_decay_rate_per_s: 36.53213898490879
    simultaneous_gain_margin_hz: 100.65842420897408
    simultaneous_phase_margin_hz: 61.41958729613032
    disk_margin_alpha: 0.35457670933753777
    disk_margin_hz: 74.14890502598952
    sensitivity_peak_hz: 76.29534747606534
    complementary_peak_hz: 70.8922971382505
    cross_error_pct:
      '20': 12.462215638852452
    overshoot_pct: 39.44375520868206
    settling_time_s: 0.03991670846510675
    peak_time_s: 0.00930793253369549
    poles:
    - re: -36.53213898490879
      im: -0.09938471135383684
      freq_hz: 5.814292016764951
      damping: 0.9999962995328547
    - re: -36.53213898490879
      im: 0.09938471135383684
      freq_hz: 5.814292016764951
      damping: 0.9999962995328547
    - re: -120.70565102609298
      im: -309.96018528669225
      freq_hz: 52.940295746315094
      damping: 0.36287861163422347
    - re: -120.70565102609298
      im: 309.96018528669225
      freq_hz: 52.940295746315094
      damping: 0.36287861163422347
    - re: -113.68211604331773
      im: -453.2516664732685
      freq_hz: 74.37164151653597
      damping: 0.24327916313932132
    - re: -113.68211604331773
      im: 453.2516664732685
      freq_hz: 74.37164151653597
      damping: 0.24327916313932132
    - re: -1007.1089313280521
      im: -88.33725385711334
      freq_hz: 160.9017803147976
      damping: 0.9961752091198873
    - re: -1007.1089313280521
      im: 88.33725385711334
      freq_hz: 160.9017803147976
      damping: 0.9961752091198873
    - re: -55.304495950961595
      im: -1353.3970921845378
      freq_hz: 215.57960195951307
      damping: 0.04082939121232029
    - re: -55.304495950961595
      im: 1353.3970921845378
      freq_hz: 215.57960195951307
      damping: 0.04082939121232029
    loop_at_a_time:
      gain_margin_db: 7.152143474519873
      gain_margin_hz: 100.65842420897407
      phase_margin_deg: 38.31474549719471
      phase_margin_hz: 50.05127027550573
      gain_crossings:
      - freq_hz: 50.05127027550573
        phase_margin_deg: 38.31474549719471
      - freq_hz: 214.84386286167748
        phase_margin_deg: -77.69691990182656
      - freq_hz: 223.8970611507461
        phase_margin_deg: -176.2352702099946
      phase_crossings:
      - freq_hz: 100.65842420897407
        gain_margin_db: 7.152143474519873
    simultaneous:
      gain_margin_db: 4.979561305299506
      gain_margin_hz: 100.65842420897408
      phase_margin_deg: 24.933105627148507
      phase_margin_hz: 61.41958729613032
      gain_crossings:
      - freq_hz: -43.047370888893134
        phase_margin_deg: -38.808324109260866
      - freq_hz: 61.41958729613032
        phase_margin_deg: 24.933105627148507
      - freq_hz: 211.5215182359146
        phase_margin_deg: -38.158271390133564
      - freq_hz: 233.86854391366046
        phase_margin_deg: 137.50693124607005
      phase_crossings:
      - freq_hz: -100.65842420897408
        gain_margin_db: 13.37884197324929
      - freq_hz: 100.65842420897408
        gain_margin_db: 4.979561305299506
    freq_range_hz:
    - 0.005305164769729846
    - 224161.89167872586
search_record:
  convex_solves: 88
  clarabel_iterations: 731
  outer_iterations: 12
  evaluations: 645
  grid_refinements: 0
  grid_points: 385

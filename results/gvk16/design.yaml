generated_by: dtg-synth 0.1.0 from specs/gvk16.yaml; regenerate with `dtg-synth specs/gvk16.yaml`
name: gvk16
gyro: GVK-16
loop:
  K: 0.5323715674640735
  T1: 0.10277790334886056
  T2: 0.001204454543827218
requirements:
  bandwidth_hz: 93.0
  gain_margin_db: 8.0
  phase_margin_deg: 40.0
  cross_error_pct: 11.0
  cross_error_at_hz: 20.0
  peak_db: 3.5
  disk_margin_deg: 25.0
  sensitivity_peak_db: 8.0
  min_decay_rate_per_s: 10.0
status: met
objective:
  name: min_cross_error
  value: 10.313490306170381
  unit: '%'
implied_amplifier_gain_a_per_v: 4.761820818104415
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.005000030354799
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 93.0
  value: 96.81442270857272
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 8.246166485699213
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 130.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 40.0
  value: 49.843323362926554
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 50.59 Hz
- requirement: cross_error_pct
  kind: max
  limit: 11.0
  value: 10.313490306170381
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.5
  value: 1.3776706211106386
  unit: dB
  met: true
  note: max |main| (loop outputs), at 44.00 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.00995646375103
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.4436, at 205.1 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 8.0
  value: 7.802652172328665
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 96.56 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.005000030354799
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.00995646375103
  unit: deg
  sensitivity: 0.03910440528240906
  sensitivity_unit: '% per deg'
  relaxed_limit: 22.5
  objective_change: -0.09776101320602265
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.005000030354799
  unit: 1/s
  sensitivity: 0.05821386105569203
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.05821386105569203
metrics:
  stable: true
  bandwidth_hz: 96.81442270857272
  bandwidth_above_range: false
  peak_db: 1.3776706211106386
  peak_hz: 44.002111025883586
  gain_margin_db: 8.246166485699213
  gain_margin_hz: 130.58089066768005
  phase_margin_deg: 49.843323362926554
  phase_margin_hz: 50.592943300618536
  simultaneous_gain_margin_db: 5.60883418788937
  simultaneous_phase_margin_deg: 25.151503354872034
  disk_margin_db: 3.917918833636567
  disk_margin_deg: 25.00995646375103
  sensitivity_peak_db: 7.802652172328665
  complementary_peak_db: 7.293292834936561
  min_damping: 0.04600349563288994
  min_decay_rate_per_s: 10.005000030354799
  simultaneous_gain_margin_hz: 130.58089066768005
  simultaneous_phase_margin_hz: 206.30767973751912
  disk_margin_alpha: 0.443571642562513
  disk_margin_hz: 205.12992944876086
  sensitivity_peak_hz: 96.56400273093391
  complementary_peak_hz: 207.61804950882208
  cross_error_pct:
    '20': 10.313490306170381
  overshoot_pct: 18.327665909716508
  settling_time_s: 0.03580904830772953
  peak_time_s: 0.008662699786440325
  poles:
  - re: -10.005000030354799
    im: -0.002067895736274254
    freq_hz: 1.5923452444773838
    damping: 0.9999999786404018
  - re: -10.005000030354799
    im: 0.002067895736274254
    freq_hz: 1.5923452444773838
    damping: 0.9999999786404018
  - re: -182.9235547228747
    im: -324.4207094783779
    freq_hz: 59.27529736550663
    damping: 0.49115211961851446
  - re: -182.9235547228747
    im: 324.4207094783779
    freq_hz: 59.27529736550663
    damping: 0.49115211961851446
  - re: -209.36852289753844
    im: -529.3451825901021
    freq_hz: 90.59838354151714
    damping: 0.36779944679390375
  - re: -209.36852289753844
    im: 529.3451825901021
    freq_hz: 90.59838354151714
    damping: 0.36779944679390375
  - re: -1197.7496003102156
    im: -109.24559141269154
    freq_hz: 191.4190518879656
    damping: 0.9958662295918383
  - re: -1197.7496003102156
    im: 109.24559141269154
    freq_hz: 191.4190518879656
    damping: 0.9958662295918383
  - re: -60.45600373001147
    im: -1312.7697546305872
    freq_hz: 209.15523268049841
    damping: 0.04600349563288994
  - re: -60.45600373001147
    im: 1312.7697546305872
    freq_hz: 209.15523268049841
    damping: 0.04600349563288994
  loop_at_a_time:
    gain_margin_db: 8.246166485699213
    gain_margin_hz: 130.58089066768005
    phase_margin_deg: 49.843323362926554
    phase_margin_hz: 50.592943300618536
    gain_crossings:
    - freq_hz: 50.592943300618536
      phase_margin_deg: 49.843323362926554
    - freq_hz: 208.64831172980314
      phase_margin_deg: -51.464854008067164
    - freq_hz: 223.6830217083588
      phase_margin_deg: -176.12214385455258
    phase_crossings:
    - freq_hz: 130.58089066768005
      gain_margin_db: 8.246166485699213
  simultaneous:
    gain_margin_db: 5.60883418788937
    gain_margin_hz: 130.58089066768005
    phase_margin_deg: 25.151503354872034
    phase_margin_hz: 206.30767973751912
    gain_crossings:
    - freq_hz: -42.91447540775227
      phase_margin_deg: -51.94908390892368
    - freq_hz: 64.05596201172133
      phase_margin_deg: 36.89034139596487
    - freq_hz: 206.30767973751912
      phase_margin_deg: -25.151503354872034
    - freq_hz: 236.85182457340628
      phase_margin_deg: 147.9393230369662
    phase_crossings:
    - freq_hz: -130.58089066768005
      gain_margin_db: 17.183351819504118
    - freq_hz: 130.58089066768005
      gain_margin_db: 5.60883418788937
  freq_range_hz:
  - 0.0015485326894796965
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
  convex_solves: 80
  clarabel_iterations: 740
  outer_iterations: 12
  evaluations: 620
  grid_refinements: 0
  grid_points: 385

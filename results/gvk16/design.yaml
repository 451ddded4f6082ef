generated_by: dtg-synth 0.1.0 from specs/gvk16.yaml; regenerate with `dtg-synth specs/gvk16.yaml`
name: gvk16
gyro: GVK-16
controller:
  structure: pi_double_lag
  params:
    K: 0.5323696241934994
    T1: 0.10277791370749391
    T2: 0.0012044545438432462
  num:
  - 0.054715839295850444
  - 0.5323696241934994
  den:
  - 1.4910102409145511e-7
  - 0.0002475826503434402
  - 0.10277791370749391
  - 0.0
  implied_amplifier_gain_a_per_v: 4.761803436435594
loop:
  K: 0.5323696241934994
  T1: 0.10277791370749391
  T2: 0.0012044545438432462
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
  value: 10.3134903948872
  unit: '%'
implied_amplifier_gain_a_per_v: 4.761803436435594
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -10.005000055959702
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 93.0
  value: 96.81406188464334
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 8.0
  value: 8.246205024120707
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 130.6 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 40.0
  value: 49.843403199932396
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 50.59 Hz
- requirement: cross_error_pct
  kind: max
  limit: 11.0
  value: 10.3134903948872
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.5
  value: 1.3776591564030314
  unit: dB
  met: true
  note: max |main| (loop outputs), at 44.00 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.00997883974216
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.4436, at 205.1 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 8.0
  value: 7.8026153326717935
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 96.56 Hz
- requirement: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.005000055959702
  unit: 1/s
  met: true
  note: -max Re p over the closed-loop poles (slowest mode)
active_constraints:
- constraint: disk_margin_deg
  kind: min
  limit: 25.0
  value: 25.00997883974216
  unit: deg
  sensitivity: 0.03910417304715499
  sensitivity_unit: '% per deg'
  relaxed_limit: 22.5
  objective_change: -0.09776043261788747
- constraint: min_decay_rate_per_s
  kind: min
  limit: 10.0
  value: 10.005000055959702
  unit: 1/s
  sensitivity: 0.05821408620510555
  sensitivity_unit: '% per 1/s'
  relaxed_limit: 9.0
  objective_change: -0.05821408620510555
metrics:
  stable: true
  bandwidth_hz: 96.81406188464334
  bandwidth_above_range: false
  peak_db: 1.3776591564030314
  peak_hz: 44.001941345094544
  gain_margin_db: 8.246205024120707
  gain_margin_hz: 130.58089082385462
  phase_margin_deg: 49.843403199932396
  phase_margin_hz: 50.59278978013434
  simultaneous_gain_margin_db: 5.60886589970672
  simultaneous_phase_margin_deg: 25.15152393261252
  disk_margin_db: 3.917922576754267
  disk_margin_deg: 25.00997883974216
  sensitivity_peak_db: 7.8026153326717935
  complementary_peak_db: 7.293286743485284
  min_damping: 0.046003243546481956
  min_decay_rate_per_s: 10.005000055959702
  simultaneous_gain_margin_hz: 130.58089082385462
  simultaneous_phase_margin_hz: 206.30776215875653
  disk_margin_alpha: 0.44357205230724234
  disk_margin_hz: 205.1300261166772
  sensitivity_peak_hz: 96.56385352733108
  complementary_peak_hz: 207.61813311353453
  cross_error_pct:
    '20': 10.3134903948872
  overshoot_pct: 18.327585461022842
  settling_time_s: 0.035809105356485016
  peak_time_s: 0.008662731353068456
  poles:
  - re: -10.005000055959702
    im: -0.002067903727013809
    freq_hz: 1.5923452485527934
    damping: 0.9999999786402369
  - re: -10.005000055959702
    im: 0.002067903727013809
    freq_hz: 1.5923452485527934
    damping: 0.9999999786402369
  - re: -182.92377081319205
    im: -324.4198723360095
    freq_hz: 59.275198199388115
    damping: 0.49115352151161623
  - re: -182.92377081319205
    im: 324.4198723360095
    freq_hz: 59.275198199388115
    damping: 0.49115352151161623
  - re: -209.36915807956302
    im: -529.3437476903061
    freq_hz: 90.59820835967163
    damping: 0.3678012738073496
  - re: -209.36915807956302
    im: 529.3437476903061
    freq_hz: 90.59820835967163
    damping: 0.3678012738073496
  - re: -1197.7490613947452
    im: -109.24541883818007
    freq_hz: 191.41896397666378
    damping: 0.9958662388742815
  - re: -1197.7490613947452
    im: 109.24541883818007
    freq_hz: 191.41896397666378
    damping: 0.9958662388742815
  - re: -60.45569132543816
    im: -1312.7701798055002
    freq_hz: 209.1552979902244
    damping: 0.046003243546481956
  - re: -60.45569132543816
    im: 1312.7701798055002
    freq_hz: 209.1552979902244
    damping: 0.046003243546481956
  loop_at_a_time:
    gain_margin_db: 8.246205024120707
    gain_margin_hz: 130.58089082385462
    phase_margin_deg: 49.843403199932396
    phase_margin_hz: 50.59278978013434
    gain_crossings:
    - freq_hz: 50.59278978013434
      phase_margin_deg: 49.843403199932396
    - freq_hz: 208.64838305257268
      phase_margin_deg: -51.464889044843176
    - freq_hz: 223.68302524571646
      phase_margin_deg: -176.122158926502
    phase_crossings:
    - freq_hz: 130.58089082385462
      gain_margin_db: 8.246205024120707
  simultaneous:
    gain_margin_db: 5.60886589970672
    gain_margin_hz: 130.58089082385462
    phase_margin_deg: 25.15152393261252
    phase_margin_hz: 206.30776215875653
    gain_crossings:
    - freq_hz: -42.91435960916142
      phase_margin_deg: -51.949169385123696
    - freq_hz: 64.05572367554736
      phase_margin_deg: 36.8905037427414
    - freq_hz: 206.30776215875653
      phase_margin_deg: -25.15152393261252
    - freq_hz: 236.85178377245222
      phase_margin_deg: 147.93933140829142
    phase_crossings:
    - freq_hz: -130.5808908238546
      gain_margin_db: 17.18338354964103
    - freq_hz: 130.58089082385462
      gain_margin_db: 5.60886589970672
  freq_range_hz:
  - 0.0015485325334083986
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
    disk_margin_db: 3.1127040688088026
    disk_margin_deg: 20.106825855806623
    sensitivity_peak_db: 10.036878973298249
    complementary_peak_db: 8.233213445458613
    min_damping: 0.04082939121232029
    min_decay_rate_per_s: 36.53213898490879
    simultaneous_gain_margin_hz: 100.65842420897408
    simultaneous_phase_margin_hz: 61.41958729613032
    disk_margin_alpha: 0.35457670933753765
    disk_margin_hz: 74.14890487557702
    sensitivity_peak_hz: 76.29534754393153
    complementary_peak_hz: 70.89229724065687
    cross_error_pct:
      '20': 12.462215638852452
    overshoot_pct: 39.44375520868206
    settling_time_s: 0.03991670846510676
    peak_time_s: 0.009307932522041464
    poles:
    - re: -36.53213898490879
      im: -0.09938471135313891
      freq_hz: 5.814292016764951
      damping: 0.9999962995328547
    - re: -36.53213898490879
      im: 0.09938471135313891
      freq_hz: 5.814292016764951
      damping: 0.9999962995328547
    - re: -120.70565102609297
      im: -309.9601852866922
      freq_hz: 52.94029574631509
      damping: 0.36287861163422347
    - re: -120.70565102609297
      im: 309.9601852866922
      freq_hz: 52.94029574631509
      damping: 0.36287861163422347
    - re: -113.68211604331775
      im: -453.25166647326853
      freq_hz: 74.37164151653597
      damping: 0.24327916313932132
    - re: -113.68211604331775
      im: 453.25166647326853
      freq_hz: 74.37164151653597
      damping: 0.24327916313932132
    - re: -1007.1089313280522
      im: -88.33725385711367
      freq_hz: 160.9017803147976
      damping: 0.9961752091198873
    - re: -1007.1089313280522
      im: 88.33725385711367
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
      - freq_hz: 214.84386286167745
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
      - freq_hz: 233.8685439136605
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
  convex_solves: 91
  clarabel_iterations: 0
  outer_iterations: 12
  evaluations: 656
  grid_refinements: 0
  grid_points: 385

generated_by: dtg-synth 0.1.0 from specs/mg4_lead_lag.yaml; regenerate with `dtg-synth specs/mg4_lead_lag.yaml`
name: mg4_lead_lag
gyro: MG-4
controller:
  structure: pi_lead_lag
  params:
    K: 0.3605306703813177
    T1: 0.046354810031013036
    T2: 0.0007188750307373684
    T3: 0.0
    T4: 0.0007188750317767484
  num:
  - 0.01671233073587976
  - 0.3605306703813177
  den:
  - 2.3955299478810954e-8
  - 0.000066646631019919
  - 0.046354810031013036
  - 0.0
  implied_amplifier_gain_a_per_v: 4.622188081811766
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 5.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
  disk_margin_deg: 40.0
  sensitivity_peak_db: 4.5
  complementary_peak_db: 4.5
  settling_time_s: 0.2
  settling_band_pct: 0.1
status: met
objective:
  name: min_cross_error
  value: 4.583640002457718
  unit: '%'
implied_amplifier_gain_a_per_v: 4.622188081811766
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -23.860880892806165
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.00000000003947
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.74096721703776
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 217.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 65.83080210756317
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 37.46 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 4.583640002457718
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.662327274598671
  unit: dB
  met: true
  note: max |main| (loop outputs), at 9.325 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.00884070307316
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7281, at 470.4 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.8754379505047964
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 468.1 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.8082024586082386
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.1 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.1999999999740303
  unit: s
  met: true
  note: main-channel unit step (loop outputs) to ±0.1000 %
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.00000000003947
  unit: Hz
  sensitivity: 0.010733232932747706
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.06439939759648623
- constraint: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.00884070307316
  unit: deg
  sensitivity: 0.014448417920933158
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.05779367168373263
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.1999999999740303
  unit: s
  sensitivity: -5.14836660504601
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.10296733210092023
metrics:
  stable: true
  bandwidth_hz: 60.00000000003947
  bandwidth_above_range: false
  peak_db: 0.662327274598671
  peak_hz: 9.324604754934676
  gain_margin_db: 18.74096721703776
  gain_margin_hz: 217.93400012958583
  phase_margin_deg: 65.83080210756317
  phase_margin_hz: 37.46016154848428
  simultaneous_gain_margin_db: 15.70179446576196
  simultaneous_phase_margin_deg: 40.012279807705
  disk_margin_db: 6.628298697503602
  disk_margin_deg: 40.00884070307316
  sensitivity_peak_db: 3.8754379505047964
  complementary_peak_db: 3.8082024586082386
  min_damping: 0.009887212776507556
  min_decay_rate_per_s: 23.860880892806165
  simultaneous_gain_margin_hz: 217.9340001295858
  simultaneous_phase_margin_hz: 470.4244170045937
  disk_margin_alpha: 0.7281152135232262
  disk_margin_hz: 470.3500245598969
  sensitivity_peak_hz: 468.0518111348301
  complementary_peak_hz: 472.09467802498824
  cross_error_pct:
    '20': 4.583640002457718
  overshoot_pct: 8.21341609021926
  settling_time_s: 0.07449080028358797
  settling_time_0p1_pct_s: 0.1999999999740303
  peak_time_s: 0.015089977129134326
  poles:
  - re: -23.860880892806165
    im: -0.02242546491064693
    freq_hz: 3.79757881782333
    damping: 0.9999995583485287
  - re: -23.860880892806165
    im: 0.02242546491064693
    freq_hz: 3.79757881782333
    damping: 0.9999995583485287
  - re: -338.9861271013847
    im: -147.59394028868994
    freq_hz: 58.843343937386784
    damping: 0.9168635593716539
  - re: -338.9861271013847
    im: 147.59394028868994
    freq_hz: 58.843343937386784
    damping: 0.9168635593716539
  - re: -555.6565405662584
    im: -287.923687693865
    freq_hz: 99.60280025883225
    damping: 0.8878815140001077
  - re: -555.6565405662584
    im: 287.923687693865
    freq_hz: 99.60280025883225
    damping: 0.8878815140001077
  - re: -1834.2839228441533
    im: -107.39881655890848
    freq_hz: 292.4353312842867
    damping: 0.9982902957469223
  - re: -1834.2839228441533
    im: 107.39881655890848
    freq_hz: 292.4353312842867
    damping: 0.9982902957469223
  - re: -29.33725547971743
    im: -2967.0466436887964
    freq_hz: 472.24322282625195
    damping: 0.009887212776507556
  - re: -29.33725547971743
    im: 2967.0466436887964
    freq_hz: 472.24322282625195
    damping: 0.009887212776507556
  loop_at_a_time:
    gain_margin_db: 18.74096721703776
    gain_margin_hz: 217.93400012958583
    phase_margin_deg: 65.83080210756317
    phase_margin_hz: 37.46016154848428
    gain_crossings:
    - freq_hz: 37.46016154848428
      phase_margin_deg: 65.83080210756317
    - freq_hz: 472.15865275508605
      phase_margin_deg: -80.34603583182889
    - freq_hz: 477.41681274947763
      phase_margin_deg: -178.92976622566073
    phase_crossings:
    - freq_hz: 217.93400012958583
      gain_margin_db: 18.74096721703776
  simultaneous:
    gain_margin_db: 15.70179446576196
    gain_margin_hz: 217.9340001295858
    phase_margin_deg: 40.012279807705
    phase_margin_hz: 470.4244170045937
    gain_crossings:
    - freq_hz: -34.94563408610411
      phase_margin_deg: -66.44919687067215
    - freq_hz: 40.59254748840285
      phase_margin_deg: 64.38580321390707
    - freq_hz: 470.4244170045937
      phase_margin_deg: -40.012279807705
    - freq_hz: 483.99494178051765
      phase_margin_deg: 138.75523925995626
    phase_crossings:
    - freq_hz: -217.93400012958577
      gain_margin_db: 24.26269448702163
    - freq_hz: 217.9340001295858
      gain_margin_db: 15.70179446576196
  freq_range_hz:
  - 0.003433407298733723
  - 477464.829275686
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
  convex_solves: 201
  clarabel_iterations: 92
  outer_iterations: 63
  evaluations: 1507
  grid_refinements: 0
  grid_points: 385

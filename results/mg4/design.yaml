generated_by: dtg-synth 0.1.0 from specs/mg4.yaml; regenerate with `dtg-synth specs/mg4.yaml`
name: mg4
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.36053067028673347
    T1: 0.04635481002847252
    T2: 0.0007188750320239517
  num:
  - 0.016712330730579393
  - 0.36053067028673347
  den:
  - 2.395529952860892e-8
  - 0.00006664663108736477
  - 0.04635481002847252
  - 0.0
  implied_amplifier_gain_a_per_v: 4.622188080599147
loop:
  K: 0.36053067028673347
  T1: 0.04635481002847252
  T2: 0.0007188750320239517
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
  value: 4.583640003181376
  unit: '%'
implied_amplifier_gain_a_per_v: 4.622188080599147
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -23.860880894897672
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.00000000003944
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 18.740967215115113
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 217.9 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 65.83080209123075
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 37.46 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 4.583640003181376
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.6623272749411853
  unit: dB
  met: true
  note: max |main| (loop outputs), at 9.325 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.00884075157922
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7281, at 470.4 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 3.8754379416835434
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 468.1 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.80820244991487
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 472.1 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19999999997201912
  unit: s
  met: true
  note: main-channel unit step (loop outputs) to ±0.1000 %
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.00000000003944
  unit: Hz
  sensitivity: 0.010733231652290625
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.06439938991374375
- constraint: disk_margin_deg
  kind: min
  limit: 40.0
  value: 40.00884075157922
  unit: deg
  sensitivity: 0.014448425553202028
  sensitivity_unit: '% per deg'
  relaxed_limit: 36.0
  objective_change: -0.057793702212808114
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.19999999997201912
  unit: s
  sensitivity: -5.148366813342247
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.10296733626684496
metrics:
  stable: true
  bandwidth_hz: 60.00000000003944
  bandwidth_above_range: false
  peak_db: 0.6623272749411853
  peak_hz: 9.324604553898192
  gain_margin_db: 18.740967215115113
  gain_margin_hz: 217.93399989318246
  phase_margin_deg: 65.83080209123075
  phase_margin_hz: 37.460161537106956
  simultaneous_gain_margin_db: 15.70179446637463
  simultaneous_phase_margin_deg: 40.01227985619687
  disk_margin_db: 6.628298707104018
  disk_margin_deg: 40.00884075157922
  sensitivity_peak_db: 3.8754379416835434
  complementary_peak_db: 3.80820244991487
  min_damping: 0.00988721276443897
  min_decay_rate_per_s: 23.860880894897672
  simultaneous_gain_margin_hz: 217.93399989318252
  simultaneous_phase_margin_hz: 470.4244170193195
  disk_margin_alpha: 0.728115214482022
  disk_margin_hz: 470.35002458755906
  sensitivity_peak_hz: 468.0518113471638
  complementary_peak_hz: 472.09467795247997
  cross_error_pct:
    '20': 4.583640003181376
  overshoot_pct: 8.213416096509917
  settling_time_s: 0.07449080029342653
  settling_time_0p1_pct_s: 0.19999999997201912
  peak_time_s: 0.01508997704030616
  poles:
  - re: -23.860880894897672
    im: -0.0224254649210428
    freq_hz: 3.7975788181562056
    damping: 0.9999995583485284
  - re: -23.860880894897672
    im: 0.0224254649210428
    freq_hz: 3.7975788181562056
    damping: 0.9999995583485284
  - re: -338.9861269501717
    im: -147.59394058210125
    freq_hz: 58.84334393396309
    damping: 0.9168635590160108
  - re: -338.9861269501717
    im: 147.59394058210125
    freq_hz: 58.84334393396309
    damping: 0.9168635590160108
  - re: -555.6565395095618
    im: -287.92368774858284
    freq_hz: 99.60280011351625
    damping: 0.8878815136069951
  - re: -555.6565395095618
    im: 287.92368774858284
    freq_hz: 99.60280011351625
    damping: 0.8878815136069951
  - re: -1834.2839211168994
    im: -107.39881641373206
    freq_hz: 292.43533100850516
    damping: 0.998290295748321
  - re: -1834.2839211168994
    im: 107.39881641373206
    freq_hz: 292.43533100850516
    damping: 0.998290295748321
  - re: -29.33725544482884
    im: -2967.0466437823184
    freq_hz: 472.2432228410808
    damping: 0.00988721276443897
  - re: -29.33725544482884
    im: 2967.0466437823184
    freq_hz: 472.2432228410808
    damping: 0.00988721276443897
  loop_at_a_time:
    gain_margin_db: 18.740967215115113
    gain_margin_hz: 217.93399989318246
    phase_margin_deg: 65.83080209123075
    phase_margin_hz: 37.460161537106956
    gain_crossings:
    - freq_hz: 37.460161537106956
      phase_margin_deg: 65.83080209123075
    - freq_hz: 472.1586527699973
      phase_margin_deg: -80.34603592860987
    - freq_hz: 477.4168127496716
      phase_margin_deg: -178.9297662268378
    phase_crossings:
    - freq_hz: 217.93399989318246
      gain_margin_db: 18.740967215115113
  simultaneous:
    gain_margin_db: 15.70179446637463
    gain_margin_hz: 217.93399989318252
    phase_margin_deg: 40.01227985619687
    phase_margin_hz: 470.4244170193195
    gain_crossings:
    - freq_hz: -34.94563407637199
      phase_margin_deg: -66.44919685490203
    - freq_hz: 40.59254747466728
      phase_margin_deg: 64.3858031972086
    - freq_hz: 470.4244170193195
      phase_margin_deg: -40.01227985619687
    - freq_hz: 483.9949417677402
      phase_margin_deg: 138.7552392148246
    phase_crossings:
    - freq_hz: -217.93399989318252
      gain_margin_db: 24.262694476769646
    - freq_hz: 217.93399989318252
      gain_margin_db: 15.70179446637463
  freq_range_hz:
  - 0.003433407298921894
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
  convex_solves: 318
  clarabel_iterations: 186
  outer_iterations: 37
  evaluations: 2260
  grid_refinements: 0
  grid_points: 385

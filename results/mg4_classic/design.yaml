generated_by: dtg-synth 0.1.0 from specs/mg4_classic.yaml; regenerate with `dtg-synth specs/mg4_classic.yaml`
name: mg4_classic
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.4098069300744268
    T1: 0.3
    T2: 0.0005119533417107772
  num:
  - 0.12294207902232804
  - 0.4098069300744268
  den:
  - 7.862886722664954e-8
  - 0.0003071720050264663
  - 0.3
  - 0.0
  implied_amplifier_gain_a_per_v: 5.25393500095419
loop:
  K: 0.4098069300744268
  T1: 0.3
  T2: 0.0005119533417107772
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 5.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
status: met
objective:
  name: min_cross_error
  value: 3.9114204525811544
  unit: '%'
implied_amplifier_gain_a_per_v: 5.25393500095419
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -3.374879058031526
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.00000009363005
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 17.814494270551812
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 310.3 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.01124104980363
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 464.7 Hz
- requirement: cross_error_pct
  kind: max
  limit: 5.0
  value: 3.9114204525811544
  unit: '%'
  met: true
  note: at 20 Hz (loop outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.09660403556534664
  unit: dB
  met: true
  note: max |main| (loop outputs), at 2.270 Hz
active_constraints:
- constraint: bandwidth_hz
  kind: min
  limit: 60.0
  value: 60.00000009363005
  unit: Hz
  sensitivity: 0.013653881342972381
  sensitivity_unit: '% per Hz'
  relaxed_limit: 54.0
  objective_change: -0.08192328805783429
- constraint: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.01124104980363
  unit: deg
  sensitivity: 0.0013591837353316176
  sensitivity_unit: '% per deg'
  relaxed_limit: 40.5
  objective_change: -0.0061163268089922795
- constraint: search.T1
  kind: max
  limit: 0.3
  value: 0.3
  unit: s
  sensitivity: -0.08064442485744838
  sensitivity_unit: '% per unit relative change'
  relaxed_limit: 0.33
  objective_change: -0.007686234633379777
metrics:
  stable: true
  bandwidth_hz: 60.00000009363005
  bandwidth_above_range: false
  peak_db: 0.09660403556534664
  peak_hz: 2.269601624618242
  gain_margin_db: 17.814494270551812
  gain_margin_hz: 310.34685844120185
  phase_margin_deg: 45.01124104980363
  phase_margin_hz: 464.73648495721085
  simultaneous_gain_margin_db: 13.958170993256067
  simultaneous_phase_margin_deg: 22.3728524507261
  disk_margin_db: 3.4795510774697407
  disk_margin_deg: 22.36221758067076
  sensitivity_peak_db: 8.445702887034045
  complementary_peak_db: 8.345779494268772
  min_damping: 0.012314721588832605
  min_decay_rate_per_s: 3.374879058031526
  simultaneous_gain_margin_hz: 310.34685844120173
  simultaneous_phase_margin_hz: 463.57193037969466
  disk_margin_alpha: 0.39532542751776095
  disk_margin_hz: 463.38437317747014
  sensitivity_peak_hz: 462.1394123619278
  complementary_peak_hz: 464.5466500609514
  cross_error_pct:
    '20': 3.9114204525811544
  overshoot_pct: 1.2377325205777945
  settling_time_s: 0.009569915286054529
  settling_time_0p1_pct_s: 0.751232511948163
  peak_time_s: 0.019657859951867033
  poles:
  - re: -3.374879058031526
    im: -0.0000479149088026784
    freq_hz: 0.5371286844771713
    damping: 0.9999999998992153
  - re: -3.374879058031526
    im: 0.0000479149088026784
    freq_hz: 0.5371286844771713
    damping: 0.9999999998992153
  - re: -390.66904452275963
    im: -104.06701032986768
    freq_hz: 64.34511428832984
    damping: 0.966303506279759
  - re: -390.66904452275963
    im: 104.06701032986768
    freq_hz: 64.34511428832984
    damping: 0.966303506279759
  - re: -990.1826232961962
    im: -348.9746098859348
    freq_hz: 167.0933560331626
    damping: 0.9431401870342037
  - re: -990.1826232961962
    im: 348.9746098859348
    freq_hz: 167.0933560331626
    damping: 0.9431401870342037
  - re: -2486.4184008534758
    im: -164.85448152899917
    freq_hz: 396.5946213588351
    damping: 0.9978092434401106
  - re: -2486.4184008534758
    im: 164.85448152899917
    freq_hz: 396.5946213588351
    damping: 0.9978092434401106
  - re: -35.961059208895314
    im: -2919.9468340579974
    freq_hz: 464.7592144597213
    damping: 0.012314721588832605
  - re: -35.961059208895314
    im: 2919.9468340579974
    freq_hz: 464.7592144597213
    damping: 0.012314721588832605
  loop_at_a_time:
    gain_margin_db: 17.814494270551812
    gain_margin_hz: 310.34685844120185
    phase_margin_deg: 45.01124104980363
    phase_margin_hz: 464.73648495721085
    gain_crossings:
    - freq_hz: 42.847416181997964
      phase_margin_deg: 73.90534143031118
    - freq_hz: 464.73648495721085
      phase_margin_deg: -45.01124104980363
    - freq_hz: 477.2889926395825
      phase_margin_deg: -178.70774887121482
    phase_crossings:
    - freq_hz: 310.34685844120185
      gain_margin_db: 17.814494270551812
  simultaneous:
    gain_margin_db: 13.958170993256067
    gain_margin_hz: 310.34685844120173
    phase_margin_deg: 22.3728524507261
    phase_margin_hz: 463.57193037969466
    gain_crossings:
    - freq_hz: -39.52259818773018
      phase_margin_deg: -74.74041003281422
    - freq_hz: 47.165337563162176
      phase_margin_deg: 72.10169762665618
    - freq_hz: 463.57193037969466
      phase_margin_deg: -22.3728524507261
    - freq_hz: 489.64611556155876
      phase_margin_deg: 154.7611015943418
    phase_crossings:
    - freq_hz: -310.34685844120173
      gain_margin_db: 27.426156309676234
    - freq_hz: 310.34685844120173
      gain_margin_db: 13.958170993256067
  freq_range_hz:
  - 0.0005305164769729845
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
  convex_solves: 240
  clarabel_iterations: 242
  outer_iterations: 46
  evaluations: 2136
  grid_refinements: 0
  grid_points: 385
